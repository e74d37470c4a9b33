#!/usr/bin/env bash
# Drivable-route benchmark (issue 4 acceptance): 100 seeded random pairs >= 1 km apart with
# random bearings a forward-only car can leave / arrive along (--drivable-radius 4.33), default
# vehicle, with trails and without, on the Swellendam orthophoto (0.5 m cells) and on
# offroad-mapgen map1 and map2 (0.2 m cells); every route checked against the original vectors
# (strict: clearance 1.2 m within 0.1 m, |curvature| <= 1.15 / 4.33 at 1 m, ends within 1 m, on the map
# raster keeping the clearance from its edge).
# Usage: [OFFROAD_SHARED_DATA=DIR] [COUNT=N] bench/drivable_bench.sh [BUILD_DIR] [WORK_DIR] [MAP...]
#   (Release build with tests; MAP: swellendam, map2, map1 — the three by default — or bridges:
#   offroad-mapgen's map2 with seed 7 at 0.6 m pixels, planned at the default 0.6 m cells, where
#   its 3 m trail bridges need passages; COUNT: pairs per map, default 100)
# Exit status: 0 when every planner run ended normally (exit 0, or 3 = some pair has no route,
# which is a counted result) and every vector check passed; 1 otherwise (a planner crash or
# error, a failed or missing check). The summary is printed in every case.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-bench}
shift $(( $# > 2 ? 2 : $# ))
MAPS=("$@")
[ ${#MAPS[@]} -eq 0 ] && MAPS=(swellendam map2 map1)
PLAN=$B/app/offroad-plan
BENCH=$B/app/offroad-bench
GEN=$B/tools/mapgen/offroad-mapgen
CHECK=$B/tests/offroad-route-check
S=${OFFROAD_SHARED_DATA:-../shared/data}/swellendam  # the data: OFFROAD_SHARED_DATA or ../shared/data
KMAX=0.2656  # 1.15 / (2.5 / tan 30 deg)
for exe in "$PLAN" "$BENCH" "$GEN" "$CHECK"; do
  [ -x "$exe" ] || { echo "drivable_bench: $exe is missing (build it first)" >&2; exit 2; }
done
mkdir -p "$W"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
args=()
problems=()
run_map() {  # name, checker options (until --), map options...
  local name=$1; shift
  local check=()
  while [ "$1" != "--" ]; do check+=("$1"); shift; done
  shift
  "$BENCH" pairs "$@" --count "${COUNT:-100}" --min-distance 1000 --clearance 1.2 --seed 1 --drivable-radius 4.33 \
    --out "$W/$name.dpairs.csv"
  for mode in trails no-trails; do
    o=(); [ $mode = no-trails ] && o=(--no-trails)
    rm -rf "$W/drv.$name.$mode"
    rc=0
    "$PLAN" plan "$@" --pairs "$W/$name.dpairs.csv" --out-dir "$W/drv.$name.$mode" "${o[@]}" \
      > "$W/drv.$name.$mode.jsonl" 2> "$W/drv.$name.$mode.err" || rc=$?
    # 0: every pair routed; 3: some pair has no route (counted in the summary); else a failure.
    if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then
      problems+=("$name $mode: offroad-plan exited with status $rc ($(tail -1 "$W/drv.$name.$mode.err"))")
    fi
    args+=("$name $mode" "$W/drv.$name.$mode.jsonl")
    echo -n "$name $mode vector check: "
    rc=0
    "$CHECK" --dir "$W/drv.$name.$mode" --pairs "$W/$name.dpairs.csv" --clearance 1.2 --tolerance 0.1 \
      --max-curvature $KMAX "${check[@]}" > "$W/drv.$name.$mode.check" 2>&1 || rc=$?
    tail -1 "$W/drv.$name.$mode.check"
    if [ $rc -ne 0 ]; then
      head -n -1 "$W/drv.$name.$mode.check" | head -5 || true  # the first failures (the last line is shown above)
      problems+=("$name $mode: offroad-route-check exited with status $rc")
    fi
  done
}
for m in "${MAPS[@]}"; do
  case $m in
    swellendam)
      if [ -d "$S" ]; then
        run_map swellendam --obstacles "$S/buildings.geojson" --obstacles "$S/water.geojson" \
          --obstacles "$S/protected_areas.geojson" --bridges "$S/roads.geojson" --bridges "$S/trails.geojson" \
          --map "$S/ortho_3420B_wgs84.tif" -- \
          --raster "$S/ortho_3420B_wgs84.tif" --features "$S"/{trails,roads,water,buildings}.geojson \
          --layer "restricted=$S/protected_areas.geojson" --cell-size 0.5
      else
        echo "$S is absent: Swellendam part skipped"
      fi;;
    map1|map2|bridges)
      # bridges: map2's layout at 0.6 m pixels (seed 7), so planned at the default 0.6 m cells,
      # where its 3 m trail bridges are narrow passages (issue 25's stand-in for its hold-out map).
      gen=(--preset "$m"); [ "$m" = bridges ] && gen=(--preset map2 --seed 7 --pixel-size 0.6)
      [ -f "$W/$m/base.tif" ] || "$GEN" "${gen[@]}" --out "$W/$m" --quiet
      D=$W/$m
      run_map "$m" --obstacles "$D/buildings.geojson" --obstacles "$D/water.geojson" --waterways "$D/rivers.geojson" \
        --obstacles "$D/trees.geojson:3" --obstacles "$D/restricted.geojson" --bridges "$D/trails.geojson" \
        --bridges "$D/roads.geojson" --map "$D/base.tif" -- \
        --raster "$D/base.tif" --features "$D"/{trails,roads,rivers,water,buildings,trees}.geojson \
        --layer "restricted=$D/restricted.geojson";;
    *) echo "drivable_bench: unknown map $m (swellendam, map2, map1, bridges)" >&2; exit 2;;
  esac
done
[ ${#args[@]} -gt 0 ] || { echo "drivable_bench: nothing was run" >&2; exit 2; }
status=0
python3 bench/drivable_summary.py "${args[@]}" || status=1
for p in "${problems[@]+"${problems[@]}"}"; do echo "FAILED: $p"; status=1; done
exit $status
