#!/usr/bin/env node
// serve-mcap.mjs FILE [--port P] [--host H] [--rate HZ]
//
// A Foxglove WebSocket server (@foxglove/ws-protocol's FoxgloveServer on `ws`) that advertises
// every channel of an MCAP file (cdr with the ros2msg schema, or json) and, to each
// subscription, sends that channel's messages in file order at HZ messages a second (default
// 50), from the start again after the last. The self-test runs foxglove-client.mjs against it;
// it is also a stand-in server for trying a client. Prints "serve-mcap: listening on ws://H:P"
// once it listens (port 0: a free port, the line says which).

import { readFileSync } from "node:fs";
import { WebSocketServer } from "ws";
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: no named exports
const { FoxgloveServer } = wsProtocol;
import { McapStreamReader } from "@mcap/core";
import { loadCompression, decompressHandlers } from "./lib/compression.mjs";

function usage(msg) {
  if (msg) console.error(`serve-mcap: ${msg}`);
  console.error("usage: serve-mcap.mjs FILE [--port P] [--host H] [--rate HZ]");
  process.exit(2);
}

let file;
let port = 8765;
let host = "127.0.0.1";
let rate = 50;
{
  const args = process.argv.slice(2);
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    const value = () => {
      if (args[i + 1] === undefined) usage(`${a} needs a value`);
      return args[++i];
    };
    if (a === "--port") port = Number(value());
    else if (a === "--host") host = value();
    else if (a === "--rate") rate = Number(value());
    else if (a.startsWith("-")) usage(`unknown option ${a}`);
    else if (file === undefined) file = a;
    else usage(`unexpected argument ${a}`);
  }
  if (!file) usage("no FILE");
  if (!(rate > 0)) usage("--rate must be positive");
}

await loadCompression();
const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers: decompressHandlers() });
stream.append(new Uint8Array(readFileSync(file)));
const schemas = new Map();
const channels = new Map();
const messages = new Map(); // channel id -> [{logTime, data}]
for (let rec; (rec = stream.nextRecord()) !== undefined; ) {
  if (rec.type === "Schema") schemas.set(rec.id, rec);
  else if (rec.type === "Channel") channels.set(rec.id, rec);
  else if (rec.type === "Message") {
    if (!messages.has(rec.channelId)) messages.set(rec.channelId, []);
    messages.get(rec.channelId).push({ logTime: rec.logTime, data: rec.data });
  }
}

const server = new FoxgloveServer({ name: `serve-mcap ${file}`, supportedEncodings: ["cdr", "json"] });
const byServerId = new Map(); // server channel id -> mcap channel id
const td = new TextDecoder();
for (const [id, ch] of channels) {
  const schema = schemas.get(ch.schemaId);
  const serverId = server.addChannel({
    topic: ch.topic,
    encoding: ch.messageEncoding,
    schemaName: schema?.name ?? "",
    schema: schema ? td.decode(schema.data) : "",
    schemaEncoding: schema?.encoding,
  });
  byServerId.set(serverId, id);
}

const timers = new Map(); // server channel id -> interval
server.on("subscribe", (chanId) => {
  if (timers.has(chanId)) return;
  const list = messages.get(byServerId.get(chanId)) ?? [];
  if (list.length === 0) return;
  let i = 0;
  timers.set(
    chanId,
    setInterval(() => {
      const m = list[i++ % list.length];
      server.sendMessage(chanId, m.logTime, m.data);
    }, 1000 / rate),
  );
});
server.on("unsubscribe", (chanId) => {
  clearInterval(timers.get(chanId));
  timers.delete(chanId);
});
server.on("error", (e) => console.error(`serve-mcap: ${e.message}`));

const wss = new WebSocketServer({ host, port, handleProtocols: (protocols) => server.handleProtocols(protocols) });
wss.on("listening", () => {
  const a = wss.address();
  console.log(`serve-mcap: listening on ws://${a.address}:${a.port}`);
});
wss.on("connection", (conn, req) => server.handleConnection(conn, `${req.socket.remoteAddress}:${req.socket.remotePort}`));
const stop = () => {
  for (const t of timers.values()) clearInterval(t);
  wss.close();
  process.exit(0);
};
process.on("SIGTERM", stop);
process.on("SIGINT", stop);
