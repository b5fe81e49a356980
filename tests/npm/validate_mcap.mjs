// Checks an MCAP recording of ours with the reference implementations (@mcap/core's readers,
// @foxglove/rosmsg and @foxglove/rosmsg2-serialization): the container (header, summary,
// chunk and message indexes, statistics, metadata, every CRC), every message decoded with the
// file's own ros2msg schemas, and, given the JSON recording of the same run, every frame against
// it. Exits 1 with one line per problem found; prints a one-line JSON summary when all is well.
//
//   node validate_mcap.mjs RUN.mcap [--expect RUN.json] [--frames N]
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";
import { parse as parseMessageDefinition } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { crc32 } from "@foxglove/crc";
import { open, readFile } from "node:fs/promises";
import { isDeepStrictEqual } from "node:util";

const args = process.argv.slice(2);
const file = args[0];
const option = (name) => {
  const i = args.indexOf(name);
  return i > 0 ? args[i + 1] : undefined;
};
if (!file) {
  console.error("usage: validate_mcap.mjs RUN.mcap [--expect RUN.json] [--frames N]");
  process.exit(2);
}

const problems = [];
const fail = (what) => {
  if (problems.length < 20) problems.push(what);
  else if (problems.length === 20) problems.push("... (more problems not shown)");
};
const check = (ok, what) => {
  if (!ok) fail(what);
};
const near = (a, b, tol) => Math.abs(a - b) <= tol;
const deg = (rad) => (rad * 180) / Math.PI;
const wrapDeg = (d) => {
  let a = ((d % 360) + 360) % 360;
  if (a > 180) a -= 360;
  return a;
};
const sameAngleDeg = (a, b) => near(wrapDeg(a - b), 0, 1e-6);

const decompressHandlers = await loadDecompressHandlers();
const bytes = new Uint8Array(await readFile(file));
const handle = await open(file, "r");
const reader = await McapIndexedReader.Initialize({
  readable: new FileHandleReadable(handle),
  decompressHandlers,
});

// The container.
check(reader.header.profile === "ros2", `header profile is "${reader.header.profile}"`);
check(reader.header.library.startsWith("apfm-plotter "), `header library "${reader.header.library}"`);
check(reader.footer.summaryStart > 0n, "no summary");
check(reader.footer.summaryCrc !== 0, "the summary has no CRC");
check(reader.dataSectionCrc !== undefined, "the data end record has no CRC");
// McapIndexedReader checks the summary CRC; the data section's we check here: every byte
// before the data end record (13 bytes: opcode, length, CRC) just before the summary.
const dataEnd = Number(reader.footer.summaryStart) - 13;
check(bytes[dataEnd] === 0x0f, "no data end record just before the summary");
check(crc32(bytes.subarray(0, dataEnd)) === reader.dataSectionCrc, "data section CRC mismatch");
for (const opcode of [0x03, 0x04, 0x0b, 0x08, 0x0d]) {
  check(reader.summaryOffsetsByOpcode.has(opcode), `no summary offset for opcode ${opcode}`);
}
check(reader.statistics !== undefined, "no statistics");
check(reader.chunkIndexes.length > 0, "no chunk indexes");
for (const c of reader.chunkIndexes) {
  check(c.compression === "zstd", `chunk at ${c.chunkStartOffset} is "${c.compression}"`);
  check(c.messageIndexOffsets.size > 0, `chunk at ${c.chunkStartOffset} has no message index`);
}

const topics = new Map();
for (const channel of reader.channelsById.values()) {
  const schema = reader.schemasById.get(channel.schemaId);
  let decode;
  if (channel.messageEncoding === "cdr") {
    check(schema?.encoding === "ros2msg", `${channel.topic}: schema encoding ${schema?.encoding}`);
    const text = new TextDecoder().decode(schema.data);
    const msg = new MessageReader(parseMessageDefinition(text, { ros2: true }));
    decode = (data) => msg.readMessage(data);
  } else if (channel.messageEncoding === "json") {
    check(schema?.encoding === "jsonschema", `${channel.topic}: schema encoding ${schema?.encoding}`);
    JSON.parse(new TextDecoder().decode(schema.data)); // the schema must be JSON itself
    decode = (data) => JSON.parse(new TextDecoder().decode(data));
  } else {
    fail(`${channel.topic}: message encoding ${channel.messageEncoding}`);
    decode = () => null;
  }
  topics.set(channel.id, { topic: channel.topic, type: schema?.name, decode, messages: [] });
}
const byTopic = (name) => [...topics.values()].find((t) => t.topic === name);
const expectType = (topic, type) => {
  const t = byTopic(topic);
  if (t) check(t.type === type, `${topic} has type ${t.type}, want ${type}`);
  return t;
};
const fieldsTopic = expectType("/apfm/fields", "apfm_msgs/msg/Fields");
const scanTopic = expectType("/scan", "sensor_msgs/msg/LaserScan");
const poseTopic = expectType("/apfm/pose", "geometry_msgs/msg/PoseStamped");
const roomTopic = expectType("/apfm/room", "foxglove.SceneUpdate");
check(fieldsTopic !== undefined, "no /apfm/fields channel");

