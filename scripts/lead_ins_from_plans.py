#!/usr/bin/env python3
"""Lead-ins for tuning one walk in the states plans bring it in (experiment.leadIn of
configs/walk/sequenced/optimize_<Action>_in_plans.cfg), drawn from executed plans.

Reads the JSON of `skillforge plan CONFIG --execute --json` runs (bench/plan_odds.sh --keep DIR
writes them) and prints a config include: for every time the action was executed, the up to
DEPTH behaviours before it; first every context that preceded a fall in the action, then the
others by how often they came (ties by name, so the output is the same for the same runs).

  scripts/lead_ins_from_plans.py RotRight 24 runs/*.json > configs/walk/sequenced/lead_ins_RotRight_in_plans.inc
"""
import argparse
import collections
import json
import sys


def contexts(runs, action, depth):
    """(context, fell) for every execution of `action` in the runs, context = the behaviours before it."""
    for path in runs:
        try:
            with open(path) as f:
                execution = json.load(f)["execution"]
        except (OSError, ValueError, KeyError) as error:
            sys.exit(f"{path}: not the JSON of plan --execute --json ({error})")
        executed = execution["executed"]
        for i, name in enumerate(executed):
            if name == action:
                fell_here = execution["fell"] and i == len(executed) - 1
                yield tuple(executed[max(0, i - depth):i]), fell_here


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("action")
    parser.add_argument("count", type=int, help="how many lead-ins (the optimization's numExp)")
    parser.add_argument("runs", nargs="+", help="plan --execute --json outputs")
    parser.add_argument("--depth", type=int, default=4, help="behaviours before the action (default 4)")
    parser.add_argument("--about", help="where the runs came from (configs, simulator, seeds, date), for the header")
    parser.add_argument("--behaviours", default="../../../behaviors/walk/",
                        help="path from the including config to the walks (default: from configs/walk/sequenced)")
    args = parser.parse_args()

    seen = collections.Counter()
    before_fall = []
    for context, fell in contexts(args.runs, args.action, args.depth):
        seen[context] += 1
        if fell and context not in before_fall:
            before_fall.append(context)
    if not seen:
        sys.exit(f"{args.action} was never executed in these {len(args.runs)} runs")
    chosen = before_fall[:args.count]
    by_frequency = sorted(seen, key=lambda c: (-seen[c], c))
    chosen += [c for c in by_frequency if c not in chosen][:args.count - len(chosen)]

    print(f"# Lead-ins of {args.action} drawn from {len(args.runs)} executed plans by scripts/lead_ins_from_plans.py,")
    print(f"# up to {args.depth} behaviours each: the {min(len(before_fall), args.count)} contexts that preceded a fall in {args.action}, then the")
    print(f"# others by how often they came ({sum(seen.values())} executions of {args.action}); included in the experiment group.")
    if args.about:
        print(f"# The runs: {args.about}.")
    print(f"numExp = {len(chosen)};")
    items = ["[" + ", ".join(f'"{args.behaviours}{name}.xml"' for name in c) + "]" if c else '""' for c in chosen]
    print("leadIn = (" + ",\n          ".join(items) + ");")


if __name__ == "__main__":
    main()
