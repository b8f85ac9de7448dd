#!/usr/bin/env bash
# The kernel knows interfaces only and plugins know the SDK only: no plugin source includes a
# kernel header, the kernel includes no plugin header and names no plugin but in its table of
# defaults. One pass over the includes (a grep per file and header took minutes on a busy machine).
set -euo pipefail
root=$1
cd "$root"
status=0

# "file<TAB>included path" for every #include of the given sources.
includes() { grep -HoE '#include *["<][^">]+[">]' "$@" | sed -E 's/:#include *["<]([^">]+)[">]$/\t\1/' || true; }
# The lines of `includes` whose included file's name is one of the headers in $1 (a file of names).
offending() { awk -F'\t' 'NR == FNR { h[$0] = 1; next } { n = $2; sub(/.*\//, "", n); if (n in h) print $1 " -> " $2 }' "$1" -; }

kernel_headers=$(mktemp); plugin_headers=$(mktemp)
trap 'rm -f "$kernel_headers" "$plugin_headers"' EXIT
find kernel -name '*.hpp' -printf '%f\n' | sort -u > "$kernel_headers"
find plugins examples -name '*.hpp' -printf '%f\n' 2>/dev/null | sort -u > "$plugin_headers"
mapfile -t plugin_sources < <(find plugins examples \( -name '*.cpp' -o -name '*.hpp' \))
mapfile -t kernel_sources < <(find kernel \( -name '*.cpp' -o -name '*.hpp' \))

plugin_includes=$(includes "${plugin_sources[@]}")
kernel_includes=$(includes "${kernel_sources[@]}")
bad=$(offending "$kernel_headers" <<< "$plugin_includes")
[ -z "$bad" ] || { echo "plugin source includes a kernel header: $bad"; status=1; }
bad=$(awk -F'\t' '$2 ~ /^(kernel|src)\// { print $1 " -> " $2 }' <<< "$plugin_includes")
[ -z "$bad" ] || { echo "plugin source includes from the kernel tree: $bad"; status=1; }
bad=$(offending "$plugin_headers" <<< "$kernel_includes")
[ -z "$bad" ] || { echo "kernel source includes a plugin header: $bad"; status=1; }
bad=$(awk -F'\t' '$2 ~ /plugins\// { print $1 " -> " $2 }' <<< "$kernel_includes")
[ -z "$bad" ] || { echo "kernel source includes from the plugin tree: $bad"; status=1; }

# Nor does the kernel name a simulator, optimizer, executor or search plugin (a quoted name in
# code, not in a comment), but in its one table of defaults.
names=$(find plugins/simulators plugins/optimizers plugins/executors plugins/search -mindepth 1 -maxdepth 1 -type d \
          -not -name common -printf '%f\n' | sort -u | paste -sd'|')
bad=$(grep -rnE "\"($names)\"" kernel --exclude-dir=viewer --include='*.cpp' --include='*.hpp' | grep -vE '^[^:]+:[0-9]+: *//' |
      grep -v '^kernel/core/plugin_defaults.hpp:' || true)
[ -z "$bad" ] || { echo "kernel source names a plugin outside kernel/core/plugin_defaults.hpp: $bad"; status=1; }

[ $status -eq 0 ] && echo "include boundaries hold"
exit $status
