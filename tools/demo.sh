#!/usr/bin/env bash
# Set-up (tools/setup.sh), then the project's main job.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh build
echo "== apfm fields on samples/scans/two_obstacles.json (safe direction and obstacles)"
./build/app/apfm/apfm fields --scan samples/scans/two_obstacles.json |
  python3 -c 'import json,sys; d=json.load(sys.stdin); print("safe_angle_deg:", d["safe_angle_deg"]); [print("obstacle:", {k: round(v, 3) for k, v in o.items()}) for o in d["obstacles"]]' 2>/dev/null ||
  ./build/app/apfm/apfm fields --scan samples/scans/two_obstacles.json
