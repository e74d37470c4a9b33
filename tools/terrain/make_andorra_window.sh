#!/usr/bin/env bash
# Builds a 4 km x 4 km planning window of the Andorra data (OSM extract + SRTM tile) with GDAL's
# command-line tools:
#   OUT_DIR/base.tif            hillshade of the SRTM tile warped to UTM 31N (EPSG:32631) at 2 m
#                               (cubic), the window exactly; the map raster for offroad-plan
#   OUT_DIR/dem.tif             the SRTM tile cut to the window plus 1 km (its own CRS, int16,
#                               no data -32768); the DEM for --dem (or give the .hgt itself)
#   OUT_DIR/osm_lines.geojson, osm_multipolygons.geojson, osm_points.geojson
#                               the OSM layers of that name clipped to the window plus 200 m
#                               (WGS 84), with the driver's other_tags hstore column kept
#   OUT_DIR/README.txt          how to plan on it
# Usage: make_andorra_window.sh OUT_DIR [CENTRE_LON CENTRE_LAT]
#   default centre 1.69 E 42.59 N (above Soldeu: tracks, paths, forest, wetlands, lakes,
#   streams; 1900-2600 m). Data from $OFFROAD_SHARED_DATA/andorra (default ../shared/data).
set -euo pipefail

if [[ $# -ne 1 && $# -ne 3 ]]; then
    echo "usage: $0 OUT_DIR [CENTRE_LON CENTRE_LAT]" >&2
    exit 2
fi
out=$1
lon=${2:-1.69}
lat=${3:-42.59}
here=$(cd "$(dirname "$0")" && pwd)
data=${OFFROAD_SHARED_DATA:-$here/../../../shared/data}/andorra
hgt=$data/N42E001.hgt
pbf=$data/andorra.osm.pbf
for f in "$hgt" "$pbf"; do
    [[ -r $f ]] || { echo "$0: $f is missing (set OFFROAD_SHARED_DATA)" >&2; exit 2; }
done
for tool in gdalwarp gdaldem gdal_translate gdaltransform ogr2ogr; do
    command -v "$tool" > /dev/null || { echo "$0: $tool is not installed" >&2; exit 2; }
done
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The window: 4 km x 4 km in UTM 31N around the centre, on whole metres.
read -r cx cy < <(echo "$lon $lat" | gdaltransform -s_srs EPSG:4326 -t_srs EPSG:32631 -output_xy)
xmin=$(awk -v c="$cx" 'BEGIN { printf "%d", c - 2000 }')
ymin=$(awk -v c="$cy" 'BEGIN { printf "%d", c - 2000 }')
xmax=$((xmin + 4000))
ymax=$((ymin + 4000))
echo "window EPSG:32631 $xmin $ymin $xmax $ymax (centre $lon E $lat N)"

# Its lon/lat bounding box (corners) plus a margin in degrees.
bbox() {  # margin_deg -> "west south east north"
    printf '%s %s\n%s %s\n%s %s\n%s %s\n' "$xmin" "$ymin" "$xmax" "$ymin" "$xmax" "$ymax" \
        "$xmin" "$ymax" |
        gdaltransform -s_srs EPSG:32631 -t_srs EPSG:4326 -output_xy |
        awk -v m="$1" 'NR == 1 { w = e = $1; s = n = $2 }
            { if ($1 < w) w = $1; if ($1 > e) e = $1; if ($2 < s) s = $2; if ($2 > n) n = $2 }
            END { printf "%.6f %.6f %.6f %.6f\n", w - m, s - m, e + m, n + m }'
}

# Base raster: hillshade of the DEM warped to 2 m (cubic, so the shading is smooth).
gdalwarp -q -overwrite -t_srs EPSG:32631 -te "$xmin" "$ymin" "$xmax" "$ymax" -tr 2 2 -r cubic \
    -ot Float32 -dstnodata -32768 "$hgt" "$tmp/dem_2m.tif"
gdaldem hillshade -q -compute_edges -co TILED=YES -co COMPRESS=DEFLATE "$tmp/dem_2m.tif" \
    "$out/base.tif"
gdaladdo -q -r average "$out/base.tif" 2 4 8 16

# The DEM: the tile cut to the window plus about 1 km, unchanged otherwise.
read -r dw ds de dn < <(bbox 0.012)
gdal_translate -q -projwin "$dw" "$dn" "$de" "$ds" -co COMPRESS=DEFLATE "$hgt" "$out/dem.tif"

# OSM layers clipped to the window plus 200 m (about 0.0025 degree).
read -r vw vs ve vn < <(bbox 0.0025)
for layer in lines multipolygons points; do
    OGR_INTERLEAVED_READING=YES ogr2ogr -q -f GeoJSON -overwrite -spat "$vw" "$vs" "$ve" "$vn" \
        -clipsrc "$vw" "$vs" "$ve" "$vn" "$out/osm_$layer.geojson" "$pbf" "$layer"
done

cat > "$out/README.txt" <<TXT
Andorra planning window, 4 km x 4 km around $lon E $lat N, made by tools/terrain/make_andorra_window.sh
(EPSG:32631 $xmin $ymin $xmax $ymax). Data: OpenStreetMap contributors (ODbL), SRTM (NASA/USGS).
  base.tif                 hillshade at 2 m (the map raster)
  dem.tif                  SRTM 3" elevation (EPSG:4326, int16)
  osm_*.geojson            OSM lines / multipolygons / points (tags + other_tags)
Plan on it:
  offroad-plan plan --raster $out/base.tif --features $out/osm_*.geojson --dem $out/dem.tif --cell-size 0.5 ...
(--dem N42E001.hgt works as well: the DEM is warped to the map by the planner.)
TXT

for f in "$out"/base.tif "$out"/dem.tif "$out"/osm_*.geojson; do
    printf '%-40s %8s\n' "$(basename "$f")" "$(du -h "$f" | cut -f1)"
done
