#!/usr/bin/env node
// write-reference.mjs DATASET_DIR OUT [--compression zstd|lz4|none] [--rosbag2-folder]
//                     [--compressed-images] [--chunk-size BYTES] [--time-offset SECONDS]
//                     [--max-frames N] [--ros-distro NAME] [--world-frame F] [--camera-frame F]
//                     [--right-camera-frame F]
//
// Writes a dynobs dataset as a ROS 2 MCAP recording with @mcap/core's McapWriter (profile
// "ros2", ros2msg schemas as rosbag2 stores them, CDR messages from
// @foxglove/rosmsg2-serialization's MessageWriter):
//   /stereo/left/image_rect, /stereo/right/image_rect     sensor_msgs/msg/Image (mono8, or rgb8
//                                                         for colour PNGs), from the PNGs
//   /stereo/left/image_rect/compressed, .../right/...     sensor_msgs/msg/CompressedImage, the
//                                                         PNG bytes (with --compressed-images)
//   /stereo/left/camera_info, /stereo/right/camera_info   sensor_msgs/msg/CameraInfo from
//                                                         calib.yaml: plumb_bob, zero distortion,
//                                                         R = I, the right P with Tx = -fx*baseline
//   /tf                                                   tf2_msgs/msg/TFMessage, one per line of
//                                                         poses.txt: world -> stereo_left_optical
// Image and camera_info stamps are the times of times.txt; /tf stamps the times of poses.txt.
// Log and publish time are the stamp (plus --time-offset), sequence 0, as rosbag2 writes them.
// With --rosbag2-folder, OUT is a rosbag2 folder: OUT/metadata.yaml (version 8, storage mcap)
// and OUT/<basename OUT>_0.mcap, as `ros2 bag record -s mcap -o OUT` makes it.
// Prints one line: the file written, the message count per topic.

import { mkdirSync, openSync, writeSync, closeSync, writeFileSync, existsSync, readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { McapWriter } from "@mcap/core";
import { loadCompression, compressChunk } from "./lib/compression.mjs";
import { fullDefinition, makeWriter } from "./lib/ros2msg.mjs";
import { readTimes, readCalib, readPoses, listFrames, readImage, secondsToNs, rigidFrom4x4, compose } from "./lib/dataset.mjs";

const HERE = path.dirname(fileURLToPath(import.meta.url));

function usage(msg) {
  if (msg) console.error(`write-reference: ${msg}`);
  console.error(
    "usage: write-reference.mjs DATASET_DIR OUT [--compression zstd|lz4|none] [--rosbag2-folder]\n" +
      "       [--compressed-images] [--chunk-size BYTES] [--time-offset SECONDS] [--max-frames N]\n" +
      "       [--ros-distro NAME] [--world-frame F] [--camera-frame F] [--right-camera-frame F]",
  );
  process.exit(2);
}

const opts = {
  compression: "zstd",
  rosbag2Folder: false,
  compressedImages: false,
  chunkSize: 1024 * 1024,
  timeOffset: 0n,
  maxFrames: Infinity,
  rosDistro: "jazzy",
  worldFrame: "world",
  cameraFrame: "stereo_left_optical",
  rightCameraFrame: "stereo_right_optical",
};
const positional = [];
{
  const args = process.argv.slice(2);
  const value = (i, name) => {
    if (args[i + 1] === undefined) usage(`${name} needs a value`);
    return args[i + 1];
  };
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    switch (a) {
      case "--compression": opts.compression = value(i++, a); break;
      case "--rosbag2-folder": opts.rosbag2Folder = true; break;
      case "--compressed-images": opts.compressedImages = true; break;
      case "--chunk-size": opts.chunkSize = Number(value(i++, a)); break;
      case "--time-offset": opts.timeOffset = secondsToNs(value(i++, a), a); break;
      case "--max-frames": opts.maxFrames = Number(value(i++, a)); break;
      case "--ros-distro": opts.rosDistro = value(i++, a); break;
      case "--world-frame": opts.worldFrame = value(i++, a); break;
      case "--camera-frame": opts.cameraFrame = value(i++, a); break;
      case "--right-camera-frame": opts.rightCameraFrame = value(i++, a); break;
      case "-h": case "--help": usage(); break;
      default:
        if (a.startsWith("-")) usage(`unknown option ${a}`);
        positional.push(a);
    }
  }
  if (positional.length !== 2) usage("need DATASET_DIR and OUT");
  if (!["zstd", "lz4", "none"].includes(opts.compression)) usage(`--compression ${opts.compression}: zstd, lz4 or none`);
  if (!(opts.chunkSize > 0)) usage("--chunk-size must be positive");
  if (!(opts.maxFrames > 0)) usage("--max-frames must be positive");
}
const [datasetDir, out] = positional;

// rosbag2's offered_qos_profiles of a publisher as `ros2 bag record` stores it (metadata
// version 8: policies as numbers; history 3 = unknown, as endpoint discovery reports it).
function qosYaml({ transientLocal = false } = {}) {
  const inf = "\n    sec: 9223372036\n    nsec: 854775807";
  return (
    "- history: 3\n  depth: 0\n  reliability: 1\n" +
    `  durability: ${transientLocal ? 1 : 2}\n` +
    `  deadline:${inf}\n  lifespan:${inf}\n  liveliness: 1\n` +
    `  liveliness_lease_duration:${inf}\n  avoid_ros_namespace_conventions: false`
  );
}

