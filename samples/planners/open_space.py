#!/usr/bin/env python3
"""A planner for `apfm --method 'exec:python3 open_space.py'` (README, "Your own planner"):
each step it heads for the most open beam near the goal. One JSON line in, one out."""
import json, math, sys

for line in sys.stdin:
    req = json.loads(line)
    pose, goal, scan = req["pose"], req["goal"], req["scan"]
    goal_deg = 0.0  # no goal point: straight on
    if goal is not None:
        bearing = math.degrees(math.atan2(goal["y"] - pose["y"], goal["x"] - pose["x"]))
        goal_deg = (bearing - pose["yaw_deg"] + 180.0) % 360.0 - 180.0
    best, best_score = goal_deg, -math.inf
    for i, r in enumerate(scan["ranges"]):
        angle = scan["angle_min_deg"] + i * scan["angle_increment_deg"]
        off = abs((angle - goal_deg + 180.0) % 360.0 - 180.0)
        score = min(scan["range_max"] if r is None else r, 2.0) - 0.01 * off
        if score > best_score:
            best, best_score = angle, score
    print(json.dumps({"safe_angle_deg": best, "debug": {"score": best_score}}), flush=True)
