#!/usr/bin/env bash
# The kernel's folders are its layers, and dependencies between them run one way
# (docs/architecture.md):
#   app -> tools -> optimization, planning -> report -> experiment -> core -> sdk
# A kernel source includes another layer's header as "layer/name.hpp"; this checks that every
# such include, and every skillforge_<layer> a folder's CMakeLists links, is allowed below. It
# also holds the kernel to its sizes: core <= 1,500 lines, no kernel file over 450 lines.
# One pass over the includes, so it runs in well under a second.
set -euo pipefail
root=$1
cd "$root/kernel"
status=0
fail() { echo "$*"; status=1; }

layers="core experiment report planning optimization tools app"
declare -A allowed=(
  [core]=""
  [experiment]="core"
  [report]="core experiment"
  [planning]="core experiment report"
  [optimization]="core experiment report"
  [tools]="core experiment report planning optimization"
  [app]="core experiment report planning optimization tools"
)

# Every source sits in a layer's folder (viewer/ is the JS page, not C++).
stray=$(find . \( -name '*.cpp' -o -name '*.hpp' \) -not -path './viewer/*' | awk -F/ -v l=" $layers " \
          'index(l, " " $2 " ") == 0' || true)
[ -z "$stray" ] || fail "kernel source outside the layer folders ($layers): $stray"

# "layer<TAB>file<TAB>included layer" for every include of the form "layer/name.hpp".
includes=$(grep -rHoE '#include "[a-z_]+/[^"]+"' --include='*.cpp' --include='*.hpp' $layers |
           sed -E 's|^([a-z_]+)/([^:]+):#include "([a-z_]+)/.*"$|\1\t\1/\2\t\3|')
while IFS=$'\t' read -r layer file used; do
  [ -n "$layer" ] || continue
  [ "$used" = "$layer" ] && continue
  case " $layers " in *" $used "*) ;; *) continue ;; esac  # not a kernel layer (skillforge/, ...)
  case " ${allowed[$layer]} " in
    *" $used "*) ;;
    *) fail "kernel/$file includes from $used/: $layer may use only: ${allowed[$layer]:-the SDK}" ;;
  esac
done <<< "$includes"

# The targets each folder links: skillforge_<layer>, with the same rules.
for layer in $layers; do
  [ -f "$layer/CMakeLists.txt" ] || { fail "kernel/$layer has no CMakeLists.txt"; continue; }
  for used in $(grep -oE 'skillforge_(core|experiment|report|planning|optimization|tools)\b' \
                  "$layer/CMakeLists.txt" | sed 's/^skillforge_//' | sort -u); do
    [ "$used" = "$layer" ] && continue
    case " ${allowed[$layer]} " in
      *" $used "*) ;;
      *) fail "kernel/$layer/CMakeLists.txt links skillforge_$used: $layer may use only: ${allowed[$layer]:-the SDK}" ;;
    esac
  done
done

core_lines=$(cat core/*.cpp core/*.hpp | wc -l)
[ "$core_lines" -le 1500 ] || fail "kernel/core holds $core_lines lines: the kernel proper stays <= 1,500"
big=$(wc -l $(find $layers \( -name '*.cpp' -o -name '*.hpp' \)) | awk '$2 != "total" && $1 > 450 { print $2 " (" $1 ")" }')
[ -z "$big" ] || fail "kernel files over 450 lines: $big"

[ $status -eq 0 ] && echo "kernel layers hold (core: $core_lines lines)"
exit $status