// Every message, through the index (CRCs of every chunk checked on the way).
let count = 0;
let lastTime = -1n;
for await (const m of reader.readMessages({ validateCrcs: true })) {
  const t = topics.get(m.channelId);
  check(m.logTime >= lastTime, `message ${count} goes back in time`);
  lastTime = m.logTime;
  check(m.logTime === m.publishTime, `message ${count}: log time is not the publish time`);
  const value = t.decode(m.data);
  if (value?.header) {
    const stamp = BigInt(value.header.stamp.sec) * 1000000000n + BigInt(value.header.stamp.nanosec);
    check(stamp === m.logTime, `${t.topic} message ${t.messages.length}: stamp is not log time`);
  }
  t.messages.push(value);
  ++count;
}
check(reader.statistics && reader.statistics.messageCount === BigInt(count),
      `statistics count ${reader.statistics?.messageCount} for ${count} messages`);
for (const [id, t] of topics) {
  const n = reader.statistics?.channelMessageCounts.get(id);
  check(n === BigInt(t.messages.length), `${t.topic}: statistics say ${n} for ${t.messages.length}`);
}

// The same file read front to back, as a stream (no index): the same messages.
{
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let streamed = 0;
  let sawDataEnd = false;
  for (let r; (r = stream.nextRecord()); ) {
    if (r.type === "Message") ++streamed;
    if (r.type === "DataEnd") sawDataEnd = true;
  }
  check(stream.done(), "the stream reader did not reach the end");
  check(sawDataEnd, "the stream reader saw no data end");
  check(streamed === count, `stream reader read ${streamed} messages, the index ${count}`);
}

// The metadata record: `apfm` with the meta JSON.
let meta;
let startNs = 0n; // meta.start_time_ns, read from the text: JSON.parse would round it to a double
for await (const md of reader.readMetadata({ name: "apfm" })) {
  check(meta === undefined, "two apfm metadata records");
  const text = md.metadata.get("meta");
  meta = JSON.parse(text);
  const start = /"start_time_ns":(\d+)/.exec(text);
  if (start) startNs = BigInt(start[1]);
}
// Fields layout 2 holds the fields as float32, layout 1 as float64: the file's schema says which.
const fieldsSchema = fieldsTopic
  ? new TextDecoder().decode(
      reader.schemasById.get([...reader.channelsById.values()].find((c) => c.topic === "/apfm/fields").schemaId).data)
  : "";
const float32Fields = fieldsSchema.includes("\nfloat32[] repulsive\n");
const asStored = (x) => (float32Fields ? Math.fround(x) : x);
check(reader.metadataIndexes.some((i) => i.name === "apfm"), "no metadata index for apfm");

const fields = fieldsTopic?.messages ?? [];
const scans = scanTopic?.messages ?? [];
const poses = poseTopic?.messages ?? [];
const frames = option("--frames");
if (frames !== undefined) check(fields.length === Number(frames), `${fields.length} frames, want ${frames}`);
for (const [i, f] of fields.entries()) {
  check(f.header.frame_id === "base_scan", `fields ${i}: frame ${f.header.frame_id}`);
  for (const key of ["repulsive", "attractive", "total"]) {
    check(f[key].length === f.repulsive.length, `fields ${i}: ${key} has another length`);
  }
}
for (const [i, s] of scans.entries()) {
  check(s.header.frame_id === "base_scan", `scan ${i}: frame ${s.header.frame_id}`);
  check(s.ranges.every((r) => r === Infinity || (r > 0 && r <= s.range_max)),
        `scan ${i}: a range that is neither a return nor +inf`);
}
for (const [i, p] of poses.entries()) check(p.header.frame_id === "world", `pose ${i}: frame`);

