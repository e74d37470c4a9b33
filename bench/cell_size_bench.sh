#!/usr/bin/env bash
# Ground-clearance benchmark (issue 14 acceptance): the Swellendam orthophoto with its layers, 100
# seeded pairs >= 1 km apart with drivable bearings (sampled once on the 0.5 m map), planned with
# the default vehicle (clearance 1.2 m) at the default cell size and at 0.5, 1, 2.31 and 4 m
# cells, with trails and without, with and without smoothing (--smooth, the app's default); every
# route checked against the original vectors in strict mode: >= 1.1 m (clearance - 0.1 m) from
# buildings, dams, the park and the map's edge, |curvature| <= 1.15 / 4.33 at 1 m, ends within 1 m.
# Exit status 1 when a planner run fails (other than exit 3, some pair without a route) or a
# check fails; the summary is printed in every case.
# Usage: bench/cell_size_bench.sh [BUILD_DIR] [WORK_DIR] [CELLS...]  (Release build with tests)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-cells}
shift $(( $# > 2 ? 2 : $# )) || true
CELLS=("$@")
[ ${#CELLS[@]} -eq 0 ] && CELLS=(default 0.5 1 2.31 4)
PLAN=$B/app/offroad-plan
BENCH=$B/app/offroad-bench
CHECK=$B/tests/offroad-route-check
S=${OFFROAD_SHARED_DATA:-../shared/data}/swellendam  # the data: OFFROAD_SHARED_DATA or ../shared/data
KMAX=0.2656  # 1.15 / (2.5 / tan 30 deg)
[ -d "$S" ] || { echo "cell_size_bench: $S is absent" >&2; exit 2; }
mkdir -p "$W"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
MAP=(--raster "$S/ortho_3420B_wgs84.tif" --features "$S"/{trails,roads,water,buildings}.geojson
     --layer "restricted=$S/protected_areas.geojson")
OBST=(--obstacles "$S/buildings.geojson" --obstacles "$S/water.geojson" --obstacles "$S/protected_areas.geojson"
      --map "$S/ortho_3420B_wgs84.tif")
[ -f "$W/pairs.csv" ] || "$BENCH" pairs "${MAP[@]}" --cell-size 0.5 --count 100 --min-distance 1000 \
  --clearance 1.2 --seed 1 --drivable-radius 4.33 --out "$W/pairs.csv"
"$PLAN" info "${MAP[@]}" | sed -n 3,4p
args=()
status=0
for cell in "${CELLS[@]}"; do
  c=(); [ "$cell" != default ] && c=(--cell-size "$cell")
  for mode in trails no-trails; do
    for smooth in plain smooth; do
      o=(); [ $mode = no-trails ] && o+=(--no-trails); [ $smooth = smooth ] && o+=(--smooth)
      run="$cell.$mode.$smooth"
      rm -rf "$W/$run"
      rc=0
      "$PLAN" plan "${MAP[@]}" "${c[@]}" --pairs "$W/pairs.csv" --out-dir "$W/$run" "${o[@]}" \
        > "$W/$run.jsonl" 2> "$W/$run.err" || rc=$?
      # 0: every pair routed; 3: some pair has no route (counted in the summary); else a failure.
      if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then
        echo "FAILED: $run: offroad-plan exited with status $rc ($(tail -1 "$W/$run.err"))"
        status=1
      fi
      args+=("$run" "$W/$run.jsonl")
      echo -n "$run strict vector check (>= 1.1 m): "
      if ! "$CHECK" --dir "$W/$run" --pairs "$W/pairs.csv" --clearance 1.2 --tolerance 0.1 \
          --max-curvature $KMAX "${OBST[@]}" > "$W/$run.check" 2>&1; then status=1; fi
      tail -1 "$W/$run.check"
      head -n -1 "$W/$run.check" | head -5 || true  # the first failures (the last line is shown above)
    done
  done
done
python3 bench/drivable_summary.py "${args[@]}" || status=1
exit $status
