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
# a track straight up the slope (crossing the road at u = 320 without a shared node), and a 15 m
# connector up the slope from the road at u = 100 (too short to sustain a grade).
s = Scene('hillside.osm', 'on a 30 degree hillside rising to the south: road and path along it, a track up it, a 15 m connector')
s.way([(40, 100), (100, 100), (200, 100), (360, 100)], {'highway': 'unclassified'})
s.way([(40, 200), (200, 200), (360, 200)], {'highway': 'path'})
s.way([(320, 40), (320, 200), (320, 360)], {'highway': 'track'})
s.way([(100, 100), (100, 115)], {'highway': 'service'})
s.write()

# A gorge along v (the test's DEM: 40 m deep at u = 200, 50 m wide each side): a track crosses it
# on a bridge at v = 200, another goes down and up through it at v = 100.
s = Scene('gorge.osm', 'a gorge at u = 200: a track bridge across it at v = 200, a track through it at v = 100')
s.way([(20, 200), (150, 200)], {'highway': 'track'})
s.way([(150, 200), (250, 200)], {'highway': 'track', 'bridge': 'yes', 'layer': '1'})
s.way([(250, 200), (380, 200)], {'highway': 'track'})
s.way([(20, 100), (200, 100), (380, 100)], {'highway': 'track'})
s.write()

# Rails along v = 200 across the map: a track crosses them at a shared railway=level_crossing
# node at u = 100; another track crosses them at u = 300 without one (at grade: no crossing).
s = Scene('rail_crossings.osm', 'rails along v = 200: a level crossing at u = 100, a track over the rails without one at u = 300')
s.node(100, 200, {'railway': 'level_crossing'})
s.way([(-50, 200), (100, 200), (450, 200)], {'railway': 'rail'})
s.way([(100, 20), (100, 200), (100, 380)], {'highway': 'track'})
s.way([(300, 20), (300, 380)], {'highway': 'track'})
s.way([(100, 20), (300, 20)], {'highway': 'track'})
s.way([(100, 380), (300, 380)], {'highway': 'track'})
s.write()

# A motorway (two carriageways, v = 195 and 205) across the map: a track crosses it at grade at
# u = 50 (no shared node); 300 m east it passes on a bridge over another track at u = 350.
s = Scene('motorway_underpass.osm', 'a motorway along v = 200: crossed at grade at u = 50 (not a crossing), on a bridge over a track at u = 350')
for v, d in ((195, 1), (205, -1)):
    pts = [(-50, v), (340, v), (360, v), (450, v)]
    if d < 0:
        pts = pts[::-1]
    s.way(pts[:2] if d > 0 else pts[:2], {'highway': 'motorway', 'oneway': 'yes'})
    s.way(pts[1:3], {'highway': 'motorway', 'oneway': 'yes', 'bridge': 'yes', 'layer': '1'})
    s.way(pts[2:], {'highway': 'motorway', 'oneway': 'yes'})
s.way([(50, 20), (50, 380)], {'highway': 'track'})
s.way([(350, 20), (350, 380)], {'highway': 'track'})
s.way([(50, 20), (350, 20)], {'highway': 'track'})
s.way([(50, 380), (350, 380)], {'highway': 'track'})
s.write()

# A stream along v = 100 piped under a track in a culvert (u = 170..230); a building across
# u = 150..250, v = 250..300 with a service road through its passage at u = 200; a track on a
# bridge over a road (no shared node) at (200, 200).
s = Scene('culvert_passage_levels.osm', 'a culverted stream, a building passage and a track bridge over a road')
s.way([(-50, 100), (170, 100)], {'waterway': 'stream'})
s.way([(170, 100), (230, 100)], {'waterway': 'stream', 'tunnel': 'culvert'})
s.way([(230, 100), (450, 100)], {'waterway': 'stream'})
s.way([(200, 20), (200, 180)], {'highway': 'track'})
s.way([(150, 250), (250, 250), (250, 300), (150, 300), (150, 250)], {'building': 'yes'})
s.way([(200, 230), (200, 250)], {'highway': 'service', 'width': '4'})
s.way([(200, 250), (200, 300)], {'highway': 'service', 'width': '4', 'tunnel': 'building_passage'})
s.way([(200, 300), (200, 330)], {'highway': 'service', 'width': '4'})
s.way([(20, 200), (380, 200)], {'highway': 'unclassified'})
s.way([(300, 120), (300, 190)], {'highway': 'track'})
s.way([(300, 190), (300, 210)], {'highway': 'track', 'bridge': 'yes', 'layer': '1'})
s.way([(300, 210), (300, 280)], {'highway': 'track'})
s.way([(100, 120), (100, 280)], {'highway': 'track'})  # at grade over the road: a junction
s.write()

