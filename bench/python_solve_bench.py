#!/usr/bin/env python3
"""What `apfm.solve` adds over the C++ call (issue 32: at most 2 us for a 360-beam scan).

Each round times the C++ side with `apfm bench fields SCAN` (solveInto with a reused Solution,
CPU time of its thread: the `scans_per_s` line) and then the Python side, a loop of
`apfm.solve(scan)` returning a new apfm.Solution each time (CPU time of this thread, the
median of 5 loops); the rounds alternate so a change in the machine's load falls on both.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_solve_bench.py \\
        build/app/apfm/apfm samples/scans/paper_t1.json
"""
import argparse
import json
import os
import statistics
import subprocess
import time

import apfm


def cpp_us(cli, scan_file, seconds):
    out = subprocess.run([cli, "bench", "fields", scan_file, "--seconds", str(seconds)],
                         capture_output=True, text=True, check=True).stdout
    rate = float(out.strip().splitlines()[-1].split()[-1])  # "scans_per_s N"
    return 1e6 / rate


def python_us(scan, calls):
    loops = []
    for _ in range(5):
        start = time.thread_time()
        for _ in range(calls):
            apfm.solve(scan)
        loops.append((time.thread_time() - start) / calls * 1e6)
    return statistics.median(loops)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cli", help="the apfm program")
    parser.add_argument("scan", help="a scan file (JSON)")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--calls", type=int, default=20000)
    parser.add_argument("--seconds", type=float, default=1.0, help="C++ CPU seconds a round")
    args = parser.parse_args()
    with open(args.scan) as f:
        doc = json.load(f)
    ranges = [float("nan") if r is None else r for r in doc["ranges"]]
    scan = apfm.Scan(ranges, doc["angle_min_deg"], doc["angle_increment_deg"], doc["range_max"])
    apfm.solve(scan)  # NumPy and the planner's buffers, before timing
    cpp, py = [], []
    for k in range(args.rounds):
        cpp.append(cpp_us(args.cli, args.scan, args.seconds))
        py.append(python_us(scan, args.calls))
        print(f"round {k}: C++ solveInto {cpp[-1]:.2f} us, apfm.solve {py[-1]:.2f} us")
    c, p = statistics.median(cpp), statistics.median(py)
    print(f"median: C++ {c:.2f} us, Python {p:.2f} us, over C++ {p - c:+.2f} us "
          f"(load average {os.getloadavg()[0]:.2f})")


if __name__ == "__main__":
    main()
