// Reads a dynobs dataset folder (docs/dataset-format.md): left/ and right/ PNGs paired by file
// name, times.txt, calib.yaml in the rectified pinhole form, poses.txt (TUM) if present.
// A reference implementation for the tests, independent of the C++ reader: it takes the files
// as the format describes them and refuses, naming the file, what it does not handle.

import { readFileSync, readdirSync, existsSync } from "node:fs";
import path from "node:path";
import { PNG } from "pngjs";

// Seconds as written in a text file -> integer nanoseconds, exactly for plain decimals.
export function secondsToNs(text, where) {
  const t = text.trim();
  const m = /^([+-]?)(\d+)(?:\.(\d*))?$/.exec(t);
  if (m) {
    const frac = (m[3] ?? "").padEnd(9, "0");
    let ns = BigInt(m[2]) * 1_000_000_000n + BigInt(frac.slice(0, 9) || "0");
    // round half up on the tenth digit
    if (frac.length > 9 && frac[9] >= "5") ns += 1n;
    return m[1] === "-" ? -ns : ns;
  }
  const v = Number(t);
  if (!Number.isFinite(v)) throw new Error(`${where}: '${text}' is not a time in seconds`);
  return BigInt(Math.round(v * 1e9));
}

function contentLines(file) {
  const out = [];
  readFileSync(file, "utf8").split(/\r?\n/).forEach((raw, i) => {
    const line = raw.replace(/#.*$/, "").trim();
    if (line) out.push({ line, number: i + 1 });
  });
  return out;
}

export function readTimes(dir) {
  const file = path.join(dir, "times.txt");
  const times = contentLines(file).map(({ line, number }) => {
    const fields = line.split(/\s+/);
    if (fields.length !== 1) throw new Error(`${file}:${number}: one time per line, got '${line}'`);
    return secondsToNs(fields[0], `${file}:${number}`);
  });
  for (let i = 1; i < times.length; i++) {
    if (times[i] <= times[i - 1]) throw new Error(`${file}: times must strictly increase (line of frame ${i})`);
  }
  return times;
}

// calib.yaml, pinhole form: flat "key: number" lines. T_body_camera (16 numbers) is allowed.
export function readCalib(dir) {
  const file = path.join(dir, "calib.yaml");
  const text = readFileSync(file, "utf8").replace(/#[^\n]*/g, "");
  const calib = {};
  const flat = text.replace(/\[[^\]]*\]/g, (list) => list.replace(/\s+/g, " "));
  for (const raw of flat.split(/\r?\n/)) {
    const line = raw.trim();
    if (!line) continue;
    const m = /^([A-Za-z_][A-Za-z0-9_]*)\s*:\s*(.*)$/.exec(line);
    if (!m) throw new Error(`${file}: cannot read line '${line}'`);
    const [, key, value] = m;
    if (value.startsWith("[")) {
      calib[key] = value.replace(/^\[|\]$/g, "").split(",").map((v) => Number(v.trim()));
    } else {
      calib[key] = Number(value);
    }
    if ([].concat(calib[key]).some((v) => !Number.isFinite(v))) {
      throw new Error(`${file}: field '${key}': not a number: '${value}'`);
    }
  }
  if ("K1" in calib || "R" in calib) {
    throw new Error(`${file}: an unrectified rig (K1, D1, ..., R, T); write-reference takes the rectified pinhole form only`);
  }
  for (const k of ["fx", "fy", "cx", "cy", "baseline_m"]) {
    if (!(k in calib)) throw new Error(`${file}: missing key '${k}'`);
  }
  for (const k of Object.keys(calib)) {
    if (!["fx", "fy", "cx", "cy", "baseline_m", "width", "height", "T_body_camera"].includes(k)) {
      throw new Error(`${file}: unknown key '${k}'`);
    }
  }
  if (calib.T_body_camera && calib.T_body_camera.length !== 16) {
    throw new Error(`${file}: field 'T_body_camera': 16 numbers, got ${calib.T_body_camera.length}`);
  }
  return calib;
}

export function readPoses(dir) {
  const file = path.join(dir, "poses.txt");
  if (!existsSync(file)) return null;
  return contentLines(file).map(({ line, number }) => {
    const f = line.split(/\s+/);
    if (f.length !== 8) throw new Error(`${file}:${number}: 8 fields (time tx ty tz qx qy qz qw), got ${f.length}`);
    const v = f.slice(1).map(Number);
    if (v.some((x) => !Number.isFinite(x))) throw new Error(`${file}:${number}: not a number`);
    const [tx, ty, tz, qx, qy, qz, qw] = v;
    const n = Math.hypot(qx, qy, qz, qw);
    if (!(n >= 0.9 && n <= 1.1)) throw new Error(`${file}:${number}: quaternion norm ${n}`);
    return {
      time: secondsToNs(f[0], `${file}:${number}`),
      t: [tx, ty, tz],
      q: [qx / n, qy / n, qz / n, qw / n],
    };
  });
}

export function listFrames(dir) {
  const names = (sub) =>
    readdirSync(path.join(dir, sub)).filter((n) => n.toLowerCase().endsWith(".png"));
  const left = names("left").sort((a, b) => Buffer.compare(Buffer.from(a), Buffer.from(b)));
  const right = new Set(names("right"));
  for (const n of left) {
    if (!right.has(n)) throw new Error(`${path.join(dir, "left", n)}: no right image of the same name`);
  }
  if (right.size !== left.length) throw new Error(`${dir}: right/ has images without a left partner`);
  return left.map((n) => ({ left: path.join(dir, "left", n), right: path.join(dir, "right", n) }));
}

// A PNG -> {width, height, encoding: "mono8" | "rgb8", step, data}. 16-bit PNGs come out as
// 8 bits (pngjs keeps the high byte), alpha is dropped.
export function readImage(file) {
  const bytes = readFileSync(file);
  let png;
  try {
    png = PNG.sync.read(bytes);
  } catch (e) {
    throw new Error(`${file}: not a readable PNG: ${e.message}`);
  }
  const { width, height, data } = png;
  const grey = png.colorType === 0 || png.colorType === 4;
  const channels = grey ? 1 : 3;
  const out = new Uint8Array(width * height * channels);
  for (let i = 0, j = 0; i < width * height; i++, j += 4) {
    if (grey) out[i] = data[j];
    else {
      out[3 * i] = data[j];
      out[3 * i + 1] = data[j + 1];
      out[3 * i + 2] = data[j + 2];
    }
  }
  return { width, height, encoding: grey ? "mono8" : "rgb8", step: width * channels, data: out, png: bytes };
}

// --- rigid transforms: {t: [x y z], q: [x y z w]} ---

function quatToMatrix([x, y, z, w]) {
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
    2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y),
  ];
}

