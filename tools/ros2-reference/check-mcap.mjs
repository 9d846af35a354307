#!/usr/bin/env node
// check-mcap.mjs FILE [--json OUT] [--strict] [--quiet] [--stream-only]
//
// Checks an MCAP file with @mcap/core, the reference implementation, and decodes every message:
//   1. McapIndexedReader: header, footer, summary section (its CRC), chunk indexes, message
//      indexes; every message read through the indexes with CRC validation.
//   2. McapStreamReader with validateCrcs: every record in file order, chunk CRCs, the data
//      section CRC, nothing after the closing magic.
//   3. Both passes must see the same messages per channel (log time and content), and the
//      Statistics record, if there is one, must count them.
//   4. Every message is decoded by its channel's schema: ros2msg schemas with cdr messages
//      (@foxglove/rosmsg parse, ros2: true; @foxglove/rosmsg2-serialization MessageReader), or
//      json messages. A cdr message must start with a CDR_LE/CDR_BE encapsulation header, and
//      may end at most 3 zero bytes (alignment padding) after its last field; re-encoding the
//      decoded message must give the same bytes (with --strict, padding or a re-encoding that
//      differs is an error; otherwise it is counted in the summary). An Image's data must have
//      step * height bytes.
// --stream-only leaves out 1 and 3, for files without a summary or index (rosbag2's
// "fastwrite" preset writes no chunks); by default an index is required.
// Prints a JSON summary (and writes it to OUT with --json): per topic the schema, the message
// count, the first and last log time and the first message, decoded, with long arrays
// summarised as {length, sum, sha256}. Exits 1, with "check-mcap: FILE: what" on stderr, on any
// failure; the JSON then has "ok": false and "errors".

import { readFileSync, writeFileSync } from "node:fs";
import { crc32 } from "@foxglove/crc";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadCompression, decompressHandlers } from "./lib/compression.mjs";
import { makeReader, makeWriter, ros2TimeNames } from "./lib/ros2msg.mjs";
import { sha256, summarise, toJson } from "./lib/summary.mjs";

function usage(msg) {
  if (msg) console.error(`check-mcap: ${msg}`);
  console.error("usage: check-mcap.mjs FILE [--json OUT] [--strict] [--quiet] [--stream-only]");
  process.exit(2);
}

const args = process.argv.slice(2);
let file;
let jsonOut;
let strict = false;
let quiet = false;
let streamOnly = false;
for (let i = 0; i < args.length; i++) {
  const a = args[i];
  if (a === "--json") {
    jsonOut = args[++i];
    if (jsonOut === undefined) usage("--json needs a file name");
  } else if (a === "--strict") strict = true;
  else if (a === "--quiet") quiet = true;
  else if (a === "--stream-only") streamOnly = true;
  else if (a === "-h" || a === "--help") usage();
  else if (a.startsWith("-")) usage(`unknown option ${a}`);
  else if (file === undefined) file = a;
  else usage(`unexpected argument ${a}`);
}
if (file === undefined) usage("no FILE");

class CheckError extends Error {}
const fail = (msg) => {
  throw new CheckError(msg);
};

const nsToS = (ns) => Number(ns) / 1e9;

async function indexedPass(bytes, handlers) {
  const readable = {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, size) => {
      const end = offset + size;
      if (end > BigInt(bytes.byteLength)) {
        fail(`indexed read of ${size} bytes at ${offset} runs past the end of the file`);
      }
      return bytes.subarray(Number(offset), Number(end));
    },
  };
  let reader;
  try {
    reader = await McapIndexedReader.Initialize({ readable, decompressHandlers: handlers });
  } catch (e) {
    fail(`indexed reader (summary, footer, indexes): ${e.message}`);
  }
  const perChannel = new Map();
  let previous = -1n;
  try {
    for await (const m of reader.readMessages({ validateCrcs: true })) {
      if (m.logTime < previous) fail(`indexed read not in log time order at channel ${m.channelId}`);
      previous = m.logTime;
      if (!perChannel.has(m.channelId)) perChannel.set(m.channelId, []);
      perChannel.get(m.channelId).push(`${m.logTime}:${m.publishTime}:${sha256(m.data)}`);
    }
  } catch (e) {
    if (e instanceof CheckError) throw e;
    fail(`reading messages through the index: ${e.message}`);
  }
  return { reader, perChannel };
}

