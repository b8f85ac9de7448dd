#!/usr/bin/env bash
# The README's main job cut to 200 candidates (--budget 200) on the threads and on the processes
# executor, two workers each: the wall time of each and whether their logs agree (they must).
#   bench/executors.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for executor in threads processes; do
  { cat "$root/configs/thesis/side_kick_cmaes.cfg" | sed "s|\"\\.\\./|\"$root/configs/|g; /numThread/d"
    echo "executor = { name = \"$executor\"; $( [ $executor = threads ] && echo 'threads = 2;' || echo 'processes = 2;') };"; } > "$out/$executor.cfg"
  start=$(date +%s.%N)
  "$build/bin/skillforge" optimize "$out/$executor.cfg" --budget 200 --out "$out/$executor" > /dev/null
  echo "$executor: $(echo "$(date +%s.%N) - $start" | bc) s"
done
cmp -s "$out/threads/log.csv" "$out/processes/log.csv" && echo "the logs agree" || { echo "the logs differ"; exit 1; }
