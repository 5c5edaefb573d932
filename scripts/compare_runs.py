#!/usr/bin/env python3
"""Compares two runs of the same case (one process and several, say): every diagnostics row and
every numeric result of summary.json but the costs, relative to each column's largest magnitude.
Usage: compare_runs.py DIR_A DIR_B BOUND. Exits 1 when a difference exceeds BOUND."""
import csv
import json
import sys

COSTS = {"wall_seconds", "ms_per_step", "rebuilds", "threads", "bytes_per_particle"}


def rows(path):
    with open(path) as f:
        table = list(csv.reader(f))
    return table[0], [[float(v) for v in row] for row in table[1:]]


def main(a, b, bound):
    worst, where = 0.0, "nothing"
    (head_a, rows_a), (head_b, rows_b) = rows(f"{a}/diagnostics.csv"), rows(f"{b}/diagnostics.csv")
    if head_a != head_b or len(rows_a) != len(rows_b):
        sys.exit(f"{a} and {b}: different diagnostics ({len(rows_a)} and {len(rows_b)} rows)")
    for c, name in enumerate(head_a):
        scale = max(abs(r[c]) for r in rows_a) or 1.0
        for r, (ra, rb) in enumerate(zip(rows_a, rows_b)):
            d = abs(ra[c] - rb[c]) / scale
            if d > worst:
                worst, where = d, f"diagnostics `{name}` row {r}"
    sa, sb = (json.load(open(f"{d}/summary.json")) for d in (a, b))
    for key, va in sa.items():
        if key in COSTS or isinstance(va, bool) or not isinstance(va, (int, float)):
            continue
        vb = sb.get(key)
        if not isinstance(vb, (int, float)):
            sys.exit(f"{b}/summary.json lacks `{key}`")
        d = abs(va - vb) / (abs(va) or 1.0)
        if d > worst:
            worst, where = d, f"summary `{key}`"
    print(f"{b} against {a}: largest relative difference {worst:.2e} ({where})")
    if worst > bound:
        sys.exit(f"that is more than {bound:g}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]))
