#!/usr/bin/env python3
"""A planner that shows its work (README, "Your own planner"): each beam's cost is a repulsive
part (near returns cost more) plus an attractive part (away from the goal costs more); it heads
for the cheapest beam and answers the three costs as its "fields" and two "debug" values, which
the plotter draws and the Series panel plots."""
import json, math, sys

for line in sys.stdin:
    req = json.loads(line)
    pose, goal, scan = req["pose"], req["goal"], req["scan"]
    goal_deg = 0.0
    if goal is not None:
        bearing = math.degrees(math.atan2(goal["y"] - pose["y"], goal["x"] - pose["x"]))
        goal_deg = (bearing - pose["yaw_deg"] + 180.0) % 360.0 - 180.0
    angles, rep, att = [], [], []
    for i, r in enumerate(scan["ranges"]):
        angle = scan["angle_min_deg"] + i * scan["angle_increment_deg"]
        reach = scan["range_max"] if r is None else r
        angles.append(angle)
        rep.append(1.0 / max(reach, 0.05))
        att.append(0.005 * abs((angle - goal_deg + 180.0) % 360.0 - 180.0))
    total = [a + b for a, b in zip(rep, att)]
    best = min(range(len(total)), key=total.__getitem__)
    print(json.dumps({"safe_angle_deg": angles[best],
                      "fields": {"angle_deg": angles, "repulsive": rep, "attractive": att,
                                 "total": total},
                      "debug": {"best_cost": total[best], "nearest_m": 1.0 / max(rep)}}),
          flush=True)
