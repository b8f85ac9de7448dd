#!/usr/bin/env bash
# The simspark simulator against a real rcssserver3d, when one is on PATH: the hand-made side
# kick must kick the ball to the left. rcssserver3d is not in Debian 12's archive: without it the
# test is reported as skipped (exit 77), saying why.
#   real_server_test.sh SKILLFORGE_EXE SOURCE_DIR WORK_DIR
set -uo pipefail
exe=$1 src=$2 work=$3
if ! command -v rcssserver3d > /dev/null; then
  echo "SKIPPED: rcssserver3d is not on PATH (it is not in Debian 12's archive); install it to run this test"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$src/scripts/simspark-settings.sh" "$work/settings" || exit 1
sed -e "s|^simulator = .*|simulator = { name = \"simspark\"; serverSettings = \"$work/settings\"; };|" \
    -e "s|\"\\.\\./\\.\\./behaviors|\"$src/behaviors|g" "$src/configs/kicks/side_kick_left.cfg" > "$work/side.cfg"
"$exe" run "$work/side.cfg" --json > "$work/out.json" || { cat "$work/out.json"; exit 1; }
python3 - "$work/out.json" <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))[0]
assert not e.get("failure"), e.get("failure")
y = e["ball_displacement_m"]["y"]
print(f"the side kick on rcssserver3d: ball {y:.2f} m to the left, fell: {e['fell']}")
assert y > 0.3, "the ball did not go left"
PY