function mcapCoreVersion() {
  try {
    return JSON.parse(readFileSync(path.join(HERE, "node_modules/@mcap/core/package.json"), "utf8")).version;
  } catch {
    return "?";
  }
}

// IWritable over a file descriptor
class FileWritable {
  #fd;
  #pos = 0n;
  constructor(file) {
    this.#fd = openSync(file, "w");
  }
  position() {
    return this.#pos;
  }
  async write(buffer) {
    let off = 0;
    while (off < buffer.byteLength) off += writeSync(this.#fd, buffer, off, buffer.byteLength - off);
    this.#pos += BigInt(buffer.byteLength);
  }
  close() {
    closeSync(this.#fd);
  }
}

const stamp = (ns) => ({ sec: Number(ns / 1_000_000_000n), nanosec: Number(ns % 1_000_000_000n) });

async function main() {
  const times = readTimes(datasetDir);
  const calib = readCalib(datasetDir);
  const poses = readPoses(datasetDir);
  let frames = listFrames(datasetDir);
  if (frames.length !== times.length) {
    throw new Error(`${datasetDir}: ${frames.length} image pairs but ${times.length} times in times.txt`);
  }
  frames = frames.slice(0, Math.min(frames.length, opts.maxFrames));
  if (frames.length === 0) throw new Error(`${datasetDir}: no frames`);
  const lastFrameTime = times[frames.length - 1];

  let mcapFile = out;
  if (opts.rosbag2Folder) {
    if (existsSync(out)) throw new Error(`${out}: exists (rosbag2 refuses an existing output folder too)`);
    mkdirSync(out, { recursive: true });
    mcapFile = path.join(out, `${path.basename(path.resolve(out))}_0.mcap`);
  }

  await loadCompression();
  const writable = new FileWritable(mcapFile);
  const writer = new McapWriter({
    writable,
    useChunks: true,
    chunkSize: opts.chunkSize,
    compressChunk: compressChunk(opts.compression),
  });
  await writer.start({ profile: "ros2", library: `dynobs tools/ros2-reference (@mcap/core ${mcapCoreVersion()})` });

  const topics = new Map(); // topic -> {channelId, serialize, type, count, qos}
  const schemaIds = new Map();
  async function addTopic(topic, type, qos = qosYaml()) {
    const text = fullDefinition(type);
    if (!schemaIds.has(type)) {
      schemaIds.set(type, await writer.registerSchema({ name: type, encoding: "ros2msg", data: new TextEncoder().encode(text) }));
    }
    const channelId = await writer.registerChannel({
      topic,
      messageEncoding: "cdr",
      schemaId: schemaIds.get(type),
      metadata: new Map([["offered_qos_profiles", qos], ["topic_type_hash", ""]]),
    });
    const w = makeWriter(text);
    topics.set(topic, { channelId, type, qos, count: 0, serialize: (m) => w.writeMessage(m) });
  }

  const L = "/stereo/left", R = "/stereo/right";
  if (poses) await addTopic("/tf", "tf2_msgs/msg/TFMessage");
  await addTopic(`${L}/image_rect`, "sensor_msgs/msg/Image");
  await addTopic(`${R}/image_rect`, "sensor_msgs/msg/Image");
  if (opts.compressedImages) {
    await addTopic(`${L}/image_rect/compressed`, "sensor_msgs/msg/CompressedImage");
    await addTopic(`${R}/image_rect/compressed`, "sensor_msgs/msg/CompressedImage");
  }
  await addTopic(`${L}/camera_info`, "sensor_msgs/msg/CameraInfo");
  await addTopic(`${R}/camera_info`, "sensor_msgs/msg/CameraInfo");

  // the messages, in time order; at one time: /tf, images, compressed images, camera infos
  const events = [];
  if (poses) {
    const bodyCamera = calib.T_body_camera ? rigidFrom4x4(calib.T_body_camera) : null;
    for (const p of poses) {
      // the poses that the written frames use: up to the last frame's time (and one after it,
      // for interpolation)
      if (p.time > lastFrameTime && events.length > 0 && events[events.length - 1].time > lastFrameTime) break;
      const pose = bodyCamera ? compose({ t: p.t, q: p.q }, bodyCamera) : { t: p.t, q: p.q };
      events.push({ time: p.time, rank: 0, kind: "tf", pose });
    }
  }
  frames.forEach((f, i) => events.push({ time: times[i], rank: 1, kind: "frame", frame: f }));
  events.sort((a, b) => (a.time < b.time ? -1 : a.time > b.time ? 1 : a.rank - b.rank));

  let size = null;
  const put = async (topic, ns, msg) => {
    const t = topics.get(topic);
    const logTime = ns + opts.timeOffset;
    if (logTime < 0n) throw new Error(`time ${ns} ns + offset is negative: MCAP times are unsigned`);
    await writer.addMessage({ channelId: t.channelId, sequence: 0, logTime, publishTime: logTime, data: t.serialize(msg) });
    t.count++;
  };
  for (const ev of events) {
    const ns = ev.time + opts.timeOffset;
    if (ev.kind === "tf") {
      const [x, y, z] = ev.pose.t;
      const [qx, qy, qz, qw] = ev.pose.q;
      await put("/tf", ev.time, {
        transforms: [{
          header: { stamp: stamp(ns), frame_id: opts.worldFrame },
          child_frame_id: opts.cameraFrame,
          transform: { translation: { x, y, z }, rotation: { x: qx, y: qy, z: qz, w: qw } },
        }],
      });
      continue;
    }
    const left = readImage(ev.frame.left);
    const right = readImage(ev.frame.right);
    if (left.width !== right.width || left.height !== right.height || left.encoding !== right.encoding) {
      throw new Error(`${ev.frame.right}: not the size and kind of ${ev.frame.left}`);
    }
    if (size === null) {
      size = { width: left.width, height: left.height };
      if ((calib.width !== undefined && calib.width !== size.width) || (calib.height !== undefined && calib.height !== size.height)) {
        throw new Error(`${ev.frame.left}: ${size.width}x${size.height}, calib.yaml says ${calib.width}x${calib.height}`);
      }
    } else if (left.width !== size.width || left.height !== size.height) {
      throw new Error(`${ev.frame.left}: ${left.width}x${left.height}, the first frame is ${size.width}x${size.height}`);
    }
    for (const [side, img, frameId] of [[L, left, opts.cameraFrame], [R, right, opts.rightCameraFrame]]) {
      await put(`${side}/image_rect`, ev.time, {
        header: { stamp: stamp(ns), frame_id: frameId },
        height: img.height, width: img.width, encoding: img.encoding, is_bigendian: 0, step: img.step, data: img.data,
      });
    }
    if (opts.compressedImages) {
      for (const [side, img, frameId] of [[L, left, opts.cameraFrame], [R, right, opts.rightCameraFrame]]) {
        await put(`${side}/image_rect/compressed`, ev.time, {
          header: { stamp: stamp(ns), frame_id: frameId }, format: "png", data: new Uint8Array(img.png),
        });
      }
    }
    for (const [side, frameId, tx] of [[L, opts.cameraFrame, 0], [R, opts.rightCameraFrame, -calib.fx * calib.baseline_m]]) {
      await put(`${side}/camera_info`, ev.time, {
        header: { stamp: stamp(ns), frame_id: frameId },
        height: size.height, width: size.width,
        distortion_model: "plumb_bob",
        d: [0, 0, 0, 0, 0],
        k: [calib.fx, 0, calib.cx, 0, calib.fy, calib.cy, 0, 0, 1],
        r: [1, 0, 0, 0, 1, 0, 0, 0, 1],
        p: [calib.fx, 0, calib.cx, tx, 0, calib.fy, calib.cy, 0, 0, 0, 1, 0],
        binning_x: 0, binning_y: 0,
        roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
      });
    }
  }
  await writer.addMetadata({ name: "rosbag2", metadata: new Map([["ROS_DISTRO", opts.rosDistro]]) });
  await writer.end();
  writable.close();

  const stats = writer.statistics;
  if (opts.rosbag2Folder) {
    const start = stats.messageStartTime;
    const duration = stats.messageEndTime - stats.messageStartTime;
    const rel = path.basename(mcapFile);
    const q = (s) => JSON.stringify(s); // a YAML double-quoted scalar
    let y = "rosbag2_bagfile_information:\n";
    y += "  version: 8\n  storage_identifier: mcap\n";
    y += `  duration:\n    nanoseconds: ${duration}\n`;
    y += `  starting_time:\n    nanoseconds_since_epoch: ${start}\n`;
    y += `  message_count: ${stats.messageCount}\n`;
    y += "  topics_with_message_count:\n";
    for (const [name, t] of topics) {
      y += `    - topic_metadata:\n        name: ${name}\n        type: ${t.type}\n`;
      y += "        serialization_format: cdr\n";
      y += `        offered_qos_profiles: ${q(t.qos)}\n`;
      y += `        type_description_hash: ""\n`;
      y += `      message_count: ${t.count}\n`;
    }
    y += `  compression_format: ""\n  compression_mode: ""\n`;
    y += `  relative_file_paths:\n    - ${rel}\n`;
    y += `  files:\n    - path: ${rel}\n      starting_time:\n        nanoseconds_since_epoch: ${start}\n`;
    y += `      duration:\n        nanoseconds: ${duration}\n      message_count: ${stats.messageCount}\n`;
    y += "  custom_data: ~\n";
    y += `  ros_distro: ${opts.rosDistro}\n`;
    writeFileSync(path.join(out, "metadata.yaml"), y);
  }
  const counts = [...topics].map(([name, t]) => `${name} ${t.count}`).join(", ");
  console.log(`write-reference: ${mcapFile}: ${stats.messageCount} messages (${counts}), chunks ${opts.compression}`);
}

main().catch((e) => {
  console.error(`write-reference: ${e.message}`);
  process.exit(1);
});
