#!/usr/bin/env bash
# Planning benchmark (issue 3 acceptance): 100 seeded random pairs >= 1 km apart in free space,
# clearance 1.2 m, with trails (graph and wavefront) and without, on the Swellendam orthophoto
# (0.5 m cells) and on offroad-mapgen map1 and map2 (0.2 m cells).
# Usage: bench/plan_bench.sh [BUILD_DIR] [WORK_DIR]   (Release build expected)
# Exit status 1 when a planner run fails other than by exit 3 (some pair without a route).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-bench}
PLAN=$B/app/offroad-plan
BENCH=$B/app/offroad-bench
GEN=$B/tools/mapgen/offroad-mapgen
S=${OFFROAD_SHARED_DATA:-../shared/data}/swellendam  # the data: OFFROAD_SHARED_DATA or ../shared/data
mkdir -p "$W"
status=0
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
run_map() {  # name, map options...
  local name=$1; shift
  "$BENCH" pairs "$@" --count 100 --min-distance 1000 --clearance 1.2 --seed 1 --out "$W/$name.pairs.csv"
  local args=()
  for mode in graph wavefront no-trails; do
    case $mode in
      graph) o=();; wavefront) o=(--trail-method wavefront);; no-trails) o=(--no-trails);;
    esac
    rc=0
    "$PLAN" plan "$@" --global-only --clearance 1.2 --pairs "$W/$name.pairs.csv" --out-dir "$W/$name.$mode" "${o[@]}" \
      > "$W/$name.$mode.jsonl" || rc=$?
    # 0: every pair routed; 3: some pair has no route (counted in the summary); else a failure.
    if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then echo "FAILED: $name $mode: offroad-plan exited with status $rc"; status=1; fi
    args+=("$name $mode" "$W/$name.$mode.jsonl")
  done
  python3 bench/summarize.py "${args[@]}" || status=1
}
if [ -d "$S" ]; then
  run_map swellendam --raster "$S/ortho_3420B_wgs84.tif" --features "$S"/{trails,roads,water,buildings}.geojson \
    --layer "restricted=$S/protected_areas.geojson" --cell-size 0.5
fi
for p in map2 map1; do
  [ -f "$W/$p/base.tif" ] || "$GEN" --preset "$p" --out "$W/$p" --quiet
  D=$W/$p
  run_map "$p" --raster "$D/base.tif" --features "$D"/{trails,roads,rivers,water,buildings,trees}.geojson \
    --layer "restricted=$D/restricted.geojson"
done
exit $status