function streamPass(bytes, handlers) {
  const stream = new McapStreamReader({ validateCrcs: true, decompressHandlers: handlers, includeChunks: true });
  stream.append(bytes);
  const records = {
    schemas: new Map(), channels: new Map(), messages: [], metadata: [], chunks: {}, attachments: 0,
    chunksWithCrc: 0, chunksWithoutCrc: 0,
  };
  let header;
  let statistics;
  let dataEnd;
  let dataEndOffset;
  for (;;) {
    let rec;
    try {
      rec = stream.nextRecord();
    } catch (e) {
      fail(`stream reader (CRCs on): ${e.message}`);
    }
    if (rec === undefined) break;
    switch (rec.type) {
      case "Header":
        header = rec;
        break;
      case "Schema": {
        const prev = records.schemas.get(rec.id);
        if (prev && (prev.name !== rec.name || prev.encoding !== rec.encoding || sha256(prev.data) !== sha256(rec.data))) {
          fail(`schema ${rec.id} is written twice with different content`);
        }
        records.schemas.set(rec.id, rec);
        break;
      }
      case "Channel": {
        const prev = records.channels.get(rec.id);
        if (prev && (prev.topic !== rec.topic || prev.schemaId !== rec.schemaId || prev.messageEncoding !== rec.messageEncoding)) {
          fail(`channel ${rec.id} is written twice with different content`);
        }
        records.channels.set(rec.id, rec);
        break;
      }
      case "Message":
        if (!records.channels.has(rec.channelId)) fail(`message on channel ${rec.channelId} before its Channel record`);
        records.messages.push(rec);
        break;
      case "Chunk":
        records.chunks[rec.compression || "none"] = (records.chunks[rec.compression || "none"] ?? 0) + 1;
        if (rec.uncompressedCrc !== 0) records.chunksWithCrc++;
        else records.chunksWithoutCrc++;
        break;
      case "Metadata":
        records.metadata.push({ name: rec.name, metadata: Object.fromEntries(rec.metadata) });
        break;
      case "Attachment":
        records.attachments++;
        break;
      case "Statistics":
        statistics = rec;
        break;
      case "DataEnd":
        dataEnd = rec;
        // opcode, uint64 length, uint32 crc: 13 bytes, just consumed
        dataEndOffset = bytes.byteLength - stream.bytesRemaining() - 13;
        break;
      default:
        break;
    }
  }
  if (!stream.done()) {
    fail(`the file ends inside a record or before the footer and closing magic (${stream.bytesRemaining()} bytes left unread)`);
  }
  if (stream.bytesRemaining() !== 0) fail(`${stream.bytesRemaining()} bytes after the closing magic`);
  if (header === undefined) fail("no Header record");
  if (dataEnd === undefined) fail("no DataEnd record");
  return { header, statistics, dataEnd, dataEndOffset, records };
}

