#!/usr/bin/python3
"""Issue 26's real-data regression test: a window of a raw OpenStreetMap extract, planned as a
user would (offroad-plan --features FILE.osm[.gz], defaults, car4x4), judged by an independent
check on the true geometry — this file's own reading of the README's rules, with GDAL/GEOS, not
the planner's grid or code.

  osm_window_check.py OFFROAD_PLAN OSM_FILE LON LAT SIZE_M WORK_DIR [PAIRS] [SEED] [--dem DEM]
                      [--plan-arg ARG ...]

--plan-arg passes ARG on to offroad-plan (the negative tests: a planner told to ignore a rule must
fail the check).

The check's rules (README: the tag table, "OpenStreetMap's levels, rails and barriers", the
profile's mapped ways): blockers are buildings, walls, fences, hedges, cliffs, trees (6 m crowns),
keep-out areas, water (rivers 10 m, streams 3 m, water areas) not in a culvert or on a bridge,
railways at grade (3 m) and motorways (10 m; links 5 m), each buffered by half its width, and
closing barrier nodes on car ways (a disc of the way's width + 1 m). Decks are car ways (not path,
footway, bridleway, cycleway, steps, pedestrian) on a bridge, in a building passage or tagged
ford=yes, and 10 m of a car way each side of a railway=level_crossing or ford=yes node it shares,
or of a node it shares with a motorway on the ground (a junction): they let the vehicle's centre
through water, rails and motorways (building passages also through buildings) within half
the deck's width (`width`, else `est_width`, else 3 m for tracks, 6 m for roads) less the
clearance. The vehicle's centre must keep the clearance (1.2 m, less the ground rule's 0.1 m)
from every blocker off the decks. A car way in a tunnel other than a building passage is
underground: no deck, it joins the free space at its two ends, and a route within its half width
is not judged there (nothing on the surface blocks it).

Free space = window less the buffered blockers, with the deck corridors added back over the
blockers they carve; two points are connected when they lie in the same polygon of it, or in
two that an underground way's ends join. Random
pairs in free space (seeded) are planned; every connected pair must be found and every route
must keep the clearance from the blockers off the decks. Exit 0 when all hold, 1 otherwise; prints
a summary and one line per failure. Skips (exit 0, "SKIP" printed) when OSM_FILE is absent.

With --dem (mountains: the planner gets the DEM too, car4x4's 20 degree limit), the pairs are on
the car ways and the check adds the README's terrain rules, computed here with GDAL (the DEM
warped to the window's UTM zone at its own resolution — the shorter of its pixel's sides, 68 m
for a 3 arc-second tile at 42.5 N — bilinear; Horn slope by gdal.DEMProcessing, sampled
bilinearly): a way is engineered, so the ground under it is not steep; its sustained grade along
the way (the rise over two DEM pixels, at least 20 m, centred on each point; the whole way when
it is shorter, and nothing on a way shorter than 20 m) closes that way where it is over the
limit, except where another way's band covers it (a steep way does not close the road it joins).
Grades within 2 degrees of the limit are too close to call between two resamplings of a 90 m
DEM: those pieces are left out of the connectivity (not claimed) and of the route checks. Two
pair points are connected when they lie in the same part of the car ways' corridors (half the
way's width less 0.8 m: where the vehicle's centre keeps the clearance from the steep hillside
beside the way's band of half its width + 1 m) less the blockers and the closed pieces. Every
route must also keep off ground steeper than the limit + SLOPE_TOLERANCE (the two resamplings'
difference) wherever it is more than 1 m beyond a way's band, and drive at most 50 m along ways
closed to a car (path, footway, bridleway, cycleway, steps, pedestrian: within 2 m of one and
more than 2 m from every car way). Skips when the DEM is absent.
"""
import array
import bisect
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
MAX_SLOPE_DEG = 20.0  # car4x4's default
UNSURE_DEG = 2.0
SLOPE_TOLERANCE_DEG = 2.0
FOOTPATH_LIMIT_M = 50.0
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


