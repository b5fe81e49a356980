#!/usr/bin/env python3
"""The cheapest planner: it answers every request at once without reading it (stand still), to
measure what the exec protocol itself costs a step (README, "Your own planner")."""
import sys

out = sys.stdout.buffer
for line in sys.stdin.buffer:
    out.write(b'{"v": 0, "w": 0}\n')
    out.flush()
