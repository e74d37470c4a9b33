#!/usr/bin/python3
"""Writes the small OSM XML files of tests/data/osm/ (issue 26's per-rule tests).

The ways and their tags are written here by hand, in local metres: u east and v south of the
test rasters' north-west corner (455000, 6234000) in UTM 34S (EPSG:32734), the frame of
tests/core/test_support.hpp's write_geotiff. GDAL turns them into the lon/lat OSM files carry.
Run it (Debian's python3 with python3-gdal) after changing a scene; the .osm files are committed.
"""
import os
from osgeo import osr

X0, Y0 = 455000.0, 6234000.0
HERE = os.path.dirname(os.path.abspath(__file__))

utm = osr.SpatialReference()
utm.ImportFromEPSG(32734)
wgs = osr.SpatialReference()
wgs.ImportFromEPSG(4326)
wgs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
utm.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
to_wgs = osr.CoordinateTransformation(utm, wgs)


class Scene:
    def __init__(self, name, comment):
        self.name, self.comment = name, comment
        self.nodes = {}  # (u, v) -> (id, tags)
        self.ways = []

    def node(self, u, v, tags=None):
        key = (round(u, 3), round(v, 3))
        if key not in self.nodes:
            self.nodes[key] = [len(self.nodes) + 1, dict(tags or {})]
        elif tags:
            self.nodes[key][1].update(tags)
        return self.nodes[key][0]

    def way(self, points, tags):
        self.ways.append(([self.node(u, v) for u, v in points], tags))

    def write(self):
        out = ['<?xml version="1.0" encoding="UTF-8"?>',
               '<osm version="0.6" generator="tests/data/osm/make_osm.py">',
               '  <!-- ' + self.comment + ' -->']
        for (u, v), (nid, tags) in sorted(self.nodes.items(), key=lambda kv: kv[1][0]):
            lon, lat, _ = to_wgs.TransformPoint(X0 + u, Y0 - v)
            line = f'  <node id="{nid}" version="1" lat="{lat:.8f}" lon="{lon:.8f}"'
            if tags:
                out.append(line + '>')
                out += [f'    <tag k="{k}" v="{val}"/>' for k, val in tags.items()]
                out.append('  </node>')
            else:
                out.append(line + '/>')
        for wid, (refs, tags) in enumerate(self.ways, start=1):
            out.append(f'  <way id="{wid}" version="1">')
            out += [f'    <nd ref="{r}"/>' for r in refs]
            out += [f'    <tag k="{k}" v="{val}"/>' for k, val in tags.items()]
            out.append('  </way>')
        out.append('</osm>')
        with open(os.path.join(HERE, self.name), 'w') as f:
            f.write('\n'.join(out) + '\n')


# Who may drive what: eight parallel ways from u = 40 to 360, one every 40 m of v.
s = Scene('ways_access.osm', 'highway types and access tags: one way per row, v = 40, 80, ... 320')
rows = [
    {'highway': 'track'},
    {'highway': 'footway'},
    {'highway': 'track', 'access': 'no', 'agricultural': 'yes'},
    {'highway': 'track', 'access': 'no'},
    {'highway': 'path', 'motor_vehicle': 'yes'},
    {'highway': 'track', 'access': 'private'},
    {'highway': 'cycleway'},
    {'highway': 'service', 'vehicle': 'no'},
]
for i, tags in enumerate(rows):
    v = 40.0 * (i + 1)
    s.way([(40, v), (200, v), (360, v)], tags)
s.write()

# A hillside rising 30 degrees southwards (the test's DEM): a road and a path along the contours,
# a track straight up the slope.
s = Scene('hillside.osm', 'on a 30 degree hillside rising to the south: road and path along it, a track up it')
s.way([(40, 100), (200, 100), (360, 100)], {'highway': 'unclassified'})
s.way([(40, 200), (200, 200), (360, 200)], {'highway': 'path'})
s.way([(320, 40), (320, 200), (320, 360)], {'highway': 'track'})
s.write()

# A gorge along v (the test's DEM: 40 m deep at u = 200, 50 m wide each side): a track crosses it
# on a bridge at v = 200, another goes down and up through it at v = 100.
s = Scene('gorge.osm', 'a gorge at u = 200: a track bridge across it at v = 200, a track through it at v = 100')
s.way([(20, 200), (150, 200)], {'highway': 'track'})
s.way([(150, 200), (250, 200)], {'highway': 'track', 'bridge': 'yes', 'layer': '1'})
s.way([(250, 200), (380, 200)], {'highway': 'track'})
s.way([(20, 100), (200, 100), (380, 100)], {'highway': 'track'})
s.write()
