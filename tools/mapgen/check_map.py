#!/usr/bin/env python3
"""Checks an offroad-mapgen output directory (pure python, no GDAL bindings needed).

Usage: python3 tools/mapgen/check_map.py DIR   -> prints statistics, last line OK or PROBLEMS."""
import csv, json, math, sys
from collections import defaultdict

d = sys.argv[1]
man = json.load(open(f"{d}/map.json"))
gt = man["geotransform"]
px = man["pixel_size_m"]
W, H = man["width"] * px, man["height"] * px
bb = man["bbox"]


def to_m(c):
    return ((c[0] - gt[0]) / gt[1] * px, (c[1] - gt[3]) / gt[5] * px)


def load(name):
    return json.load(open(f"{d}/{name}.geojson"))["features"]


problems = []


def bad(msg):
    problems.append(msg)


def inside_bbox(c):
    return bb["west"] <= c[0] <= bb["east"] and bb["south"] <= c[1] <= bb["north"]


layers = {n: load(n) for n in ["trails", "roads", "rivers", "water", "buildings", "trees", "restricted"]}
for n, feats in layers.items():
    for f in feats:
        g = f["geometry"]
        cs = [g["coordinates"]] if g["type"] == "Point" else (g["coordinates"] if g["type"] == "LineString" else [c for r in g["coordinates"] for c in r])
        for c in cs:
            if not inside_bbox(c):
                bad(f"{n}: coordinate outside raster extent {c}")
                break
        for k, v in f["properties"].items():
            if not isinstance(v, str):
                bad(f"{n}: non-string property {k}={v!r}")


def seg_pt_dist(p, a, b):
    ax, ay = a; bx, by = b; dx, dy = bx - ax, by - ay
    l2 = dx * dx + dy * dy
    t = 0 if l2 == 0 else max(0, min(1, ((p[0] - ax) * dx + (p[1] - ay) * dy) / l2))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def seg_inter(a, b, c, d):
    d1, d2, d3, d4 = cross(c, d, a), cross(c, d, b), cross(a, b, c), cross(a, b, d)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 != 0 and d2 != 0 and d3 != 0 and d4 != 0:
        return True
    return min(seg_pt_dist(a, c, d), seg_pt_dist(b, c, d), seg_pt_dist(c, a, b), seg_pt_dist(d, a, b)) < 1e-9


def seg_dist(a, b, c, d):
    if seg_inter(a, b, c, d):
        return 0.0
    return min(seg_pt_dist(a, c, d), seg_pt_dist(b, c, d), seg_pt_dist(c, a, b), seg_pt_dist(d, a, b))


