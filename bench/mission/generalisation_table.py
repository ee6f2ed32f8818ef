#!/usr/bin/env python3
"""The generalisation benchmark's tables: one row per building, the failure table and the acceptance figures.

Reads every runs.csv under the folder given (the batches bench/mission/generalisation.sh writes: one per
scenario of the family, one for the generated buildings with a variant per generator seed) and prints Markdown.
A run's outcomes are its metrics.json `mission.outcomes` counts (sim/cosim/object_outcome.hpp). The mean
errors are over objects (each run's metrics.json `objects`), so a large floor weighs as its objects do.
"""
import csv
import json
import statistics
import sys
from pathlib import Path

OUTCOMES = ["found", "misplaced", "wrong_object", "never_discovered", "radio_off", "unreachable",
            "not_recognised", "no_descriptors", "timed_out", "not_a_target"]


def number(row, key):
    text = row.get(key, "")
    return float(text) if text not in ("", None) else None


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def object_errors(batch_dir, row, key):
    """The per-object `key` errors of the run a runs.csv row stands for (its metrics.json)."""
    run = batch_dir / "runs" / (row["variant"] or "base") / f"seed-{row['seed']}" / "metrics.json"
    if not run.exists():
        return []
    objects = json.loads(run.read_text()).get("objects", [])
    return [o[key] for o in objects if o.get(key) is not None]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: generalisation_table.py DIR")
    root = Path(sys.argv[1])
    tables = sorted(root.rglob("runs.csv"))
    if not tables:
        sys.exit(f"{root}: no runs.csv found (run bench/mission/generalisation.sh first)")
    buildings = {}  # name -> rows
    for table in tables:
        batch = table.parent.relative_to(root).as_posix()
        with table.open(newline="") as f:
            for row in csv.DictReader(f):
                name = batch if row["variant"] in ("", "base") else f"{batch} {row['variant']}"
                row["coarse"] = object_errors(table.parent, row, "coarse_error_m")
                row["refined"] = object_errors(table.parent, row, "refined_error_m")
                buildings.setdefault(name, []).append(row)

    print("| building | runs | objects | correct | found | false labels | coarse m | refined m | collisions (median) | mission s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    all_rows = []
    for name, rows in buildings.items():
        all_rows += rows
        objects = sum(number(r, "mission.objects") or 0 for r in rows)
        correct = sum(number(r, "mission.correct") or 0 for r in rows)
        found = sum(number(r, "mission.outcomes.found") or 0 for r in rows)
        false_labels = sum(number(r, "false_labels") or 0 for r in rows)
        collisions = statistics.median(number(r, "collisions") or 0 for r in rows)
        print(f"| {name} | {len(rows)} | {objects:.0f} | {correct:.0f} | {found:.0f} | {false_labels:.0f} | "
              f"{fmt(mean(e for r in rows for e in r['coarse']))} | "
              f"{fmt(mean(e for r in rows for e in r['refined']), 3)} | {collisions:.0f} | "
              f"{fmt(mean(number(r, 'mission.time_s') for r in rows), 0)} |")

    objects = sum(number(r, "mission.objects") or 0 for r in all_rows)
    print("\n| outcome | objects | share |")
    print("|---|---|---|")
    for outcome in OUTCOMES:
        n = sum(number(r, f"mission.outcomes.{outcome}") or 0 for r in all_rows)
        print(f"| {outcome} | {n:.0f} | {100 * n / objects if objects else 0:.1f} % |")

    correct = sum(number(r, "mission.correct") or 0 for r in all_rows)
    print(f"\nover {len(all_rows)} runs, {objects:.0f} smart objects: "
          f"{100 * correct / objects if objects else 0:.1f} % recognised and associated correctly; "
          f"false labels {sum(number(r, 'false_labels') or 0 for r in all_rows):.0f}; "
          f"mean coarse {fmt(mean(e for r in all_rows for e in r['coarse']))} m; "
          f"mean refined {fmt(mean(e for r in all_rows for e in r['refined']), 3)} m (over objects); "
          f"median collisions {statistics.median(number(r, 'collisions') or 0 for r in all_rows):.0f}")


if __name__ == "__main__":
    main()
