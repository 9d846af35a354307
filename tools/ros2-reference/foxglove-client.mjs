#!/usr/bin/env node
// foxglove-client.mjs URL --topic T [--count N] [--timeout S] [--full]
//
// Connects to a Foxglove WebSocket server (subprotocol foxglove.websocket.v1) with
// @foxglove/ws-protocol's FoxgloveClient over `ws`, prints the serverInfo and the advertised
// channels, subscribes to topic T, decodes N messages (default 1) by the channel's schema
// (encoding cdr with a ros2msg schema, or json) and prints them: one JSON object a line,
//   {"type":"serverInfo", ...the serverInfo message}
//   {"type":"channels","channels":[{id, topic, encoding, schemaName, schemaEncoding}, ...]}
//   {"type":"message","topic":T,"index":i,"timestamp":"ns","bytes":n,"message":{...}}
// (long arrays summarised as {length, sum, sha256}; with --full, byte arrays in full as
// base64). Exits 0 after N messages; 1 on a timeout (default 10 s, from connecting to the Nth
// message), a connection or protocol error, a server status message of level error, a topic
// that is not advertised within the timeout, or a message that does not decode.

import WebSocket from "ws";
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: no named exports
const { FoxgloveClient } = wsProtocol;
import { makeReader, ros2TimeNames } from "./lib/ros2msg.mjs";
import { summarise } from "./lib/summary.mjs";

function usage(msg) {
  if (msg) console.error(`foxglove-client: ${msg}`);
  console.error("usage: foxglove-client.mjs URL --topic T [--count N] [--timeout S] [--full]");
  process.exit(2);
}

let url;
let topic;
let count = 1;
let timeoutS = 10;
let full = false;
{
  const args = process.argv.slice(2);
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    const value = () => {
      if (args[i + 1] === undefined) usage(`${a} needs a value`);
      return args[++i];
    };
    if (a === "--topic") topic = value();
    else if (a === "--count") count = Number(value());
    else if (a === "--timeout") timeoutS = Number(value());
    else if (a === "--full") full = true;
    else if (a === "-h" || a === "--help") usage();
    else if (a.startsWith("-")) usage(`unknown option ${a}`);
    else if (url === undefined) url = a;
    else usage(`unexpected argument ${a}`);
  }
  if (!url) usage("no URL");
  if (!topic) usage("no --topic");
  if (!(Number.isInteger(count) && count > 0)) usage("--count must be a positive integer");
  if (!(timeoutS > 0)) usage("--timeout must be positive");
}

const line = (obj) =>
  process.stdout.write(
    JSON.stringify(obj, (_k, v) => {
      if (typeof v === "bigint") return v.toString();
      return v;
    }) + "\n",
  );

function expand(value) {
  // --full: byte arrays as base64, other typed arrays as plain arrays
  if (typeof value === "bigint") return value.toString();
  if (value === null || typeof value !== "object") return value;
  if (value instanceof Uint8Array) return { base64: Buffer.from(value).toString("base64") };
  if (ArrayBuffer.isView(value)) return Array.from(value, expand);
  if (Array.isArray(value)) return value.map(expand);
  return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, expand(v)]));
}

let finished = false;
let client;
function finish(code, msg) {
  if (finished) return;
  finished = true;
  if (msg) console.error(`foxglove-client: ${url}: ${msg}`);
  try {
    client?.close();
  } catch {
    // closing a socket that never opened
  }
  // let stdout drain, then leave even if the socket lingers
  process.stdout.write("", () => process.exit(code));
  setTimeout(() => process.exit(code), 1000).unref();
}

const advertised = new Set();
const timer = setTimeout(() => {
  if (subscription === undefined) {
    finish(1, `timeout after ${timeoutS} s: ${topic} not advertised (advertised: ${[...advertised].join(", ") || "none"})`);
  } else {
    finish(1, `timeout after ${timeoutS} s (${received} of ${count} messages on ${topic})`);
  }
}, timeoutS * 1000);

let received = 0;
let subscription;
let decode;
const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
ws.on("upgrade", (res) => {
  const proto = res.headers["sec-websocket-protocol"];
  if (proto !== FoxgloveClient.SUPPORTED_SUBPROTOCOL) {
    finish(1, `server chose subprotocol '${proto ?? ""}', not ${FoxgloveClient.SUPPORTED_SUBPROTOCOL}`);
  }
});
ws.on("unexpected-response", (_req, res) => finish(1, `HTTP ${res.statusCode} instead of a WebSocket upgrade`));
client = new FoxgloveClient({ ws });

client.on("error", (e) => finish(1, `error: ${e?.message ?? e}`));
client.on("close", (e) => {
  if (!finished) finish(1, `connection closed (code ${e?.code ?? "?"}${e?.reason ? `, ${e.reason}` : ""}) after ${received} of ${count} messages`);
});
client.on("serverInfo", (info) => line({ type: "serverInfo", ...info }));
client.on("status", (s) => {
  console.error(`foxglove-client: server status (level ${s.level}): ${s.message}`);
  if (s.level >= 2) finish(1, `server error status: ${s.message}`);
});
client.on("advertise", (channels) => {
  line({
    type: "channels",
    channels: channels.map((c) => ({ id: c.id, topic: c.topic, encoding: c.encoding, schemaName: c.schemaName, schemaEncoding: c.schemaEncoding ?? null })),
  });
  for (const c of channels) advertised.add(c.topic);
  if (subscription !== undefined) return;
  const ch = channels.find((c) => c.topic === topic);
  if (!ch) return;
  try {
    if (ch.encoding === "cdr") {
      if (ch.schemaEncoding !== undefined && ch.schemaEncoding !== "ros2msg") {
        throw new Error(`schema encoding '${ch.schemaEncoding}' for cdr, not ros2msg`);
      }
      const reader = makeReader(ch.schema);
      decode = (bytes) => ros2TimeNames(reader.readMessage(bytes));
    } else if (ch.encoding === "json") {
      const td = new TextDecoder("utf-8", { fatal: true });
      decode = (bytes) => JSON.parse(td.decode(bytes));
    } else {
      throw new Error(`message encoding '${ch.encoding}' is not supported (cdr or json)`);
    }
  } catch (e) {
    finish(1, `${topic}: ${e.message}`);
    return;
  }
  subscription = { id: client.subscribe(ch.id), channel: ch };
});
client.on("message", (event) => {
  if (!subscription || event.subscriptionId !== subscription.id || finished) return;
  const bytes = new Uint8Array(event.data.buffer, event.data.byteOffset, event.data.byteLength);
  let msg;
  try {
    msg = decode(bytes);
  } catch (e) {
    finish(1, `${topic} message ${received}: does not decode as ${subscription.channel.schemaName}: ${e.message}`);
    return;
  }
  line({ type: "message", topic, index: received, timestamp: event.timestamp, bytes: bytes.byteLength, message: full ? expand(msg) : summarise(msg) });
  received++;
  if (received >= count) {
    clearTimeout(timer);
    finish(0);
  }
});
