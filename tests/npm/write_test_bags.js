// Writes the MCAP bags tests/bag reads, with the reference MCAP writer (@mcap/core) and the
// reference ROS 2 CDR serializer (@foxglove/rosmsg2-serialization): usage
//   node write_test_bags.js OUTDIR
// Bags: zstd, lz4 (frames made by Debian's lz4 tool), unindexed (no summary), small chunks,
// unchunked, 270-degree 1081-beam scans, 360-beam full-circle scans, odometry, two LaserScan
// topics, and one recording in our own layout (MCAP_LAYOUT: `apfm` metadata, /apfm/fields).
// Scan k has stamp 1700000000 s + 0.1 k; odometry runs at 30 Hz offset by 5 ms with
// x = 0.1 t, y = -0.05 t, yaw = 0.2 t (t seconds from the first scan), so poses interpolate
// exactly. tests/bag/npm_bags_test.cpp checks every number written here.
"use strict";
const fs = require("fs");
const path = require("path");
const { execFileSync } = require("child_process");
const { McapWriter } = require("@mcap/core");
const { parse } = require("@foxglove/rosmsg");
const { MessageWriter } = require("@foxglove/rosmsg2-serialization");
const zstd = require("@foxglove/wasm-zstd");

const SEP = "\n" + "=".repeat(80) + "\n";
const HEADER = "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id" + SEP +
  "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec";
const LASER_SCAN = "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\n" +
  "float32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\nfloat32 range_min\n" +
  "float32 range_max\nfloat32[] ranges\nfloat32[] intensities" + SEP + HEADER;
const POSE = "MSG: geometry_msgs/Pose\ngeometry_msgs/Point position\n" +
  "geometry_msgs/Quaternion orientation" + SEP + "MSG: geometry_msgs/Point\nfloat64 x\n" +
  "float64 y\nfloat64 z" + SEP + "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\n" +
  "float64 z 0\nfloat64 w 1";
const ODOMETRY = "std_msgs/Header header\nstring child_frame_id\n" +
  "geometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist" + SEP +
  "MSG: geometry_msgs/PoseWithCovariance\ngeometry_msgs/Pose pose\nfloat64[36] covariance" + SEP +
  POSE + SEP + "MSG: geometry_msgs/TwistWithCovariance\ngeometry_msgs/Twist twist\n" +
  "float64[36] covariance" + SEP + "MSG: geometry_msgs/Twist\ngeometry_msgs/Vector3 linear\n" +
  "geometry_msgs/Vector3 angular" + SEP + "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\n" +
  "float64 z" + SEP + HEADER;
const POSE_STAMPED = "std_msgs/Header header\ngeometry_msgs/Pose pose" + SEP + POSE + SEP + HEADER;
const FIELDS = "std_msgs/Header header\nfloat64 angle_min\nfloat64 angle_increment\n" +
  "float64[] repulsive\nfloat64[] attractive\nfloat64[] total\nfloat64 safe_angle\n" +
  "apfm_msgs/Obstacle[] obstacles" + SEP + "MSG: apfm_msgs/Obstacle\nfloat64 center\n" +
  "float64 width\nfloat64 distance\nfloat64 sigma\nfloat64 amplitude\nuint32 first_beam\n" +
  "uint32 count" + SEP + HEADER;

const BASE_S = 1700000000;
const writers = {};
function writerFor(def) {
  if (!writers[def]) writers[def] = new MessageWriter(parse(def, { ros2: true }));
  return writers[def];
}
function stamp(t) {
  const ns = BigInt(BASE_S) * 1000000000n + BigInt(Math.round(t * 1e9));
  return { sec: Number(ns / 1000000000n), nanosec: Number(ns % 1000000000n) };
}
function ns(t) { return BigInt(BASE_S) * 1000000000n + BigInt(Math.round(t * 1e9)); }

