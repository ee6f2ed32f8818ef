#!/usr/bin/env python3
"""Per-variant table of a few metrics of a Monte Carlo batch, read from its runs.csv (one row per run).

    python3 bench/batch/analyse_runs.py runs/mc-office            # the batch folder, or its runs.csv
    python3 bench/batch/analyse_runs.py runs/mc-office --metric slam.robot_final_error_m --metric collisions

Standard library only. The interval is summary.md's: the Student t interval of the mean, cut at 0 when no
value is negative (errors, times, counts cannot be), printed with the same six significant digits, so a row
here matches the summary's. Start here to make your own table: `read_runs` gives {variant: [row dict]}.
"""
import argparse
import csv
import math
import os
import sys

DEFAULT_METRICS = ("motes[*].error_m", "slam.robot_final_error_m", "odometry_final_error_m",
                   "objects[*].recognised", "mission.time_s")


def read_runs(path):
    """{variant: [row]} in file order (variants in batch order, seeds ascending); empty cells are None."""
    if os.path.isdir(path):
        path = os.path.join(path, "runs.csv")
    runs = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            values = {k: (float(v) if v != "" else None) for k, v in row.items() if k not in ("variant", "seed")}
            runs.setdefault(row["variant"], []).append(values)
    return runs


def t_quantile_975(dof):
    """97.5 % quantile of Student's t: Simpson's rule on the density, then bisection."""
    log_c = math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2) - 0.5 * math.log(dof * math.pi)

    def cdf_above_half(t, steps=4000):
        h = t / steps
        f = lambda x: math.exp(log_c - (dof + 1) / 2 * math.log1p(x * x / dof))
        s = f(0) + f(t) + sum((4 if i % 2 else 2) * f(i * h) for i in range(1, steps))
        return s * h / 3

    lo, hi = 0.0, 1.0
    while cdf_above_half(hi) < 0.475:
        hi *= 2
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if cdf_above_half(mid) < 0.475 else (lo, mid)
    return (lo + hi) / 2


def mean_interval(x):
    """(mean, low, high); low and high are None below 2 values."""
    n = len(x)
    m = sum(x) / n
    if n < 2:
        return m, None, None
    sd = math.sqrt(sum((v - m) ** 2 for v in x) / (n - 1))
    half = t_quantile_975(n - 1) * sd / math.sqrt(n)
    low = m - half
    if min(x) >= 0:
        low = max(low, 0.0)
    return m, low, m + half


def number(v):
    return "-" if v is None else "%.6g" % (0.0 if v == 0 else v)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("batch", help="batch folder of smartobj mc / merge, or its runs.csv")
    parser.add_argument("--metric", action="append", help="a column of runs.csv (repeatable); default: "
                        + ", ".join(DEFAULT_METRICS) + " (those the batch has)")
    args = parser.parse_args()
    try:
        runs = read_runs(args.batch)
    except (OSError, KeyError, ValueError) as e:
        sys.exit("analyse_runs: %s: cannot read runs.csv: %s" % (args.batch, e))
    columns = set().union(*(row.keys() for rows in runs.values() for row in rows)) if runs else set()
    unknown = [m for m in args.metric or () if m not in columns]
    if unknown:
        sys.exit("analyse_runs: %s has no column %s" % (args.batch, ", ".join(unknown)))
    metrics = args.metric or [m for m in DEFAULT_METRICS if m in columns]

    table = [("variant", "metric", "runs", "n", "mean", "95 % CI")]
    for variant, rows in runs.items():
        for metric in metrics:
            x = [r[metric] for r in rows if r.get(metric) is not None]
            if not x:
                table.append((variant, metric, str(len(rows)), "0", "-", "-"))
                continue
            m, low, high = mean_interval(x)
            ci = "-" if low is None else "[%s, %s]" % (number(low), number(high))
            table.append((variant, metric, str(len(rows)), str(len(x)), number(m), ci))
    widths = [max(len(row[i]) for row in table) for i in range(len(table[0]))]
    for row in table:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())


if __name__ == "__main__":
    main()
