#!/usr/bin/env python3
"""Summarises bench/terrain_bench.sh (plain python3, no numpy).
Usage: terrain_summary.py WORK_DIR LABEL PREFIX [LABEL PREFIX ...]
For each run PREFIX.jsonl (offroad-plan batch lines), PREFIX.report.csv (offroad-route-check
--report), PREFIX.conn.csv (offroad-route-check connected) and PREFIX.check: routes found, exit-3
reasons by kind, misses (connected on the grid but not routed), route checks, steepest terrain
under a route, ETA agreement, query median/p95, preparation time, peak RSS; then time vs length
objective (without and with land cover) and the per-pair table of the Andorra run. Exits 1 when a file is missing."""
import csv
import json
import os
import statistics
import sys

ONE_OFF = ("clearance_grid", "comfort_grid", "trail_network", "wavefront_raster")


def pct(values, q):
    s = sorted(values)
    if not s:
        return float("nan")
    return s[max(0, min(len(s) - 1, int(round(q * (len(s) - 1)))))]


def med(values):
    return statistics.median(values) if values else float("nan")


def reason_kind(error):
    e = (error or "").lower()
    if "steeper" in e or "slope" in e or "climb" in e:
        return "slope"
    if "time limit" in e:
        return "time_limit"
    if "blocked" in e or "obstacle" in e or "unreachable" in e:
        return "obstacle"
    return "other"


def load(prefix):
    rows = [json.loads(l) for l in open(prefix + ".jsonl") if l.startswith("{")]
    report = {int(r["index"]): r for r in csv.DictReader(open(prefix + ".report.csv"))}
    conn = {int(r["index"]): r for r in csv.DictReader(open(prefix + ".conn.csv"))}
    check = open(prefix + ".check").read().strip().splitlines()
    return rows, report, conn, check


def info_file(work, label):
    name = "swlc" if label == "sw.landcover" else label.split(".")[0]
    path = os.path.join(work, name + ".info.json")
    return json.load(open(path)) if os.path.exists(path) else None


def summarise(work, label, prefix):
    rows, report, conn, check = load(prefix)
    ok = [r for r in rows if r["ok"]]
    kinds = {}
    for r in rows:
        if not r["ok"]:
            k = reason_kind(r["error"])
            kinds[k] = kinds.get(k, 0) + 1
    misses = [r for r in rows if not r["ok"] and conn.get(r["index"], {}).get("connected") == "1"]
    extra = [r for r in ok if conn.get(r["index"], {}).get("connected") == "0"]
    t_ok = [r["times_s"]["total"] for r in ok]
    t_all = [r["times_s"]["total"] for r in rows]
    first = rows[0]["times_s"] if rows else {}
    prep = first.get("map_build", 0.0) + sum(first.get(k, 0.0) for k in ONE_OFF)
    info = info_file(work, label)
    slopes = [float(r["max_slope_deg"]) for r in report.values() if r["max_slope_deg"] != "nan"]
    diffs = [abs(float(r["eta_s"]) - float(r["recomputed_eta_s"])) / float(r["recomputed_eta_s"])
             for r in report.values()
             if r["eta_s"] != "nan" and r["recomputed_eta_s"] not in ("nan", "0")]
    problems = {}
    for r in report.values():
        if r["problem"] != "none":
            problems[r["problem"]] = problems.get(r["problem"], 0) + 1
    print(f"{label}: found {len(ok)}/{len(rows)}; exit 3 by reason {kinds or '{}'}; "
          f"connected on the grid {sum(1 for c in conn.values() if c['connected'] == '1')}, "
          f"misses {len(misses)}, routed but not connected {len(extra)}")
    print(f"    check: {check[-1] if check else '?'}; failures by kind {problems or '{}'}; "
          f"steepest terrain under a route {max(slopes or [float('nan')]):.2f} deg; "
          f"ETA vs recomputed: median {100 * med(diffs):.2f} %, max {100 * max(diffs or [float('nan')]):.2f} %")
    print(f"    query s: found median {med(t_ok):.3f} p95 {pct(t_ok, 0.95):.3f}; all median "
          f"{med(t_all):.3f} p95 {pct(t_all, 0.95):.3f}; preparation {prep:.2f} s (map incl. DEM "
          f"{first.get('map_build', 0.0):.2f} s, one-off grids/network "
          f"{prep - first.get('map_build', 0.0):.2f} s"
          + (f"; info: map {info['times_s']['total']:.2f} s, steep {100 * info.get('steep_share', 0):.1f} %"
             if info else "") + ")"
          f"; peak RSS {max([r['peak_rss_mb'] for r in rows] or [0]):.0f} MB; "
          f"median ETA {med([r['eta_s'] for r in ok]):.0f} s, climb {med([r['climb_m'] for r in ok]):.0f} m")
    for r in misses:
        print(f"    miss: pair {r['index']}: {r['error']}")
    for line in check[:-1][:5]:
        print(f"    {line}")
    return rows


def objective(runs, time_label, length_label, what):
    if time_label not in runs or length_label not in runs:
        return
    t = {r["index"]: r for r in runs[time_label] if r["ok"]}
    n = {r["index"]: r for r in runs[length_label] if r["ok"]}
    both = sorted(set(t) & set(n))
    if not both:
        print(f"objective ({what}): no pair routed by both")
        return
    mt = med([t[i]["eta_s"] for i in both])
    ml = med([n[i]["eta_s"] for i in both])
    ratios = [t[i]["eta_s"] / n[i]["eta_s"] for i in both if n[i]["eta_s"] > 0]
    slower = sum(1 for r in ratios if r > 1.0 + 1e-9)
    print(f"objective ({what}, {len(both)} pairs routed by both): median ETA time "
          f"{mt:.0f} s, length {ml:.0f} s, ratio {mt / ml:.3f} (needs <= 0.97); per-pair ratio "
          f"median {med(ratios):.3f}, {slower} pairs slower by time; median length time "
          f"{med([t[i]['length_m'] for i in both]):.0f} m, length {med([n[i]['length_m'] for i in both]):.0f} m")


def per_pair(label, prefix):
    rows, report, conn, _ = load(prefix)
    print(f"{label} per pair: index ok status eta_s length_m climb_m connected check max_slope_deg")
    for r in rows:
        i = r["index"]
        rep = report.get(i, {})
        print(f"    {i:3d} {int(r['ok'])} {r['status']:<14} {r['eta_s']:8.0f} {r['length_m']:7.0f} "
              f"{r['climb_m']:6.0f} {conn.get(i, {}).get('connected', '?')} "
              f"{rep.get('problem', '-'):<8} {rep.get('max_slope_deg', '-')}"
              + ("" if r["ok"] else f"  {r['error']}"))


def main():
    work = sys.argv[1]
    args = sys.argv[2:]
    runs = {}
    status = 0
    for label, prefix in zip(args[0::2], args[1::2]):
        try:
            runs[label] = summarise(work, label, prefix)
        except (OSError, ValueError, KeyError) as e:
            print(f"{label}: cannot summarise ({e})")
            status = 1
    objective(runs, "sw.trails", "sw.length", "Swellendam, trails")
    objective(runs, "sw.landcover", "sw.landcover.length", "Swellendam, trails, land cover")
    if "ad.trails" in runs:
        per_pair("ad.trails", os.path.join(work, "ad.trails"))
    return status


if __name__ == "__main__":
    sys.exit(main())