// Beam i of scan k: 4 m, a 2 m obstacle on beams [n/2 - 20, n/2 + 20), and the readings REP 117
// calls no return: +inf at beam 3, NaN at beam 4, below range_min at beam 5, above range_max
// at beam 6.
// With `noisy` (the benchmark's bag) every reading is a pseudo-random 0.5 to 3.5 m, so that the
// bag compresses as real scans do.
let seed = 12345;
function random() {  // xorshift32
  seed ^= seed << 13; seed >>>= 0;
  seed ^= seed >>> 17;
  seed ^= seed << 5; seed >>>= 0;
  return seed / 4294967296;
}
function scanRanges(n, k, noisy) {
  const r = new Float32Array(n).fill(4.0);
  if (noisy) {
    for (let i = 0; i < n; ++i) r[i] = 0.5 + 3.0 * random();
    return r;
  }
  for (let i = Math.floor(n / 2) - 20; i < Math.floor(n / 2) + 20; ++i) r[i] = 2.0 + 0.01 * k;
  r[3] = Infinity; r[4] = NaN; r[5] = 0.05; r[6] = 12.5;
  return r;
}
function laserScan(t, beams, angleMin, increment, k, zeroStamp, noisy) {
  return writerFor(LASER_SCAN).writeMessage({
    header: { stamp: zeroStamp ? { sec: 0, nanosec: 0 } : stamp(t), frame_id: "base_scan" },
    angle_min: angleMin, angle_max: angleMin + (beams - 1) * increment,
    angle_increment: increment, time_increment: 0, scan_time: 0.1, range_min: 0.12,
    range_max: 10.0, ranges: scanRanges(beams, k, noisy), intensities: new Float32Array(0),
  });
}
function odometry(t) {
  const yaw = 0.2 * t;
  return writerFor(ODOMETRY).writeMessage({
    header: { stamp: stamp(t), frame_id: "odom" }, child_frame_id: "base_footprint",
    pose: { pose: { position: { x: 0.1 * t, y: -0.05 * t, z: 0 },
                    orientation: { x: 0, y: 0, z: Math.sin(yaw / 2), w: Math.cos(yaw / 2) } },
            covariance: new Float64Array(36) },
    twist: { twist: { linear: { x: 0.1, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0.2 } },
             covariance: new Float64Array(36) },
  });
}

class MemoryWritable {
  constructor() { this.parts = []; this.size = 0n; }
  position() { return this.size; }
  async write(buf) { this.parts.push(Buffer.from(buf)); this.size += BigInt(buf.byteLength); }
  bytes() { return Buffer.concat(this.parts); }
}

const compressors = {
  none: undefined,
  zstd: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }),
  lz4: (data) => ({ compression: "lz4",
                    compressedData: execFileSync("lz4", ["-c", "-q"], { input: data }) }),
};

async function writeBag(file, opts) {
  const out = new MemoryWritable();
  const indexed = opts.indexed !== false;
  const w = new McapWriter({
    writable: out, useChunks: opts.chunks !== false, chunkSize: opts.chunkSize ?? 1024 * 1024,
    compressChunk: compressors[opts.compression ?? "zstd"], useStatistics: indexed,
    useSummaryOffsets: indexed, useChunkIndex: indexed, useMessageIndex: indexed,
    useMetadataIndex: indexed, useAttachmentIndex: indexed, repeatSchemas: indexed,
    repeatChannels: indexed,
  });
  await w.start({ profile: "ros2", library: "write_test_bags.js" });
  const channel = async (topic, name, def, encoding = "cdr") => {
    const schemaId = await w.registerSchema({
      name, encoding: "ros2msg", data: new TextEncoder().encode(def) });
    return w.registerChannel({ topic, schemaId, messageEncoding: encoding, metadata: new Map() });
  };
  const scanTopics = opts.scanTopics ?? ["/scan"];
  const scanChannels = [];
  for (const t of scanTopics) scanChannels.push(await channel(t, "sensor_msgs/msg/LaserScan", LASER_SCAN));
  const odomChannel = opts.odometry ? await channel("/odom", "nav_msgs/msg/Odometry", ODOMETRY) : null;
  const messages = [];
  const beams = opts.beams;
  const increment = opts.increment;
  for (let k = 0; k < opts.scans; ++k) {
    const t = 0.1 * k;
    const zero = opts.zeroStampAt === k;
    for (const ch of scanChannels) {
      messages.push({ channelId: ch, logTime: ns(t + 0.002), data: laserScan(t, beams, opts.angleMin, increment, k, zero, opts.noisy) });
    }
  }
  if (odomChannel !== null) {
    for (let j = 0; 0.005 + j / 30 < 0.1 * opts.scans; ++j) {
      const t = 0.005 + j / 30;
      messages.push({ channelId: odomChannel, logTime: ns(t + 0.001), data: odometry(t) });
    }
  }
  messages.sort((a, b) => (a.logTime < b.logTime ? -1 : a.logTime > b.logTime ? 1 : 0));
  let seq = 0;
  for (const m of messages) {
    await w.addMessage({ channelId: m.channelId, sequence: seq++, logTime: m.logTime,
                         publishTime: m.logTime, data: m.data });
  }
  await w.end();
  fs.writeFileSync(file, out.bytes());
}