function decodeAll(records, counts) {
  const readers = new Map();
  const topics = {};
  for (const [id, ch] of [...records.channels].sort((a, b) => a[0] - b[0])) {
    const schema = records.schemas.get(ch.schemaId);
    if (topics[ch.topic]) fail(`topic ${ch.topic} has two channels (${topics[ch.topic].channel_id} and ${id})`);
    topics[ch.topic] = {
      channel_id: id,
      schema_name: schema?.name ?? null,
      schema_encoding: schema?.encoding ?? null,
      message_encoding: ch.messageEncoding,
      channel_metadata: Object.fromEntries(ch.metadata),
      message_count: 0,
      first_log_time: null,
      last_log_time: null,
      first_log_time_s: null,
      last_log_time_s: null,
      padded_messages: 0,
      reencode_mismatches: 0,
      first_message: null,
    };
    let decode;
    const where = `channel ${id} (${ch.topic})`;
    if (ch.messageEncoding === "cdr") {
      if (ch.schemaId === 0 || schema === undefined) fail(`${where}: cdr messages without a schema`);
      if (schema.encoding !== "ros2msg") fail(`${where}: schema encoding '${schema.encoding}', not ros2msg`);
      const text = new TextDecoder("utf-8", { fatal: true }).decode(schema.data);
      let reader;
      let writer;
      try {
        reader = makeReader(text);
        writer = makeWriter(text);
      } catch (e) {
        fail(`${where}: schema ${schema.name} does not parse as ros2msg: ${e.message}`);
      }
      decode = (data, info) => {
        if (data.byteLength < 4) fail(`${info}: ${data.byteLength} bytes, too short for a CDR header`);
        if (data[0] !== 0 || (data[1] !== 0 && data[1] !== 1)) {
          fail(`${info}: CDR encapsulation ${data[0]},${data[1]} is neither CDR_BE (0,0) nor CDR_LE (0,1)`);
        }
        let msg;
        try {
          msg = reader.readMessage(data);
        } catch (e) {
          fail(`${info}: does not decode as ${schema.name}: ${e.message}`);
        }
        const size = writer.calculateByteSize(msg);
        const trailing = data.byteLength - size;
        if (trailing < 0) fail(`${info}: decoding read past the message (${size} > ${data.byteLength} bytes)`);
        if (trailing > 3) fail(`${info}: ${trailing} bytes after the last field of ${schema.name}`);
        if (trailing > 0) {
          if (data.subarray(size).some((b) => b !== 0)) fail(`${info}: ${trailing} non-zero bytes after the last field`);
          if (strict) fail(`${info}: ${trailing} padding bytes after the last field (--strict)`);
          topics[ch.topic].padded_messages++;
        }
        if (data[1] === 1) {
          const again = writer.writeMessage(msg);
          const same = again.byteLength === size && Buffer.compare(Buffer.from(again), Buffer.from(data.subarray(0, size))) === 0;
          if (!same) {
            if (strict) fail(`${info}: re-encoding the decoded message gives other bytes (--strict)`);
            topics[ch.topic].reencode_mismatches++;
          }
        }
        if (schema.name === "sensor_msgs/msg/Image" && msg.data.length !== msg.step * msg.height) {
          fail(`${info}: Image data has ${msg.data.length} bytes, step * height = ${msg.step * msg.height}`);
        }
        return ros2TimeNames(msg);
      };
    } else if (ch.messageEncoding === "json") {
      decode = (data, info) => {
        try {
          return JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(data));
        } catch (e) {
          fail(`${info}: not JSON: ${e.message}`);
        }
      };
    } else {
      fail(`${where}: message encoding '${ch.messageEncoding}' is not supported (cdr or json)`);
    }
    readers.set(id, decode);
  }
  let previous = -1n;
  let inOrder = true;
  for (const m of records.messages) {
    if (m.logTime < previous) inOrder = false;
    previous = m.logTime;
    const ch = records.channels.get(m.channelId);
    const t = topics[ch.topic];
    const info = `${ch.topic} message ${t.message_count} (log time ${m.logTime})`;
    const msg = readers.get(m.channelId)(m.data, info);
    if (t.message_count === 0) t.first_message = summarise(msg);
    t.message_count++;
    if (t.first_log_time === null || m.logTime < BigInt(t.first_log_time)) t.first_log_time = m.logTime.toString();
    if (t.last_log_time === null || m.logTime > BigInt(t.last_log_time)) t.last_log_time = m.logTime.toString();
  }
  for (const t of Object.values(topics)) {
    t.first_log_time_s = t.first_log_time === null ? null : nsToS(t.first_log_time);
    t.last_log_time_s = t.last_log_time === null ? null : nsToS(t.last_log_time);
    if (counts) counts.set(t.channel_id, t.message_count);
  }
  return { topics, inOrder };
}

