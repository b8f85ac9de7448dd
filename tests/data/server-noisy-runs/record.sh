#!/usr/bin/env bash
# Runs every walk's run.cfg below this folder 24 times on the official server, rcssserver3d, each
# run beamed a little off (configs/simulation/simspark_beam_noise.cfg, copied here as
# server_simulator.cfg: the measurement adds its beam noise to the simulator it measures), and
# writes what each run measured to outcomes.json (`skillforge run --json`). Run it again whenever
# a recorded walk changes (README.md).
#   tests/data/server-noisy-runs/record.sh [SKILLFORGE_EXE] [NAME...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../../build/bin/skillforge}
shift || true
cp "$here/../../../configs/simulation/simspark_beam_noise.cfg" "$here/server_simulator.cfg"
for cfg in "$here"/*/run.cfg; do
  dir=$(dirname "$cfg")
  name=$(basename "$dir")
  if [ $# -gt 0 ] && [[ ! " $* " == *" $name "* ]]; then continue; fi
  status=0
  "$exe" run "$cfg" --simulator "$here/server_simulator.cfg" --experiments 24 --json > "$dir/outcomes.json" || status=$?
  [ "$status" -le 1 ] || { echo "record.sh: $cfg: skillforge exited with $status" >&2; exit 1; }
  echo "recorded $name"
done
