#!/usr/bin/env bash
# The odds that executed plans reach their goal: each plan config executed with --seed 1..N on one
# simulator (beam noise gives each seed its own run), two at a time; one line per run and a tally
# per config. On the server each noise-free run is one deterministic, chaotic trajectory, so one
# run says little: the odds over seeds are what to compare when a walk or a domain changes.
#   bench/plan_odds.sh SIMULATOR_FILE SEEDS CONFIG... [--build DIR] [--keep DIR]
#   bench/plan_odds.sh configs/simulation/ode_beam_noise.cfg 12 configs/plan_exp*_simspark.cfg
# SEEDS is N (seeds 1..N) or FIRST-LAST (more runs to add to an earlier tally: 25-48).
# --keep DIR keeps each run's JSON as DIR/<config>_<seed>.json (scripts/lead_ins_from_plans.py reads them).
# (the server's simulator files need /opt/rcssserver3d/bin on PATH; the JSON is read with python3.)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 3 ] || { echo "usage: bench/plan_odds.sh SIMULATOR_FILE SEEDS(N or FIRST-LAST) CONFIG... [--build DIR] [--keep DIR]" >&2; exit 2; }
simulator=$1 seeds=$2; shift 2
case $seeds in
  *-*) first=${seeds%-*} last=${seeds#*-} ;;
  *) first=1 last=$seeds ;;
esac
[[ $first =~ ^[0-9]+$ && $last =~ ^[0-9]+$ ]] || { echo "bench/plan_odds.sh: SEEDS is N or FIRST-LAST, not $seeds" >&2; exit 2; }
build=$root/build keep="" configs=()
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --keep) keep=$(mkdir -p "$2" && cd "$2" && pwd); shift 2 ;;
    *) configs+=("$1"); shift ;;
  esac
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run_one() {  # config seed: writes the line "config seed reached fell duration [the behaviour it fell in]"
  local name json
  name=$(basename "$1" .cfg)
  json=${keep:-$out}/${name}_$2.json
  "$build/bin/skillforge" plan "$1" --execute --json --simulator "$simulator" --seed "$2" --out "$out/${name}_$2" > "$json" 2>/dev/null || true
  python3 -c '
import json, sys
name, seed = sys.argv[1:3]
try:
    e = json.load(open(sys.argv[3]))["execution"]
except (ValueError, KeyError):
    print(name, seed, "error", "-", "-"); sys.exit()
fell_in = e["executed"][-1] if e["fell"] and e["executed"] else ""
print(name, seed, "yes" if e["reached_goal"] else "no", "yes" if e["fell"] else "no", round(e["executed_duration_s"], 1), fell_in)
' "$name" "$2" "$json" > "$out/${name}_$2.line"   # a file each: two runs never write into one line
}
export -f run_one
export build simulator out keep

for config in "${configs[@]}"; do
  for seed in $(seq "$first" "$last"); do echo "$config $seed"; done
done | xargs -P 2 -n 2 bash -c 'run_one "$0" "$1"'
cat "$out"/*.line | sort -k1,1 -k2,2n | tee "$out/runs"
echo "config: reached of runs (falls)"; echo "falls in: $(awk '$4 == "yes" { print $6 }' "$out/runs" | sort | uniq -c | tr -s ' ' | paste -sd,)"
awk '{ n[$1]++; if ($3 == "yes") r[$1]++; if ($4 == "yes") f[$1]++ }
     END { for (c in n) printf "%s: %d of %d (%d fall)\n", c, r[c], n[c], f[c] }' "$out/runs" | sort
