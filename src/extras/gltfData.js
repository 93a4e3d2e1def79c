// Reading a checked glTF document's data: buffers (the GLB's binary chunk, data: URIs, or
// files loaded through a callback), accessors copied into tightly packed typed arrays, index
// values checked against the vertex count, and images as bytes with their type.
import { COMPONENT_BYTES } from './gltfDocument.js';
import { ModelError } from './ModelError.js';
import { pathOf } from './gltfCheck.js';

/** Typed array class by accessor componentType. */
const ARRAYS = { 5120: Int8Array, 5121: Uint8Array, 5122: Int16Array, 5123: Uint16Array, 5125: Uint32Array, 5126: Float32Array };

/** DataView reader by componentType (little-endian, as glTF stores every number). */
const READERS = {
  5120: (v, o) => v.getInt8(o),
  5121: (v, o) => v.getUint8(o),
  5122: (v, o) => v.getInt16(o, true),
  5123: (v, o) => v.getUint16(o, true),
  5125: (v, o) => v.getUint32(o, true),
  5126: (v, o) => v.getFloat32(o, true),
};

/** The attribute names of OGL's GLTFLoader (and of the demos' shaders), by glTF semantic. */
export const ATTRIBUTE_NAMES = Object.freeze({
  POSITION: 'position',
  NORMAL: 'normal',
  TANGENT: 'tangent',
  TEXCOORD_0: 'uv',
  TEXCOORD_1: 'uv2',
  COLOR_0: 'color',
});

/**
 * `uri` relative to the file at `base`, as a browser resolves a link: data:, blob: and
 * absolute URIs are kept, a path starting with '/' replaces the base's path, anything else
 * replaces the base's last segment. Works for names without a scheme ('model.gltf') too.
 * @param {string} uri
 * @param {string} base the glTF file's own URL or name
 * @returns {string}
 */
export function resolveURI(uri, base) {
  if (/^[a-z][a-z0-9+.-]*:/i.test(uri) || uri.startsWith('//')) return uri;
  const origin = /^[a-z][a-z0-9+.-]*:\/\/[^/]*/i.exec(base)?.[0] ?? '';
  if (uri.startsWith('/')) return origin + uri;
  return base.slice(0, base.lastIndexOf('/') + 1) + uri;
}

/**
 * The bytes of a data: URI (base64 or percent-encoded).
 * @param {string} uri
 * @param {import('./GLTFPath.js').GLTFPath} path where the URI is, for the error
 * @returns {Uint8Array}
 */
export function decodeDataURI(uri, path) {
  const comma = uri.indexOf(',');
  if (comma < 0) path.fail('the data: URI has no comma before its data', 'data:[<type>][;base64],<data>');
  const head = uri.slice(5, comma);
  const body = uri.slice(comma + 1);
  let text;
  try {
    text = /;base64$/i.test(head) ? atob(body) : decodeURIComponent(body);
  } catch (err) {
    path.fail(`the data: URI does not decode (${err instanceof Error ? err.message : String(err)})`, 'base64 or percent-encoded data', err);
  }
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i) & 0xff;
  return bytes;
}

/**
 * A callback that loads a file the glTF refers to: the resolved URL in, its bytes out.
 * @typedef {(url: string) => Promise<Uint8Array>} ResourceLoader
 */

/** The bytes a uri names: a data: URI decoded here, anything else through `load`. */
async function bytesOf(uri, base, path, load) {
  if (/^data:/i.test(uri)) return decodeDataURI(uri, path);
  const target = resolveURI(uri, base);
  try {
    return await load(target);
  } catch (err) {
    if (!(err instanceof ModelError)) throw err; // an abort, with the signal's reason
    return path.fail(`${JSON.stringify(uri)} could not be loaded: ${err.message}`, 'a file that loads', err);
  }
}

/**
 * Each buffer's bytes, checked to hold at least the byteLength the document declares.
 * @param {import('./gltfDocument.js').GLTFDocument} doc
 * @param {Uint8Array | null} bin the GLB's binary chunk
 * @param {string} url the glTF file
 * @param {ResourceLoader} load
 * @returns {Promise<Uint8Array[]>}
 */
