#!/usr/bin/env bash
# Installs the dependencies, builds (Release) and runs the main job on the bundled demo map:
# the desktop app when a display is available and the app is built, otherwise the CLI.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-deps.sh
JOBS="${JOBS:-$(nproc)}"
cmake --preset release
cmake --build --preset release -j "$JOBS"
BIN=build/release
DEMO=$BIN/demo
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$BIN/app/offroad-planner" ]; then
  exec "$BIN/app/offroad-planner" --demo
fi
MAP=(--raster "$DEMO/base.tif"
     --features "$DEMO/trails.geojson" "$DEMO/roads.geojson" "$DEMO/rivers.geojson"
                "$DEMO/water.geojson" "$DEMO/buildings.geojson" "$DEMO/trees.geojson"
     --layer "restricted=$DEMO/restricted.geojson")
echo "== offroad-plan info on the demo map ($DEMO) =="
"$BIN/app/offroad-plan" info "${MAP[@]}" --write-grid "$DEMO/grid.tif"
# The first benchmark pair of the demo map: start and goal with bearings.
IFS=, read -r slon slat sbrg glon glat gbrg < <(sed -n 2p "$DEMO/pairs.csv")
echo
echo "== offroad-plan plan from ($slon, $slat) to ($glon, $glat) =="
exec "$BIN/app/offroad-plan" plan "${MAP[@]}" --start "$slon,$slat,$sbrg" --goal "$glon,$glat,$gbrg" \
  --out "$DEMO/route.geojson" --gpx "$DEMO/route.gpx"
