// A Foxglove WebSocket server on 127.0.0.1 for the tests of `apfm-plotter --connect`: the
// protocol library's own server (@foxglove/ws-protocol's FoxgloveServer on `ws`) replaying the
// messages of an MCAP bag the reference writer wrote (write_test_bags.js), in log-time order,
// one every --interval ms, stamped with their log time. Usage:
//   node foxglove_test_server.js --bag BAG.mcap [options]
// It prints "PORT <n>" once it listens (on a free port) and replays while a client is
// subscribed to a LaserScan channel: a message is sent once, and a client that comes back gets
// the rest. Options:
//   --subprotocol websocket|sdk|other  the one name the server accepts (default websocket, the
//                                      library's own; sdk is foxglove_bridge 3.x's; other accepts
//                                      neither of the client's)
//   --drop-after N     after the N-th scan: every connection cut and the server gone for
//                      --down-ms (1000), then back on the same port
//   --bad              before the replay, bad messages: text that is not JSON, JSON without op,
//                      a 5-byte binary, a message for a subscription never made, an unknown
//                      opcode, and the first scan cut short
//   --out-of-order N   after the N-th scan: scan N-1 again as it was (a duplicate), then scan
//                      N-1 stamped 1 ns later (out of order: older than scan N, a stamp never
//                      sent), then the replay goes on
//   --only TOPIC,...   advertise only these topics of the bag
//   --plain-http       no WebSocket at all: an HTTP server answering 200
//   --not-foxglove     a WebSocket server whose first message is not serverInfo
//   --exit-with-stdin  exit when standard input closes: the test that started it holds that
//                      pipe, so a test that crashes takes its server with it
//   --synthetic HZ,BEAMS  no bag: a robot driving about a pillar in a 6 m square room,
//                      live (stamped now): LaserScans of BEAMS beams at HZ, odometry at 30 Hz,
//                      serialized by the reference CDR writer (for the screenshot and benchmark)
//   --count N          with --synthetic: stop after N scans
//   --speed X          with --synthetic: send X times faster than real time (the stamps still
//                      1/HZ s apart, from the start; odometry at 30 Hz of the robot's time)
"use strict";
const fs = require("fs/promises");
const http = require("http");
const { WebSocketServer } = require("ws");
const { FoxgloveServer } = require("@foxglove/ws-protocol");
const { McapIndexedReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { parse } = require("@foxglove/rosmsg");
const { MessageWriter } = require("@foxglove/rosmsg2-serialization");

const SUBPROTOCOLS = { websocket: "foxglove.websocket.v1", sdk: "foxglove.sdk.v1",
                       other: "foxglove.websocket.v2" };

function parseArgs(argv) {
  const a = { subprotocol: "websocket", interval: 5, downMs: 1000, dropAfter: -1, bad: false,
              only: null, plainHttp: false, notFoxglove: false, bag: null, outOfOrder: -1,
              count: Infinity, speed: 0 };
  for (let i = 2; i < argv.length; ++i) {
    const k = argv[i];
    const v = () => argv[++i];
    if (k === "--bag") a.bag = v();
    else if (k === "--subprotocol") a.subprotocol = v();
    else if (k === "--interval") a.interval = Number(v());
    else if (k === "--down-ms") a.downMs = Number(v());
    else if (k === "--drop-after") a.dropAfter = Number(v());
    else if (k === "--bad") a.bad = true;
    else if (k === "--only") a.only = v().split(",");
    else if (k === "--plain-http") a.plainHttp = true;
    else if (k === "--not-foxglove") a.notFoxglove = true;
    else if (k === "--synthetic") a.synthetic = v().split(",").map(Number);
    else if (k === "--exit-with-stdin") a.exitWithStdin = true;
    else if (k === "--out-of-order") a.outOfOrder = Number(v());
    else if (k === "--count") a.count = Number(v());
    else if (k === "--speed") a.speed = Number(v());
    else throw new Error("unknown option " + k);
  }
  return a;
}

async function readBag(path) {
  const handle = await fs.open(path, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buf = Buffer.alloc(Number(length));
      await handle.read(buf, 0, Number(length), Number(offset));
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({
    readable, decompressHandlers: await loadDecompressHandlers() });
  const channels = [];
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    channels.push({ id, topic: ch.topic, encoding: ch.messageEncoding, schemaName: schema.name,
                    schemaEncoding: schema.encoding, schema: new TextDecoder().decode(schema.data) });
  }
  const messages = [];
  for await (const m of reader.readMessages()) {
    messages.push({ channelId: m.channelId, logTime: m.logTime, data: Buffer.from(m.data) });
  }
  await handle.close();
  return { channels, messages };
}

function listen(server) {
  return new Promise((resolve) => server.listen(server.wantedPort ?? 0, "127.0.0.1", resolve));
}

async function main() {
  const args = parseArgs(process.argv);
  if (args.exitWithStdin) {
    process.stdin.on("end", () => process.exit(0));
    process.stdin.on("error", () => process.exit(0));
    process.stdin.resume();
  }
  if (args.plainHttp) {
    const server = http.createServer((req, res) => { res.writeHead(200); res.end("hello\n"); });
    await listen(server);
    console.log(`PORT ${server.address().port}`);
    return;
  }
  if (args.notFoxglove) {
    const server = http.createServer();
    const wss = new WebSocketServer({ server, handleProtocols: (p) => [...p][0] ?? false });
    wss.on("connection", (ws) => ws.send(JSON.stringify({ hello: "world" })));
    await listen(server);
    console.log(`PORT ${server.address().port}`);
    return;
  }
  if (args.synthetic) {
    await synthetic(args);
    return;
  }
  const bag = await readBag(args.bag);
  const fox = new FoxgloveServer({ name: "apfm-test-server" });
  const channelOf = new Map();  // the bag's channel id -> the server's
  const scanChannels = new Set();
  for (const ch of bag.channels) {
    if (args.only && !args.only.includes(ch.topic)) continue;
    const id = fox.addChannel({ topic: ch.topic, encoding: ch.encoding, schemaName: ch.schemaName,
                                schemaEncoding: ch.schemaEncoding, schema: ch.schema });
    channelOf.set(ch.id, id);
    if (ch.schemaName === "sensor_msgs/msg/LaserScan") scanChannels.add(id);
  }
  const messages = bag.messages.filter((m) => channelOf.has(m.channelId));
  const subscribed = new Set();
  const sockets = new Set();
  let next = 0;
  let scansSent = 0;
  let down = false;
  let timer = null;
  let badDone = false;
  let lastScan = null;

  const sendBad = () => {
    for (const ws of sockets) {
      ws.send("this is not JSON {");
      ws.send(JSON.stringify({ no: "op" }));
      ws.send(Buffer.from([1, 2, 3, 4, 5]));
      const unknown = Buffer.alloc(13 + 8);
      unknown.writeUInt8(1, 0);
      unknown.writeUInt32LE(999, 1);
      ws.send(unknown);
      ws.send(Buffer.from([0x7f, 0, 0, 0]));
    }
    const firstScan = messages.find((m) => scanChannels.has(channelOf.get(m.channelId)));
    if (firstScan) {
      fox.sendMessage(channelOf.get(firstScan.channelId), firstScan.logTime - 1000000n,
                      firstScan.data.subarray(0, Math.floor(firstScan.data.length / 2)));
    }
  };

  const step = () => {
    timer = null;
    if (down || next >= messages.length) return;
    if (![...scanChannels].some((c) => subscribed.has(c))) return;
    const m = messages[next++];
    const ch = channelOf.get(m.channelId);
    fox.sendMessage(ch, m.logTime, m.data);
    if (scanChannels.has(ch)) ++scansSent;
    if (scanChannels.has(ch) && scansSent === args.outOfOrder && lastScan) {
      fox.sendMessage(ch, lastScan.logTime, lastScan.data);
      // CDR: 4 bytes of encapsulation, then the header's stamp (int32 sec, uint32 nanosec).
      const later = Buffer.from(lastScan.data);
      const le = later[1] === 1;
      const nsec = le ? later.readUInt32LE(8) : later.readUInt32BE(8);
      if (nsec < 999999999) {
        if (le) later.writeUInt32LE(nsec + 1, 8); else later.writeUInt32BE(nsec + 1, 8);
      }
      fox.sendMessage(ch, lastScan.logTime + 1n, later);
    }
    if (scanChannels.has(ch)) lastScan = m;
    if (scanChannels.has(ch) && scansSent === args.dropAfter) {
      goAway();
      return;
    }
    timer = setTimeout(step, args.interval);
  };
  const kick = () => { if (timer === null && !down) timer = setTimeout(step, 50); };

  fox.on("subscribe", (id) => {
    subscribed.add(id);
    if (args.bad && !badDone && scanChannels.has(id)) {
      badDone = true;
      setTimeout(sendBad, 20);
    }
    kick();
  });
  fox.on("unsubscribe", (id) => subscribed.delete(id));
  fox.on("error", (e) => console.error("server error:", e.message));

  let server = null;
  let port = 0;
  const up = async () => {
    server = http.createServer();
    server.wantedPort = port;
    const wss = new WebSocketServer({
      server, handleProtocols: (protocols) =>
        protocols.has(SUBPROTOCOLS[args.subprotocol]) ? SUBPROTOCOLS[args.subprotocol] : false });
    wss.on("connection", (ws, req) => {
      sockets.add(ws);
      ws.on("close", () => sockets.delete(ws));
      fox.handleConnection(ws, `${req.socket.remoteAddress}:${req.socket.remotePort}`);
    });
    server.wss = wss;
    await listen(server);
    port = server.address().port;
  };
  // The robot goes away: what was sent has left (a pause), then every connection is cut without
  // a closing handshake and nothing listens until it comes back.
  const goAway = () => {
    down = true;
    setTimeout(() => {
      for (const ws of sockets) ws.terminate();
      server.wss.close();
      server.close();
      setTimeout(async () => {
        await up();
        down = false;
        kick();
      }, args.downMs);
    }, 200);
  };
  await up();
  console.log(`PORT ${port}`);
}

// A robot that is not a bag: its messages made as they are sent.
async function synthetic(args) {
  const [hz, beams] = args.synthetic;
  const defs = require("./write_test_bags.js");
  const scanWriter = new MessageWriter(parse(defs.LASER_SCAN, { ros2: true }));
  const odomWriter = new MessageWriter(parse(defs.ODOMETRY, { ros2: true }));
  const fox = new FoxgloveServer({ name: "apfm-synthetic-robot" });
  const scanCh = fox.addChannel({ topic: "/scan", encoding: "cdr", schemaName: "sensor_msgs/msg/LaserScan",
                                  schemaEncoding: "ros2msg", schema: defs.LASER_SCAN });
  const odomCh = fox.addChannel({ topic: "/odom", encoding: "cdr", schemaName: "nav_msgs/msg/Odometry",
                                  schemaEncoding: "ros2msg", schema: defs.ODOMETRY });
  const t0 = Date.now();
  const pose = (t) => {
    // About the pillar at about 0.3 m/s, 0.85 to 1.55 m from its centre, the heading swaying
    // 0.4 rad either side of the circle's: the pillar's range and bearing change as it drives.
    const a = 0.25 * t, r = 1.2 + 0.35 * Math.sin(0.13 * t);
    return { x: r * Math.cos(a), y: r * Math.sin(a), yaw: a + Math.PI / 2 + 0.4 * Math.sin(0.31 * t) };
  };
  const stampOf = (ms) => ({ sec: Math.floor(ms / 1000), nanosec: (ms % 1000) * 1000000 });
  const range = (p, angle) => {
    const dx = Math.cos(angle), dy = Math.sin(angle);
    let best = Infinity;
    for (const [n, d] of [[dx, 3 - p.x], [-dx, 3 + p.x], [dy, 3 - p.y], [-dy, 3 + p.y]]) {
      if (n > 1e-9) best = Math.min(best, d / n);
    }
    // A pillar of 0.5 m radius at the room's centre.
    const cx = -p.x, cy = -p.y, b = cx * dx + cy * dy, c = cx * cx + cy * cy - 0.25;
    const disc = b * b - c;
    if (disc >= 0 && b - Math.sqrt(disc) > 0) best = Math.min(best, b - Math.sqrt(disc));
    return best > 3.5 ? Infinity : best;
  };
  const increment = (2 * Math.PI) / beams;
  let scans = 0;
  const sendScan = (ms) => {
    const p = pose((ms - t0) / 1000);
    const ranges = new Float32Array(beams);
    for (let i = 0; i < beams; ++i) ranges[i] = range(p, p.yaw - Math.PI + i * increment);
    const data = scanWriter.writeMessage({
      header: { stamp: stampOf(ms), frame_id: "base_scan" }, angle_min: -Math.PI,
      angle_max: -Math.PI + (beams - 1) * increment, angle_increment: increment,
      time_increment: 0, scan_time: 1 / hz, range_min: 0.12, range_max: 3.5, ranges,
      intensities: new Float32Array(0) });
    fox.sendMessage(scanCh, BigInt(ms) * 1000000n, data);
    ++scans;
  };
  const sendOdom = (ms) => {
    const p = pose((ms - t0) / 1000);
    const data = odomWriter.writeMessage({
      header: { stamp: stampOf(ms), frame_id: "odom" }, child_frame_id: "base_footprint",
      pose: { pose: { position: { x: p.x, y: p.y, z: 0 },
                      orientation: { x: 0, y: 0, z: Math.sin(p.yaw / 2), w: Math.cos(p.yaw / 2) } },
              covariance: new Float64Array(36) },
      twist: { twist: { linear: { x: 0.3, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0.25 } },
               covariance: new Float64Array(36) } });
    fox.sendMessage(odomCh, BigInt(ms) * 1000000n, data);
  };
  if (args.speed > 0) {
    // Faster than real time, from the first subscription: the robot's clock runs at --speed
    // times the wall's; each scan goes with the odometry up to the first after its stamp.
    let started = null;
    let odoms = 0;
    const scanMs = 1000 / hz, odomMs = 1000 / 30;
    const tick = () => {
      const due = Math.min(args.count, Math.floor(((Date.now() - started) * args.speed) / scanMs) + 1);
      while (scans < due) {
        const ms = t0 + Math.round(scans * scanMs);
        while (t0 + Math.round(odoms * odomMs) <= ms + odomMs) sendOdom(t0 + Math.round(odoms++ * odomMs));
        sendScan(ms);
      }
      if (scans >= args.count) clearInterval(timer);
    };
    let timer = null;
    fox.on("subscribe", (id) => {
      if (id !== scanCh || started !== null) return;
      started = Date.now();
      timer = setInterval(tick, Math.max(1, scanMs / args.speed / 2));
    });
  } else {
    const scanTimer = setInterval(() => {
      sendScan(Date.now());
      if (scans >= args.count) clearInterval(scanTimer);
    }, 1000 / hz);
    setInterval(() => sendOdom(Date.now()), 1000 / 30);
  }
  const server = http.createServer();
  const wss = new WebSocketServer({ server, handleProtocols: (p) => fox.handleProtocols(p) });
  wss.on("connection", (ws, req) => fox.handleConnection(ws, `${req.socket.remotePort}`));
  await listen(server);
  console.log(`PORT ${server.address().port}`);
}

main().catch((e) => { console.error(e); process.exit(1); });
