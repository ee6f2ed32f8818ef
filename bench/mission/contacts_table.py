#!/usr/bin/env python3
"""Where a mission's contacts happen: every `collision` event of the runs under a folder, classified.

For each contact (events.jsonl, category `robot`, on by default) it finds, from the run's own scenario.yaml and
truth.tum: the obstacle nearest the robot's true body (a wall, a wall's free end, i.e. a door frame, furniture, or
an object standing on the floor), the mission's phase (from the mission events before it), what the body was doing
in the 0.5 s before (driving, turning in place, backing off) and the SLAM pose's error then (slam.tum). Contacts
within 3 s and 0.3 m of the previous one are one episode (a body grinding on the same spot); an episode within 0.3 m
of an earlier one is a repeat (the robot came back to what it had bumped into).
  python3 bench/mission/contacts_table.py RUNS_DIR
"""
import bisect
import collections
import json
import math
import statistics
import sys
from pathlib import Path

import yaml

ROBOT_LENGTH, ROBOT_WIDTH = 0.44, 0.38
PHASE_OF_EVENT = {
    "mission_explore": "explore", "mission_explored": "travel", "mission_travel": "travel",
    "mission_discovery_mode": "transfer", "mission_scan": "scan", "mission_approach": "approach",
    "mission_labelled": "travel", "mission_gave_up": "travel",
}


def read_tum(path):
    times, poses = [], []
    for line in path.read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        t, x, y, _, qx, qy, qz, qw = map(float, line.split())
        times.append(t)
        poses.append((x, y, 2 * math.atan2(qz, qw)))
    return times, poses


def pose_at(track, t):
    times, poses = track
    i = min(max(bisect.bisect_left(times, t), 0), len(times) - 1)
    return poses[i]


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def segment_distance(p, a, b):
    ax, ay, bx, by = a[0], a[1], b[0], b[1]
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    u = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L2))
    return math.hypot(p[0] - ax - u * dx, p[1] - ay - u * dy), u * math.sqrt(L2), math.sqrt(L2)


def box_distance(p, cx, cy, th, hx, hy):
    c, s = math.cos(th), math.sin(th)
    lx = c * (p[0] - cx) + s * (p[1] - cy)
    ly = -s * (p[0] - cx) + c * (p[1] - cy)
    qx, qy = abs(lx) - hx, abs(ly) - hy
    return math.hypot(max(qx, 0), max(qy, 0)) + min(max(qx, qy), 0)


def obstacles(scenario):
    """(kind, name, distance function) for every wall segment, furniture box and floor object."""
    world = scenario["world"]
    segments = []
    for w in world.get("walls", []):
        pts = w.get("polygon") or w.get("points")
        closed = "polygon" in w
        n = len(pts) if closed else len(pts) - 1
        for k in range(n):
            segments.append((pts[k], pts[(k + 1) % len(pts)], w.get("thickness_m", 0.1) / 2))
    out = []
    for i, (a, b, half) in enumerate(segments):
        # An end that meets no other wall is a door's or an opening's frame.
        free_ends = []
        for end in (a, b):
            met = any(segment_distance(end, c, d)[0] < h2 + half + 0.02
                      for j, (c, d, h2) in enumerate(segments) if j != i)
            free_ends.append(not met)

        def wall(p, a=a, b=b, half=half, free_ends=free_ends):
            d, along, length = segment_distance(p, a, b)
            near_end = (along < 0.25 and free_ends[0]) or (length - along < 0.25 and free_ends[1])
            return d - half, "door frame" if near_end else "wall"
        out.append(wall)
    for f in world.get("furniture", []):
        pose, (sx, sy) = f["pose"], f["size_m"]
        out.append(lambda p, pose=pose, sx=sx, sy=sy: (
            box_distance(p, pose["x"], pose["y"], pose.get("theta", 0), sx / 2, sy / 2), "furniture"))
    for o in scenario.get("objects", []):
        if o.get("base_z_m", 0) > 0.01:
            continue
        pose = o["pose"]
        if o.get("shape") == "cylinder":
            r = o["diameter_m"] / 2
            out.append(lambda p, pose=pose, r=r: (math.hypot(p[0] - pose["x"], p[1] - pose["y"]) - r, "floor object"))
        else:
            sx, sy = o["size_m"]
            out.append(lambda p, pose=pose, sx=sx, sy=sy: (
                box_distance(p, pose["x"], pose["y"], pose.get("theta", 0), sx / 2, sy / 2), "floor object"))
    return out