function matrixToQuat(m) {
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
  const tr = m00 + m11 + m22;
  let x, y, z, w;
  if (tr > 0) {
    const s = Math.sqrt(tr + 1) * 2;
    w = s / 4; x = (m21 - m12) / s; y = (m02 - m20) / s; z = (m10 - m01) / s;
  } else if (m00 > m11 && m00 > m22) {
    const s = Math.sqrt(1 + m00 - m11 - m22) * 2;
    w = (m21 - m12) / s; x = s / 4; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = Math.sqrt(1 + m11 - m00 - m22) * 2;
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = s / 4; z = (m12 + m21) / s;
  } else {
    const s = Math.sqrt(1 + m22 - m00 - m11) * 2;
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = s / 4;
  }
  const n = Math.hypot(x, y, z, w);
  return [x / n, y / n, z / n, w / n];
}

function quatMul([ax, ay, az, aw], [bx, by, bz, bw]) {
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

// T_body_camera (16 numbers, row-major 4x4) -> {t, q}
export function rigidFrom4x4(m) {
  return { t: [m[3], m[7], m[11]], q: matrixToQuat([m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]) };
}

// a * b
export function compose(a, b) {
  const r = quatToMatrix(a.q);
  const [x, y, z] = b.t;
  return {
    t: [
      a.t[0] + r[0] * x + r[1] * y + r[2] * z,
      a.t[1] + r[3] * x + r[4] * y + r[5] * z,
      a.t[2] + r[6] * x + r[7] * y + r[8] * z,
    ],
    q: quatMul(a.q, b.q),
  };
}
