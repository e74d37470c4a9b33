#!/usr/bin/env python3
"""Plots of an `offroad-bench table` run: DIR/time_memory.png (mean query time against peak
memory, one point per method) and DIR/length_time.png (route length over the straight line
against query time, one point per route found, coloured by method), from DIR/results.json and
DIR/queries.csv. Without python3-matplotlib it says so and exits 0 (the table is written by
offroad-bench itself).  Usage: table_plots.py DIR"""
import csv
import json
import os
import sys


def main():
    if len(sys.argv) != 2:
        print("usage: table_plots.py DIR", file=sys.stderr)
        return 2
    out = sys.argv[1]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("table_plots.py: python3-matplotlib is not installed (tools/setup-deps.sh installs "
              "it): no plots, the table is written")
        return 0
    with open(os.path.join(out, "results.json")) as f:
        results = json.load(f)
    title = "%s, %d pairs" % (results["map"], results["pairs"])

    fig, ax = plt.subplots(figsize=(8, 5))
    markers = "os^vD<>pPX*h"
    for i, m in enumerate(results["methods"]):
        t, mem = m.get("time_mean_s"), m.get("peak_rss_mb")
        if t is None or mem is None:
            continue
        # A legend, not labels beside the points: several methods share a point (the OMPL
        # planners all sit at the time limit).
        ax.scatter(t, mem / 1024.0, s=50, marker=markers[i % len(markers)], alpha=0.8,
                   label="%s (%.0f %% found)" % (m["method"], 100 * m["success_rate"]))
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_xscale("log")
    ax.set_xlabel("mean query time (s)")
    ax.set_ylabel("peak RSS (GB)")
    ax.set_title("Time vs memory: " + title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "time_memory.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(7, 5))
    by_method = {}
    with open(os.path.join(out, "queries.csv")) as f:
        for row in csv.DictReader(f):
            if row["found"] != "1" or row["method"] == "straight":
                continue
            straight = float(row["straight_m"])
            if straight > 0:
                by_method.setdefault(row["method"], ([], []))
                by_method[row["method"]][0].append(float(row["time_s"]))
                by_method[row["method"]][1].append(float(row["length_m"]) / straight)
    for name, (t, r) in by_method.items():
        ax.scatter(t, r, s=12, label=name)
    ax.set_xscale("log")
    ax.set_xlabel("query time (s)")
    ax.set_ylabel("length / straight line")
    ax.set_title("Length vs time: " + title)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "length_time.png"), dpi=120)
    print("table_plots.py: wrote %s and %s" % (os.path.join(out, "time_memory.png"),
                                              os.path.join(out, "length_time.png")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