// Our recording's layout: 5 frames of 8 beams, fields i + k, safe angle on beam 2.
async function writeRecording(file) {
  const out = new MemoryWritable();
  const w = new McapWriter({ writable: out, useChunks: true, compressChunk: compressors.zstd,
                             useStatistics: true, useSummaryOffsets: true, useChunkIndex: true,
                             useMessageIndex: true, useMetadataIndex: true });
  await w.start({ profile: "ros2", library: "apfm-plotter test" });
  const schema = async (name, def) => w.registerSchema({ name, encoding: "ros2msg", data: new TextEncoder().encode(def) });
  const scanCh = await w.registerChannel({ topic: "/scan", schemaId: await schema("sensor_msgs/msg/LaserScan", LASER_SCAN), messageEncoding: "cdr", metadata: new Map() });
  const fieldsCh = await w.registerChannel({ topic: "/apfm/fields", schemaId: await schema("apfm_msgs/msg/Fields", FIELDS), messageEncoding: "cdr", metadata: new Map() });
  const poseCh = await w.registerChannel({ topic: "/apfm/pose", schemaId: await schema("geometry_msgs/msg/PoseStamped", POSE_STAMPED), messageEncoding: "cdr", metadata: new Map() });
  const meta = { format: "apfm-recording", version: 1, status: "reached", room: null };
  await w.addMetadata({ name: "apfm", metadata: new Map([["meta", JSON.stringify(meta)]]) });
  const n = 8, inc = (2 * Math.PI) / n;
  for (let k = 0; k < 5; ++k) {
    const t = 0.5 * k;
    const st = { sec: Math.floor(t), nanosec: Math.round((t - Math.floor(t)) * 1e9) };
    const logTime = BigInt(Math.round(t * 1e9));
    const vals = (o) => Float64Array.from({ length: n }, (_, i) => i + k + o);
    await w.addMessage({ channelId: scanCh, sequence: k, logTime, publishTime: logTime,
      data: writerFor(LASER_SCAN).writeMessage({ header: { stamp: st, frame_id: "base_scan" },
        angle_min: -Math.PI + inc, angle_max: Math.PI, angle_increment: inc, time_increment: 0,
        scan_time: 0, range_min: 0, range_max: 3.5, ranges: Float32Array.from({ length: n }, (_, i) => (i === 1 ? Infinity : 1 + 0.25 * i)),
        intensities: new Float32Array(0) }) });
    await w.addMessage({ channelId: fieldsCh, sequence: k, logTime, publishTime: logTime,
      data: writerFor(FIELDS).writeMessage({ header: { stamp: st, frame_id: "base_scan" },
        angle_min: -Math.PI + inc, angle_increment: inc, repulsive: vals(0), attractive: vals(0.5),
        total: vals(1), safe_angle: -Math.PI + 3 * inc,
        obstacles: [{ center: 0.5, width: 0.25, distance: 1.5, sigma: 0.3, amplitude: 2.0, first_beam: 4, count: 1 }] }) });
    await w.addMessage({ channelId: poseCh, sequence: k, logTime, publishTime: logTime,
      data: writerFor(POSE_STAMPED).writeMessage({ header: { stamp: st, frame_id: "world" },
        pose: { position: { x: k, y: 2 * k, z: 0 }, orientation: { x: 0, y: 0, z: Math.sin(0.25), w: Math.cos(0.25) } } }) });
  }
  await w.end();
  fs.writeFileSync(file, out.bytes());
}

async function main() {
  const dir = process.argv[2];
  if (!dir) throw new Error("usage: node write_test_bags.js OUTDIR");
  fs.mkdirSync(dir, { recursive: true });
  await zstd.isLoaded;
  const lidar270 = { beams: 1081, angleMin: (-135 * Math.PI) / 180, increment: Math.fround((270 * Math.PI) / 180 / 1080) };
  const lidar360 = { beams: 360, angleMin: 0, increment: Math.fround((2 * Math.PI) / 360) };
  await writeBag(path.join(dir, "scans_zstd.mcap"), { ...lidar270, scans: 20, odometry: true, compression: "zstd" });
  await writeBag(path.join(dir, "scans_lz4.mcap"), { ...lidar270, scans: 20, odometry: true, compression: "lz4" });
  await writeBag(path.join(dir, "scans_unindexed.mcap"), { ...lidar270, scans: 20, odometry: true, indexed: false });
  await writeBag(path.join(dir, "scans_small_chunks.mcap"), { ...lidar270, scans: 20, odometry: true, chunkSize: 512 });
  await writeBag(path.join(dir, "scans_360_unchunked.mcap"), { ...lidar360, scans: 30, odometry: true, chunks: false, zeroStampAt: 0 });
  await writeBag(path.join(dir, "scans_no_odometry.mcap"), { ...lidar360, scans: 10, compression: "none" });
  await writeBag(path.join(dir, "two_scan_topics.mcap"), { ...lidar360, scans: 5, scanTopics: ["/scan_front", "/scan_rear"] });
  await writeBag(path.join(dir, "scan_and_scan2.mcap"), { ...lidar360, scans: 5, scanTopics: ["/scan2", "/scan"] });
  await writeRecording(path.join(dir, "recording.mcap"));
}

module.exports = { writeBag, writerFor, zstd, LASER_SCAN, ODOMETRY };
if (require.main === module) main().catch((e) => { console.error(e); process.exit(1); });
