// Chunk compression for MCAP: decompression with the reference libraries compiled to
// WebAssembly (@foxglove/wasm-lz4: liblz4's frame decoder; @foxglove/wasm-zstd: libzstd), the
// ones @mcap/support uses; compression with libzstd (wasm-zstd) and, for lz4, lz4js (a
// JavaScript LZ4 frame encoder: wasm-lz4 only decodes). Everything is inside the npm packages:
// nothing is fetched at run time.

import lz4Decompress from "@foxglove/wasm-lz4";
import zstd from "@foxglove/wasm-zstd";
import lz4js from "lz4js";

let loaded = false;

export async function loadCompression() {
  if (loaded) return;
  await lz4Decompress.isLoaded;
  await zstd.isLoaded;
  loaded = true;
}

// For McapIndexedReader / McapStreamReader: {compression: (data, size) => Uint8Array}.
// Each checks that the output has exactly the size the chunk record declares.
export function decompressHandlers() {
  const exact = (name, fn) => (data, size) => {
    const n = Number(size);
    const out = fn(data, n);
    if (out.byteLength !== n) {
      throw new Error(`${name} chunk decompressed to ${out.byteLength} bytes, the chunk says ${n}`);
    }
    return out;
  };
  return {
    lz4: exact("lz4", (data, n) => lz4Decompress(data, n)),
    zstd: exact("zstd", (data, n) => zstd.decompress(data, n)),
  };
}

// For McapWriter's compressChunk option; undefined for uncompressed chunks.
export function compressChunk(kind, level = 3) {
  switch (kind) {
    case "none":
      return undefined;
    case "zstd":
      return (data) => ({ compression: "zstd", compressedData: zstd.compress(data, level) });
    case "lz4":
      return (data) => ({ compression: "lz4", compressedData: lz4js.compress(data) });
    default:
      throw new Error(`unknown compression '${kind}' (zstd, lz4 or none)`);
  }
}
