// The benchmark's baseline: the official TypeScript MCAP reader (@mcap/core's indexed reader,
// @mcap/support's decompressors) reading every message of a bag and the reference ROS 2 CDR
// reader (@foxglove/rosmsg2-serialization) decoding each one. Prints seconds as JSON:
//   node read_bag_baseline.js BAG.mcap   ->  {"open_s":..., "read_decode_s":..., "messages":...}
"use strict";
const fs = require("fs/promises");
const { McapIndexedReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

(async () => {
  const path = process.argv[2];
  const handle = await fs.open(path, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buf = Buffer.alloc(Number(length));
      await handle.read(buf, 0, Number(length), Number(offset));
      return buf;
    },
  };
  const t0 = process.hrtime.bigint();
  const decompressHandlers = await loadDecompressHandlers();
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const t1 = process.hrtime.bigint();
  const readers = new Map();
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    readers.set(id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }
  let n = 0;
  let check = 0;
  for await (const m of reader.readMessages()) {
    const msg = readers.get(m.channelId).readMessage(m.data);
    if (msg.ranges) check += msg.ranges.length;
    ++n;
  }
  const t2 = process.hrtime.bigint();
  await handle.close();
  console.log(JSON.stringify({ open_s: Number(t1 - t0) / 1e9, read_decode_s: Number(t2 - t0) / 1e9,
                               messages: n, beams: check }));
})().catch((e) => { console.error(e); process.exit(1); });
