#!/usr/bin/env bash
# Regenerates the hostile-input corpus of this folder with GDAL's own tools, printf, head and
# Python's struct (none of the project's code): every file is a class of bad input that
# tests/bad_input_corpus.py feeds to offroad-plan. Run from anywhere; writes next to itself.
# The files are committed; cases too large to commit (a million-vertex polygon) and those that
# must be made at run time (a FIFO, a directory, an unreadable file) are made by the test.
set -euo pipefail
cd "$(dirname "$0")"
export GDAL_PAM_ENABLED=NO
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
UL="-a_ullr 364000 6238000 364800 6237400"  # somewhere in UTM 34S

# --- rasters
gdal_create -q -of GTiff -outsize 64 64 -bands 1 -ot Byte -burn 7 -a_srs EPSG:32734 $UL "$T/good.tif"
head -c 600 "$T/good.tif" > raster_truncated.tif
: > raster_empty.tif
noise() { python3 -c "import random,sys; random.seed($2); sys.stdout.buffer.write(bytes(random.getrandbits(8) for _ in range($1)))"; }
{ printf 'II*\0'; noise 4092 1; } > raster_random_bytes.tif
gdal_create -q -of GTiff -outsize 64 64 -bands 1 -ot Byte "$T/nogeo.tif"
cp "$T/nogeo.tif" raster_no_georeferencing.tif
# A valid little GeoTIFF whose ImageWidth/ImageLength tags (256/257) are patched to 200 000 px.
python3 - "$T/good.tif" raster_huge_header.tif <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], 'rb').read())
assert data[:4] == b'II*\x00'
ifd = struct.unpack_from('<I', data, 4)[0]
n = struct.unpack_from('<H', data, ifd)[0]
for i in range(n):
    e = ifd + 2 + 12 * i
    tag, typ = struct.unpack_from('<HH', data, e)
    if tag in (256, 257):
        if typ == 3:   # SHORT cannot hold 200 000: make it LONG
            struct.pack_into('<HHII', data, e, tag, 4, 1, 200000)
        else:
            struct.pack_into('<I', data, e + 8, 200000)
open(sys.argv[2], 'wb').write(data)
PY
printf 'this is not a raster\n' > raster_text.tif
# A DEM without a CRS and a truncated DEM.
gdal_create -q -of GTiff -outsize 32 32 -bands 1 -ot Float32 -burn 100 "$T/dem_nocrs.tif"
cp "$T/dem_nocrs.tif" dem_no_crs.tif
head -c 400 "$T/good.tif" > dem_truncated.tif
# Colour images over the demo map where one band of class codes or elevations belongs (issue 24:
# the band-1 VRT crashed the planner on these), compressed to stay small.
DEMO_UL="-a_ullr 20.49 -33.99 20.51 -34.01"
gdal_create -q -of GTiff -outsize 32 32 -bands 3 -ot Byte -burn 10 -burn 20 -burn 30 -a_srs EPSG:4326 $DEMO_UL -co COMPRESS=DEFLATE landcover_rgb_byte.tif
gdal_create -q -of GTiff -outsize 32 32 -bands 3 -ot Float32 -burn 100 -a_srs EPSG:4326 $DEMO_UL -co COMPRESS=DEFLATE landcover_rgb_float32.tif
gdal_create -q -of GTiff -outsize 32 32 -bands 3 -ot Float32 -burn 250 -a_srs EPSG:4326 $DEMO_UL -co COMPRESS=DEFLATE dem_rgb_float32.tif
# Float64 elevations beyond Float32's range over the demo map: warped to Float32 they were
# infinities (and their bilinear mean NaN) before non-finite values became no data (fuzz_dem).
gdal_create -q -of GTiff -outsize 32 32 -bands 1 -ot Float64 -burn 1e306 -a_srs EPSG:4326 $DEMO_UL -co COMPRESS=DEFLATE dem_float64_huge.tif
# A band-interleaved 3-band GeoTIFF (one strip per band) cut inside band 3's strip: band 1's
# first and last pixel still read.
gdal_create -q -of GTiff -outsize 64 64 -bands 3 -ot Byte -burn 7 -a_srs EPSG:32734 $UL -co INTERLEAVE=BAND -co BLOCKYSIZE=64 "$T/planar.tif"
python3 - "$T/planar.tif" raster_band3_truncated.tif <<'PY'
import struct, sys
data = open(sys.argv[1], 'rb').read()
assert data[:4] == b'II*\x00'
ifd = struct.unpack_from('<I', data, 4)[0]
n = struct.unpack_from('<H', data, ifd)[0]
offsets = None
for i in range(n):
    tag, typ, count, value = struct.unpack_from('<HHII', data, ifd + 2 + 12 * i)
    if tag == 273:  # StripOffsets: one strip per band
        assert count == 3 and typ == 4
        offsets = struct.unpack_from('<3I', data, value)
assert offsets is not None and offsets[2] > offsets[1] > offsets[0] > ifd
open(sys.argv[2], 'wb').write(data[:offsets[2] + 64 * 64 // 2])
PY

# --- vector files (GeoJSON; OGR's reader tolerates NaN / Infinity tokens)
poly() {  # poly FILE X1 Y1 : a building polygon with one given vertex, the rest on the demo map
  printf '{"type":"FeatureCollection","features":[{"type":"Feature","properties":{"building":"yes"},"geometry":{"type":"Polygon","coordinates":[[[%s,%s],[20.501,-33.999],[20.502,-33.999],[%s,%s]]]}}]}\n' "$2" "$3" "$2" "$3" > "$1"
}
poly vector_nan.geojson NaN -33.998
poly vector_infinity.geojson Infinity -33.998
poly vector_far_away.geojson 1e20 -33.998
poly vector_latitude_out_of_range.geojson 20.5 -133.998
: > vector_empty.geojson
printf '{"type":"FeatureCollection","features":[{"type":"Feature","properties":{"highway":"track"},"geometry":{"type":"LineString","coordinates":[[20.50,-33.99],[20.5' > vector_truncated.geojson
noise 2048 2 > vector_random_bytes.geojson
# Declares UTM 34S but holds lon/lat: every feature lands near the CRS origin, off the map.
printf '{"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::32734"}},"features":[{"type":"Feature","properties":{"highway":"track"},"geometry":{"type":"LineString","coordinates":[[20.50,-33.99],[20.51,-34.00]]}}]}\n' > vector_wrong_crs.geojson

# A bzip2 name (no GDAL virtual file system reads bzip2: refused by its name with what to do).
printf 'BZh91AY&SY' > vector_bzip2.osm.bz2

# --- profile, pairs, MovingAI
printf '{"name": "broken", "speed_kmh": {"open": 20' > profile_truncated.json
printf '{"name": "nan", "speed_kmh": {"open": NaN, "trail": 30}}\n' > profile_nan.json
printf 'start_lon,start_lat\n20.5,-33.99\n' > pairs_bad_header.csv
printf 'start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n20.5,-33.99,,NaN,-34.0,\n' > pairs_nan.csv
printf 'start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n21.5,-33.99,,20.503,-34.0007,\n' > pairs_outside_map.csv
printf 'type octile\nheight 4\nwidth 4\nmap\n....\n..' > movingai_truncated.map
printf 'type octile\nheight 2000000000\nwidth 2000000000\nmap\n....\n' > movingai_huge_header.map
printf 'version 1\n0\tx.map\t4\t4\t0\t0\t3\n' > movingai_short_line.map.scen
echo "make_corpus: wrote $(ls | grep -vc make_corpus) files"