# Three fenced lanes (fences 4 m either side of a track): a bollard on the track at u = 200 in
# the lane at v = 100, a locked gate in the lane at v = 200, an open gate in the lane at v = 300;
# a bollard with motor_vehicle=yes on a track at v = 380.
s = Scene('barriers.osm', 'fenced lanes with a bollard (v = 100), a locked gate (v = 200), an open gate (v = 300)')
for v, tags in ((100, {'barrier': 'bollard'}), (200, {'barrier': 'gate', 'locked': 'yes'}),
                (300, {'barrier': 'gate'})):
    s.node(200, v, tags)
    s.way([(20, v), (200, v), (380, v)], {'highway': 'track'})
    s.way([(20, v - 4), (380, v - 4)], {'barrier': 'fence'})
    s.way([(20, v + 4), (380, v + 4)], {'barrier': 'fence'})
s.node(200, 380, {'barrier': 'bollard', 'motor_vehicle': 'yes'})
s.way([(20, 380), (200, 380), (380, 380)], {'highway': 'track'})
s.write()

# A river (10 m) along v = 200: a track fords it at a ford=yes node at u = 100, another track
# crosses it at u = 300 without one (no crossing).
s = Scene('ford.osm', 'a river along v = 200: a ford node on a track at u = 100, a track without one at u = 300')
s.node(100, 200, {'ford': 'yes'})
s.way([(-50, 200), (100, 200), (450, 200)], {'waterway': 'river'})
s.way([(100, 20), (100, 200), (100, 380)], {'highway': 'track'})
s.way([(300, 20), (300, 380)], {'highway': 'track'})
s.write()

# A road tunnel (layer -1) along v = 200 from u = 100 to 300, under a building at
# u = 150..200, v = 150..250 and an open field east of it; surface roads lead to both portals.
s = Scene('road_tunnel.osm', 'a road tunnel along v = 200 (u = 100..300) under a building (u = 150..200) and a field')
s.way([(20, 200), (100, 200)], {'highway': 'unclassified'})
s.way([(100, 200), (200, 200), (300, 200)], {'highway': 'unclassified', 'tunnel': 'yes', 'layer': '-1'})
s.way([(300, 200), (380, 200)], {'highway': 'unclassified'})
s.way([(150, 150), (200, 150), (200, 250), (150, 250), (150, 150)], {'building': 'yes'})
s.write()

# A motorway (eastbound carriageway v = 195, westbound v = 205) across the map; a road from the
# north at u = 100 joins the eastbound carriageway by an on-ramp, an off-ramp leaves it for a road
# north at u = 300; a fence along u = 200 from the north edge into the carriageway cuts the land
# north of the motorway in two.
s = Scene('motorway_links.osm', 'a motorway along v = 200 with an on-ramp from a road at u = 100 and an off-ramp to a road at u = 300, a fence between them')
s.way([(-50, 195), (140, 195), (260, 195), (450, 195)], {'highway': 'motorway'})
s.way([(450, 205), (-50, 205)], {'highway': 'motorway'})
s.way([(100, 30), (100, 150)], {'highway': 'unclassified'})
s.way([(100, 150), (104, 170), (118, 187), (140, 195)], {'highway': 'motorway_link'})
s.way([(260, 195), (282, 187), (296, 170), (300, 150)], {'highway': 'motorway_link'})
s.way([(300, 150), (300, 30)], {'highway': 'unclassified'})
s.way([(200, -10), (200, 192)], {'barrier': 'fence'})
s.write()
