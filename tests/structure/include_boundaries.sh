#!/usr/bin/env bash
# The kernel knows interfaces only and plugins know the SDK only: no plugin source includes a
# kernel header, and the kernel includes no plugin header.
set -euo pipefail
root=$1
status=0

kernel_headers=$(cd "$root/kernel" && find . -name '*.hpp' -printf '%f\n' | sort -u)
plugin_headers=$(cd "$root" && find plugins examples -name '*.hpp' -printf '%f\n' 2>/dev/null | sort -u)

while IFS= read -r file; do
  while IFS= read -r header; do
    [ -n "$header" ] || continue
    if grep -Eq "#include *[\"<]([^\">]*/)?$header[\">]" "$file"; then
      echo "plugin source includes a kernel header: $file -> $header"; status=1
    fi
  done <<< "$kernel_headers"
  if grep -Eq '#include *["<](kernel|src)/' "$file"; then
    echo "plugin source includes from the kernel tree: $file"; status=1
  fi
done < <(find "$root/plugins" "$root/examples" -name '*.cpp' -o -name '*.hpp')

while IFS= read -r file; do
  while IFS= read -r header; do
    [ -n "$header" ] || continue
    if grep -Eq "#include *[\"<]([^\">]*/)?$header[\">]" "$file"; then
      echo "kernel source includes a plugin header: $file -> $header"; status=1
    fi
  done <<< "$plugin_headers"
  if grep -Eq '#include *["<][^">]*plugins/' "$file"; then
    echo "kernel source includes from the plugin tree: $file"; status=1
  fi
done < <(find "$root/kernel" -name '*.cpp' -o -name '*.hpp')

[ $status -eq 0 ] && echo "include boundaries hold"
exit $status
