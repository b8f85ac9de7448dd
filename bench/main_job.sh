#!/usr/bin/env bash
# The README's main job in full (configs/thesis/side_kick_cmaes.cfg: 1,500 candidates x 10
# experiments, then the start and the best on 50 fresh experiments each), timed, and held to the
# README's claims on the validation: the objective (eq. 3.1) at least 1.3 times the hand-made
# kick's, the kick more than 1.1 times as long, faster, falling in at most 2% of the experiments.
# Exit 1 when a claim fails. About 2.5 minutes on two cores (tests/ runs its first 300 candidates).
#   bench/main_job.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/bin/skillforge" optimize "$root/configs/thesis/side_kick_cmaes.cfg" --out "$out/run" > /dev/null
python3 - "$out/run/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
v = s["validation"]; a = v["initial"]; b = v["best"]
claims = {
    "validated fitness >= 1.3x the start's": b["fitness"] >= 1.3 * a["fitness"],
    "ball distance > 1.1x": b["behaviour"]["ball_distance_m"] > 1.1 * a["behaviour"]["ball_distance_m"],
    "faster": b["behaviour"]["behaviour_duration_s"] < a["behaviour"]["behaviour_duration_s"],
    "falls <= 2%": b["behaviour"]["fell_fraction"] <= 0.02,
}
print(f"wall {s['wall_time_s']:.0f} s, simulated {s['simulated_time_s']:.0f} s, {s['evaluations']} evaluations")
print(f"validated fitness {a['fitness']:.2f} -> {b['fitness']:.2f}, ball {a['behaviour']['ball_distance_m']:.2f} -> "
      f"{b['behaviour']['ball_distance_m']:.2f} m, {a['behaviour']['behaviour_duration_s']:.2f} -> "
      f"{b['behaviour']['behaviour_duration_s']:.2f} s, falls {b['behaviour']['fell_fraction']:.0%}")
for claim, ok in claims.items(): print(("holds  " if ok else "FAILS  ") + claim)
sys.exit(0 if all(claims.values()) else 1)
PY