export async function loadBuffers(doc, bin, url, load) {
  const buffers = [];
  // One at a time, so that the byte limit of `load` stops the first file over it.
  for (let i = 0; i < doc.buffers.length; i++) {
    const { uri, byteLength } = doc.buffers[i];
    const path = pathOf(url, 'buffers', i);
    const bytes = uri === null ? /** @type {Uint8Array} */ (bin) : await bytesOf(uri, url, path.at('uri'), load);
    if (bytes.length < byteLength) {
      const source = uri === null ? 'the binary chunk' : /^data:/i.test(uri) ? 'the data: URI' : JSON.stringify(uri);
      path.at('byteLength').fail(`${source} has ${bytes.length} bytes, fewer than the ${byteLength} declared (truncated?)`, `at least ${byteLength} bytes`);
    }
    buffers.push(bytes);
  }
  return buffers;
}

/**
 * An accessor's elements as a new, tightly packed typed array of its component type.
 * @param {import('./gltfDocument.js').GLTFDocument} doc
 * @param {number} index the accessor
 * @param {Uint8Array[]} buffers from loadBuffers
 * @returns {Int8Array | Uint8Array | Int16Array | Uint16Array | Uint32Array | Float32Array}
 */
export function readAccessor(doc, index, buffers) {
  const a = doc.accessors[index];
  const view = doc.bufferViews[a.bufferView];
  const bytes = buffers[view.buffer];
  const data = new ARRAYS[a.componentType](a.count * a.size);
  const dv = new DataView(bytes.buffer, bytes.byteOffset + view.byteOffset + a.byteOffset);
  const read = READERS[a.componentType];
  const step = COMPONENT_BYTES[a.componentType];
  for (let i = 0, k = 0; i < a.count; i++) {
    const start = i * a.stride;
    for (let c = 0; c < a.size; c++) data[k++] = read(dv, start + c * step);
  }
  return data;
}

/** Throws at the first value that is NaN or ±Infinity (float data only). */
function checkFinite(data, path, accessor) {
  for (let i = 0; i < data.length; i++) {
    if (!Number.isFinite(data[i])) path.fail(`accessors[${accessor}] holds ${data[i]} at component ${i}`, 'finite numbers');
  }
}

/** Throws at the first index that is not less than the vertex count. */
function checkIndexRange(data, vertexCount, path, accessor) {
  for (let i = 0; i < data.length; i++) {
    if (data[i] >= vertexCount) {
      path.fail(`accessors[${accessor}][${i}] is ${data[i]}, out of range (expected less than ${vertexCount}, the vertex count)`, `indices less than ${vertexCount}`);
    }
  }
}

/**
 * @typedef {object} GLTFAttributeData
 * @property {Int8Array | Uint8Array | Int16Array | Uint16Array | Uint32Array | Float32Array} data tightly packed
 * @property {number} size components per vertex
 * @property {number} type the GL component type (gl.FLOAT ...)
 * @property {boolean} normalized
 * @property {number} count elements
 * @property {number[] | undefined} min
 * @property {number[] | undefined} max
 */

/**
 * Every primitive's attributes (by OGL's names: position, normal, uv ...) and indices, read
 * and checked: floats finite, indices less than the vertex count.
 * @param {string} url
 * @param {import('./gltfDocument.js').GLTFDocument} doc
 * @param {Uint8Array[]} buffers
 * @returns {{ name?: string, extras?: any, primitives: { attributes: Record<string, GLTFAttributeData>,
 *   material: number | null, mode: number }[] }[]}
 */
export function readMeshes(url, doc, buffers) {
  /** @type {Map<string, any>} an accessor used by several primitives is read once */
  const read = new Map();
  const attribute = (index, path, isIndex, vertexCount) => {
    const key = isIndex ? `${index} < ${vertexCount}` : String(index);
    if (read.has(key)) return read.get(key);
    const a = doc.accessors[index];
    const data = readAccessor(doc, index, buffers);
    if (a.componentType === 5126) checkFinite(data, path, index);
    if (isIndex) checkIndexRange(data, vertexCount, path, index);
    const result = { data, size: a.size, type: a.componentType, normalized: a.normalized, count: a.count, min: a.min, max: a.max };
    read.set(key, result);
    return result;
  };
  return doc.meshes.map((mesh, m) => ({
    name: mesh.name,
    extras: mesh.extras,
    primitives: mesh.primitives.map((p, k) => {
      const path = pathOf(url, 'meshes', m).at('primitives').at(k);
      /** @type {Record<string, GLTFAttributeData>} */
      const attributes = {};
      for (const [semantic, index] of Object.entries(p.attributes)) {
        const name = ATTRIBUTE_NAMES[semantic];
        if (name) attributes[name] = attribute(index, path.at('attributes').at(semantic), false, 0);
      }
      if (p.indices !== null) attributes.index = attribute(p.indices, path.at('indices'), true, p.vertexCount);
      return { attributes, material: p.material, mode: p.mode };
    }),
  }));
}

