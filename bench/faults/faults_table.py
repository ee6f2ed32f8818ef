#!/usr/bin/env python3
"""The fault benchmark's table (bench/faults/README.md) from a folder of runs written by bench/faults/run.sh.

Per scenario: runs, crashes and hangs (a run's exit code; 124 is the time limit), missions completed, objects found
(outcome `found`: the right object, its label on it) against the baseline office on the same seeds, whether the
object the fault hit was found, the mission's time against the baseline, and the recovery figure of the kind:
  - mote_off (with an end), tx_power, interference, camera_outage: seconds from the fault's end (or start, for one
    that lasts) to the label of the object it hit (any label, for the camera);
  - kidnap, slippery_floor: seconds until the SLAM pose error came back under max(1 m, error at the start + 0.5 m)
    (metrics faults.schedule[*].pose_recovered_after_s; never: the run ended first);
  - blocked_passage: collisions more than the baseline; object_moved, battery: as mote_off.
For kidnap and slippery_floor also: runs declared lost / found again (metrics slam.robot_lost, relocalisations), and
*copes*: runs that completed the mission, had the pose back (pose_recovered_after_s, the last return under the
threshold) within POSE_BACK_S of the fault and found at least the baseline's objects on the same seed less one.
Usage: faults_table.py OUT
"""
import csv
import json
import os
import statistics
import sys

POSE_BACK_S = 120.0
POSE_FAULTS = ("kidnap", "slippery_floor")


def load(run_dir):
    with open(os.path.join(run_dir, "metrics.json")) as f:
        metrics = json.load(f)
    events = []
    path = os.path.join(run_dir, "events.jsonl")
    if os.path.exists(path):
        with open(path) as f:
            events = [json.loads(line) for line in f]
    return metrics, events


def found(metrics, name=None):
    objs = metrics.get("objects", [])
    return sum(1 for o in objs if o.get("outcome") == "found" and (name is None or o.get("name") == name))


def hit_object(fault):
    """The object a fault is about: its mote's, the one moved, or for an interference area the smart objects inside."""
    if fault.get("mote"):
        return [fault["mote"]]
    if fault.get("object"):
        return [fault["object"]]
    return []


def label_time(events, metrics, names):
    ids = {o["mote_id"] for o in metrics.get("objects", []) if o.get("name") in names}
    for e in events:
        if e["type"] == "mission_labelled" and (not ids or e.get("mote") in ids):
            yield e["t"]


def recovery(metrics, events):
    faults = metrics.get("faults", {}).get("schedule", [])
    if not faults:
        return None, ""
    f = faults[0]
    kind = f["kind"]
    if kind in ("kidnap", "slippery_floor"):
        return f.get("pose_recovered_after_s"), "pose back"
    if kind == "blocked_passage":
        return None, "collisions"
    since = f["until_s"] if f.get("until_s") is not None else f.get("began_s")
    if since is None:
        return None, "label after"
    names = hit_object(f)
    times = [t for t in label_time(events, metrics, names) if t >= since]
    return (times[0] - since if times else None), "label after"


def mean(xs):
    xs = [x for x in xs if x is not None]
    return statistics.mean(xs) if xs else None


def fmt(x, digits=1):
    return "-" if x is None else f"{x:.{digits}f}"


def main(out):
    status = {}
    with open(os.path.join(out, "status.csv")) as f:
        for row in csv.DictReader(f):
            status[(row["scenario"], int(row["seed"]))] = int(row["exit_code"])
    scenarios = sorted({s for s, _ in status}, key=lambda s: (s != "office", s))
    base = {}
    for (s, seed), code in status.items():
        if s == "office" and code == 0:
            base[seed] = load(os.path.join(out, f"office-seed{seed}"))[0]
    print("| scenario | fault | runs | crashed / hung | missions done | objects found (baseline) | "
          "its object found | mission time vs baseline | recovery | copes |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for s in scenarios:
        seeds = sorted(seed for sc, seed in status if sc == s)
        crashed = sum(1 for seed in seeds if status[(s, seed)] not in (0, 124))
        hung = sum(1 for seed in seeds if status[(s, seed)] == 124)
        done, objs, objs_base, own, dt, rec, extra_collisions = 0, [], [], [], [], [], []
        kind, what = "none", ""
        lost, relocated, copes = 0, 0, 0
        for seed in seeds:
            if status[(s, seed)] != 0:
                continue
            m, ev = load(os.path.join(out, f"{s}-seed{seed}"))
            done += 1 if m.get("mission", {}).get("complete") else 0
            objs.append(found(m))
            b = base.get(seed)
            if b:
                objs_base.append(found(b))
                dt.append(m["mission"]["time_s"] - b["mission"]["time_s"])
            sched = m.get("faults", {}).get("schedule", [])
            if sched:
                kind = ", ".join(sorted({f["kind"] for f in sched}))
                names = hit_object(sched[0])
                if names:
                    own.append(1 if all(found(m, n) for n in names) else 0)
                r, what = recovery(m, ev)
                rec.append(r)
                if sched[0]["kind"] in POSE_FAULTS:
                    slam = m.get("slam", {})
                    lost += 1 if slam.get("robot_lost", 0) > 0 else 0
                    relocated += 1 if slam.get("relocalisations", 0) > 0 else 0
                    copes += 1 if (m.get("mission", {}).get("complete") and r is not None and r <= POSE_BACK_S and
                                   b and found(m) >= found(b) - 1) else 0
                if what == "collisions" and b:
                    extra_collisions.append(m["collisions"] - b["collisions"])
        n = len(seeds)
        ok = n - crashed - hung
        own_text = f"{sum(own)} / {len(own)}" if own else "-"
        if what == "collisions":
            rec_text = f"+{fmt(mean(extra_collisions))} collisions"
        elif what:
            got = [r for r in rec if r is not None]
            rec_text = f"{what} {fmt(mean(got))} s ({len(got)} of {len(rec)})"
            if kind in POSE_FAULTS:
                rec_text += f"; lost {lost}, found {relocated}"
        else:
            rec_text = "-"
        print(f"| {s} | {kind} | {n} | {crashed} / {hung} | {done} / {ok} | {fmt(mean(objs))} ({fmt(mean(objs_base))}) | "
              f"{own_text} | {('+' if (mean(dt) or 0) >= 0 else '') + fmt(mean(dt))} s | {rec_text} | "
              f"{f'{copes} / {ok}' if kind in POSE_FAULTS else '-'} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
