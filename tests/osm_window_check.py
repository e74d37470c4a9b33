#!/usr/bin/python3
"""Issue 26's real-data regression test: a window of a raw OpenStreetMap extract, planned as a
user would (offroad-plan --features FILE.osm[.gz], defaults, car4x4), judged by an independent
check on the true geometry — this file's own reading of the README's rules, with GDAL/GEOS, not
the planner's grid or code.

  osm_window_check.py OFFROAD_PLAN OSM_FILE LON LAT SIZE_M WORK_DIR [PAIRS] [SEED]

The check's rules (README: the tag table, "OpenStreetMap's levels, rails and barriers", the
profile's mapped ways): blockers are buildings, walls, fences, hedges, cliffs, trees (6 m crowns),
keep-out areas, water (rivers 10 m, streams 3 m, water areas) not in a culvert or on a bridge,
railways at grade (3 m) and motorways (10 m; links 5 m), each buffered by half its width, and
closing barrier nodes on car ways (a disc of the way's width + 1 m). Decks are car ways (not path,
footway, bridleway, cycleway, steps, pedestrian) on a bridge, in a tunnel or tagged ford=yes, and
10 m of a car way each side of a railway=level_crossing or ford=yes node it shares: they let the
vehicle's centre through water, rails and motorways (tunnels also through buildings) within half
the deck's width (`width`, else `est_width`, else 3 m for tracks, 6 m for roads) less the
clearance. The vehicle's centre must keep the clearance (1.2 m, less the ground rule's 0.1 m)
from every blocker off the decks.

Free space = window less the buffered blockers, with the deck corridors added back over the
blockers they carve; two points are connected when they lie in the same polygon of it. Random
pairs in free space (seeded) are planned; every connected pair must be found and every route
must keep the clearance from the blockers off the decks. Exit 0 when all hold, 1 otherwise; prints
a summary and one line per failure. Skips (exit 0, "SKIP" printed) when OSM_FILE is absent.
"""
import json
import math
import os
import random
import subprocess
import sys

from osgeo import gdal, ogr, osr

gdal.UseExceptions()
ogr.UseExceptions()

CLEARANCE = 1.2
TOLERANCE = 0.1
CAR_CLOSED = {'path', 'footway', 'bridleway', 'cycleway', 'steps', 'pedestrian'}
CLOSING_BARRIERS = {'bollard', 'cycle_barrier', 'block', 'chain', 'jersey_barrier',
                    'kissing_gate', 'stile', 'turnstile', 'full-height_turnstile', 'log',
                    'motorcycle_barrier', 'bar'}


def parse_tags(feature):
    tags = {}
    for i in range(feature.GetFieldCount()):
        name = feature.GetFieldDefnRef(i).GetName()
        if name == 'other_tags' or not feature.IsFieldSetAndNotNull(i):
            continue
        tags[name] = feature.GetFieldAsString(i)
    other = feature.GetField('other_tags') if feature.GetFieldIndex('other_tags') >= 0 else None
    if other:
        for part in other.split('","'):
            part = part.strip('"')
            if '"=>"' in part:
                k, v = part.split('"=>"', 1)
                tags[k] = v
    return tags


def width_of(tags, default):
    for key in ('width', 'est_width'):
        if key in tags:
            try:
                w = float(tags[key].replace(',', '.').replace('m', '').strip())
                if w > 0:
                    return w
            except ValueError:
                pass
    return default


def yes(tags, key):
    return key in tags and tags[key] != 'no'


def car_may_drive(tags):
    """The profile's mapped ways (docs/PROFILE.md "Mapped ways"), car4x4."""
    motor = None
    explicit = False
    for key in ('motorcar', 'motor_vehicle', 'vehicle', 'access'):
        if key in tags:
            motor = tags[key]
            explicit = key in ('motorcar', 'motor_vehicle')
            break
    ok_values = {'yes', 'designated', 'permissive', 'destination', 'discouraged',
                 'agricultural', 'forestry'}
    if tags.get('highway') in CAR_CLOSED:
        return explicit and motor in ok_values - {'agricultural', 'forestry'}
    if motor is None:
        return True
    work = tags.get('agricultural') in ('yes', 'designated', 'permissive') or \
        tags.get('forestry') in ('yes', 'designated', 'permissive')
    return motor in ok_values or work


