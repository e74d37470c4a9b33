#!/usr/bin/python3
"""Usage: osm_footpath_check.py FILE.osm[.pbf] ROUTE.geojson... (routes in UTM 31N: Andorra).
Metres of each route along OSM path/footway/bridleway/cycleway lines (within 2 m of one and
more than 2 m from any other highway line: GEOS buffers and intersections). Independent of the planner: reads
the OSM file with GDAL and the routes' GeoJSON."""
import glob, json, math, sys
from osgeo import ogr, osr
osm, routes = sys.argv[1], sys.argv[2:]
src = ogr.Open(osm)
lay = src.GetLayerByName('lines')
wgs = osr.SpatialReference(); wgs.ImportFromEPSG(4326); wgs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
utm = osr.SpatialReference(); utm.ImportFromEPSG(32631); utm.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
tr = osr.CoordinateTransformation(wgs, utm)
foot = ogr.Geometry(ogr.wkbMultiLineString); other = ogr.Geometry(ogr.wkbMultiLineString)
for f in lay:
    h = f.GetField('highway')
    if not h: continue
    g = f.GetGeometryRef().Clone(); g.Transform(tr)
    (foot if h in ('path', 'footway', 'bridleway', 'cycleway', 'steps', 'pedestrian') else other).AddGeometry(g)
foot_b = foot.Buffer(2.0, 2); other_b = other.Buffer(2.0, 2)
for r in routes:
    j = json.load(open(r))
    line = ogr.Geometry(ogr.wkbLineString)
    for feat in j['features']:
        g = feat['geometry']
        if g['type'] != 'LineString' or feat['properties'].get('role') != 'route': continue
        for c in g['coordinates']:
            x, y, *_ = tr.TransformPoint(c[0], c[1]); line.AddPoint_2D(x, y)
    on = line.Intersection(foot_b).Difference(other_b)
    print(f"{r}: {line.Length():.0f} m, along footpaths {on.Length():.0f} m")
