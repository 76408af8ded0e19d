// Read an MCAP file with the TypeScript reference reader (@mcap/core) and print what it holds
// as JSON: the indexed reader's messages (topic, log time, data) and counts, the streaming
// reader's counts, the statistics, schemas and metadata. Both readers validate CRCs.
// Usage: node read_mcap.js FILE
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const fzstd = require("fzstd");
const lz4 = require("lz4js");

const decompressHandlers = {
  zstd: (buffer, size) => fzstd.decompress(buffer, new Uint8Array(Number(size))),
  lz4: (buffer) => Uint8Array.from(lz4.decompress(buffer)),
};

async function main(path) {
  const bytes = new Uint8Array(fs.readFileSync(path));
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const decoder = new TextDecoder();
  const messages = [];
  const counts = {};
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const topic = reader.channelsById.get(m.channelId).topic;
    counts[topic] = (counts[topic] || 0) + 1;
    messages.push([topic, m.logTime.toString(), decoder.decode(m.data)]);
  }
  const metadata = [];
  for await (const m of reader.readMetadata()) {
    metadata.push({ name: m.name, metadata: Object.fromEntries(m.metadata) });
  }
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const streamCounts = {};
  const topics = new Map();
  let record;
  while ((record = stream.nextRecord())) {
    if (record.type === "Channel") topics.set(record.id, record.topic);
    if (record.type === "Message") {
      const topic = topics.get(record.channelId);
      streamCounts[topic] = (streamCounts[topic] || 0) + 1;
    }
  }
  const stats = reader.statistics;
  console.log(JSON.stringify({
    profile: reader.header.profile,
    messageCount: stats ? stats.messageCount.toString() : null,
    chunkCount: reader.chunkIndexes.length,
    schemas: [...reader.schemasById.values()].map((s) => [s.name, s.encoding]),
    counts, streamCounts, streamDone: stream.done(), metadata, messages,
  }));
}

main(process.argv[2]).catch((error) => {
  console.error(error && error.stack ? error.stack : String(error));
  process.exit(1);
});