class Grid:
    def __init__(self, cell=20.0):
        self.cell = cell
        self.cells = defaultdict(list)
        self.segs = []

    def add(self, a, b, tag):
        i = len(self.segs)
        self.segs.append((a, b, tag))
        c = self.cell
        for cx in range(int(min(a[0], b[0]) // c), int(max(a[0], b[0]) // c) + 1):
            for cy in range(int(min(a[1], b[1]) // c), int(max(a[1], b[1]) // c) + 1):
                self.cells[(cx, cy)].append(i)

    def near(self, a, b, r):
        c = self.cell
        seen = set()
        for cx in range(int((min(a[0], b[0]) - r) // c), int((max(a[0], b[0]) + r) // c) + 1):
            for cy in range(int((min(a[1], b[1]) - r) // c), int((max(a[1], b[1]) + r) // c) + 1):
                for i in self.cells.get((cx, cy), ()):
                    if i not in seen:
                        seen.add(i)
                        yield self.segs[i]

    def min_dist(self, a, b, r, pred=lambda t: True):
        m = r
        for s in self.near(a, b, r):
            if pred(s[2]):
                m = min(m, seg_dist(a, b, s[0], s[1]))
        return m


def lines(feats):
    return [[to_m(c) for c in f["geometry"]["coordinates"]] for f in feats]


trails = lines(layers["trails"])
tprops = [f["properties"] for f in layers["trails"]]
roads = lines(layers["roads"])
rprops = [f["properties"] for f in layers["roads"]]
rivers = lines(layers["rivers"])
rvprops = [f["properties"] for f in layers["rivers"]]

# --- vertex spacing
for name, ls in [("trails", trails), ("roads", roads), ("rivers", rivers)]:
    mx = max(math.dist(l[i - 1], l[i]) for l in ls for i in range(1, len(l)))
    print(f"{name}: {len(ls)} lines, max vertex spacing {mx:.2f} m")
    if mx > 20:
        bad(f"{name}: vertex spacing {mx:.1f} m > 20 m")

# --- trail connectivity (junctions = shared exact end coordinates)
raw = [f["geometry"]["coordinates"] for f in layers["trails"]]
parent = {}


def find(x):
    while parent.setdefault(x, x) != x:
        parent[x] = parent[parent[x]]
        x = parent[x]
    return x


deg = defaultdict(int)
for cs in raw:
    a, b = tuple(cs[0]), tuple(cs[-1])
    deg[a] += 1
    deg[b] += 1
    parent[find(a)] = find(b)
comps = {find(k) for k in deg}
# junctions with roads: trail endpoints that are road vertices
road_vertices = {tuple(c) for f in layers["roads"] for c in f["geometry"]["coordinates"]}
at_road = sum(1 for k in deg if k in road_vertices)
hist = defaultdict(int)
for k, v in deg.items():
    hist[v] += 1
dead = sum(1 for k, v in deg.items() if v == 1 and k not in road_vertices)
print(f"trails: {len(comps)} connected component(s); node degree histogram {dict(sorted(hist.items()))}; "
      f"{dead} dead ends, {at_road} trail nodes on roads")
if len(comps) != 1:
    bad(f"trail network has {len(comps)} components")
# interior vertices shared with other ways (would be junctions hidden inside a way)
endpoints = set(deg)
interior = defaultdict(int)
for cs in raw:
    for c in cs[1:-1]:
        interior[tuple(c)] += 1
hidden = [k for k, v in interior.items() if v > 1 or k in endpoints]
if hidden:
    bad(f"{len(hidden)} trail vertices are shared inside ways")

# --- trails must not cross each other except at shared end points
tg = Grid()
for i, l in enumerate(trails):
    for j in range(1, len(l)):
        tg.add(l[j - 1], l[j], (i, j))
ncross = 0
for i, l in enumerate(trails):
    for j in range(1, len(l)):
        a, b = l[j - 1], l[j]
        for (c, e, (k, m)) in tg.near(a, b, 0.01):
            if k <= i:
                continue
            if seg_inter(a, b, c, e):
                shared = {a, b} & {c, e}
                if not shared:
                    ncross += 1
if ncross:
    bad(f"{ncross} trail/trail crossings not at a shared vertex")
print(f"trails: {ncross} crossings away from junctions")

# --- water crossing only by bridges
wg = Grid()
for i, l in enumerate(rivers):
    for j in range(1, len(l)):
        wg.add(l[j - 1], l[j], rvprops[i]["waterway"])
for name, ls, props in [("trails", trails, tprops), ("roads", roads, rprops)]:
    nb = 0
    min_river = min_stream = 1e9
    for l, p in zip(ls, props):
        isb = p.get("bridge") == "yes"
        crosses = False
        for j in range(1, len(l)):
            for (c, e, ww) in wg.near(l[j - 1], l[j], 20):
                dd = seg_dist(l[j - 1], l[j], c, e)
                if dd == 0:
                    crosses = True
                if not isb:
                    if ww == "river":
                        min_river = min(min_river, dd)
                    else:
                        min_stream = min(min_stream, dd)
        if crosses and not isb:
            bad(f"{name}: non-bridge way crosses water")
        if isb:
            nb += 1
            if not crosses:
                bad(f"{name}: bridge does not cross water")
    print(f"{name}: {nb} bridges; non-bridge ways keep >= {min_river:.1f} m from river and >= {min_stream:.1f} m from stream centrelines")
    if min_river < 10:
        bad(f"{name}: non-bridge way within {min_river:.1f} m of a river centreline")

# --- polygons
def point_in_ring(p, r):
    inside = False
    n = len(r)
    for i in range(n):
        a, b = r[i], r[i - 1]
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if p[0] < x:
                inside = not inside
    return inside


def rings(f):
    return [[to_m(c) for c in r[:-1]] for r in f["geometry"]["coordinates"]]


def area(r):
    return 0.5 * abs(sum(r[i - 1][0] * r[i][1] - r[i][0] * r[i - 1][1] for i in range(len(r))))


def concave(r):
    s = [cross(r[i - 2], r[i - 1], r[i]) for i in range(len(r))]
    return any(v > 0 for v in s) and any(v < 0 for v in s)


lakes = [rings(f) for f in layers["water"]]
print(f"water: {len(lakes)} lakes, {sum(len(l) - 1 for l in lakes)} islands, {sum(concave(l[0]) for l in lakes)} concave, "
      f"areas {[round(area(l[0])) for l in lakes]} m2")
if not any(len(l) > 1 for l in lakes):
    bad("no lake with an island")
restricted = [rings(f) for f in layers["restricted"]]
frac = sum(area(r[0]) for r in restricted) / (W * H)
print(f"restricted: {len(restricted)} polygons, {sum(concave(r[0]) for r in restricted)} concave, {100 * frac:.1f} % of the map")
buildings = [rings(f) for f in layers["buildings"]]
btypes = defaultdict(int)
for f in layers["buildings"]:
    btypes[f["properties"]["building"]] += 1
sides = [math.dist(r[0][i - 1], r[0][i]) for r in buildings for i in range(len(r[0]))]
print(f"buildings: {len(buildings)} {dict(btypes)}, {sum(len(r[0]) > 4 for r in buildings)} L-shaped, sides {min(sides):.1f}..{max(sides):.1f} m")

tw = lambda p: 1.5 if p.get("highway") == "track" or p.get("bridge") == "yes" else 0.75
for name, polys, clear in [("lake", lakes, 0.0), ("building", buildings, 0.0)]:
    worst = 1e9
    for poly in polys:
        r = poly[0]
        for i in range(len(r)):
            worst = min(worst, tg.min_dist(r[i - 1], r[i], 50))
        for l in trails:
            for v in l[:: max(1, len(l) // 50)]:
                if point_in_ring(v, r) and not any(point_in_ring(v, h) for h in poly[1:]):
                    bad(f"trail vertex inside {name}")
    print(f"{name}s: min distance to trail centrelines {worst:.1f} m")
    if worst <= 1.5:
        bad(f"{name} overlaps a trail")
trees = [(to_m(f["geometry"]["coordinates"]), float(f["properties"].get("diameter_crown", "0")) / 2) for f in layers["trees"]]
worst = 1e9
for p, r in trees:
    worst = min(worst, tg.min_dist(p, p, 30) - r)
print(f"trees: {len(trees)}, min gap crown edge to trail centreline {worst:.2f} m")
if worst <= 1.5:
    bad("tree crown on a trail")

# --- pairs
pairs = list(csv.DictReader(open(f"{d}/pairs.csv")))
diag = math.hypot(W, H)
mind = 1e9
rg = Grid()
for i, l in enumerate(rivers):
    for j in range(1, len(l)):
        rg.add(l[j - 1], l[j], 0)
for row in pairs:
    for k in ("start", "goal"):
        p = to_m((float(row[k + "_lon"]), float(row[k + "_lat"])))
        b = float(row[k + "_bearing"])
        if not (0 <= b < 360):
            bad("bearing out of range")
        if any(point_in_ring(p, r[0]) for r in restricted):
            bad("pair point in restricted area")
        if any(point_in_ring(p, l[0]) for l in lakes) or any(point_in_ring(p, r[0]) for r in buildings):
            bad("pair point in water/building")
        if rg.min_dist(p, p, 20) < 6.5:
            bad("pair point near river")
        for t, r in trees:
            if math.dist(t, p) < r + 5:
                bad("pair point near tree")
    a = to_m((float(row["start_lon"]), float(row["start_lat"])))
    b = to_m((float(row["goal_lon"]), float(row["goal_lat"])))
    mind = min(mind, math.dist(a, b) / diag)
print(f"pairs: {len(pairs)}, min start-goal distance {100 * mind:.1f} % of the diagonal")
if len(pairs) != 100 or mind < 0.3:
    bad("pairs")

print("OK" if not problems else "PROBLEMS:\n  " + "\n  ".join(sorted(set(problems))))
sys.exit(1 if problems else 0)
