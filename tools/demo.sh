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
echo "== offroad-plan info on the demo map ($DEMO) =="
exec "$BIN/app/offroad-plan" info --raster "$DEMO/base.tif" \
  --features "$DEMO/trails.geojson" "$DEMO/roads.geojson" "$DEMO/rivers.geojson" \
             "$DEMO/water.geojson" "$DEMO/buildings.geojson" "$DEMO/trees.geojson" \
  --layer "restricted=$DEMO/restricted.geojson" \
  --write-grid "$DEMO/grid.tif"
