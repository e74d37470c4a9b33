#!/usr/bin/env python3
"""ctest bad_input_corpus (issue 13 point 7): every class of hostile input in tests/data/bad/
(made by its make_corpus.sh with GDAL's tools, not by this project) and a few made here (a FIFO,
a directory, an unreadable file, a million-vertex polygon, sparse 200 000 and 2 000 000 px
GeoTIFFs) is fed to offroad-plan. Each case asserts the exit code (2: bad input, 3: an
unplannable query), that stderr is exactly one line matching the case's pattern, that it costs
at most 10 s of CPU (and ends within 60 s of wall time: no hang), and that its peak RSS stays
below 1 GB. Two controls (good files in other CRSs and
formats) must be accepted silently, so the checks cannot refuse everything.

Usage: bad_input_corpus.py OFFROAD_PLAN BAD_DIR DEMO_DIR WORK_DIR"""
import json
import gzip
import os
import re
import shutil
import signal
import subprocess
import sys
import time

TIME_LIMIT_S = 10.0   # CPU seconds (user + system): what the case costs, whatever the load
HANG_LIMIT_S = 60.0   # wall seconds: a case still running then hangs (a FIFO read would block)
RSS_LIMIT_KB = 1024 * 1024
# Under a sanitizer build (the asan test preset sets OFFROAD_SANITIZER) the CPU and RSS limits,
# which are Release figures, do not apply: ASan's checks cost CPU and its shadow memory RSS. The
# exit code, the one line and the hang limit do; a sanitizer report fails the case (more lines).
SANITIZED = bool(os.environ.get("OFFROAD_SANITIZER"))


def run(cmd, as_user=None):
    """Runs cmd (optionally as another user via setpriv); returns (exit, stderr, seconds, KB)."""
    if as_user:
        cmd = ["setpriv", "--reuid=" + as_user, "--regid=" + as_user, "--clear-groups"] + cmd
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = b""
    deadline = t0 + HANG_LIMIT_S
    os.set_blocking(p.stderr.fileno(), False)
    while True:
        chunk = p.stderr.read()
        if chunk:
            err += chunk
        pid, status, usage = os.wait4(p.pid, os.WNOHANG)
        if pid == p.pid:
            break
        if time.monotonic() > deadline:
            p.kill()
            pid, status, usage = os.wait4(p.pid, 0)
            break
        time.sleep(0.02)
    rest = p.stderr.read()
    if rest:
        err += rest
    elapsed = time.monotonic() - t0
    code = os.waitstatus_to_exitcode(status)
    cpu = usage.ru_utime + usage.ru_stime
    return code, err.decode("utf-8", "replace"), cpu, elapsed, usage.ru_maxrss


def million_vertex_polygon(path):
    """A building polygon of 1 000 000 vertices on a circle inside the demo map."""
    import math
    n = 1000000
    with open(path, "w") as f:
        f.write('{"type":"FeatureCollection","features":[{"type":"Feature",'
                '"properties":{"building":"yes"},"geometry":{"type":"Polygon","coordinates":[[')
        for i in range(n):
            a = 2 * math.pi * i / n
            f.write("[%.7f,%.7f]," % (20.5 + 0.001 * math.cos(a), -34.0 + 0.001 * math.sin(a)))
        f.write("[20.501,-34.0]]]}}]}\n")


def inside_a_building(demo):
    """A lon/lat inside the demo map's first building (the mean of its outer ring)."""
    with open(os.path.join(demo, "buildings.geojson")) as f:
        ring = json.load(f)["features"][0]["geometry"]["coordinates"][0]
    ring = ring[:-1]
    return "%.7f,%.7f" % (sum(p[0] for p in ring) / len(ring), sum(p[1] for p in ring) / len(ring))


