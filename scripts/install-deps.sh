#!/usr/bin/env bash
# Installs SkillForge's build and test dependencies from Debian 12's packages.
# Safe to run again: apt-get skips what is already there. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libsimbody-dev libeigen3-dev libboost-dev
  libconfig++-dev liblua5.4-dev libtinyxml2-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # Optional for a build, installed so tests and benchmarks cover them: the pagmo2 bridge
  # plugin and its test, and the peers of bench/optimizers (pagmo2 and NLopt).
  libpagmo-dev libnlopt-cxx-dev
  # The replay viewer's browser test: Debian's Chromium, driven headless by playwright-core.
  chromium
  # The mpi executor plugin and its test (Open MPI).
  libopenmpi-dev openmpi-bin
  # The ode simulator, the official server's twin: the server's own engine, ODE 0.16.
  libode-dev
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# Node.js and npm bundle the replay viewer (three.js from the npm registry): Debian's, unless the
# machine already has a node and an npm of its own.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

node_major="$(node -p 'process.versions.node.split(".")[0]')"
if [ "$node_major" -lt 20 ]; then
  echo "install-deps: Node.js $(node --version) is too old: the viewer's browser test (playwright-core) needs 20 or later" >&2
  exit 1
fi

# The viewer's npm packages, exactly as kernel/viewer/package-lock.json pins them; done again
# only when the lock file changed (the stamp is a copy of the lock it installed).
viewer="$(cd "$(dirname "$0")/.." && pwd)/kernel/viewer"
stamp="$viewer/node_modules/.skillforge-installed-lock.json"
if ! cmp -s "$viewer/package-lock.json" "$stamp" 2>/dev/null; then
  echo "install-deps: npm ci in kernel/viewer"
  npm ci --prefix "$viewer" --no-audit --no-fund --loglevel=error
  cp "$viewer/package-lock.json" "$stamp"
fi
