#!/usr/bin/env bash
# The paper's Table 2 on one of our maps (issue 12): offroad-bench table with the map's options
# and its route check, results in bench/results/<map>/ (table.md, queries.csv, results.json,
# machine.json, PNG plots when python3-matplotlib is installed).
# Usage: [OFFROAD_SHARED_DATA=DIR] bench/table_bench.sh MAP [BUILD_DIR] [WORK_DIR] [-- TABLE OPTIONS...]
#   MAP: swellendam (0.5 m), map1, map2 (offroad-mapgen presets, 0.2 m), andorra (a 4 km window,
#   tools/terrain/make_andorra_window.sh, with its DEM, 0.5 m). Extra options after -- go to
#   offroad-bench table (e.g. --count 10, --methods proposed,jps, --quick).
# Defaults: 100 pairs >= 1 km apart, seed 1, 10 s per query: hours for the OMPL peers.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: $0 MAP [BUILD_DIR] [WORK_DIR] [-- OPTIONS...]" >&2; exit 2; }
M=$1; shift
B=build/release; W=/tmp/offroad-bench
[ $# -gt 0 ] && [ "$1" != "--" ] && { B=$1; shift; }
[ $# -gt 0 ] && [ "$1" != "--" ] && { W=$1; shift; }
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
BENCH=$B/app/offroad-bench
GEN=$B/tools/mapgen/offroad-mapgen
CHECK=$B/tests/offroad-route-check
for exe in "$BENCH" "$GEN" "$CHECK"; do
  [ -x "$exe" ] || { echo "table_bench: $exe is missing (build it first)" >&2; exit 2; }
done
DATA=${OFFROAD_SHARED_DATA:-../shared/data}
OUT=bench/results/$M
PAIRS=()  # sampled by offroad-bench table unless a map sets --pairs
C=(--clearance 1.2 --tolerance 0.5 --max-curvature 0.2656)  # 1.15 / rho_min 4.33 m
mkdir -p "$W"
case $M in
  swellendam)
    S=$DATA/swellendam
    MAP=(--raster "$S/ortho_3420B_wgs84.tif" --features "$S"/{trails,roads,water,buildings}.geojson
         --layer "restricted=$S/protected_areas.geojson" --cell-size 0.5)
    CHK="$CHECK ${C[*]} --obstacles $S/buildings.geojson --obstacles $S/water.geojson --obstacles $S/protected_areas.geojson --bridges $S/roads.geojson --bridges $S/trails.geojson --map $S/ortho_3420B_wgs84.tif"
    PAPER=map1;;
  map1|map2)
    D=$W/$M
    [ -f "$D/base.tif" ] || "$GEN" --preset "$M" --out "$D" --quiet
    MAP=(--raster "$D/base.tif" --features "$D"/{trails,roads,rivers,water,buildings,trees}.geojson
         --layer "restricted=$D/restricted.geojson")
    CHK="$CHECK ${C[*]} --obstacles $D/buildings.geojson --obstacles $D/water.geojson --waterways $D/rivers.geojson --obstacles $D/trees.geojson:3 --obstacles $D/restricted.geojson --bridges $D/trails.geojson --bridges $D/roads.geojson --map $D/base.tif"
    PAPER=$M;;
  andorra)
    A=$W/andorra
    [ -f "$A/base.tif" ] || tools/terrain/make_andorra_window.sh "$A" > "$W/andorra.make.log"
    # The GeoJSON driver cannot overwrite a layer in place: remove the files first.
    rm -f "$A/chk_buildings.geojson" "$A/chk_water.geojson"
    ogr2ogr -where "building IS NOT NULL" "$A/chk_buildings.geojson" "$A/osm_multipolygons.geojson"
    ogr2ogr -where "natural = 'water'" "$A/chk_water.geojson" "$A/osm_multipolygons.geojson"
    MAP=(--raster "$A/base.tif" --features "$A"/osm_{lines,multipolygons,points}.geojson
         --dem "$A/dem.tif" --cell-size 0.5 --allow-empty-layers)
    # Most of the window is steeper than 20 deg (about 4 % of sampled pairs are connected): the
    # table's pairs are the first 100 of 5000 sampled (seed 1) that are connected on the written
    # grid at the clearance (offroad-route-check connected), so the table measures routing.
    if [ ! -f "$A/table_pairs.csv" ]; then
      "$B/app/offroad-plan" info "${MAP[@]}" --write-grid "$A/grid.tif" > /dev/null
      "$BENCH" pairs "${MAP[@]}" --count 5000 --min-distance 1000 --clearance 1.2 --seed 1 \
        --drivable-radius 4.33 --out "$A/sampled.csv"
      "$CHECK" connected --grid "$A/grid.tif" --clearance 1.2 --pairs "$A/sampled.csv" \
        --out "$A/sampled.conn.csv" > /dev/null
      awk -F, 'NR == FNR { if (FNR > 1 && $2 == 1) keep[$1 + 2] = 1; next }
               FNR == 1 || (FNR in keep && n++ < 100)' "$A/sampled.conn.csv" "$A/sampled.csv" \
        > "$A/table_pairs.csv"
    fi
    PAIRS=(--pairs "$A/table_pairs.csv")
    CHK="$CHECK ${C[*]} --epsg 32631 --obstacles $A/chk_buildings.geojson --obstacles $A/chk_water.geojson --map $A/base.tif --dem $A/dem.tif --max-slope 20"
    PAPER=map2;;
  *) echo "table_bench: unknown map $M (swellendam, map1, map2, andorra)" >&2; exit 2;;
esac
exec "$BENCH" table --map "$M" "${MAP[@]}" "${PAIRS[@]}" --paper-map "$PAPER" --out "$OUT" --check "$CHK" "$@"
