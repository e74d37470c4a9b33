#!/bin/bash
# The 169 M-cell generated map of issue 28's checks: 13000 x 13000 px at 0.6 m (7.8 km square
# round 20.5 E, 34.0 S), offroad-mapgen's layers, a patchwork land cover (ESA WorldCover codes,
# 10 m pixels: 500 random ellipses of tree cover, shrubland, grassland, bare, herbaceous wetland
# on grassland) and a smooth DEM (40 random hills 300-1500 m across, up to +-60 m; grades p50 3 %,
# p99 12 %, max 17 %). Needs Debian's python3-gdal and python3-numpy (/usr/bin/python3).
# usage: make_big_map.sh BUILD_DIR OUT_DIR
set -euo pipefail
B=$1; O=$2
mkdir -p "$O"
"$B/tools/mapgen/offroad-mapgen" --out "$O" --width 13000 --height 13000 --pixel-size 0.6 --seed 7 --quiet
"$B/tools/terrain/offroad-landcover-synth" "$O/base.tif" "$O/lc.tif"  # its grid (99.9 % grass)
head -41 "$O/pairs.csv" > "$O/p40.csv"
/usr/bin/python3 - "$O" <<'PY'
import random, sys
import numpy as np
from osgeo import gdal, osr
o = sys.argv[1]
src = gdal.Open(o + '/lc.tif'); W, H = src.RasterXSize, src.RasterYSize
rng = random.Random(3)
a = np.full((H, W), 30, np.uint8)
yy, xx = np.mgrid[0:H, 0:W]
for _ in range(500):
    cx, cy = rng.uniform(0, W), rng.uniform(0, H)
    rx, ry = rng.uniform(3, 40), rng.uniform(3, 40)
    a[((xx - cx) / rx) ** 2 + ((yy - cy) / ry) ** 2 <= 1] = rng.choice([10, 10, 20, 20, 30, 60, 90])
out = gdal.GetDriverByName('GTiff').Create(o + '/lc_patch.tif', W, H, 1, gdal.GDT_Byte)
out.SetGeoTransform(src.GetGeoTransform()); out.SetProjection(src.GetProjection())
out.GetRasterBand(1).WriteArray(a); out.GetRasterBand(1).SetNoDataValue(0); out = None
w0, s0, e0, n0, px = 20.45, -34.04, 20.55, -33.96, 0.0003
W, H = int((e0 - w0) / px), int((n0 - s0) / px)
rng = random.Random(5)
yy, xx = np.mgrid[0:H, 0:W].astype(float)
z = np.full((H, W), 150.0)
mx, my = px * 92500, px * 111000
for _ in range(40):
    cx, cy, r, h = rng.uniform(0, W), rng.uniform(0, H), rng.uniform(300, 1500), rng.uniform(-60, 60)
    z += h * np.exp(-(((xx - cx) * mx) ** 2 + ((yy - cy) * my) ** 2) / (r * r))
out = gdal.GetDriverByName('GTiff').Create(o + '/dem_hills.tif', W, H, 1, gdal.GDT_Float32)
out.SetGeoTransform([w0, px, 0, n0, 0, -px])
srs = osr.SpatialReference(); srs.ImportFromEPSG(4326); out.SetProjection(srs.ExportToWkt())
out.GetRasterBand(1).WriteArray(z.astype(np.float32)); out = None
PY
echo "run: /usr/bin/time -v $B/app/offroad-plan plan --raster $O/base.tif --features $O/{trails,roads,rivers,water,buildings,trees}.geojson --layer restricted=$O/restricted.geojson --dem $O/dem_hills.tif --landcover $O/lc_patch.tif --pairs $O/p40.csv --json"
