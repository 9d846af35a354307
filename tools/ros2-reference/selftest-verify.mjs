#!/usr/bin/env node
// selftest-verify.mjs SUMMARY.json DATASET_DIR [--compressed-images] [--frames N] [--compression C]
//
// Part of selftest.sh: checks a check-mcap.mjs summary of a write-reference.mjs recording
// against the dataset it came from. The first left and right image must have the PNG's pixels:
// the PNG is decoded here with node:zlib and the PNG filter rules, not with pngjs (which
// write-reference uses), and compared by sha256 with the decoded message's data. Also: the
// message counts, the first stamps, camera_info (K, P with the right camera's -fx*baseline),
// the first /tf (poses.txt's first line) and the compressed images' bytes (the PNG files).
// Prints one line per check; exits 1 if any fails.

import { readFileSync, readdirSync } from "node:fs";
import { inflateSync } from "node:zlib";
import { createHash } from "node:crypto";
import path from "node:path";

const args = process.argv.slice(2);
const [summaryFile, dir] = args.filter((a, i) => !a.startsWith("--") && args[i - 1] !== "--frames" && args[i - 1] !== "--compression");
const compression = args.includes("--compression") ? args[args.indexOf("--compression") + 1] : undefined;
const compressed = args.includes("--compressed-images");
const framesArg = args.includes("--frames") ? Number(args[args.indexOf("--frames") + 1]) : undefined;
if (!summaryFile || !dir) {
  console.error("usage: selftest-verify.mjs SUMMARY.json DATASET_DIR [--compressed-images] [--frames N]");
  process.exit(2);
}