// Against the JSON recording of the same run.
const expectPath = option("--expect");
if (expectPath) {
  const doc = JSON.parse(await readFile(expectPath, "utf8"));
  check(isDeepStrictEqual(meta, doc.meta), "the apfm metadata is not the JSON recording's meta");
  check(fields.length === doc.forces.length, `${fields.length} frames, the JSON has ${doc.forces.length}`);
  const withScan = (doc.lidar ?? []).filter((l) => l.samples.length > 0).length;
  check(scans.length === withScan, `${scans.length} scans, the JSON has ${withScan}`);
  check(poses.length === doc.forces.filter((f) => f.pose).length, "pose count");
  const rangeMax = doc.meta?.parameters?.range_max ?? 6;
  const scanQueue = [...scans];
  const poseQueue = [...poses];
  for (let i = 0; i < Math.min(fields.length, doc.forces.length); ++i) {
    const f = fields[i];
    const j = doc.forces[i];
    if (j.time !== undefined) {
      const ns = startNs + BigInt(Math.round(j.time * 1e9));
      const stamp = BigInt(f.header.stamp.sec) * 1000000000n + BigInt(f.header.stamp.nanosec);
      check(stamp === ns, `frame ${i}: stamp ${stamp}, time ${j.time}`);
    }
    for (const key of ["repulsive", "attractive", "total"]) {
      check(f[key].length === j[key].length, `frame ${i}: ${key} has ${f[key].length}, JSON ${j[key].length}`);
      for (let k = 0; k < Math.min(f[key].length, j[key].length); ++k) {
        check(f[key][k] === asStored(j[key][k].magnitude),
              `frame ${i}: ${key}[${k}] ${f[key][k]} != ${j[key][k].magnitude}`);
        check(sameAngleDeg(deg(f.angle_min + k * f.angle_increment), j[key][k].angle),
              `frame ${i}: ${key}[${k}] angle`);
      }
    }
    if (j.safe_angle_deg !== undefined) {
      check(near(deg(f.safe_angle), j.safe_angle_deg, 1e-9), `frame ${i}: safe angle`);
    }
    const obstacles = j.obstacles ?? [];
    check(f.obstacles.length === obstacles.length, `frame ${i}: ${f.obstacles.length} obstacles`);
    for (let k = 0; k < Math.min(f.obstacles.length, obstacles.length); ++k) {
      const a = f.obstacles[k];
      const b = obstacles[k];
      check(near(deg(a.center), b.center_deg, 1e-9) && near(deg(a.width), b.width_deg, 1e-9) &&
              a.distance === b.distance && near(deg(a.sigma), b.sigma_deg, 1e-9) &&
              a.amplitude === b.amplitude && a.first_beam === b.first_beam && a.count === b.count,
            `frame ${i}: obstacle ${k} differs`);
    }
    if (j.pose) {
      const p = poseQueue.shift();
      const yaw = 2 * Math.atan2(p.pose.orientation.z, p.pose.orientation.w);
      check(p.pose.position.x === j.pose.x && p.pose.position.y === j.pose.y &&
              sameAngleDeg(deg(yaw), j.pose.yaw_deg),
            `frame ${i}: pose differs`);
    }
    const lidar = doc.lidar?.[i]?.samples ?? [];
    if (lidar.length > 0) {
      const s = scanQueue.shift();
      check(s.ranges.length === lidar.length, `frame ${i}: ${s.ranges.length} beams`);
      check(s.range_max === Math.fround(rangeMax), `frame ${i}: range_max ${s.range_max}`);
      for (let k = 0; k < Math.min(s.ranges.length, lidar.length); ++k) {
        const want = lidar[k].distance;
        const got = s.ranges[k];
        // The JSON writes no return as range_max; a return at exactly range_max reads the same.
        check(got === Infinity ? want === rangeMax : got === Math.fround(want),
              `frame ${i}: range ${k}: ${got} for ${want}`);
        // float32 angles: a few microdegrees off the double the JSON was written from.
        check(near(wrapDeg(deg(s.angle_min + k * s.angle_increment) - lidar[k].angle), 0, 1e-3),
              `frame ${i}: beam ${k} angle`);
      }
    }
  }
}

// The room: one SceneUpdate that draws the room of the meta.
if (meta?.room && Object.keys(meta.room).length > 0) {
  check(roomTopic?.messages.length === 1, "want one /apfm/room message");
  const update = roomTopic?.messages[0];
  const room = update?.entities.find((e) => e.id === "room");
  check(room?.frame_id === "world", "the room entity is not in the world frame");
  const obstacles = meta.room.obstacles ?? [];
  const cylinders = obstacles.filter((o) => o.type === "cylinder");
  const cubes = obstacles.filter((o) => o.type !== "cylinder").length + (meta.room.room ? 4 : 0);
  check(room?.cubes.length === cubes, `room: ${room?.cubes.length} cubes, want ${cubes}`);
  check(room?.cylinders.length === cylinders.length, `room: ${room?.cylinders.length} cylinders`);
  for (const [k, c] of cylinders.entries()) {
    const drawn = room?.cylinders[k];
    check(drawn?.pose.position.x === c.x && drawn?.pose.position.y === c.y &&
            near(drawn?.size.x, 2 * c.radius, 1e-12),
          `room: cylinder ${k} is not where the room has it`);
  }
}

await handle.close();
if (problems.length > 0) {
  for (const p of problems) console.error(`${file}: ${p}`);
  process.exit(1);
}
console.log(JSON.stringify({
  file, messages: count, frames: fields.length, scans: scans.length,
  chunks: reader.chunkIndexes.length, has_meta: meta !== undefined,
}));
