#!/usr/bin/env python3
"""Summarises `offroad-plan plan --drivable --pairs` JSON lines for the drivable-route issue:
routes found, medians of CSD / MOD / length over the 8-connected grid optimum, max |curvature|,
median and p95 query time, peak RSS, and the median time of every stage.
Usage: drivable_summary.py LABEL FILE.jsonl [LABEL FILE.jsonl ...]"""
import collections
import json
import statistics
import sys


def pct(values, q):
    s = sorted(values)
    if not s:
        return float("nan")
    return s[max(0, min(len(s) - 1, int(round(q * (len(s) - 1)))))]


def med(values):
    return statistics.median(values) if values else float("nan")


print(f'{"run":<28} {"found":>7} {"CSD":>6} {"MOD m":>6} {"max|k|":>7} {"len/opt":>7} '
      f'{"med s":>6} {"p95 s":>6} {"RSS MB":>6}  stages (median s)')
args = sys.argv[1:]
for label, path in zip(args[0::2], args[1::2]):
    rows = [json.loads(l) for l in open(path) if l.startswith("{")]
    if not rows:
        print(f'{label:<28} no results in {path}')
        continue
    ok = [r for r in rows if r["ok"]]
    t = [r["times_s"]["total"] for r in ok]
    ratio = [r["length_m"] / r["grid_length_m"] for r in ok if r.get("grid_length_m")]
    stages = collections.defaultdict(list)
    for r in ok:
        for k, v in r["times_s"].items():
            if k not in ("total", "map_build", "clearance_grid", "comfort_grid", "trail_network", "wavefront_raster",
                         "ground_clearance_grid", "ground_comfort_grid", "ground_trail_network",
                         "ground_wavefront_raster"):
                stages[k].append(v)
    st = " ".join(f"{k} {med(v):.3f}" for k, v in stages.items())
    print(f'{label:<28} {len(ok):>3}/{len(rows):<3} {med([r["csd"] for r in ok]):6.3f} '
          f'{med([r["mod_m"] for r in ok]):6.2f} {max([r["max_abs_curvature"] for r in ok] or [0]):7.3f} '
          f'{med(ratio):7.3f} {med(t):6.3f} {pct(t, 0.95):6.3f} {max(r["peak_rss_mb"] for r in rows):6.1f}  {st}')
    for r in rows:
        if not r["ok"]:
            print(f'    pair {r["index"]}: {r["error"]}')