def body_points(pose, step=0.02):
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    hx, hy = ROBOT_LENGTH / 2, ROBOT_WIDTH / 2
    pts = []
    for u in [-hx + k * step for k in range(int(2 * hx / step) + 1)]:
        pts += [(u, -hy), (u, hy)]
    for v in [-hy + k * step for k in range(int(2 * hy / step) + 1)]:
        pts += [(-hx, v), (hx, v)]
    return [(x + c * u - s * v, y + s * u + c * v) for u, v in pts]


def nearest_kind(obs, pose):
    best = (1e9, "?")
    for p in body_points(pose):
        for f in obs:
            d, kind = f(p)
            if d < best[0]:
                best = (d, kind)
    return best[1]


def motion(truth, t):
    a, b = pose_at(truth, t - 0.5), pose_at(truth, t)
    forward = (b[0] - a[0]) * math.cos(a[2]) + (b[1] - a[1]) * math.sin(a[2])
    turn = abs(wrap(b[2] - a[2]))
    if forward < -0.02:
        return "backing off"
    if abs(forward) < 0.02 and turn > 0.05:
        return "turning in place"
    if abs(forward) < 0.02:
        return "pushing (still)"
    # Faster than the follower's arcs turn (heading_gain x turn_in_place): an on-the-spot turn begun at speed.
    if turn / 0.5 > 1.6:
        return "swinging into a turn"
    return "driving"


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: contacts_table.py RUNS_DIR")
    root = Path(sys.argv[1])
    rows, per_run = [], {}
    for events in sorted(root.rglob("events.jsonl")):
        run = events.parent
        scenario = yaml.safe_load((run / "scenario.yaml").read_text())
        obs = obstacles(scenario)
        truth, slam = read_tum(run / "truth.tum"), read_tum(run / "slam.tum")
        phase, last, starts = "explore", None, []
        count = 0
        for line in events.read_text().splitlines():
            e = json.loads(line)
            phase = PHASE_OF_EVENT.get(e["type"], phase)
            if e["type"] != "collision":
                continue
            count += 1
            t = e["t"]
            true_pose, est = pose_at(truth, t), pose_at(slam, t)
            new_episode = last is None or t - last[0] > 3 or math.hypot(e["x"] - last[1], e["y"] - last[2]) > 0.3
            # Another episode where an earlier one was: the robot came back to what it had bumped into.
            repeat = new_episode and any(math.hypot(e["x"] - x, e["y"] - y) < 0.3 for x, y in starts)
            if new_episode:
                starts.append((e["x"], e["y"]))
            last = (t, e["x"], e["y"])
            rows.append({
                "run": str(run.relative_to(root)), "phase": phase, "kind": nearest_kind(obs, true_pose),
                "doing": motion(truth, t), "episode": new_episode, "repeat": repeat,
                "pos_err": math.hypot(true_pose[0] - est[0], true_pose[1] - est[1]),
                "head_err": abs(math.degrees(wrap(true_pose[2] - est[2]))),
            })
        per_run[str(run.relative_to(root))] = count
    if not rows:
        sys.exit(f"{root}: no collision events")
    print(f"{len(rows)} contacts in {len(per_run)} runs ({sum(r['episode'] for r in rows)} episodes); "
          f"per run median {statistics.median(per_run.values())}: " +
          ", ".join(f"{k} {v}" for k, v in sorted(per_run.items(), key=lambda kv: -kv[1])))
    for key in ("phase", "kind", "doing"):
        c = collections.Counter(r[key] for r in rows)
        e = collections.Counter(r[key] for r in rows if r["episode"])
        print(f"by {key}: " + ", ".join(f"{k} {v} ({e[k]} episodes)" for k, v in c.most_common()))
    print(f"episodes where an earlier one was (the same obstacle met again): {sum(r['repeat'] for r in rows)}")
    c = collections.Counter((r["phase"], r["kind"]) for r in rows)
    print("phase x obstacle: " + ", ".join(f"{p}/{k} {v}" for (p, k), v in c.most_common()))
    for name, sel in (("all", rows), ("explore", [r for r in rows if r["phase"] == "explore"])):
        if sel:
            print(f"pose error at contact ({name}): position median {statistics.median(r['pos_err'] for r in sel):.2f} m, "
                  f"heading median {statistics.median(r['head_err'] for r in sel):.1f} deg; "
                  f"position > 0.2 m in {sum(r['pos_err'] > 0.2 for r in sel)} of {len(sel)}")


if __name__ == "__main__":
    main()
