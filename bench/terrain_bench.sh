#!/usr/bin/env bash
# Terrain acceptance benchmark (issue 11): DEM slope limits, land cover, the time objective.
#   swellendam  Swellendam orthophoto at 0.5 m, its layers, --dem srtm_dem_wgs84.tif --max-slope 12;
#               N (100) seeded random pairs >= 1 km apart (offroad-bench pairs on that map);
#               trails and --no-trails: every pair routed or exit 3 with its reason; the misses
#               connectivity-checked on the written grid (offroad-route-check connected, clearance
#               1.2 m); every route through offroad-route-check (vectors, curvature, ends, map,
#               terrain slope <= 12 + 1 deg from its own gdalwarp + gdaldem slope, eta_s within 2 %
#               of its recomputation from the written grid, the profile and the DEM)
#   objective   the same pairs with trails and --objective length: median ETA of time vs length
#   andorra     a 4 km x 4 km Andorra window (tools/terrain/make_andorra_window.sh), 0.5 m cells,
#               default car profile (max slope 20), 50 pairs connected on its grid (of 2000 sampled),
#               trails; the same checks (obstacles:
#               OSM buildings and water polygons; the slope not within half the width + 1 m of a
#               car's mapped road or track, --ways), reported per pair
#   landcover   Swellendam as above plus --landcover from offroad-landcover-synth (ESA codes),
#               the same pairs, trails, --objective time and length
# Usage: [OFFROAD_SHARED_DATA=DIR] [N=100] bench/terrain_bench.sh [BUILD_DIR] [WORK_DIR] [PART...]
#   (Release build with tests: offroad-plan, offroad-bench, offroad-route-check,
#   offroad-landcover-synth; PART: swellendam objective andorra landcover, all by default)
# Exit status: 0 when every planner run ended normally (0, or 3 = some pair has no route) and
# every route check passed; 1 otherwise. The summary (bench/terrain_summary.py) is printed always.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-terrain-bench}
shift $(( $# > 2 ? 2 : $# ))
PARTS=("$@")
[ ${#PARTS[@]} -eq 0 ] && PARTS=(swellendam objective andorra landcover)
N=${N:-100}
PLAN=$B/app/offroad-plan
BENCH=$B/app/offroad-bench
CHECK=$B/tests/offroad-route-check
SYNTH=$B/tools/terrain/offroad-landcover-synth
DATA=${OFFROAD_SHARED_DATA:-../shared/data}
S=$DATA/swellendam
KMAX=0.2656  # 1.15 / (2.5 / tan 30 deg)
for exe in "$PLAN" "$BENCH" "$CHECK"; do
  [ -x "$exe" ] || { echo "terrain_bench: $exe is missing (build it first)" >&2; exit 2; }
done
[ -d "$S" ] || { echo "terrain_bench: $S is absent" >&2; exit 2; }
mkdir -p "$W"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
problems=()
summary=()  # label dir triples for the summariser

SW_MAP=(--raster "$S/ortho_3420B_wgs84.tif" --features "$S"/{trails,roads,water,buildings}.geojson
        --layer "restricted=$S/protected_areas.geojson" --cell-size 0.5
        --dem "$S/srtm_dem_wgs84.tif" --max-slope 12)
SW_CHECK=(--obstacles "$S/buildings.geojson" --obstacles "$S/water.geojson"
          --obstacles "$S/protected_areas.geojson" --bridges "$S/roads.geojson"
          --bridges "$S/trails.geojson" --map "$S/ortho_3420B_wgs84.tif" --epsg 32734
          --dem "$S/srtm_dem_wgs84.tif" --max-slope 12)

# run NAME PAIRS GRID PROFILE "CHECK ARGS" -- PLAN ARGS...: plans the pairs, checks every route,
# connectivity-checks the pairs on GRID; writes W/NAME.{jsonl,err,check,report.csv,conn.csv}.
run() {
  local name=$1 pairs=$2 grid=$3 profile=$4; shift 4
  local check=()
  while [ "$1" != "--" ]; do check+=("$1"); shift; done
  shift
  rm -rf "$W/$name.routes"
  local rc=0
  "$PLAN" plan "$@" --pairs "$pairs" --out-dir "$W/$name.routes" > "$W/$name.jsonl" 2> "$W/$name.err" || rc=$?
  if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then
    problems+=("$name: offroad-plan exited with status $rc ($(tail -1 "$W/$name.err"))")
  fi
  rc=0
  "$CHECK" --dir "$W/$name.routes" --pairs "$pairs" --clearance 1.2 --tolerance 0.5 \
    --max-curvature $KMAX "${check[@]}" --grid "$grid" --profile "$profile" \
    --report "$W/$name.report.csv" > "$W/$name.check" 2>&1 || rc=$?
  echo "$name route check: $(tail -1 "$W/$name.check")"
  if [ $rc -ne 0 ]; then
    head -n -1 "$W/$name.check" | head -5 || true
    problems+=("$name: offroad-route-check exited with status $rc")
  fi
  "$CHECK" connected --grid "$grid" --clearance 1.2 --pairs "$pairs" --profile "$profile" \
    --out "$W/$name.conn.csv" > /dev/null || problems+=("$name: connectivity check failed")
  summary+=("$name" "$W/$name")
}

# info_grid NAME MAP ARGS...: the map's --json report and its written class grid.
info_grid() {
  local name=$1; shift
  "$PLAN" info "$@" --json --write-grid "$W/$name.grid.tif" > "$W/$name.info.json"
}

sw_pairs() {
  [ -f "$W/sw.pairs.csv" ] || "$BENCH" pairs "${SW_MAP[@]}" --count "$N" --min-distance 1000 \
    --clearance 1.2 --seed 1 --drivable-radius 4.33 --out "$W/sw.pairs.csv"
  [ -f "$W/sw.grid.tif" ] || info_grid sw "${SW_MAP[@]}"
}

for part in "${PARTS[@]}"; do
  case $part in
    swellendam)
      sw_pairs
      run sw.trails "$W/sw.pairs.csv" "$W/sw.grid.tif" car4x4 "${SW_CHECK[@]}" -- "${SW_MAP[@]}"
      run sw.no-trails "$W/sw.pairs.csv" "$W/sw.grid.tif" car4x4 "${SW_CHECK[@]}" -- \
        "${SW_MAP[@]}" --no-trails;;
    objective)
      sw_pairs
      [ -f "$W/sw.trails.jsonl" ] || run sw.trails "$W/sw.pairs.csv" "$W/sw.grid.tif" car4x4 \
        "${SW_CHECK[@]}" -- "${SW_MAP[@]}"
      run sw.length "$W/sw.pairs.csv" "$W/sw.grid.tif" car4x4 "${SW_CHECK[@]}" -- \
        "${SW_MAP[@]}" --objective length;;
    andorra)
      A=$W/andorra
      [ -f "$A/base.tif" ] || tools/terrain/make_andorra_window.sh "$A" > "$W/andorra.make.log"
      # The checker's obstacles: OSM buildings and water polygons (streams and cliffs are not
      # checked here: their OSM bridges and widths are in other_tags, which it does not read).
      rm -f "$A/chk_buildings.geojson" "$A/chk_water.geojson"  # GeoJSON cannot be overwritten in place
      ogr2ogr -where "building IS NOT NULL" "$A/chk_buildings.geojson" "$A/osm_multipolygons.geojson"
      ogr2ogr -where "natural = 'water'" "$A/chk_water.geojson" "$A/osm_multipolygons.geojson"
      AD_MAP=(--raster "$A/base.tif" --features "$A"/osm_{lines,multipolygons,points}.geojson
              --dem "$A/dem.tif" --cell-size 0.5 --allow-empty-layers)
      info_grid ad "${AD_MAP[@]}"
      # Most of the window is steeper than 20 deg: of 2000 sampled pairs (~4 % connected), the
      # first 50 that are connected on the written grid (offroad-route-check connected), so the
      # run tests routing, not sampling luck.
      if [ ! -f "$W/ad.pairs.csv" ]; then
        "$BENCH" pairs "${AD_MAP[@]}" --count 2000 --min-distance 1000 --clearance 1.2 --seed 1 \
          --drivable-radius 4.33 --out "$W/ad.sampled.csv"
        "$CHECK" connected --grid "$W/ad.grid.tif" --clearance 1.2 --pairs "$W/ad.sampled.csv" \
          --out "$W/ad.sampled.conn.csv" > /dev/null
        awk -F, 'NR == FNR { if (FNR > 1 && $2 == 1) keep[$1 + 2] = 1; next }
                 FNR == 1 || (FNR in keep && n++ < 50)' "$W/ad.sampled.conn.csv" "$W/ad.sampled.csv" \
          > "$W/ad.pairs.csv"
      fi
      AD_CHECK=(--obstacles "$A/chk_buildings.geojson" --obstacles "$A/chk_water.geojson"
                --map "$A/base.tif" --epsg 32631 --dem "$A/dem.tif" --max-slope 20
                --ways "$A/osm_lines.geojson")  # a mapped road's hillside slope is not its own
      run ad.trails "$W/ad.pairs.csv" "$W/ad.grid.tif" car4x4 "${AD_CHECK[@]}" -- "${AD_MAP[@]}";;
    landcover)
      sw_pairs
      if [ -x "$SYNTH" ]; then
        [ -f "$W/sw.landcover.tif" ] || "$SYNTH" "$S/ortho_3420B_wgs84.tif" "$W/sw.landcover.tif" > /dev/null
        LC_MAP=("${SW_MAP[@]}" --landcover "$W/sw.landcover.tif")
        info_grid swlc "${LC_MAP[@]}"
        run sw.landcover "$W/sw.pairs.csv" "$W/swlc.grid.tif" car4x4 "${SW_CHECK[@]}" -- "${LC_MAP[@]}"
        run sw.landcover.length "$W/sw.pairs.csv" "$W/swlc.grid.tif" car4x4 "${SW_CHECK[@]}" -- \
          "${LC_MAP[@]}" --objective length
      else
        echo "$SYNTH is missing: land-cover part skipped"
      fi;;
    *) echo "terrain_bench: unknown part $part (swellendam, objective, andorra, landcover)" >&2; exit 2;;
  esac
done
status=0
python3 bench/terrain_summary.py "$W" "${summary[@]}" || status=1
for p in "${problems[@]+"${problems[@]}"}"; do echo "FAILED: $p"; status=1; done
exit $status
