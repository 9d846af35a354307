#!/usr/bin/env node
// selftest-bad-mcap.mjs OUT KIND
//
// Part of selftest.sh: writes a small, structurally valid MCAP (profile ros2, one /tf channel,
// three messages) whose second message's CDR is wrong in one way, so that check-mcap.mjs must
// refuse it. KIND:
//   good               nothing wrong (check-mcap must accept it)
//   trailing-bytes     8 bytes after the message's last field
//   truncated          the message cut in the middle of a field
//   bad-encapsulation  a CDR header that is neither CDR_LE nor CDR_BE
//   nonzero-padding    3 trailing bytes that are not zero
//   no-schema          a cdr channel without a schema
//   image-size         a sensor_msgs/msg/Image whose data is not step * height bytes
//   unindexed          nothing wrong, but no chunks, index or summary (check-mcap needs
//                      --stream-only for it)

import { openSync, writeSync, closeSync } from "node:fs";
import { McapWriter } from "@mcap/core";
import { fullDefinition, makeWriter } from "./lib/ros2msg.mjs";

const [out, kind] = process.argv.slice(2);
const kinds = ["good", "trailing-bytes", "truncated", "bad-encapsulation", "nonzero-padding", "no-schema", "image-size", "unindexed"];
if (!out || !kinds.includes(kind)) {
  console.error(`usage: selftest-bad-mcap.mjs OUT ${kinds.join("|")}`);
  process.exit(2);
}

const fd = openSync(out, "w");
let pos = 0n;
const writable = {
  position: () => pos,
  write: async (b) => {
    writeSync(fd, b);
    pos += BigInt(b.byteLength);
  },
};
const writer = kind === "unindexed"
  ? new McapWriter({ writable, useChunks: false, useStatistics: false, useSummaryOffsets: false, useChunkIndex: false, useMessageIndex: false, useAttachmentIndex: false, useMetadataIndex: false })
  : new McapWriter({ writable, useChunks: true });
await writer.start({ profile: "ros2", library: "selftest-bad-mcap" });
const type = "tf2_msgs/msg/TFMessage";
const text = fullDefinition(type);
const schemaId = kind === "no-schema" ? 0 : await writer.registerSchema({ name: type, encoding: "ros2msg", data: new TextEncoder().encode(text) });
const channelId = await writer.registerChannel({ topic: "/tf", messageEncoding: "cdr", schemaId, metadata: new Map() });
const w = makeWriter(text);
for (let i = 0; i < 3; i++) {
  const msg = {
    transforms: [{
      header: { stamp: { sec: i, nanosec: 0 }, frame_id: "world" },
      child_frame_id: "stereo_left_optical",
      transform: { translation: { x: i, y: 0, z: 1 }, rotation: { x: 0, y: 0, z: 0, w: 1 } },
    }],
  };
  let data = w.writeMessage(msg);
  if (i === 1) {
    if (kind === "trailing-bytes") data = Uint8Array.from([...data, 0, 0, 0, 0, 0, 0, 0, 0]);
    else if (kind === "truncated") data = data.subarray(0, data.byteLength - 20);
    else if (kind === "bad-encapsulation") data = Uint8Array.from([0, 7, 0, 0, ...data.subarray(4)]);
    else if (kind === "nonzero-padding") data = Uint8Array.from([...data, 1, 2, 3]);
  }
  const t = BigInt(i) * 1_000_000_000n;
  await writer.addMessage({ channelId, sequence: 0, logTime: t, publishTime: t, data });
}
if (kind === "image-size") {
  const imageType = "sensor_msgs/msg/Image";
  const imageText = fullDefinition(imageType);
  const sid = await writer.registerSchema({ name: imageType, encoding: "ros2msg", data: new TextEncoder().encode(imageText) });
  const cid = await writer.registerChannel({ topic: "/image", messageEncoding: "cdr", schemaId: sid, metadata: new Map() });
  const data = makeWriter(imageText).writeMessage({
    header: { stamp: { sec: 0, nanosec: 0 }, frame_id: "c" },
    height: 4, width: 4, encoding: "mono8", is_bigendian: 0, step: 4, data: new Uint8Array(15),
  });
  await writer.addMessage({ channelId: cid, sequence: 0, logTime: 0n, publishTime: 0n, data });
}
await writer.end();
closeSync(fd);
