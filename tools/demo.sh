#!/usr/bin/env bash
# Set-up (tools/setup.sh), then the project's main job: the paper's run, simulated in the
# paper's room, opened in the plotter (with no display: its plots and report exported).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh build

apfm=build/app/apfm/apfm
plotter=build/app/plotter/apfm-plotter
mkdir -p out
echo "== The paper's run: apfm simulate in samples/rooms/paper_room.json (step_time 1.4 s)"
"$apfm" simulate --room samples/rooms/paper_room.json --params samples/params/paper.json \
  --out out/paper_run.json
echo "   recording: out/paper_run.json"
echo "== first scan (the paper's Fig. 6-7: safe direction -14 deg)"
"$apfm" scan --room samples/rooms/paper_room.json --pose 0,0,0 > out/paper_t1_scan.json
"$apfm" fields --scan out/paper_t1_scan.json | /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
print("   safe direction:", d["safe_angle_deg"], "deg")
for o in d["obstacles"]:
    lo, hi = o["center_deg"] - o["width_deg"] / 2, o["center_deg"] + o["width_deg"] / 2
    print("   obstacle %.1f..%.1f deg at %.3f m" % (lo, hi, o["distance"]))'

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "== Opening the plotter on out/paper_run.json"
  exec "$plotter" out/paper_run.json
elif "$plotter" --help 2>/dev/null | grep -q -- "--report"; then
  echo "== No display: exporting the plots and the paper report"
  "$plotter" --export out/figures --frames 0,15,27 --format png,svg,csv out/paper_run.json > out/figures.txt
  "$plotter" --report out/paper_report.pdf out/paper_run.json
  echo "   plots of frames 0, 15, 27 (the paper's t1, t16, t28): out/figures/ ($(wc -l < out/figures.txt) files)"
  echo "   the paper-figure report: out/paper_report.pdf"
else
  echo "== No display: the plotter's view of the run"
  "$apfm" inspect out/paper_run.json
fi
