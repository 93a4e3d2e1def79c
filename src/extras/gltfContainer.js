// A glTF file's two spellings: JSON text (.gltf), or the binary container (.glb) of a
// 12-byte header and chunks, the first JSON, the optional second the binary buffer
// (glTF 2.0 specification, section 4.4, "Binary glTF Layout").
import { describe } from '../math/describe.js';
import { ModelError } from './ModelError.js';
import { whereJsonFails } from './jsonErrorPosition.js';

/** 'glTF', 'JSON' and 'BIN\0' as little-endian 32-bit words. */
const GLB_MAGIC = 0x46546c67;
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;
const HEADER_BYTES = 12;
const CHUNK_HEADER_BYTES = 8;

/** The error of a container problem: `field` names the part of the container. */
function containerError(url, field, index, problem, expected, cause) {
  const where = index === null ? field : `${field}[${index}]`;
  return new ModelError(`${url}: ${where}: ${problem}`, { url, field, index, expected, cause });
}

/** Up to 8 bytes as printable text, for messages about what a file starts with. */
function printable(bytes, start, length) {
  let s = '';
  for (let i = start; i < Math.min(bytes.length, start + length); i++) {
    const b = bytes[i];
    s += b >= 32 && b < 127 ? String.fromCharCode(b) : '.';
  }
  return JSON.stringify(s);
}

/**
 * UTF-8 text to the glTF JSON object, with errors naming line and column.
 * @param {Uint8Array} bytes
 * @param {string} url
 * @param {string} field 'JSON' for a .gltf file, 'chunks' for a GLB's JSON chunk
 * @param {number | null} index
 * @returns {Record<string, any>}
 */
function parseJSONBytes(bytes, url, field, index) {
  let text;
  try {
    // fatal: broken UTF-8 is an error, not silent U+FFFD; the decoder drops a BOM.
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch (err) {
    throw containerError(url, field, index, 'the JSON is not valid UTF-8 text', 'UTF-8 JSON text', err);
  }
  let json;
  try {
    json = JSON.parse(text);
  } catch (err) {
    const reason = err instanceof Error ? err.message : String(err);
    const where = whereJsonFails(text);
    throw containerError(url, field, index, `invalid JSON${where}: ${reason}`, 'valid JSON', err);
  }
  if (json === null || typeof json !== 'object' || Array.isArray(json)) {
    const expected = 'a JSON object with an "asset" field';
    throw containerError(url, field, index, `expected ${expected}, got ${describe(json, true)}`, expected);
  }
  return json;
}

/**
 * Reads the GLB container: header, JSON chunk, optional BIN chunk (unknown chunks after them
 * are skipped, as the specification asks).
 * @param {Uint8Array} bytes
 * @param {string} url
 * @returns {{ json: Record<string, any>, bin: Uint8Array | null }}
 */
function readGLB(bytes, url) {
  if (bytes.length < HEADER_BYTES) {
    throw containerError(url, 'header', null, `the file has ${bytes.length} bytes, fewer than the 12 of a GLB header (truncated?)`, 'a 12-byte GLB header');
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getUint32(4, true);
  if (version !== 2) {
    throw containerError(url, 'version', null, `GLB version ${version} is not supported (expected 2, glTF 2.0)`, 'version 2');
  }
  const length = view.getUint32(8, true);
  if (length > bytes.length) {
    throw containerError(url, 'length', null, `the header gives ${length} bytes, but the file has ${bytes.length} (truncated?)`, `${length} bytes`);
  }
  if (length < HEADER_BYTES + CHUNK_HEADER_BYTES) {
    throw containerError(url, 'length', null, `the header gives ${length} bytes, too few for a JSON chunk`, 'at least 20 bytes');
  }
  let json = null;
  let bin = null;
  for (let offset = HEADER_BYTES, chunk = 0; offset < length; chunk++) {
    if (offset + CHUNK_HEADER_BYTES > length) {
      throw containerError(url, 'chunks', chunk, `the chunk header at byte ${offset} runs past the end of the file (${length} bytes)`, 'an 8-byte chunk header');
    }
    const chunkLength = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const start = offset + CHUNK_HEADER_BYTES;
    if (chunkLength > length - start) {
      throw containerError(url, 'chunks', chunk, `the chunk says it has ${chunkLength} bytes, but only ${length - start} follow (truncated?)`, `at most ${length - start} bytes`);
    }
    const data = bytes.subarray(start, start + chunkLength);
    if (chunk === 0) {
      if (type !== CHUNK_JSON) {
        throw containerError(url, 'chunks', 0, `the first chunk is of type ${printable(bytes, offset + 4, 4)} (expected "JSON")`, 'a JSON chunk first');
      }
      json = parseJSONBytes(data, url, 'chunks', 0);
    } else if (chunk === 1 && type === CHUNK_BIN) {
      bin = data;
    }
    offset = start + chunkLength;
  }
  return { json: /** @type {Record<string, any>} */ (json), bin };
}

/**
 * Reads a glTF file in either spelling: a GLB container (it starts with the bytes "glTF") or
 * JSON text (optionally after a byte-order mark and white space). Pure: no DOM, no WebGL.
 *
 * @param {Uint8Array} bytes the whole file
 * @param {string} url the file's name, for error messages
 * @returns {{ json: Record<string, any>, bin: Uint8Array | null }} the glTF JSON, and the
 *   GLB's binary chunk (a view into `bytes`; null for JSON text or a GLB without one)
 * @throws {ModelError} for an empty file, a file that is neither, a GLB whose header or
 *   chunks are wrong or cut short, and JSON that does not parse or is not an object
 */
export function readGLTFContainer(bytes, url) {
  if (bytes.length >= 4 && new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === GLB_MAGIC) {
    return readGLB(bytes, url);
  }
  let first = bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf ? 3 : 0;
  while (first < bytes.length && (bytes[first] === 32 || bytes[first] === 9 || bytes[first] === 10 || bytes[first] === 13)) first++;
  if (first >= bytes.length) {
    throw containerError(url, 'magic', null, 'the file is empty (expected a .glb starting with "glTF", or .gltf JSON)', 'a glTF file');
  }
  if (bytes[first] !== 0x7b) {
    throw containerError(
      url,
      'magic',
      null,
      `the file starts with ${printable(bytes, 0, 8)}: neither a GLB (which starts with "glTF") nor glTF JSON (which starts with "{")`,
      'a glTF file',
    );
  }
  return { json: parseJSONBytes(bytes, url, 'JSON', null), bin: null };
}
