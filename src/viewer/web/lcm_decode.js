// Decoders for the LCM messages the page takes as raw bytes (as_bytes): lidar_t and particles_t,
// and the map tile frames of botlab_viewer (src/viewer/map_tiles.hpp). LCM encodes big-endian
// and starts each message with its 8-byte fingerprint; nested structs carry none.
"use strict";

const LcmDecode = (() => {
  function fingerprintHex(view) {
    let s = "";
    for (let i = 0; i < 8; ++i) s += view.getUint8(i).toString(16).padStart(2, "0");
    return s;
  }
  const FP_LIDAR = "89dc5b879a5056cf";
  const FP_PARTICLES = "e2a767ec6d2ab420";

  function lidar(buffer) {
    const v = new DataView(buffer);
    if (buffer.byteLength < 20 || fingerprintHex(v) !== FP_LIDAR) return null;
    let o = 8;
    const utime = Number(v.getBigInt64(o)); o += 8;
    const n = v.getInt32(o); o += 4;
    if (n < 0 || buffer.byteLength < o + n * 20) return null;
    const ranges = new Float32Array(n), thetas = new Float32Array(n);
    for (let i = 0; i < n; ++i) ranges[i] = v.getFloat32(o + 4 * i);
    o += 4 * n;
    for (let i = 0; i < n; ++i) thetas[i] = v.getFloat32(o + 4 * i);
    return { utime, ranges, thetas };
  }

  function particles(buffer) {
    const v = new DataView(buffer);
    if (buffer.byteLength < 20 || fingerprintHex(v) !== FP_PARTICLES) return null;
    let o = 8;
    const utime = Number(v.getBigInt64(o)); o += 8;
    const n = v.getInt32(o); o += 4;
    const size = 20 + 20 + 8;
    if (n < 0 || buffer.byteLength < o + n * size) return null;
    const x = new Float32Array(n), y = new Float32Array(n), theta = new Float32Array(n), weight = new Float64Array(n);
    for (let i = 0; i < n; ++i, o += size) {
      x[i] = v.getFloat32(o + 8);
      y[i] = v.getFloat32(o + 12);
      theta[i] = v.getFloat32(o + 16);
      weight[i] = v.getFloat64(o + 40);
    }
    return { utime, n, x, y, theta, weight };
  }

  // Tile frame: little-endian header, then a zlib stream (DecompressionStream "deflate").
  const TILE_MAGIC = 0x31544D42;
  async function tileFrame(buffer) {
    const v = new DataView(buffer);
    if (buffer.byteLength < 52 || v.getUint32(0, true) !== TILE_MAGIC) return null;
    const f = {
      sequence: v.getUint32(4, true),
      keyframe: (v.getUint32(8, true) & 1) !== 0,
      width: v.getInt32(12, true),
      height: v.getInt32(16, true),
      originX: v.getFloat32(20, true),
      originY: v.getFloat32(24, true),
      metersPerCell: v.getFloat32(28, true),
      tileSize: v.getUint32(32, true),
      numTiles: v.getUint32(36, true),
      utime: v.getFloat64(40, true),
      tiles: [],
    };
    const zbytes = v.getUint32(48, true);
    if (buffer.byteLength !== 52 + zbytes || f.width <= 0 || f.height <= 0 || f.tileSize <= 0) return null;
    const stream = new Blob([new Uint8Array(buffer, 52, zbytes)]).stream().pipeThrough(new DecompressionStream("deflate"));
    const raw = new Uint8Array(await new Response(stream).arrayBuffer());
    const rv = new DataView(raw.buffer);
    let o = 0;
    for (let i = 0; i < f.numTiles; ++i) {
      if (o + 4 > raw.length) return null;
      const tx = rv.getUint16(o, true), ty = rv.getUint16(o + 2, true);
      o += 4;
      const w = Math.min(f.tileSize, f.width - tx * f.tileSize), h = Math.min(f.tileSize, f.height - ty * f.tileSize);
      if (w <= 0 || h <= 0 || o + w * h > raw.length) return null;
      f.tiles.push({ tx, ty, w, h, cells: new Int8Array(raw.buffer, o, w * h) });
      o += w * h;
    }
    return f;
  }

  return { lidar, particles, tileFrame };
})();
