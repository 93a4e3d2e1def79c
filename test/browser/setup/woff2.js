// The characters a WOFF2 font file maps to glyphs, read from the file itself (its cmap
// table), so that a test can check a shipped subset without trusting the script that made
// it. Formats: WOFF2 (W3C, 2018) for the container, OpenType cmap subtables 4 and 12.
import { brotliDecompressSync } from 'node:zlib';

const GLYF = 10; // indices into WOFF2's table of known tags
const LOCA = 11;
const CMAP = 0;

/** Reads WOFF2's UIntBase128 at `at`; returns [value, next offset]. */
function base128(bytes, at) {
  let value = 0;
  for (let i = 0; i < 5; i++) {
    const b = bytes[at + i];
    value = value * 128 + (b & 0x7f);
    if (!(b & 0x80)) return [value, at + i + 1];
  }
  throw new Error(`woff2: UIntBase128 at byte ${at} is longer than 5 bytes`);
}

/** The decompressed bytes of the cmap table of a (single-font) WOFF2 file. */
function cmapTable(file, name) {
  const view = new DataView(file.buffer, file.byteOffset, file.byteLength);
  if (view.getUint32(0) !== 0x774f4632) throw new Error(`${name}: not a WOFF2 file (no 'wOF2' signature)`);
  if (view.getUint32(4) === 0x74746366) throw new Error(`${name}: font collections are not read here`);
  const numTables = view.getUint16(12);
  const compressedSize = view.getUint32(20);
  let at = 48;
  let offset = 0; // in the decompressed stream, where tables follow each other unpadded
  let found = null;
  for (let t = 0; t < numTables; t++) {
    const flags = file[at++];
    const tag = flags & 0x3f;
    if (tag === 63) at += 4; // an explicit tag we do not need
    const version = flags >> 6;
    let length;
    [length, at] = base128(file, at);
    // glyf and loca are transformed at version 0, every other table at a non-zero version.
    const transformed = tag === GLYF || tag === LOCA ? version === 0 : version !== 0;
    if (transformed) [length, at] = base128(file, at);
    if (tag === CMAP) found = { offset, length };
    offset += length;
  }
  if (!found) throw new Error(`${name}: no cmap table`);
  const stream = brotliDecompressSync(file.subarray(at, at + compressedSize));
  return stream.subarray(found.offset, found.offset + found.length);
}

/**
 * The set of code points that `file` (the bytes of a WOFF2 font) maps to a glyph other
 * than .notdef.
 * @param {Uint8Array} file
 * @param {string} [name]  for error messages
 * @returns {Set<number>}
 */
export function woff2CodePoints(file, name = 'font') {
  const cmap = cmapTable(file, name);
  const v = new DataView(cmap.buffer, cmap.byteOffset, cmap.byteLength);
  const subtables = [];
  for (let i = 0; i < v.getUint16(2); i++) {
    const offset = v.getUint32(4 + 8 * i + 4);
    subtables.push({ platform: v.getUint16(4 + 8 * i), encoding: v.getUint16(4 + 8 * i + 2), offset, format: v.getUint16(offset) });
  }
  const points = new Set();
  // The fullest Unicode subtable: format 12 (all planes) if there is one, else format 4.
  const full = subtables.find((s) => s.format === 12 && (s.platform === 3 || s.platform === 0));
  const bmp = subtables.find((s) => s.format === 4 && (s.platform === 3 || s.platform === 0));
  if (full) {
    const groups = v.getUint32(full.offset + 12);
    for (let g = 0; g < groups; g++) {
      const at = full.offset + 16 + 12 * g;
      const start = v.getUint32(at);
      const end = v.getUint32(at + 4);
      const glyph = v.getUint32(at + 8);
      for (let c = start; c <= end; c++) if (glyph + (c - start) !== 0) points.add(c);
    }
    return points;
  }
  if (!bmp) throw new Error(`${name}: no Unicode cmap subtable of format 4 or 12`);
  const segX2 = v.getUint16(bmp.offset + 6);
  const ends = bmp.offset + 14;
  const starts = ends + segX2 + 2;
  const deltas = starts + segX2;
  const ranges = deltas + segX2;
  for (let s = 0; s < segX2 / 2; s++) {
    const end = v.getUint16(ends + 2 * s);
    const start = v.getUint16(starts + 2 * s);
    const delta = v.getInt16(deltas + 2 * s);
    const range = v.getUint16(ranges + 2 * s);
    for (let c = start; c <= end && c !== 0xffff; c++) {
      let glyph;
      if (range === 0) glyph = (c + delta) & 0xffff;
      else {
        glyph = v.getUint16(ranges + 2 * s + range + 2 * (c - start));
        if (glyph !== 0) glyph = (glyph + delta) & 0xffff;
      }
      if (glyph !== 0) points.add(c);
    }
  }
  return points;
}