/** The image type its first bytes show, or null. */
export function sniffImage(bytes) {
  const starts = (...b) => b.every((v, i) => bytes[i] === v);
  if (starts(0x89, 0x50, 0x4e, 0x47)) return 'image/png';
  if (starts(0xff, 0xd8, 0xff)) return 'image/jpeg';
  if (starts(0x47, 0x49, 0x46, 0x38)) return 'image/gif';
  if (starts(0x52, 0x49, 0x46, 0x46) && bytes[8] === 0x57 && bytes[9] === 0x45 && bytes[10] === 0x42 && bytes[11] === 0x50) return 'image/webp';
  return null;
}

/**
 * The width and height an image's header declares (PNG, JPEG, GIF, WebP), read before it is
 * decoded, so that a small file declaring a huge picture is refused before the decoder
 * allocates it; null when the header does not say.
 * @param {Uint8Array} bytes
 * @param {string} mimeType as sniffImage gives it
 * @returns {{ width: number, height: number } | null}
 */
export function imageSize(bytes, mimeType) {
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const has = (n) => bytes.length >= n;
  if (mimeType === 'image/png' && has(24)) return { width: dv.getUint32(16), height: dv.getUint32(20) };
  if (mimeType === 'image/gif' && has(10)) return { width: dv.getUint16(6, true), height: dv.getUint16(8, true) };
  if (mimeType === 'image/webp' && has(31)) {
    const chunk = String.fromCharCode(...bytes.subarray(12, 16));
    if (chunk === 'VP8X') return { width: 1 + (dv.getUint32(24, true) & 0xffffff), height: 1 + (dv.getUint32(27, true) & 0xffffff) };
    if (chunk === 'VP8L') {
      const bits = dv.getUint32(21, true);
      return { width: 1 + (bits & 0x3fff), height: 1 + ((bits >>> 14) & 0x3fff) };
    }
    if (chunk === 'VP8 ') return { width: dv.getUint16(26, true) & 0x3fff, height: dv.getUint16(28, true) & 0x3fff };
    return null;
  }
  if (mimeType === 'image/jpeg') {
    // Segments from byte 2: FF, marker, 2-byte length; a start-of-frame (C0–CF but C4, C8,
    // CC) holds precision, height and width.
    for (let i = 2; i + 9 <= bytes.length; ) {
      if (bytes[i] !== 0xff) return null;
      const marker = bytes[i + 1];
      if (marker >= 0xc0 && marker <= 0xcf && marker !== 0xc4 && marker !== 0xc8 && marker !== 0xcc) {
        return { width: dv.getUint16(i + 7), height: dv.getUint16(i + 5) };
      }
      i += 2 + dv.getUint16(i + 2);
    }
  }
  return null;
}

/**
 * Each image's bytes, type (PNG, JPEG, WebP or GIF, recognised by its first bytes) and the size
 * its header declares, from its buffer view or its uri.
 * @param {string} url
 * @param {import('./gltfDocument.js').GLTFDocument} doc
 * @param {Uint8Array[]} buffers
 * @param {ResourceLoader} load
 * @returns {Promise<{ bytes: Uint8Array, mimeType: string, size: { width: number, height: number } | null, name?: string }[]>}
 */
export async function loadImages(url, doc, buffers, load) {
  const images = [];
  for (let i = 0; i < doc.images.length; i++) {
    const img = doc.images[i];
    const path = pathOf(url, 'images', i);
    let bytes;
    if (img.uri !== null) {
      bytes = await bytesOf(img.uri, url, path.at('uri'), load);
    } else {
      const view = doc.bufferViews[/** @type {number} */ (img.bufferView)];
      bytes = buffers[view.buffer].subarray(view.byteOffset, view.byteOffset + view.byteLength);
    }
    const mimeType = sniffImage(bytes);
    if (mimeType === null) {
      let start = '';
      for (const b of bytes.subarray(0, 8)) start += b >= 32 && b < 127 ? String.fromCharCode(b) : '.';
      path.fail(`not a PNG, JPEG, WebP or GIF image (${bytes.length} bytes starting with ${JSON.stringify(start)})`, 'a PNG or JPEG image');
    }
    images.push({ bytes, mimeType: /** @type {string} */ (mimeType), size: imageSize(bytes, /** @type {string} */ (mimeType)), name: img.name });
  }
  return images;
}
