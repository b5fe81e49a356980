import json, math, subprocess, sys
# usage: make_paper_node_samples.py OUT_DIR PATH_TO_APFM  (the fields come from `apfm fields`)
APFM = sys.argv[2] if len(sys.argv) > 2 else "apfm"
RMAX = 6.0
# A robot in a 7.4 m square room with two cylinders, moving ahead; ranges rounded to mm.
def cast(px, py, yaw, ang_deg, shapes, half=3.7):
    a = yaw + math.radians(ang_deg)
    dx, dy = math.cos(a), math.sin(a)
    best = RMAX + 1
    for (cx, cy, r) in shapes:
        fx, fy = px - cx, py - cy
        b = fx*dx + fy*dy
        c = fx*fx + fy*fy - r*r
        disc = b*b - c
        if disc >= 0:
            t = -b - math.sqrt(disc)
            if t > 1e-9: best = min(best, t)
    for (n, d) in ((dx, half - px), (-dx, half + px), (dy, half - py), (-dy, half + py)):
        if n > 1e-12: best = min(best, d / n)
    return round(best, 3) if best <= RMAX else None
shapes = [(0.75, 0.36, 0.22), (-0.6, -0.6, 0.3), (2.0, -0.7, 0.35)]
poses = [(0.0, 0.0), (0.1, -0.02), (0.2, -0.05), (0.3, -0.07)]
frames = []
for (px, py) in poses:
    angles = list(range(-179, 181))
    ranges = [cast(px, py, 0.0, a, shapes) for a in angles]
    scan = {"angle_min_deg": -179, "angle_increment_deg": 1, "range_max": RMAX, "ranges": ranges}
    json.dump(scan, open("scan.json", "w"))
    out = json.loads(subprocess.check_output([APFM, "fields", "--scan", "scan.json"]))
    lidar = [{"angle": a, "distance": (r if r is not None else RMAX)} for a, r in zip(angles, ranges)]
    frames.append((out, lidar))
def node_file(path, to360, one_attr_frame=None):
    forces, lidars = [], []
    for k, (out, lidar) in enumerate(frames):
        def conv(arr):
            items = [{"angle": int(s["angle"] % 360 if to360 else s["angle"]), "magnitude": s["magnitude"]} for s in arr]
            if to360: items.sort(key=lambda s: s["angle"])
            return items
        f = {"repulsive": conv(out["repulsive"]), "attractive": conv(out["attractive"]), "total": conv(out["total"])}
        if one_attr_frame == k:
            f["attractive"] = [s for s in f["attractive"] if s["angle"] == 0]
        forces.append(f)
        samples = [{"angle": int(s["angle"] % 360 if to360 else s["angle"]), "distance": s["distance"]} for s in lidar]
        if to360: samples.sort(key=lambda s: s["angle"])
        lidars.append({"samples": samples})
    with open(path, "w") as fh:
        json.dump({"forces": forces, "lidar": lidars}, fh, indent=4)
        fh.write("\n")
    for k, (out, _) in enumerate(frames):
        print(path, k, "safe", out["safe_angle_deg"], "obstacles", len(out["obstacles"]))
node_file(sys.argv[1] + "/paper_node_small.json", False)
node_file(sys.argv[1] + "/paper_node_0_359.json", True, one_attr_frame=1)
