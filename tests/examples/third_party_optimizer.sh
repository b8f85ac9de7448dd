#!/usr/bin/env bash
# Installs SkillForge to a fresh prefix, builds examples/third_party_optimizer against that
# installed SDK only, and runs it through the installed kernel on a benchmark problem.
set -euo pipefail
source_dir=$1 build_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix

cmake --install "$build_dir" --prefix "$prefix" > "$work/install.log"
# Only the installed package may be found: no path into the source or build tree.
cmake -S "$source_dir/examples/third_party_optimizer" -B "$work/build" -G Ninja \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
plugin=$work/build/skillforge_optimizer_one_plus_one.so
test -f "$plugin"

cat > "$work/run.cfg" <<CFG
name = "third-party";
plugins = [ "$plugin" ];
problem = { function = "sphere"; dimension = 5; shift = true; };
algorithm = { name = "one_plus_one"; initialStep = 0.1; };
budget = { evaluations = 600; };
CFG

"$prefix/bin/skillforge" plugins --json > "$work/plugins.json"
grep -q '"name": "random"' "$work/plugins.json"   # the installed kernel finds its own plugins

"$prefix/bin/skillforge" check "$work/run.cfg"
"$prefix/bin/skillforge" optimize "$work/run.cfg" --out "$work/run" > "$work/optimize.log"
python3 - "$work/run/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["algorithm"]["name"] == "one_plus_one", s["algorithm"]
assert 0 < s["evaluations"] <= 600, s["evaluations"]  # stops early once converged
# A (1+1)-ES gets a 5-D sphere close to its optimum in 600 evaluations; random search does not.
assert s["best"]["data"]["f"] < 1e-3, s["best"]
print("third-party plugin: best f =", s["best"]["data"]["f"])
PY
