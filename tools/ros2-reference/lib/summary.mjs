// JSON-ready summaries of decoded messages: bigints as decimal strings, typed arrays and long
// arrays as {length, sum, sha256} (sum of the elements; sha256 of the elements' bytes, little
// endian, for typed arrays, of their JSON for other arrays).

import { createHash } from "node:crypto";

export const SHORT_ARRAY = 16;

export function sha256(bytes) {
  return createHash("sha256").update(bytes).digest("hex");
}

function typedArraySummary(a) {
  let sum = 0;
  if (a instanceof BigInt64Array || a instanceof BigUint64Array) {
    let s = 0n;
    for (const v of a) s += v;
    sum = s.toString();
  } else {
    for (let i = 0; i < a.length; i++) sum += a[i];
  }
  const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  return { length: a.length, sum, sha256: sha256(bytes) };
}

export function summarise(value) {
  if (typeof value === "bigint") return value.toString();
  if (value === null || typeof value !== "object") return value;
  if (ArrayBuffer.isView(value)) {
    if (value.length <= SHORT_ARRAY && !(value instanceof Uint8Array || value instanceof Int8Array)) {
      return Array.from(value, summarise);
    }
    if (value.length <= SHORT_ARRAY) return Array.from(value);
    return typedArraySummary(value);
  }
  if (Array.isArray(value)) {
    if (value.length <= SHORT_ARRAY) return value.map(summarise);
    const items = value.map(summarise);
    const numeric = items.every((v) => typeof v === "number");
    return {
      length: value.length,
      sum: numeric ? items.reduce((a, b) => a + b, 0) : null,
      sha256: sha256(Buffer.from(JSON.stringify(items))),
    };
  }
  const out = {};
  for (const [k, v] of Object.entries(value)) out[k] = summarise(v);
  return out;
}

// JSON.stringify that writes bigints as decimal strings.
export function toJson(value, indent = 2) {
  return JSON.stringify(value, (_k, v) => (typeof v === "bigint" ? v.toString() : v), indent);
}