class Raster:
    """A single-band float raster read whole, sampled bilinearly at UTM points (NaN outside)."""

    def __init__(self, path):
        ds = gdal.Open(path)
        gt = ds.GetGeoTransform()
        self.x0, self.px, self.y0, self.py = gt[0], gt[1], gt[3], gt[5]
        self.w, self.h = ds.RasterXSize, ds.RasterYSize
        band = ds.GetRasterBand(1)
        nodata = band.GetNoDataValue()
        raw = band.ReadRaster(buf_type=gdal.GDT_Float32)
        self.v = array.array('f')
        self.v.frombytes(raw)
        if nodata is not None:
            for i, z in enumerate(self.v):
                if z == nodata:
                    self.v[i] = math.nan

    def at(self, x, y):
        u = (x - self.x0) / self.px - 0.5
        v = (y - self.y0) / self.py - 0.5
        c, r = int(math.floor(u)), int(math.floor(v))
        if c < 0 or r < 0 or c + 1 >= self.w or r + 1 >= self.h:
            return math.nan
        fu, fv = u - c, v - r
        a, b = self.v[r * self.w + c], self.v[r * self.w + c + 1]
        d, e = self.v[(r + 1) * self.w + c], self.v[(r + 1) * self.w + c + 1]
        return (a * (1 - fu) + b * fu) * (1 - fv) + (d * (1 - fu) + e * fu) * fv


def points_along(line, step):
    """(distance, x, y) every `step` metres along a line string (and at its end)."""
    out = []
    n = line.GetPointCount()
    s = 0.0
    for i in range(n - 1):
        ax, ay = line.GetX(i), line.GetY(i)
        bx, by = line.GetX(i + 1), line.GetY(i + 1)
        seg = math.hypot(bx - ax, by - ay)
        k = 0
        while k * step < seg:
            t = k * step / seg
            out.append((s + k * step, ax + t * (bx - ax), ay + t * (by - ay)))
            k += 1
        s += seg
    if n:
        out.append((s, line.GetX(n - 1), line.GetY(n - 1)))
    return out


def line_strings(g):
    """The line strings of a geometry, as copies (OGR's child references die with their parent)."""
    if g.GetGeometryType() in (ogr.wkbLineString, ogr.wkbLineString25D):
        return [g.Clone()]
    return [g.GetGeometryRef(i).Clone() for i in range(g.GetGeometryCount())
            if g.GetGeometryRef(i).GetGeometryType() in (ogr.wkbLineString, ogr.wkbLineString25D)]


def grade_pieces(line, dem, window_m):
    """The pieces (as buffers' centre lines: lists of points) of a way whose sustained grade is
    over the limit, and those within UNSURE_DEG of it: (closed, unsure) lists of (x, y) lists."""
    pts = points_along(line, 10.0)
    if len(pts) < 2 or pts[-1][0] < 20.0:  # shorter than 20 m: too short to sustain a grade
        return [], []
    total = pts[-1][0]
    half = min(max(20.0, window_m), total) / 2.0

    dist = [p[0] for p in pts]

    def z_at(s):
        # Interpolate between the samples around s, clamped to the line.
        s = max(0.0, min(total, s))
        k = max(0, min(bisect.bisect_right(dist, s) - 1, len(pts) - 2))
        (s0, x0, y0), (s1, x1, y1) = pts[k], pts[k + 1]
        t = 0.0 if s1 <= s0 else (s - s0) / (s1 - s0)
        return dem.at(x0 + t * (x1 - x0), y0 + t * (y1 - y0))

    hi = math.tan(math.radians(MAX_SLOPE_DEG + UNSURE_DEG))
    lo = math.tan(math.radians(MAX_SLOPE_DEG - UNSURE_DEG))
    closed, unsure = [], []
    for s, x, y in pts:
        a = max(0.0, min(s - half, total - 2 * half))
        b = a + 2 * half
        za, zb = z_at(a), z_at(b)
        if math.isnan(za) or math.isnan(zb) or b <= a:
            continue
        g = abs(zb - za) / (b - a)
        if g > lo:
            piece = [(px, py) for ps, px, py in pts if a - 10.0 <= ps <= b + 10.0]
            (closed if g > hi else unsure).append(piece)
    return closed, unsure


def pieces_area(pieces, radius):
    geoms = []
    for piece in pieces:
        if len(piece) < 2:
            continue
        g = ogr.Geometry(ogr.wkbLineString)
        for x, y in piece:
            g.AddPoint_2D(x, y)
        geoms.append(g.Buffer(radius, 4))
    return geoms


