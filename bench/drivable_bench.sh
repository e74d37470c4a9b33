#!/usr/bin/env bash
# Drivable-route benchmark (issue 4 acceptance): 100 seeded random pairs >= 1 km apart with
# random bearings a forward-only car can leave / arrive along (--drivable-radius 4.33), default
# vehicle, with trails and without, on the Swellendam orthophoto (0.5 m cells) and on
# offroad-mapgen map1 and map2 (0.2 m cells); every route checked against the original vectors
# (clearance 1.2 m within one cell, |curvature| <= 1.15 / 4.33 at 1 m, ends within 1 m).
# Usage: bench/drivable_bench.sh [BUILD_DIR] [WORK_DIR]   (Release build with tests expected)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-bench}
PLAN=$B/app/offroad-plan
BENCH=$B/app/offroad-bench
GEN=$B/tools/mapgen/offroad-mapgen
CHECK=$B/tests/offroad-route-check
S=../shared/data/swellendam
KMAX=0.2656  # 1.15 / (2.5 / tan 30 deg)
mkdir -p "$W"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
args=()
run_map() {  # name, checker options (until --), map options...
  local name=$1; shift
  local check=()
  while [ "$1" != "--" ]; do check+=("$1"); shift; done
  shift
  "$BENCH" pairs "$@" --count 100 --min-distance 1000 --clearance 1.2 --seed 1 --drivable-radius 4.33 \
    --out "$W/$name.dpairs.csv"
  for mode in trails no-trails; do
    o=(); [ $mode = no-trails ] && o=(--no-trails)
    "$PLAN" plan "$@" --pairs "$W/$name.dpairs.csv" --out-dir "$W/drv.$name.$mode" "${o[@]}" \
      > "$W/drv.$name.$mode.jsonl" || true
    args+=("$name $mode" "$W/drv.$name.$mode.jsonl")
    if [ -x "$CHECK" ]; then
      echo -n "$name $mode vector check: "
      "$CHECK" --dir "$W/drv.$name.$mode" --pairs "$W/$name.dpairs.csv" --clearance 1.2 --tolerance 0.5 \
        --max-curvature $KMAX "${check[@]}" | tail -1 || true
    fi
  done
}
if [ -d "$S" ]; then
  run_map swellendam --obstacles "$S/buildings.geojson" --obstacles "$S/water.geojson" \
    --obstacles "$S/protected_areas.geojson" --bridges "$S/roads.geojson" --bridges "$S/trails.geojson" -- \
    --raster "$S/ortho_3420B_wgs84.tif" --features "$S"/{trails,roads,water,buildings}.geojson \
    --layer "restricted=$S/protected_areas.geojson" --cell-size 0.5
fi
for p in map2 map1; do
  [ -f "$W/$p/base.tif" ] || "$GEN" --preset "$p" --out "$W/$p" --quiet
  D=$W/$p
  run_map "$p" --obstacles "$D/buildings.geojson" --obstacles "$D/water.geojson" --waterways "$D/rivers.geojson" \
    --obstacles "$D/trees.geojson:3" --obstacles "$D/restricted.geojson" --bridges "$D/trails.geojson" \
    --bridges "$D/roads.geojson" -- \
    --raster "$D/base.tif" --features "$D"/{trails,roads,rivers,water,buildings,trees}.geojson \
    --layer "restricted=$D/restricted.geojson"
done
python3 bench/drivable_summary.py "${args[@]}"
