#!/usr/bin/env python3
"""ctest bench_table_quick: `offroad-bench table --quick` on the demo map (10 pairs, 0.3 s per
query) with the route checker, then checks that the harness works: every method's child ran to
the end and answered every pair, the table, CSV, JSON and machine description exist and their
numbers parse, the straight line is never longer than a route found, and bad options exit 2
with one line. It checks the harness, not the numbers (measurements belong in bench/).
Usage: bench_table_quick.py OFFROAD_BENCH OFFROAD_ROUTE_CHECK DEMO_DIR WORK_DIR"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

METHODS = ["proposed", "proposed-no-trails", "proposed+smooth", "jps", "astar", "rrtstar",
           "informed_rrtstar", "dubins_rrtstar", "hybrid_astar_whole", "straight"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main():
    bench, check, demo, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    d = lambda f: os.path.join(demo, f)
    map_args = ["--raster", d("base.tif"), "--features"] + [
        d(f + ".geojson") for f in ["trails", "roads", "rivers", "water", "buildings", "trees"]
    ] + ["--layer", "restricted=" + d("restricted.geojson")]
    checker = " ".join([check, "--clearance 1.2 --tolerance 0.5 --max-curvature 0.2656",
                        "--obstacles", d("buildings.geojson"), "--obstacles", d("water.geojson"),
                        "--waterways", d("rivers.geojson"), "--obstacles",
                        d("trees.geojson") + ":3", "--obstacles", d("restricted.geojson"),
                        "--bridges", d("trails.geojson"), "--bridges", d("roads.geojson"),
                        "--map", d("base.tif")])
    # Two method processes at a time: the results must still come back in table order.
    r = subprocess.run([bench, "table", "--map", "demo", "--quick", "--jobs", "2", "--out", work,
                        "--check", checker] + map_args, capture_output=True, text=True)
    print(r.stdout + r.stderr)
    if r.returncode != 0:
        fail("offroad-bench table exited %d" % r.returncode)
    for f in ["table.md", "queries.csv", "results.json", "machine.json", "pairs.csv"]:
        if not os.path.isfile(os.path.join(work, f)):
            fail(f + " is missing")
    with open(os.path.join(work, "results.json")) as f:
        res = json.load(f)
    names = [m["method"] for m in res["methods"]]
    if names != METHODS:
        fail("methods run: %s" % names)
    for m in res["methods"]:
        if m["exit_code"] != 0 or m["pairs"] != 10:
            fail("%s: exit %s, %s pairs" % (m["method"], m["exit_code"], m["pairs"]))
        for key in ["time_mean_s", "time_p95_s", "prep_s", "peak_rss_mb"]:
            if not (isinstance(m[key], (int, float)) and m[key] >= 0):
                fail("%s: %s = %r" % (m["method"], key, m[key]))
        if m["found"] > 0 and m["check_pass"] is None:
            fail("%s: routes found but not checked" % m["method"])
    rows = list(csv.DictReader(open(os.path.join(work, "queries.csv"))))
    if len(rows) != 10 * len(METHODS):
        fail("queries.csv has %d rows" % len(rows))
    for row in rows:
        float(row["time_s"])
        if row["found"] == "1":
            length, straight = float(row["length_m"]), float(row["straight_m"])
            if not (math.isfinite(length) and length >= straight - 1.0):
                fail("%s pair %s: length %s < straight %s" % (row["method"], row["index"],
                                                             length, straight))
            if row["check"] == "":
                fail("%s pair %s: found but not checked" % (row["method"], row["index"]))
    table = open(os.path.join(work, "table.md")).read()
    for text in ["| proposed |", "| dubins_rrtstar |", "paper: Proposed", "Machine:",
                 "2 method processes ran at once", "peers' clearance grid: cell squares"]:
        if text not in table:
            fail("table.md lacks " + text)
    # Bad options: exit 2, one line.
    for bad in [["--methods", "proposed,bogus"], ["--paper-map", "map3"], ["--jobs", "0"],
                ["--peer-grid", "corners"]]:
        r = subprocess.run([bench, "table", "--map", "demo", "--out", work + ".bad"] + map_args +
                           bad, capture_output=True, text=True)
        if r.returncode != 2 or r.stderr.count("\n") != 1 or bad[1] not in r.stderr:
            fail("%s: exit %d, stderr %r" % (bad, r.returncode, r.stderr))
    print("bench_table_quick: ok")


if __name__ == "__main__":
    main()