def terrain_rules(dem_path, utm, window, work, car_ways, closed_ways, free):
    """The --dem rules (module docstring): the car ways' corridors and their parts, a sampler of
    pair points on the car ways, and the route check (slope, closed pieces, footpaths)."""
    x0, y0, x1, y1 = window
    dem_utm = os.path.join(work, 'dem_utm.tif')
    slope_tif = os.path.join(work, 'slope.tif')
    # The DEM's own resolution: the shorter of its pixel's sides in metres.
    src = gdal.Open(dem_path)
    gt = src.GetGeoTransform()
    lat = src.RasterYSize * gt[5] / 2.0 + gt[3]
    res = min(abs(gt[1]) * 111320.0 * math.cos(math.radians(lat)), abs(gt[5]) * 110574.0) \
        if src.GetSpatialRef().IsGeographic() else min(abs(gt[1]), abs(gt[5]))
    src = None
    gdal.Warp(dem_utm, dem_path, dstSRS=utm.ExportToWkt(), xRes=res, yRes=res,
              outputBounds=(x0 - 600, y0 - 600, x1 + 600, y1 + 600), resampleAlg='bilinear',
              outputType=gdal.GDT_Float32)
    gdal.DEMProcessing(slope_tif, dem_utm, 'slope')
    dem, slope = Raster(dem_utm), Raster(slope_tif)
    corridors, bands, closed, unsure, lines = [], [], [], [], []
    near = ogr.CreateGeometryFromWkt(
        f'POLYGON(({x0 - 300} {y0 - 300},{x1 + 300} {y0 - 300},{x1 + 300} {y1 + 300},'
        f'{x0 - 300} {y1 + 300},{x0 - 300} {y0 - 300}))')
    for g, w in car_ways:
        # Grades are measured on the whole way (not its clip), as it is mapped.
        c, u = [], []
        for ls in line_strings(g):
            if ls.GetPointCount() >= 2:
                ci, ui = grade_pieces(ls, dem, 2.0 * res)
                c += ci
                u += ui
        own_closed = pieces_area(c, w / 2.0)
        own_unsure = pieces_area(u, w / 2.0 + 2.0)
        closed += own_closed
        unsure += own_unsure
        for ls in line_strings(g.Intersection(near)):
            if ls.GetPointCount() < 2:
                continue
            corridor = ls.Buffer(max(0.3, w / 2.0 - 0.8), 4)
            band = ls.Buffer(w / 2.0 + 2.0, 4)
            for a in own_closed + own_unsure:  # a steep piece closes its own way, no other
                corridor = corridor.Difference(a)
            for a in own_closed:
                band = band.Difference(a)
            corridors.append(corridor)
            bands.append(band)
            lines.append(ls)

    def union(geoms):
        m = ogr.Geometry(ogr.wkbMultiPolygon)
        for g in geoms:
            g = g.MakeValid() if not g.IsValid() else g
            for k in range(g.GetGeometryCount()) if g.GetGeometryType() == ogr.wkbMultiPolygon else [None]:
                part = g if k is None else g.GetGeometryRef(k)
                if part.GetGeometryType() == ogr.wkbPolygon:
                    m.AddGeometry(part)
        return m.UnionCascaded() if m.GetGeometryCount() else ogr.Geometry(ogr.wkbPolygon)

    closed_area, unsure_area = union(closed), union(unsure)
    road = union(corridors).Intersection(free)
    parts = [road.GetGeometryRef(i).Clone() for i in range(road.GetGeometryCount())] \
        if road.GetGeometryType() == ogr.wkbMultiPolygon else [road]
    exempt = union(bands).Union(unsure_area)
    # The closed pieces no other way's band covers: the route check's closed ground.
    closed_area = closed_area.Difference(union(bands))
    car_zone = union([ls.Buffer(2.0, 4) for ls in lines])
    foot_zone = union([ls.Buffer(2.0, 4) for g in closed_ways for ls in line_strings(g)])
    foot_zone = foot_zone.Difference(car_zone)
    lengths = [ls.Length() for ls in lines]
    total = sum(lengths)
    print(f'terrain: {len(lines)} car-way lines ({total / 1000:.1f} km), {len(closed)} pieces over '
          f'{MAX_SLOPE_DEG:g} deg along the way, {len(unsure)} within {UNSURE_DEG:g} deg of it, '
          f'{len(parts)} corridor parts')

    def sample(rng):
        d = rng.uniform(0.0, total)
        for ls, n in zip(lines, lengths):
            if d <= n:
                p = ls.Value(d)
                q = ogr.Geometry(ogr.wkbPoint)
                q.AddPoint_2D(p.GetX(), p.GetY())
                return q
            d -= n
        return None

    def check(i, route):
        out = []
        on_closed = route.Intersection(closed_area)
        if on_closed is not None and not on_closed.IsEmpty() and on_closed.Length() > 5.0:
            out.append(f'pair {i}: {on_closed.Length():.0f} m on way pieces steeper than '
                       f'{MAX_SLOPE_DEG:g} deg along the way')
        off = route.Difference(exempt)
        worst = 0.0
        for ls in line_strings(off) if off is not None and not off.IsEmpty() else []:
            for _, x, y in points_along(ls, 5.0):
                v = slope.at(x, y)
                if not math.isnan(v):
                    worst = max(worst, v)
        if worst > MAX_SLOPE_DEG + SLOPE_TOLERANCE_DEG:
            out.append(f'pair {i}: off the ways on ground of {worst:.1f} deg (limit '
                       f'{MAX_SLOPE_DEG:g} + {SLOPE_TOLERANCE_DEG:g})')
        foot = route.Intersection(foot_zone)
        foot_m = 0.0 if foot is None or foot.IsEmpty() else foot.Length()
        if foot_m > FOOTPATH_LIMIT_M:
            out.append(f'pair {i}: {foot_m:.0f} m along ways closed to a car')
        print(f'pair {i}: steepest off-way ground {worst:.1f} deg, {foot_m:.0f} m near footpaths')
        return out

    return {'parts': parts, 'sample': sample, 'check': check}


