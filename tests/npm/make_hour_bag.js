// The benchmark's one-hour bag (issue 13, "Speed and memory"): 36,000 LaserScans of 360 beams
// at 10 Hz and 108,000 odometry messages at 30 Hz, zstd chunks, with the reference writer.
//   node make_hour_bag.js OUT.mcap
"use strict";
const { writeBag, zstd } = require("./write_test_bags.js");

(async () => {
  const out = process.argv[2];
  if (!out) throw new Error("usage: node make_hour_bag.js OUT.mcap");
  await zstd.isLoaded;
  await writeBag(out, { beams: 360, angleMin: 0, increment: Math.fround((2 * Math.PI) / 360),
                        scans: 36000, odometry: true, compression: "zstd", noisy: true });
})().catch((e) => { console.error(e); process.exit(1); });
