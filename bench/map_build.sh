#!/usr/bin/env bash
# Measures intermediate-map build time and peak RSS with `offroad-plan info --json` on the
# Swellendam orthophoto (both copies) and on offroad-mapgen map1/map2.
# Usage: bench/map_build.sh [BUILD_DIR] [WORK_DIR]   (Release build expected)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-bench}
PLAN=$B/app/offroad-plan
GEN=$B/tools/mapgen/offroad-mapgen
S=${OFFROAD_SHARED_DATA:-../shared/data}/swellendam  # the data: OFFROAD_SHARED_DATA or ../shared/data
mkdir -p "$W"
row() {  # name, json file
  python3 - "$1" "$2" <<'PY'
import json, sys
j = json.load(open(sys.argv[2]))
t = j["times_s"]
print(f'{sys.argv[1]:<22} {j["grid_width"]:>6} x {j["grid_height"]:<6} {j["cell_size_m"]:>5.2f} m'
      f'  build {t["total"]:6.2f} s (raster {t.get("rasterise",0):.2f} s)  peak RSS {j["peak_rss_mb"]:7.1f} MB')
PY
}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
if [ -d "$S" ]; then
  for r in ortho_3420B_wgs84 ortho_3420B_utm34s; do
    "$PLAN" info --raster "$S/$r.tif" --features "$S"/{trails,roads,water,buildings}.geojson \
      --layer "restricted=$S/protected_areas.geojson" --cell-size 0.5 --json > "$W/$r.json"
    row "swellendam $r" "$W/$r.json"
  done
fi
for p in map2 map1; do
  [ -f "$W/$p/base.tif" ] || "$GEN" --preset "$p" --out "$W/$p" --quiet
  D=$W/$p
  "$PLAN" info --raster "$D/base.tif" --features "$D"/{trails,roads,rivers,water,buildings,trees}.geojson \
    --layer "restricted=$D/restricted.geojson" --json > "$W/$p.json"
  row "mapgen $p" "$W/$p.json"
done