async function main() {
  const summary = { file, ok: false };
  try {
    let bytes;
    try {
      bytes = new Uint8Array(readFileSync(file));
    } catch (e) {
      fail(`cannot read: ${e.message}`);
    }
    summary.bytes = bytes.byteLength;
    await loadCompression();
    const handlers = decompressHandlers();

    const indexed = streamOnly ? null : await indexedPass(bytes, handlers);
    const streamed = streamPass(bytes, handlers);
    const { header, statistics, records } = streamed;
    summary.profile = header.profile;
    summary.library = header.library;
    summary.chunks = records.chunks;
    summary.indexed = indexed && {
      chunk_indexes: indexed.reader.chunkIndexes.length,
      summary_offsets: indexed.reader.summaryOffsetsByOpcode.size,
      statistics: indexed.reader.statistics !== undefined,
    };
    // McapStreamReader does not check the data section CRC: it covers every byte before DataEnd
    if (indexed && Number(indexed.reader.dataEndOffset) !== streamed.dataEndOffset) {
      fail(`DataEnd at ${streamed.dataEndOffset} in the file, the footer's summary says ${indexed.reader.dataEndOffset}`);
    }
    const dataEndOffset = streamed.dataEndOffset;
    if (streamed.dataEnd.dataSectionCrc !== 0) {
      const crc = crc32(bytes.subarray(0, dataEndOffset));
      if (crc !== streamed.dataEnd.dataSectionCrc) {
        fail(`Incorrect data section CRC ${crc} (DataEnd says ${streamed.dataEnd.dataSectionCrc})`);
      }
    }
    summary.crcs = {
      data_section: streamed.dataEnd.dataSectionCrc !== 0,
      summary: indexed ? indexed.reader.footer.summaryCrc !== 0 : null,
      chunks_with_crc: records.chunksWithCrc,
      chunks_without_crc: records.chunksWithoutCrc,
    };
    summary.metadata = records.metadata;
    summary.attachments = records.attachments;

    // the two passes agree
    const streamedPerChannel = new Map();
    for (const m of records.messages) {
      if (!streamedPerChannel.has(m.channelId)) streamedPerChannel.set(m.channelId, []);
      streamedPerChannel.get(m.channelId).push(`${m.logTime}:${m.publishTime}:${sha256(m.data)}`);
    }
    for (const id of indexed ? new Set([...streamedPerChannel.keys(), ...indexed.perChannel.keys()]) : []) {
      const a = (streamedPerChannel.get(id) ?? []).slice().sort();
      const b = (indexed.perChannel.get(id) ?? []).slice().sort();
      if (a.length !== b.length && b.length === 0 && indexed.reader.chunkIndexes.length === 0) {
        fail(`no chunk index: channel ${id} has ${a.length} messages in the file, none can be read through the index (--stream-only checks a file without index)`);
      }
      if (a.length !== b.length) fail(`channel ${id}: ${a.length} messages in the file, ${b.length} through the index`);
      for (let i = 0; i < a.length; i++) {
        if (a[i] !== b[i]) fail(`channel ${id}: the messages read through the index differ from those in the file`);
      }
    }
    for (const [id, ch] of indexed ? indexed.reader.channelsById : []) {
      const s = records.channels.get(id);
      if (!s || s.topic !== ch.topic || s.schemaId !== ch.schemaId) fail(`summary channel ${id} (${ch.topic}) differs from the data section's`);
    }

    const counts = new Map();
    const decoded = decodeAll(records, counts);
    summary.topics = decoded.topics;
    summary.log_time_order = decoded.inOrder;
    summary.message_count = records.messages.length;
    if (records.messages.length > 0) {
      let lo = records.messages[0].logTime;
      let hi = lo;
      for (const m of records.messages) {
        if (m.logTime < lo) lo = m.logTime;
        if (m.logTime > hi) hi = m.logTime;
      }
      summary.start_time = lo.toString();
      summary.end_time = hi.toString();
    }

    if (statistics) {
      if (statistics.messageCount !== BigInt(records.messages.length)) {
        fail(`Statistics count ${statistics.messageCount} messages, the file has ${records.messages.length}`);
      }
      if (statistics.channelCount !== records.channels.size) fail(`Statistics count ${statistics.channelCount} channels, the file has ${records.channels.size}`);
      if (statistics.schemaCount !== records.schemas.size) fail(`Statistics count ${statistics.schemaCount} schemas, the file has ${records.schemas.size}`);
      for (const [id, n] of counts) {
        const s = statistics.channelMessageCounts.get(id) ?? 0n;
        if (s !== BigInt(n)) fail(`Statistics count ${s} messages on channel ${id}, the file has ${n}`);
      }
      if (records.messages.length > 0) {
        if (statistics.messageStartTime.toString() !== summary.start_time || statistics.messageEndTime.toString() !== summary.end_time) {
          fail(`Statistics time range ${statistics.messageStartTime}..${statistics.messageEndTime} is not the messages' ${summary.start_time}..${summary.end_time}`);
        }
      }
      summary.statistics = {
        message_count: statistics.messageCount.toString(),
        schema_count: statistics.schemaCount,
        channel_count: statistics.channelCount,
        chunk_count: statistics.chunkCount,
        metadata_count: statistics.metadataCount,
        attachment_count: statistics.attachmentCount,
      };
    } else {
      summary.statistics = null;
    }
    summary.ok = true;
  } catch (e) {
    summary.errors = [e instanceof CheckError ? e.message : `unexpected: ${e.stack ?? e}`];
    console.error(`check-mcap: ${file}: ${summary.errors[0]}`);
  }
  const text = toJson(summary);
  if (jsonOut) writeFileSync(jsonOut, text + "\n");
  if (!quiet) console.log(text);
  process.exit(summary.ok ? 0 : 1);
}

main();
