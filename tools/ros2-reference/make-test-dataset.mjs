#!/usr/bin/env node
// make-test-dataset.mjs OUT [--frames N] [--width W] [--height H] [--color]
//
// A small dynobs dataset for the self-test when no build/dynobs is at hand: left/ and right/
// PNGs (8-bit grey, or RGB with --color) of a moving pattern with some noise, times.txt at
// 20 Hz, calib.yaml (pinhole form) and poses.txt (a camera moving forward). Not a scene the
// pipeline can use: only the file formats matter here.

import { mkdirSync, writeFileSync, existsSync } from "node:fs";
import path from "node:path";
import { PNG } from "pngjs";

const args = process.argv.slice(2);
let out;
let frames = 8, width = 64, height = 48, color = false;
for (let i = 0; i < args.length; i++) {
  const a = args[i];
  if (a === "--frames") frames = Number(args[++i]);
  else if (a === "--width") width = Number(args[++i]);
  else if (a === "--height") height = Number(args[++i]);
  else if (a === "--color") color = true;
  else if (!a.startsWith("-") && out === undefined) out = a;
  else {
    console.error("usage: make-test-dataset.mjs OUT [--frames N] [--width W] [--height H] [--color]");
    process.exit(2);
  }
}
if (!out) {
  console.error("usage: make-test-dataset.mjs OUT [--frames N] [--width W] [--height H] [--color]");
  process.exit(2);
}
if (existsSync(path.join(out, "left"))) {
  console.error(`make-test-dataset: ${out}/left exists`);
  process.exit(1);
}
mkdirSync(path.join(out, "left"), { recursive: true });
mkdirSync(path.join(out, "right"), { recursive: true });

let seed = 12345;
const rand = () => ((seed = (seed * 1103515245 + 12345) >>> 0) >>> 24);

function image(frame, shift) {
  const png = new PNG({ width, height, colorType: color ? 2 : 0, inputColorType: 6, inputHasAlpha: true, bitDepth: 8 });
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const v = (((x + shift + 3 * frame) >> 2) ^ (y >> 2)) & 1 ? 200 : 40;
      const j = 4 * (y * width + x);
      const n = rand() & 15;
      png.data[j] = v + n;
      png.data[j + 1] = color ? (x * 4 + frame) & 255 : v + n;
      png.data[j + 2] = color ? (y * 5) & 255 : v + n;
      png.data[j + 3] = 255;
    }
  }
  return PNG.sync.write(png, { colorType: color ? 2 : 0, inputColorType: 6, inputHasAlpha: true, bitDepth: 8 });
}

const times = [];
const poses = ["# time tx ty tz qx qy qz qw"];
for (let i = 0; i < frames; i++) {
  const name = String(i).padStart(6, "0") + ".png";
  writeFileSync(path.join(out, "left", name), image(i, 0));
  writeFileSync(path.join(out, "right", name), image(i, 4));
  const t = (i * 0.05).toFixed(2);
  times.push(t);
  // forward-looking camera (z_cam = x_world, x_cam = -y_world), 1.2 m up, moving along x
  poses.push(`${t} ${(i * 0.03).toFixed(2)} 0 1.2 -0.5 0.5 -0.5 0.5`);
}
writeFileSync(path.join(out, "times.txt"), times.join("\n") + "\n");
writeFileSync(path.join(out, "poses.txt"), poses.join("\n") + "\n");
const fx = width * 0.8;
writeFileSync(
  path.join(out, "calib.yaml"),
  `# make-test-dataset.mjs\nfx: ${fx}\nfy: ${fx}\ncx: ${(width - 1) / 2}\ncy: ${(height - 1) / 2}\nbaseline_m: 0.12\nwidth: ${width}\nheight: ${height}\n`,
);
console.log(`make-test-dataset: ${frames} frames of ${width}x${height} ${color ? "RGB" : "grey"} in ${out}`);
