#!/usr/bin/env bash
# Records every recording's run.cfg below this folder on the official server, rcssserver3d:
# server.csv, every cycle as `skillforge run --trace` writes it, and outcome.json, what the
# experiment measured (`run --json`). Run it again whenever a recorded behaviour changes.
#   tests/data/server-recordings/record.sh [SKILLFORGE_EXE] [NAME...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../../build/bin/skillforge}
shift || true
server=$here/../../../configs/simulation/simspark.cfg
for cfg in "$here"/*/*/run.cfg; do
  dir=$(dirname "$cfg")
  name=$(basename "$dir")
  if [ $# -gt 0 ] && [[ ! " $* " == *" $name "* ]]; then continue; fi
  status=0
  "$exe" run "$cfg" --simulator "$server" --trace "$dir/server.csv" --json > "$dir/outcome.json" || status=$?
  [ "$status" -le 1 ] || { echo "record.sh: $cfg: skillforge exited with $status" >&2; exit 1; }
  echo "recorded $(basename "$(dirname "$dir")")/$name"
done