def main():
    plan, bad, demo, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chmod(work, 0o755)
    b = lambda name: os.path.join(bad, name)
    w = lambda name: os.path.join(work, name)
    os.mkfifo(w("fifo.tif"))
    os.mkfifo(w("fifo.geojson"))
    os.mkdir(w("folder.tif"))
    shutil.copy(b("raster_no_georeferencing.tif"), w("unreadable.tif"))
    os.chmod(w("unreadable.tif"), 0)
    million_vertex_polygon(w("million.geojson"))
    # Valid GeoTIFFs whose data is all sparse (no tile written): 200 000 and 2 000 000 px square
    # at 0.5 m, made by GDAL's gdal_create (gdal-bin).
    for name, px in [("sparse_huge.tif", 200000), ("sparse_giant.tif", 2000000)]:
        ext = 0.5 * px
        subprocess.run(["gdal_create", "-q", "-of", "GTiff", "-outsize", str(px), str(px),
                        "-bands", "1", "-ot", "Byte", "-a_srs", "EPSG:32734", "-a_ullr", "300000",
                        str(6300000 + ext), str(300000 + ext), "6300000", "-co", "SPARSE_OK=YES",
                        "-co", "TILED=YES", "-co", "BLOCKXSIZE=8192", "-co", "BLOCKYSIZE=8192",
                        "-co", "BIGTIFF=YES", w(name)], check=True)
    # Controls that must be accepted: the demo's trails as GeoPackage in EPSG:4326 (whose axis
    # order is lat/lon) and as GeoJSON in UTM 34S, both made by ogr2ogr.
    trails = os.path.join(demo, "trails.geojson")
    subprocess.run(["ogr2ogr", "-f", "GPKG", "-t_srs", "EPSG:4326", w("trails_4326.gpkg"), trails],
                   check=True)
    subprocess.run(["ogr2ogr", "-f", "GeoJSON", "-t_srs", "EPSG:32734", w("trails_utm.geojson"),
                    trails], check=True)
    # A gzip-compressed copy of the demo trails (read through /vsigzip/).
    with open(trails, "rb") as src, gzip.open(w("trails.geojson.gz"), "wb") as dst:
        dst.write(src.read())
    raster = os.path.join(demo, "base.tif")
    layers = ["--features"] + [os.path.join(demo, n + ".geojson")
                               for n in ["trails", "roads", "water", "buildings"]]
    ok_start, ok_goal = "20.4998546,-33.9988942", "20.5030453,-34.0007396"
    plan_on = lambda *extra: [plan, "plan", "--raster", raster] + layers + list(extra)
    a_to_b = ["--start", ok_start, "--goal", ok_goal]
    info_raster = lambda path: [plan, "info", "--raster", path]
    info_layer = lambda path: [plan, "info", "--raster", raster, "--features", path]
    # (name, command, exit code, pattern of the one stderr line, run as nobody when root)
    cases = [
        ("control: GeoPackage in EPSG:4326", info_layer(w("trails_4326.gpkg")), 0, None),
        ("control: GeoJSON in UTM 34S", info_layer(w("trails_utm.geojson")), 0, None),
        ("control: gzip-compressed GeoJSON", info_layer(w("trails.geojson.gz")), 0, None),
        ("vector bzip2-compressed", info_layer(b("vector_bzip2.osm.bz2")), 2, r"vector_bzip2\.osm\.bz2: bzip2-compressed files cannot be read; decompress it first"),
        ("raster missing", info_raster(w("nope.tif")), 2, r"nope\.tif: raster file does not exist"),
        ("raster empty", info_raster(b("raster_empty.tif")), 2, r"raster_empty\.tif: cannot be read as a raster"),
        ("raster truncated", info_raster(b("raster_truncated.tif")), 2, r"raster_truncated\.tif: raster pixels cannot be read, the file is truncated or corrupt"),
        ("raster random bytes", info_raster(b("raster_random_bytes.tif")), 2, r"raster_random_bytes\.tif: cannot be read as a raster"),
        ("raster is text", info_raster(b("raster_text.tif")), 2, r"raster_text\.tif: cannot be read as a raster"),
        ("raster without georeferencing", info_raster(b("raster_no_georeferencing.tif")), 2, r"raster_no_georeferencing\.tif: raster has no georeferencing"),
        ("raster header claims 200000 x 200000 px", info_raster(b("raster_huge_header.tif")), 2, r"raster_huge_header\.tif: raster pixels cannot be read, the file is truncated or corrupt"),
        ("raster strip claims 20 GB (found by fuzz_raster)", info_raster(b("raster_huge_block.tif")), 2, r"raster_huge_block\.tif: raster pixels cannot be read, the file is truncated or corrupt \(band 1: a block of 318967104 x 64 pixels would take \d+ MB, over the 256 MB one block may take: the header is corrupt\)"),
        ("raster of 65270 pixel-interleaved bands, 13 GB strips (found by fuzz_raster)", info_raster(b("raster_many_bands.tif")), 2, r"raster_many_bands\.tif: raster pixels cannot be read, the file is truncated or corrupt \(band 1 \(pixel interleaved\): a block of 200000 x 1 pixels x 65270 bands would take \d+ MB, over the 256 MB"),
        ("DEM strip claims 20 GB", info_layer(os.path.join(demo, "trails.geojson")) + ["--dem", b("raster_huge_block.tif")], 2, r"raster_huge_block\.tif: the DEM's pixels cannot be read, the file is truncated or corrupt \(band 1: a block of"),
        ("raster 200000 x 200000 px, sparse", info_raster(w("sparse_huge.tif")), 2, r"sparse_huge\.tif: the planning grid of 200000 x 200000 cells of 0\.50 m needs about \d+ MB, over the memory budget of \d+ MB"),
        ("raster 2e6 x 2e6 px, sparse", info_raster(w("sparse_giant.tif")), 2, r"sparse_giant\.tif: the planning grid of 2000000 x 2000000 cells of 0\.50 m needs about \d+ MB, over the memory budget"),
        ("raster is a directory", info_raster(w("folder.tif")), 2, r"folder\.tif: is a directory, not a raster file"),
        ("raster is a FIFO", info_raster(w("fifo.tif")), 2, r"fifo\.tif: is not a regular file"),
        ("raster unreadable", info_raster(w("unreadable.tif")), 2, r"unreadable\.tif: cannot be read \(Permission denied\)", True),
        ("vector with NaN", info_layer(b("vector_nan.geojson")), 2, r"vector_nan\.geojson: feature 0 has a coordinate that is not a finite number"),
        ("vector with Infinity", info_layer(b("vector_infinity.geojson")), 2, r"vector_infinity\.geojson: feature 0 has a coordinate that is not a finite number"),
        ("vector far away", info_layer(b("vector_far_away.geojson")), 2, r"vector_far_away\.geojson: feature 0 has a coordinate that is no longitude/latitude \(1e\+20"),
        ("vector latitude out of range", info_layer(b("vector_latitude_out_of_range.geojson")), 2, r"feature 0 has a coordinate that is no longitude/latitude"),
        ("vector empty file", info_layer(b("vector_empty.geojson")), 2, r"vector_empty\.geojson: cannot be read as a vector file"),
        ("vector truncated", info_layer(b("vector_truncated.geojson")), 2, r"vector_truncated\.geojson: cannot be read as a vector file"),
        ("vector random bytes", info_layer(b("vector_random_bytes.geojson")), 2, r"vector_random_bytes\.geojson: cannot be read as a vector file"),
        ("vector in the wrong CRS", info_layer(b("vector_wrong_crs.geojson")), 2, r"vector_wrong_crs\.geojson: .*no feature"),
        ("vector with a million vertices", info_layer(w("million.geojson")), 2, r"million\.geojson: feature 0 has 1000001 vertices, more than the limit of 250000"),
        ("vector is a FIFO", info_layer(w("fifo.geojson")), 2, r"fifo\.geojson: is not a regular file"),
        ("vector missing", info_layer(w("gone.geojson")), 2, r"gone\.geojson: vector file does not exist"),
        ("DEM without CRS", info_layer(os.path.join(demo, "trails.geojson")) + ["--dem", b("dem_no_crs.tif")], 2, r"dem_no_crs\.tif: the DEM has no coordinate reference system"),
        ("DEM truncated", info_layer(os.path.join(demo, "trails.geojson")) + ["--dem", b("dem_truncated.tif")], 2, r"dem_truncated\.tif: the DEM's pixels cannot be read, the file is truncated or corrupt"),
        ("land cover of 3 Byte bands (a colour image; crashed, issue 24)", info_layer(os.path.join(demo, "trails.geojson")) + ["--landcover", b("landcover_rgb_byte.tif")], 2, r"landcover_rgb_byte\.tif: the land cover has 3 bands; it must be one band of class codes"),
        ("land cover of 3 Float32 bands (crashed, issue 24)", info_layer(os.path.join(demo, "trails.geojson")) + ["--landcover", b("landcover_rgb_float32.tif")], 2, r"landcover_rgb_float32\.tif: the land cover has 3 bands; it must be one band of class codes"),
        ("DEM of 3 Float32 bands (crashed, issue 24)", info_layer(os.path.join(demo, "trails.geojson")) + ["--dem", b("dem_rgb_float32.tif")], 2, r"dem_rgb_float32\.tif: the DEM has 3 bands; it must be one band of elevations"),
        ("DEM of Float64 values beyond Float32's range (found by fuzz_dem)", info_layer(os.path.join(demo, "trails.geojson")) + ["--dem", b("dem_float64_huge.tif")], 2, r"dem_float64_huge\.tif does not cover the map \(no elevation at any map cell\)"),
        ("raster cut short in band 3 of 3", info_raster(b("raster_band3_truncated.tif")), 2, r"raster_band3_truncated\.tif: raster pixels cannot be read, the file is truncated or corrupt \(band 3: "),
        ("DEM is a FIFO", info_layer(os.path.join(demo, "trails.geojson")) + ["--dem", w("fifo.tif")], 2, r"fifo\.tif: the DEM is not a regular file"),
        ("profile truncated", plan_on("--profile", b("profile_truncated.json"), *a_to_b), 2, r"profile_truncated\.json: "),
        ("profile with NaN", plan_on("--profile", b("profile_nan.json"), *a_to_b), 2, r"profile_nan\.json: "),
        ("pairs with a bad header", plan_on("--pairs", b("pairs_bad_header.csv")), 2, r"pairs_bad_header\.csv: header must be"),
        ("pairs with NaN", plan_on("--pairs", b("pairs_nan.csv")), 2, r"pairs_nan\.csv: line 2: "),
        ("pairs outside the map", plan_on("--pairs", b("pairs_outside_map.csv")), 2, r"start of pair 1 21\.5000000,-33\.9900000 is outside the map \(the map spans lon"),
        ("pairs file is a FIFO", plan_on("--pairs", w("fifo.geojson")), 2, r"fifo\.geojson: pairs file is not a regular file"),
        ("start outside the map", plan_on("--start", "21.5,-33.99", "--goal", ok_goal), 2, r"start 21\.5000000,-33\.9900000 is outside the map"),
        ("goal NaN", plan_on("--start", ok_start, "--goal", "nan,-34"), 2, r"--goal nan,-34: expected LON,LAT"),
        ("start inside a building", plan_on("--start", inside_a_building(demo), "--goal", ok_goal), 3, r"no route: start .*inside a building"),
        ("cell size zero", info_layer(os.path.join(demo, "trails.geojson")) + ["--cell-size", "0"], 2, r"cell"),
        ("cell size 1 mm", info_layer(os.path.join(demo, "trails.geojson")) + ["--cell-size", "0.001"], 2, r"cell"),
        ("memory budget too small", info_layer(os.path.join(demo, "trails.geojson")) + ["--max-memory", "10"], 2, r"MB"),
        ("MovingAI map truncated", [plan, "grid", "--map", b("movingai_truncated.map"), "--scen", b("movingai_short_line.map.scen")], 2, r"movingai_truncated\.map:6: map row 1 has 2 cells, expected 4"),
        ("MovingAI header claims 2e9 x 2e9", [plan, "grid", "--map", b("movingai_huge_header.map"), "--scen", b("movingai_short_line.map.scen")], 2, r"movingai_huge_header\.map:2: bad height '2000000000'"),
    ]
    root = os.geteuid() == 0
    failures = []
    for case in cases:
        name, cmd, want_code, pattern = case[:4]
        as_nobody = len(case) > 4 and case[4] and root
        code, err, secs, wall, kb = run(cmd, "65534" if as_nobody else None)
        lines = err.splitlines()
        prefix = "offroad-plan: error: " if want_code == 2 else "offroad-plan: "
        if pattern is None:  # a control: accepted without a word on stderr
            ok = code == 0 and not lines
        else:
            ok = (code == want_code and len(lines) == 1 and lines[0].startswith(prefix) and
                  re.search(pattern, lines[0]) is not None)
        within = SANITIZED or (secs <= TIME_LIMIT_S and kb <= RSS_LIMIT_KB)
        ok = ok and within and wall < HANG_LIMIT_S
        print("%-4s %-42s exit %3d  %5.2f s CPU  %5.2f s  %5.0f MB  %s" %
              ("ok" if ok else "FAIL", name, code, secs, wall, kb / 1024.0, err.strip()[:160]))
        if not ok:
            failures.append(name)
    if failures:
        print("bad_input_corpus: %d of %d cases failed: %s" % (len(failures), len(cases),
                                                              ", ".join(failures)))
        return 1
    print("bad_input_corpus: all %d cases ok" % len(cases))
    return 0


if __name__ == "__main__":
    sys.exit(main())
