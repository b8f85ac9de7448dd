#!/usr/bin/env bash
# Writes the rcssserver3d settings SkillForge's simspark simulator needs into a folder, for its
# serverSettings (the server copies a private ~/.simspark from it): sync mode on (one cycle per
# agent (syn)), real-time mode off (as fast as the agent allows), the single-threaded server
# (the multi-threaded one was seen to crash when a monitor connects), one monitor message per
# cycle, and no beam noise (SkillForge adds its own noise where a config asks for it).
# The settings are those of ../shared/simspark-captures (docs/simspark.md).
#   scripts/simspark-settings.sh DEST [SERVER_SHARE_DIR]
set -euo pipefail
dest=${1:?usage: simspark-settings.sh DEST [SERVER_SHARE_DIR]}
find_file() {  # the installed copy of a settings file
  local name=$1
  for dir in ${2:-} /usr/local/share /usr/share /opt; do
    [ -d "$dir" ] || continue
    local f
    f=$(find "$dir" -name "$name" -path "*s*" 2>/dev/null | head -1)
    [ -n "$f" ] && { echo "$f"; return; }
  done
  echo "simspark-settings: $name not found (is rcssserver3d installed? give its share folder as 2nd argument)" >&2
  exit 1
}
set_value() {  # set_value FILE REGEX-KEY VALUE: the line must exist
  local file=$1 key=$2 value=$3
  grep -Eq "^[[:space:]]*${key}[[:space:]]*=" "$file" || { echo "simspark-settings: no '$key = ...' in $file" >&2; exit 1; }
  sed -Ei "s|^([[:space:]]*${key}[[:space:]]*=[[:space:]]*).*|\\1${value}|" "$file"
}
mkdir -p "$dest/rsg/agent/nao"
cp "$(find_file spark.rb "${2:-}")" "$dest/spark.rb"
cp "$(find_file rcssserver3d.rb "${2:-}")" "$dest/rcssserver3d.rb"
cp "$(find_file naosoccersim.rb "${2:-}")" "$dest/naosoccersim.rb"
set_value "$dest/spark.rb" '\$agentSyncMode' true
set_value "$dest/spark.rb" '\$serverMultiThreadedMode' false
set_value "$dest/spark.rb" '\$monitorStep' 0.02
set_value "$dest/rcssserver3d.rb" '\$enableRealTimeMode' false
sed -Ei "s|addSoccerVar\\('BeamNoiseXY',[^)]*\\)|addSoccerVar('BeamNoiseXY', 0.0)|; s|addSoccerVar\\('BeamNoiseAngle',[^)]*\\)|addSoccerVar('BeamNoiseAngle', 0.0)|" "$dest/naosoccersim.rb"
echo "simspark-settings: wrote $dest (give it as serverSettings)"
