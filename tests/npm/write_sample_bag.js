// Writes a recording of `apfm simulate` (JSON) as the ROS 2 bag a robot would have recorded:
// /scan (sensor_msgs/msg/LaserScan, float32 ranges, no return as +inf) and /odom
// (nav_msgs/msg/Odometry) at each scan, zstd MCAP, with the reference writer. Made
// samples/bags/cluttered_run.mcap (see samples/bags/README.md):
//   node write_sample_bag.js RUN.json OUT.mcap
"use strict";
const fs = require("fs");
const { McapWriter } = require("@mcap/core");
const { writerFor, zstd, LASER_SCAN, ODOMETRY } = require("./write_test_bags.js");

const BASE_NS = 1700000000n * 1000000000n;

class MemoryWritable {
  constructor() { this.parts = []; this.size = 0n; }
  position() { return this.size; }
  async write(buf) { this.parts.push(Buffer.from(buf)); this.size += BigInt(buf.byteLength); }
}

(async () => {
  const [input, output] = process.argv.slice(2);
  if (!output) throw new Error("usage: node write_sample_bag.js RUN.json OUT.mcap");
  await zstd.isLoaded;
  const run = JSON.parse(fs.readFileSync(input, "utf8"));
  const rangeMax = run.meta.parameters.range_max;
  const out = new MemoryWritable();
  const w = new McapWriter({ writable: out, useChunks: true, chunkSize: 256 * 1024,
    compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 19) }),
    useStatistics: true, useSummaryOffsets: true, useChunkIndex: true, useMessageIndex: true });
  await w.start({ profile: "ros2", library: "write_sample_bag.js" });
  const channel = async (topic, name, def) => w.registerChannel({ topic, messageEncoding: "cdr",
    metadata: new Map(), schemaId: await w.registerSchema({ name, encoding: "ros2msg",
      data: new TextEncoder().encode(def) }) });
  const scanCh = await channel("/scan", "sensor_msgs/msg/LaserScan", LASER_SCAN);
  const odomCh = await channel("/odom", "nav_msgs/msg/Odometry", ODOMETRY);
  let seq = 0;
  for (let k = 0; k < run.forces.length; ++k) {
    const f = run.forces[k];
    const ns = BASE_NS + BigInt(Math.round(f.time * 1e9));
    const stamp = { sec: Number(ns / 1000000000n), nanosec: Number(ns % 1000000000n) };
    const samples = run.lidar[k].samples;
    const inc = ((samples[1].angle - samples[0].angle) * Math.PI) / 180;
    const angleMin = (samples[0].angle * Math.PI) / 180;
    const ranges = Float32Array.from(samples, (s) => (s.distance >= rangeMax ? Infinity : s.distance));
    const yaw = (f.pose.yaw_deg * Math.PI) / 180;
    // Odometry a millisecond before the scan it goes with, as a robot's drivers publish them.
    await w.addMessage({ channelId: odomCh, sequence: seq++, logTime: ns - 1000000n,
      publishTime: ns - 1000000n, data: writerFor(ODOMETRY).writeMessage({
        header: { stamp, frame_id: "odom" }, child_frame_id: "base_footprint",
        pose: { pose: { position: { x: f.pose.x, y: f.pose.y, z: 0 },
                        orientation: { x: 0, y: 0, z: Math.sin(yaw / 2), w: Math.cos(yaw / 2) } },
                covariance: new Float64Array(36) },
        twist: { twist: { linear: { x: 0, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } },
                 covariance: new Float64Array(36) } }) });
    await w.addMessage({ channelId: scanCh, sequence: seq++, logTime: ns, publishTime: ns,
      data: writerFor(LASER_SCAN).writeMessage({ header: { stamp, frame_id: "base_scan" },
        angle_min: angleMin, angle_max: angleMin + (samples.length - 1) * inc, angle_increment: inc,
        time_increment: 0, scan_time: 0.2, range_min: 0.12, range_max: rangeMax, ranges,
        intensities: new Float32Array(0) }) });
  }
  await w.end();
  fs.writeFileSync(output, Buffer.concat(out.parts));
})().catch((e) => { console.error(e); process.exit(1); });
