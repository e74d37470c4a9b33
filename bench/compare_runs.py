#!/usr/bin/env python3
"""Pair-by-pair comparison of two benchmark work directories (before/after a change).

Usage: bench/compare_runs.py BEFORE_DIR AFTER_DIR [--max-length-diff 0.001] [--max-median-ratio 1.05]

For every offroad-plan --pairs log (*.jsonl) in BEFORE_DIR that AFTER_DIR also has: the pairs
found (status per pair must match), route lengths (relative difference per pair), the route
geometry (the GeoJSON coordinates, compared exactly, of the route files in the run's out-dir:
NAME/ or NAME.routes/), ETAs, and the median query time (times_s.total over the pairs). Prints
one line per run and exits 1 when a status differs, a length differs by more than
--max-length-diff (relative), or a run's median query time rose by more than --max-median-ratio.
"""
import argparse
import json
import os
import statistics
import sys


def load(path):
    with open(path) as f:
        return {r["index"]: r for r in (json.loads(line) for line in f if line.strip())}


def geometry(run_dir, index):
    """The coordinates of every feature of a route file, or None when there is none."""
    for d in (run_dir, run_dir + ".routes"):
        p = os.path.join(d, "route_%03d.geojson" % index)
        if os.path.exists(p):
            with open(p) as f:
                doc = json.load(f)
            return [feat["geometry"]["coordinates"] for feat in doc["features"]]
    return None


def compare(before_dir, after_dir, name, max_len, max_ratio):
    b = load(os.path.join(before_dir, name))
    a = load(os.path.join(after_dir, name))
    run = name[: -len(".jsonl")]
    problems = []
    same_status = identical = both_found = 0
    worst = 0.0
    eta_worst = 0.0
    for i in sorted(b):
        rb, ra = b[i], a.get(i)
        if ra is None:
            problems.append("pair %d missing after" % i)
            continue
        if rb["status"] != ra["status"]:
            problems.append("pair %d: %s before, %s after" % (i, rb["status"], ra["status"]))
            continue
        same_status += 1
        if not rb["ok"]:
            continue
        both_found += 1
        d = abs(ra["length_m"] - rb["length_m"]) / max(rb["length_m"], 1e-9)
        worst = max(worst, d)
        if d > max_len:
            problems.append("pair %d: length %.3f m before, %.3f m after" % (i, rb["length_m"], ra["length_m"]))
        if rb.get("eta_s") and ra.get("eta_s"):
            eta_worst = max(eta_worst, abs(ra["eta_s"] - rb["eta_s"]) / rb["eta_s"])
        gb = geometry(os.path.join(before_dir, run), i)
        ga = geometry(os.path.join(after_dir, run), i)
        if gb is not None and gb == ga:
            identical += 1
    tb = [r["times_s"]["total"] for r in b.values() if "total" in r.get("times_s", {})]
    ta = [r["times_s"]["total"] for r in a.values() if "total" in r.get("times_s", {})]
    mb = statistics.median(tb) if tb else float("nan")
    ma = statistics.median(ta) if ta else float("nan")
    ratio = ma / mb if mb > 0 else float("nan")
    if ratio > max_ratio:
        problems.append("median query %.4f s before, %.4f s after (x %.3f)" % (mb, ma, ratio))
    print("%-24s pairs %3d same status %3d found %3d identical geometry %3d | max length diff %.2e, "
          "max ETA diff %.2e | median query %.4f -> %.4f s (x %.3f)"
          % (run, len(b), same_status, both_found, identical, worst, eta_worst, mb, ma, ratio))
    for p in problems:
        print("    " + p)
    return not problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--max-length-diff", type=float, default=0.001)
    ap.add_argument("--max-median-ratio", type=float, default=1.05)
    o = ap.parse_args()
    names = sorted(n for n in os.listdir(o.before) if n.endswith(".jsonl"))
    names = [n for n in names if os.path.exists(os.path.join(o.after, n))]
    if not names:
        print("compare_runs: no run in both directories", file=sys.stderr)
        return 2
    ok = all([compare(o.before, o.after, n, o.max_length_diff, o.max_median_ratio) for n in names])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
