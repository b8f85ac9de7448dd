#!/usr/bin/env bash
# The thesis's side kick optimization at its own scale (table 3.1: 500 iterations x 5
# experiments = 2,500 experiments) on the embedded simulator with two threads; prints the wall
# and simulated time. The thesis needed about five hours for it on SimSpark.
#   bench/side_kick_optimization.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/bin/skillforge" optimize "$root/configs/thesis/side_kick_hcr.cfg" --out "$out/run" > /dev/null
grep -E '"(evaluations|simulated_time_s|wall_time_s)"' "$out/run/summary.json"