def main():
    exe, osm, lon, lat, size, work = sys.argv[1:7]
    pairs_n = int(sys.argv[7]) if len(sys.argv) > 7 else 20
    seed = int(sys.argv[8]) if len(sys.argv) > 8 else 26
    lon, lat, size = float(lon), float(lat), float(size)
    if not os.path.exists(osm):
        print(f'SKIP: {osm} is absent')
        return 0
    os.makedirs(work, exist_ok=True)
    wgs = osr.SpatialReference()
    wgs.ImportFromEPSG(4326)
    wgs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    utm = osr.SpatialReference()
    utm.ImportFromEPSG(32600 + int((lon + 180) // 6) + 1)
    utm.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    to_utm = osr.CoordinateTransformation(wgs, utm)
    to_wgs = osr.CoordinateTransformation(utm, wgs)
    cx, cy, _ = to_utm.TransformPoint(lon, lat)
    x0, y0 = round(cx - size / 2), round(cy - size / 2)
    x1, y1 = x0 + size, y0 + size

    # The base raster: the window, 2 m pixels.
    base = os.path.join(work, 'base.tif')
    px = 2.0
    n = int(size / px)
    ds = gdal.GetDriverByName('GTiff').Create(base, n, n, 1, gdal.GDT_Byte)
    ds.SetGeoTransform([x0, px, 0, y1, 0, -px])
    ds.SetProjection(utm.ExportToWkt())
    ds.GetRasterBand(1).Fill(128)
    ds = None

    window = ogr.CreateGeometryFromWkt(f'POLYGON(({x0} {y0},{x1} {y0},{x1} {y1},{x0} {y1},{x0} {y0}))')
    reach = window.Buffer(200.0)
    src = gdal.OpenEx(osm if not osm.endswith('.gz') else '/vsigzip/' + osm,
                      gdal.OF_VECTOR, open_options=['INTERLEAVED_READING=NO'])
    fixed, carvable, tunnel_carvable = [], [], []  # buffered blocker areas
    decks = []  # (corridor for the centre, tunnel?)
    deck_areas = []  # the decks themselves (half width), for the route check
    car_ways = []  # (geometry, width) of the ways a car drives
    crossing_nodes, barrier_nodes = [], []

    def take(geom):
        g = geom.Clone()
        g.Transform(to_utm)
        return g if g.Intersects(reach) else None

    for layer_name in ('points', 'lines', 'multipolygons'):
        layer = src.GetLayerByName(layer_name)
        if layer is None:
            continue
        for f in layer:
            gref = f.GetGeometryRef()
            if gref is None:
                continue
            tags = parse_tags(f)
            g = take(gref)
            if g is None:
                continue
            polygon = layer_name == 'multipolygons'
            hw = tags.get('highway')
            if layer_name == 'points':
                if tags.get('railway') == 'level_crossing' or tags.get('ford') == 'yes':
                    crossing_nodes.append(g)
                elif tags.get('barrier') in CLOSING_BARRIERS and not (
                        tags.get('motor_vehicle') in ('yes', 'designated') or
                        tags.get('motorcar') in ('yes', 'designated')):
                    barrier_nodes.append(g)
                elif tags.get('natural') == 'tree':
                    fixed.append(g.Buffer(3.0 + CLEARANCE - TOLERANCE, 8))
                continue
            if 'building' in tags and tags['building'] != 'no':
                (fixed if not polygon else tunnel_carvable).append(
                    g.Buffer((0.0 if polygon else 0.5) + CLEARANCE - TOLERANCE, 4))
                continue
            if tags.get('barrier') in ('wall', 'fence'):
                fixed.append(g.Buffer(0.25 + CLEARANCE - TOLERANCE, 4))
                continue
            railway = tags.get('railway') in ('rail', 'light_rail', 'narrow_gauge', 'subway')
            motorway = hw in ('motorway', 'motorway_link') or (
                hw in ('trunk', 'trunk_link') and tags.get('motorroad') == 'yes')
            if railway or motorway:
                if yes(tags, 'bridge') or yes(tags, 'tunnel'):
                    continue  # off the ground
                half = 1.5 if railway else (5.0 if hw == 'motorway' else
                                            4.0 if hw == 'trunk' else 2.5)
                carvable.append(g.Buffer(half + CLEARANCE - TOLERANCE, 4))
                continue
            if tags.get('boundary') == 'protected_area' or (tags.get('access') == 'no' and hw is None):
                fixed.append(g.Buffer(0.5 + CLEARANCE - TOLERANCE, 4) if not polygon else
                             g.Buffer(CLEARANCE - TOLERANCE, 4))
                continue
            if hw is not None:
                if not polygon and car_may_drive(tags):
                    w = width_of(tags, 3.0 if hw in ('track',) or hw in CAR_CLOSED else 6.0)
                    car_ways.append((g, w))
                    if yes(tags, 'bridge') or yes(tags, 'tunnel') or tags.get('ford') == 'yes':
                        corridor = w / 2.0 - CLEARANCE + TOLERANCE
                        if corridor > 0:
                            decks.append((g.Buffer(corridor, 4), yes(tags, 'tunnel')))
                        deck_areas.append(g.Buffer(w / 2.0, 4))
                continue
            ww = tags.get('waterway')
            water = ww in ('river', 'stream', 'canal', 'ditch', 'drain', 'riverbank', 'dock') or \
                tags.get('natural') == 'water' or tags.get('landuse') in ('reservoir', 'basin') or \
                'water' in tags
            if water:
                if yes(tags, 'tunnel') or yes(tags, 'bridge'):
                    continue
                if polygon:
                    carvable.append(g.Buffer(CLEARANCE - TOLERANCE, 4))
                else:
                    half = 5.0 if ww == 'river' else 1.5
                    carvable.append(g.Buffer(half + CLEARANCE - TOLERANCE, 4))
                continue
            if tags.get('natural') == 'tree':
                fixed.append(g.Buffer(3.0 + CLEARANCE - TOLERANCE, 4))
            elif tags.get('natural') == 'cliff' or tags.get('barrier') == 'hedge':
                fixed.append(g.Buffer(0.5 + CLEARANCE - TOLERANCE, 4))

    # Level crossings: 10 m of each car way sharing the node, each side.
    for node in crossing_nodes:
        for g, w in car_ways:
            if g.Distance(node) < 0.05:
                piece = g.Intersection(node.Buffer(10.0, 8))
                corridor = w / 2.0 - CLEARANCE + TOLERANCE
                if corridor > 0:
                    decks.append((piece.Buffer(corridor, 4), False))
                deck_areas.append(piece.Buffer(w / 2.0, 4))
    for node in barrier_nodes:
        for g, w in car_ways:
            if g.Distance(node) < 0.05:
                fixed.append(node.Buffer((w + 1.0) / 2.0 + CLEARANCE - TOLERANCE, 8))
                break

    def union(geoms):
        m = ogr.Geometry(ogr.wkbMultiPolygon)
        for g in geoms:
            g = g.MakeValid() if not g.IsValid() else g
            if g.GetGeometryType() in (ogr.wkbPolygon, ogr.wkbMultiPolygon):
                if g.GetGeometryType() == ogr.wkbPolygon:
                    m.AddGeometry(g)
                else:
                    for i in range(g.GetGeometryCount()):
                        m.AddGeometry(g.GetGeometryRef(i))
        return m.UnionCascaded() if m.GetGeometryCount() else ogr.Geometry(ogr.wkbPolygon)

    deck_all = union([d for d, _ in decks])
    deck_tunnel = union([d for d, t in decks if t])
    blocked = union(fixed).Union(union(carvable).Difference(deck_all))
    blocked = blocked.Union(union(tunnel_carvable).Difference(deck_tunnel))
    # The map's edge: the planner keeps the clearance from outside the raster.
    inner = window.Buffer(-(CLEARANCE + px))
    free = inner.Difference(blocked)
    parts = [free.GetGeometryRef(i) for i in range(free.GetGeometryCount())] \
        if free.GetGeometryType() == ogr.wkbMultiPolygon else [free]

    # Pairs: random points of free space at least 150 m apart and 3 m inside it.
    rng = random.Random(seed)
    pairs = []
    tries = 0
    while len(pairs) < pairs_n and tries < 200000:
        tries += 1
        pts = []
        for _ in range(2):
            p = ogr.Geometry(ogr.wkbPoint)
            p.AddPoint_2D(rng.uniform(x0, x1), rng.uniform(y0, y1))
            pts.append(p)
        if pts[0].Distance(pts[1]) < 150.0:
            continue
        where = []
        for p in pts:
            k = next((i for i, part in enumerate(parts) if part.Contains(p)), None)
            if k is None or parts[k].Boundary().Distance(p) < 3.0:
                break
            where.append(k)
        if len(where) == 2:
            pairs.append((pts[0], pts[1], where[0] == where[1]))
    csv = os.path.join(work, 'pairs.csv')
    with open(csv, 'w') as out:
        out.write('start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n')
        for a, b, _ in pairs:
            alon, alat, _ = to_wgs.TransformPoint(a.GetX(), a.GetY())
            blon, blat, _ = to_wgs.TransformPoint(b.GetX(), b.GetY())
            out.write(f'{alon:.8f},{alat:.8f},,{blon:.8f},{blat:.8f},\n')
    routes = os.path.join(work, 'routes')
    cmd = [exe, 'plan', '--raster', base, '--features', osm, '--pairs', csv, '--out-dir', routes,
           '--json']
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode not in (0, 3):
        print(f'FAIL: offroad-plan exited {run.returncode}: {run.stderr.strip()[:500]}')
        return 1
    results = [json.loads(line) for line in run.stdout.splitlines() if line.strip()]
    by_index = {r['index']: r for r in results}

    # Decks for the route check: the vehicle may be on a deck's area (its half width).
    deck_zone = union(deck_areas)
    hard = union(fixed)
    soft = union(carvable).Difference(deck_zone).Union(union(tunnel_carvable).Difference(
        union([a for a, (_, t) in zip(deck_areas, decks) if t]) if decks else ogr.Geometry(ogr.wkbPolygon)))
    failures = []
    connected = sum(1 for *_, c in pairs if c)
    found = found_connected = 0
    for i, (a, b, conn) in enumerate(pairs):
        r = by_index.get(i)
        ok = r is not None and r.get('ok')
        found += 1 if ok else 0
        if conn and not ok:
            failures.append(f'pair {i}: connected on the true geometry but not found: '
                            f'{(r or {}).get("error", "no result")}')
        if not ok:
            continue
        found_connected += 1 if conn else 0
        path = os.path.join(routes, f'route_{i:03d}.geojson')
        with open(path) as fh:
            gj = json.load(fh)
        line = ogr.Geometry(ogr.wkbLineString)
        for feat in gj['features']:
            if feat['properties'].get('role') != 'route':
                continue
            for c in feat['geometry']['coordinates']:
                x, y, _ = to_utm.TransformPoint(c[0], c[1])
                line.AddPoint_2D(x, y)
        # The route's centre line must not enter the blockers' buffers (off the decks).
        for what, area in (('a building, wall, tree or keep-out', hard), ('water, rails or a motorway', soft)):
            bad = line.Intersection(area)
            if bad is not None and not bad.IsEmpty() and bad.Length() > 0.05:
                c = bad.Centroid()
                blon, blat, _ = to_wgs.TransformPoint(c.GetX(), c.GetY())
                failures.append(f'pair {i}: {bad.Length():.1f} m of the route closer than '
                                f'{CLEARANCE - TOLERANCE:.1f} m to {what} near ({blon:.5f}, {blat:.5f})')
        if not conn:
            print(f'note: pair {i} found (and kept the clearance) although the check does not connect it')
    print(f'{os.path.basename(osm)} window ({lon}, {lat}) {size:.0f} m: {len(pairs)} pairs, '
          f'{connected} connected on the true geometry, {found} found ({found_connected} of the '
          f'connected), {len(decks)} deck corridors, {len(crossing_nodes)} level-crossing nodes')
    for f in failures:
        print('FAIL:', f)
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