let failed = 0;
const check = (what, ok, detail = "") => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}${detail ? `: ${detail}` : ""}`);
  if (!ok) failed++;
};
const sha = (b) => createHash("sha256").update(b).digest("hex");

// PNG -> {width, height, channels, pixels}: 8-bit, non-interlaced, grey/grey+alpha/RGB/RGBA
function decodePng(file) {
  const b = readFileSync(file);
  if (b.readUInt32BE(0) !== 0x89504e47) throw new Error(`${file}: not a PNG`);
  let off = 8;
  let ihdr;
  const idat = [];
  while (off < b.length) {
    const len = b.readUInt32BE(off);
    const type = b.toString("latin1", off + 4, off + 8);
    const data = b.subarray(off + 8, off + 8 + len);
    if (type === "IHDR") ihdr = { width: data.readUInt32BE(0), height: data.readUInt32BE(4), depth: data[8], colorType: data[9], interlace: data[12] };
    else if (type === "IDAT") idat.push(data);
    else if (type === "IEND") break;
    off += 12 + len;
  }
  const { width, height, depth, colorType, interlace } = ihdr;
  const inChannels = { 0: 1, 2: 3, 4: 2, 6: 4 }[colorType];
  if (depth !== 8 || interlace !== 0 || inChannels === undefined) throw new Error(`${file}: decoder here takes 8-bit non-interlaced grey/RGB(A) only`);
  const raw = inflateSync(Buffer.concat(idat));
  const bpp = inChannels;
  const stride = width * bpp;
  const img = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = img.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? img.subarray((y - 1) * stride, y * stride) : Buffer.alloc(stride);
    for (let x = 0; x < stride; x++) {
      const a = x >= bpp ? row[x - bpp] : 0;
      const c = x >= bpp ? up[x - bpp] : 0;
      const u = up[x];
      let p;
      switch (filter) {
        case 0: p = 0; break;
        case 1: p = a; break;
        case 2: p = u; break;
        case 3: p = (a + u) >> 1; break;
        case 4: {
          const pa = Math.abs(u - c), pb = Math.abs(a - c), pc = Math.abs(a + u - 2 * c);
          p = pa <= pb && pa <= pc ? a : pb <= pc ? u : c;
          break;
        }
        default: throw new Error(`${file}: PNG filter ${filter}`);
      }
      row[x] = (src[x] + p) & 255;
    }
  }
  const channels = inChannels >= 3 ? 3 : 1;
  const pixels = Buffer.alloc(width * height * channels);
  for (let i = 0; i < width * height; i++) {
    for (let k = 0; k < channels; k++) pixels[i * channels + k] = img[i * inChannels + k];
  }
  return { width, height, channels, pixels };
}

const lines = (f) => readFileSync(path.join(dir, f), "utf8").split(/\r?\n/).map((l) => l.replace(/#.*$/, "").trim()).filter(Boolean);
const summary = JSON.parse(readFileSync(summaryFile, "utf8"));
const calib = Object.fromEntries(lines("calib.yaml").map((l) => l.split(/:\s*/)).map(([k, v]) => [k, Number(v)]));
const times = lines("times.txt");
const poses = lines("poses.txt").map((l) => l.split(/\s+/).map(Number));
const frames = framesArg ?? times.length;
const firstPng = readdirSync(path.join(dir, "left")).filter((n) => n.toLowerCase().endsWith(".png"))
  .sort((a, b) => Buffer.compare(Buffer.from(a), Buffer.from(b)))[0];
const ns = (s) => String(Math.round(Number(s) * 1e9));

check("check-mcap ok", summary.ok === true, (summary.errors ?? []).join("; "));
check("profile ros2", summary.profile === "ros2", summary.profile);
if (compression) {
  const kinds = Object.keys(summary.chunks ?? {});
  check(`chunks all ${compression}`, kinds.length === 1 && kinds[0] === compression, JSON.stringify(summary.chunks));
}
check("CRCs: data section, summary, every chunk", summary.crcs?.data_section && summary.crcs?.summary && summary.crcs?.chunks_without_crc === 0);
const T = summary.topics ?? {};
const topicList = ["/stereo/left/image_rect", "/stereo/right/image_rect", "/stereo/left/camera_info", "/stereo/right/camera_info"];
if (compressed) topicList.push("/stereo/left/image_rect/compressed", "/stereo/right/image_rect/compressed");
for (const t of topicList) {
  check(`${t}: ${frames} messages`, T[t]?.message_count === frames, `${T[t]?.message_count}`);
  check(`${t}: first log time ${ns(times[0])}`, T[t]?.first_log_time === ns(times[0]), T[t]?.first_log_time);
  check(`${t}: last log time ${ns(times[frames - 1])}`, T[t]?.last_log_time === ns(times[frames - 1]), T[t]?.last_log_time);
  check(`${t}: no padding, re-encodes to the same bytes`, T[t]?.padded_messages === 0 && T[t]?.reencode_mismatches === 0);
}
check("/tf: schema tf2_msgs/msg/TFMessage", T["/tf"]?.schema_name === "tf2_msgs/msg/TFMessage");

for (const side of ["left", "right"]) {
  const png = decodePng(path.join(dir, side, firstPng));
  const m = T[`/stereo/${side}/image_rect`]?.first_message ?? {};
  check(`${side} image: schema sensor_msgs/msg/Image`, T[`/stereo/${side}/image_rect`]?.schema_name === "sensor_msgs/msg/Image");
  check(`${side} image: ${png.width}x${png.height}`, m.width === png.width && m.height === png.height, `${m.width}x${m.height}`);
  check(`${side} image: encoding ${png.channels === 1 ? "mono8" : "rgb8"}, step ${png.width * png.channels}`,
    m.encoding === (png.channels === 1 ? "mono8" : "rgb8") && m.step === png.width * png.channels, `${m.encoding} ${m.step}`);
  check(`${side} image: pixels are the PNG's (sha256)`, m.data?.sha256 === sha(png.pixels) && m.data?.length === png.pixels.length);
  check(`${side} image: stamp ${times[0]} s`, m.header?.stamp?.sec * 1e9 + m.header?.stamp?.nanosec === Number(ns(times[0])));
  if (compressed) {
    const c = T[`/stereo/${side}/image_rect/compressed`]?.first_message ?? {};
    check(`${side} compressed: the PNG file's bytes`, c.format === "png" && c.data?.sha256 === sha(readFileSync(path.join(dir, side, firstPng))));
  }
  const info = T[`/stereo/${side}/camera_info`]?.first_message ?? {};
  const tx = side === "left" ? 0 : -calib.fx * calib.baseline_m;
  const k = [calib.fx, 0, calib.cx, 0, calib.fy, calib.cy, 0, 0, 1];
  const p = [calib.fx, 0, calib.cx, tx, 0, calib.fy, calib.cy, 0, 0, 0, 1, 0];
  check(`${side} camera_info: plumb_bob, d = 0, K`, info.distortion_model === "plumb_bob" && JSON.stringify(info.d) === "[0,0,0,0,0]" && JSON.stringify(info.k) === JSON.stringify(k));
  check(`${side} camera_info: P (Tx ${tx})`, JSON.stringify(info.p) === JSON.stringify(p), JSON.stringify(info.p));
  check(`${side} camera_info: ${calib.width}x${calib.height}`, info.width === calib.width && info.height === calib.height);
}
const tf = T["/tf"]?.first_message?.transforms?.[0];
const [t0, x, y, z, qx, qy, qz, qw] = poses[0];
const qn = Math.hypot(qx, qy, qz, qw);
const near = (a, b) => Math.abs(a - b) < 1e-12;
check("/tf: world -> stereo_left_optical", tf?.header?.frame_id === "world" && tf?.child_frame_id === "stereo_left_optical");
check("/tf: first pose of poses.txt", tf && near(tf.transform.translation.x, x) && near(tf.transform.translation.y, y) && near(tf.transform.translation.z, z)
  && near(tf.transform.rotation.x, qx / qn) && near(tf.transform.rotation.y, qy / qn) && near(tf.transform.rotation.z, qz / qn) && near(tf.transform.rotation.w, qw / qn));
check("/tf: first stamp", tf?.header?.stamp?.sec * 1e9 + tf?.header?.stamp?.nanosec === Number(ns(t0)));

console.log(`selftest-verify: ${failed === 0 ? "all checks passed" : `${failed} checks failed`}`);
process.exit(failed === 0 ? 0 : 1);