def main():
    args = sys.argv[1:]
    dem_path = None
    plan_args = []  # --plan-arg A: passed on to offroad-plan (the negative tests)
    while '--plan-arg' in args:
        k = args.index('--plan-arg')
        plan_args.append(args[k + 1])
        del args[k:k + 2]
    if '--dem' in args:
        k = args.index('--dem')
        dem_path = args[k + 1]
        del args[k:k + 2]
    exe, osm, lon, lat, size, work = args[0:6]
    pairs_n = int(args[6]) if len(args) > 6 else 20
    seed = int(args[7]) if len(args) > 7 else 26
    lon, lat, size = float(lon), float(lat), float(size)
    if not os.path.exists(osm):
        print(f'SKIP: {osm} is absent')
        return 0
    if dem_path is not None and not os.path.exists(dem_path):
        print(f'SKIP: {dem_path} is absent')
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
    closed_ways = []  # ways closed to a car by their highway type (footpaths and the like)
    crossing_nodes, barrier_nodes = [], []
    motorway_lines = []  # limited-access roads on the ground: their nodes make junction decks
    underground = []  # (line, width) of car ways in a tunnel other than a building passage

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
                if not polygon:
                    motorway_lines.append(g)
                continue
            if tags.get('boundary') == 'protected_area' or (tags.get('access') == 'no' and hw is None):
                fixed.append(g.Buffer(0.5 + CLEARANCE - TOLERANCE, 4) if not polygon else
                             g.Buffer(CLEARANCE - TOLERANCE, 4))
                continue
            if hw is not None:
                if not polygon and hw in CAR_CLOSED and not car_may_drive(tags):
                    closed_ways.append(g)
                if not polygon and car_may_drive(tags):
                    w = width_of(tags, 3.0 if hw in ('track',) or hw in CAR_CLOSED else 6.0)
                    car_ways.append((g, w))
                    if yes(tags, 'tunnel') and tags.get('tunnel') != 'building_passage':
                        underground.append((g, w))  # off the surface: joins it at its ends
                        continue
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

    def node_decks(node):
        # 10 m of each car way sharing the node, each side.
        for g, w in car_ways:
            if g.Distance(node) < 0.05:
                piece = g.Intersection(node.Buffer(10.0, 8))
                corridor = w / 2.0 - CLEARANCE + TOLERANCE
                if corridor > 0:
                    decks.append((piece.Buffer(corridor, 4), False))
                deck_areas.append(piece.Buffer(w / 2.0, 4))

    for node in crossing_nodes:  # level crossings and ford nodes
        node_decks(node)
    # Junctions: where a car way shares a node with a limited-access road, its deck there carves
    # the road (the way stays continuous).
    for m in motorway_lines:
        for k in range(m.GetPointCount()):
            node = ogr.Geometry(ogr.wkbPoint)
            node.AddPoint_2D(m.GetX(k), m.GetY(k))
            node_decks(node)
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
    # An underground way joins the parts its two ends lie in (union-find over the parts).
    joined = list(range(len(parts)))

    def root(i):
        while joined[i] != i:
            joined[i] = joined[joined[i]]
            i = joined[i]
        return i
    for g, _ in underground:
        ends = []
        for k in (0, g.GetPointCount() - 1):
            q = ogr.Geometry(ogr.wkbPoint)
            q.AddPoint_2D(g.GetX(k), g.GetY(k))
            ends.append(next((i for i, part in enumerate(parts) if part.Distance(q) < 1.0), None))
        if ends[0] is not None and ends[1] is not None:
            joined[root(ends[0])] = root(ends[1])

    terrain = None
    if dem_path is not None:
        terrain = terrain_rules(dem_path, utm, (x0, y0, x1, y1), work, car_ways, closed_ways, free)

    # Pairs: random points of free space at least 150 m apart and 3 m inside it (with a DEM: on
    # the car ways, connected when in the same part of their corridors).
    rng = random.Random(seed)
    pairs = []
    tries = 0
    while terrain is not None and len(pairs) < pairs_n and tries < 200000:
        tries += 1
        pts = [terrain['sample'](rng) for _ in range(2)]
        if pts[0] is None or pts[1] is None or pts[0].Distance(pts[1]) < 150.0:
            continue
        ok = all(any(part.Contains(p) and part.Boundary().Distance(p) >= 1.0 for part in parts)
                 for p in pts)
        where = [next((i for i, part in enumerate(terrain['parts']) if part.Contains(p)), None)
                 for p in pts]
        if ok and where[0] is not None and where[1] is not None:
            pairs.append((pts[0], pts[1], where[0] == where[1]))
    while terrain is None and len(pairs) < pairs_n and tries < 200000:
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
            pairs.append((pts[0], pts[1], root(where[0]) == root(where[1])))
    csv = os.path.join(work, 'pairs.csv')
    with open(csv, 'w') as out:
        out.write('start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n')
        for a, b, _ in pairs:
            alon, alat, _ = to_wgs.TransformPoint(a.GetX(), a.GetY())
            blon, blat, _ = to_wgs.TransformPoint(b.GetX(), b.GetY())
            out.write(f'{alon:.8f},{alat:.8f},,{blon:.8f},{blat:.8f},\n')
    routes = os.path.join(work, 'routes')
    cmd = [exe, 'plan', '--raster', base, '--features', osm, '--pairs', csv, '--out-dir', routes,
           '--json'] + (['--dem', dem_path] if dem_path else []) + plan_args
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode not in (0, 3):
        print(f'FAIL: offroad-plan exited {run.returncode}: {run.stderr.strip()[:500]}')
        return 1
    results = [json.loads(line) for line in run.stdout.splitlines() if line.strip()]
    by_index = {r['index']: r for r in results}

    # Decks for the route check: the vehicle may be on a deck's area (its half width).
    deck_zone = union(deck_areas)
    hard = union(fixed)
    # In a tunnel the route is off the surface: nothing above blocks it there.
    if underground:
        below = union([g.Buffer(w / 2.0 + TOLERANCE, 4) for g, w in underground])
        hard = hard.Difference(below)
    soft = union(carvable).Difference(deck_zone).Union(union(tunnel_carvable).Difference(
        union([a for a, (_, t) in zip(deck_areas, decks) if t]) if decks else ogr.Geometry(ogr.wkbPolygon)))
    if underground:
        soft = soft.Difference(below)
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
        if terrain is not None:
            failures += terrain['check'](i, line)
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
