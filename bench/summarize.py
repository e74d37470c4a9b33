#!/usr/bin/env python3
"""Summarises `offroad-plan plan --pairs` JSON lines: success rate, median/p95 query time,
peak RSS, median length and trail share. Usage: summarize.py LABEL FILE.jsonl [...]"""
import json
import statistics
import sys


def pct(values, q):
    s = sorted(values)
    if not s:
        return float("nan")
    k = max(0, min(len(s) - 1, int(round(q * (len(s) - 1)))))
    return s[k]


print(f'{"run":<34} {"ok":>7} {"median s":>9} {"p95 s":>8} {"max s":>7} {"RSS MB":>7} {"med len m":>10} {"trail %":>7}')
args = sys.argv[1:]
for label, path in zip(args[0::2], args[1::2]):
    rows = [json.loads(l) for l in open(path) if l.strip()]
    ok = [r for r in rows if r["ok"]]
    t = [r["times_s"]["total"] for r in ok]
    lengths = [r["length_m"] for r in ok]
    trail = sum(r["length_by_kind_m"].get("trail", 0.0) for r in ok)
    total = sum(lengths) or 1.0
    rss = max(r["peak_rss_mb"] for r in rows)
    print(f'{label:<34} {len(ok):>3}/{len(rows):<3} {statistics.median(t):9.4f} {pct(t, 0.95):8.4f} {max(t):7.3f} '
          f'{rss:7.1f} {statistics.median(lengths):10.1f} {100 * trail / total:7.1f}')
    for r in rows:
        if not r["ok"]:
            print(f'   pair {r["index"]}: {r["error"]}')
