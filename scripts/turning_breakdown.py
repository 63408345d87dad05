#!/usr/bin/env python3
"""Where a flight's total turning comes from (docs/turning.md).

Reads the JSON that `bgonav sim FILE --json OUT` writes (with the scenario FILE beside it) and splits each
successful run's total turning (the sum of |delta heading| over the control steps, docs/thesis.md,
decision 12) into phases, each step counted once, in this order:

  start     until the heading first comes within 10 deg of the first leg (or the UAV leaves that leg)
  goal      within `goal radius` (default: 1 s at max_speed) of the goal
  mover r1  the nearest mover's box within r1 of the UAV's disc (the danger ranges act)
  mover 2r1 the nearest mover within 2 r1 (the space-time layer and the safe stop act before r1)
  free      the rest: following the key points

For each phase it gives the turning (deg) and the part of it that is undone within the phase ("back":
|delta| summed minus |net| over each contiguous stretch, i.e. left-then-right chatter and dodges).
It also gives the global path's own turning (the B-spline polyline, from the start heading), the key-point
route's, and the number of runs with a loop (an unwrapped heading change above 300 deg within 30 s).

Usage: scripts/turning_breakdown.py RUNS.json [RUNS.json ...] [--goal-radius M]
"""
import argparse
import json
import math
import sys

import yaml


def wrap(a):
    return math.remainder(a, 2.0 * math.pi)


def polyline_turn(points, heading):
    turn = 0.0
    for a, b in zip(points, points[1:]):
        dx, dy = b[0] - a[0], b[1] - a[1]
        if dx == 0.0 and dy == 0.0:
            continue
        nxt = math.atan2(dy, dx)
        turn += abs(wrap(nxt - heading))
        heading = nxt
    return math.degrees(turn)


def box_distance(px, py, cx, cy, hx, hy):
    dx = max(abs(px - cx) - hx, 0.0)
    dy = max(abs(py - cy) - hy, 0.0)
    return math.hypot(dx, dy)


def phases_of_run(run, scenario, goal_radius):
    traj = run["trajectory"]
    keys = run["key_points"]
    goal = keys[-1]
    radius = float(scenario.get("uav", {}).get("radius", 0.5))
    r1 = float(scenario.get("local", {}).get("r1", 3.0))
    sizes = [m["size"] for m in scenario.get("dynamic_obstacles", [])]
    tracks = run["obstacles"]
    leg = None
    for k in keys[1:]:
        if math.hypot(k[0] - keys[0][0], k[1] - keys[0][1]) > 1e-9:
            leg = k
            break
    leg_bearing = math.atan2(leg[1] - keys[0][1], leg[0] - keys[0][0]) if leg else traj[0][3]
    leg_length = math.hypot(leg[0] - keys[0][0], leg[1] - keys[0][1]) if leg else 0.0
    started = False
    labels = []
    for i in range(1, len(traj)):
        t, x, y, h = traj[i][:4]
        if not started:
            along = (x - keys[0][0]) * math.cos(leg_bearing) + (y - keys[0][1]) * math.sin(leg_bearing)
            if abs(wrap(traj[i - 1][3] - leg_bearing)) < math.radians(10.0) or along > leg_length:
                started = True
        nearest = math.inf
        for m, track in enumerate(tracks):
            if i < len(track) and m < len(sizes):
                cx, cy = track[i]
                nearest = min(nearest, box_distance(x, y, cx, cy, sizes[m][0] / 2, sizes[m][1] / 2) - radius)
        if not started:
            labels.append("start")
        elif math.hypot(x - goal[0], y - goal[1]) <= goal_radius:
            labels.append("goal")
        elif nearest <= r1:
            labels.append("mover r1")
        elif nearest <= 2 * r1:
            labels.append("mover 2r1")
        else:
            labels.append("free")
    total, back = {}, {}
    stretch_label, stretch_abs, stretch_net = None, 0.0, 0.0

    def close():
        if stretch_label is not None:
            back[stretch_label] = back.get(stretch_label, 0.0) + stretch_abs - abs(stretch_net)

    for i, label in enumerate(labels, start=1):
        d = wrap(traj[i][3] - traj[i - 1][3])
        total[label] = total.get(label, 0.0) + abs(d)
        if label != stretch_label:
            close()
            stretch_label, stretch_abs, stretch_net = label, 0.0, 0.0
        stretch_abs += abs(d)
        stretch_net += d
    close()
    heading = [p[3] for p in traj]
    times = [p[0] for p in traj]
    loop = False
    j = 0
    for i in range(len(heading)):
        while times[i] - times[j] > 30.0:
            j += 1
        if any(abs(heading[i] - heading[k]) > math.radians(300.0) for k in range(j, i)):
            loop = True
            break
    return ({k: math.degrees(v) for k, v in total.items()}, {k: math.degrees(v) for k, v in back.items()}, loop)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--goal-radius", type=float, default=None)
    args = parser.parse_args()
    order = ["start", "free", "mover 2r1", "mover r1", "goal"]
    sums = {k: 0.0 for k in order}
    backs = {k: 0.0 for k in order}
    flown = spline = route = 0.0
    n = loops = failed = 0
    for name in args.runs:
        with open(name) as f:
            data = json.load(f)
        with open(data["scenario"]) as f:
            scenario = yaml.safe_load(f)
        vmax = float(scenario.get("uav", {}).get("max_speed", 2.0))
        goal_radius = args.goal_radius if args.goal_radius is not None else vmax * 1.0
        for run in data["runs"]:
            if not run["success"]:
                failed += 1
                continue
            total, back, loop = phases_of_run(run, scenario, goal_radius)
            n += 1
            loops += loop
            flown += run["total_turn_deg"]
            route += run["route_turn_deg"]
            spline += polyline_turn(run["global_path"], run["trajectory"][0][3])
            for k in order:
                sums[k] += total.get(k, 0.0)
                backs[k] += back.get(k, 0.0)
    if n == 0:
        print("no successful run", file=sys.stderr)
        return 1
    print(f"successful runs {n} (failed {failed}); means in deg per run")
    print(f"flown total {flown / n:.1f}; global path (B-spline) {spline / n:.1f}; key-point route {route / n:.1f}; "
          f"runs with a loop {loops}")
    for k in order:
        print(f"  {k:10s} {sums[k] / n:7.1f}  (undone within the phase {backs[k] / n:6.1f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
