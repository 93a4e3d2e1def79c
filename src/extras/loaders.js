// Loading models (JSON with flat attribute arrays) and textures (PNG/JPEG/WebP/GIF images)
// from URLs, with validation at the boundary: every problem in the data becomes an Error
// that names the URL, the field and the first bad index.
import { Geometry } from '../core/Geometry.js';
import { Texture } from '../core/Texture.js';

/** Default value of the `maxBytes` option of {@link loadModel}: 64 MiB. */
export const DEFAULT_MAX_MODEL_BYTES = 64 * 1024 * 1024;

/**
 * The attributes a model file may hold, with the number of values per vertex.
 * `index` is not a per-vertex attribute and is handled separately.
 * @type {Readonly<Record<string, number>>}
 */
export const MODEL_ATTRIBUTES = Object.freeze({ position: 3, normal: 3, uv: 2 });

// The largest finite float32: values beyond it would become Infinity in a Float32Array.
const FLOAT32_MAX = 3.4028234663852886e38;

/**
 * A model file that could not be loaded or is malformed. The message always starts with
 * the URL; `field` and `index` say where in the data the problem is (null when it is not
 * about one field or one element) and `expected` says what was expected there.
 */
export class ModelError extends Error {
  /**
   * @param {string} message the full message (already names url, field and index)
   * @param {object} [details]
   * @param {string} [details.url] the model's URL (or the `url` given to parseModel)
   * @param {string|null} [details.field] the attribute name ('position', 'normal', 'uv', 'index'), or null
   * @param {number|null} [details.index] the first bad element's index in that array, or null
   * @param {string|null} [details.expected] what was expected, in words
   * @param {unknown} [details.cause] the underlying error (a SyntaxError, a network TypeError ...)
   */
  constructor(message, { url = '', field = null, index = null, expected = null, cause = undefined } = {}) {
    super(message, cause === undefined ? undefined : { cause });
    this.name = 'ModelError';
    /** @type {string} */
    this.url = url;
    /** @type {string|null} */
    this.field = field;
    /** @type {number|null} */
    this.index = index;
    /** @type {string|null} */
    this.expected = expected;
  }
}

/**
 * A texture that could not be loaded: HTTP failure, an undecodable image, an image larger
 * than the GPU's MAX_TEXTURE_SIZE, or a lost WebGL context. The message starts with the URL.
 */
export class TextureError extends Error {
  /**
   * @param {string} message the full message (already names the url)
   * @param {object} [details]
   * @param {string} [details.url] the texture's URL
   * @param {'http'|'network'|'decode'|'size'|'context'} [details.reason] which check failed
   * @param {unknown} [details.cause] the underlying error
   */
  constructor(message, { url = '', reason = undefined, cause = undefined } = {}) {
    super(message, cause === undefined ? undefined : { cause });
    this.name = 'TextureError';
    /** @type {string} */
    this.url = url;
    /** @type {string|undefined} */
    this.reason = reason;
  }
}

/** Short, printable description of a JSON value for error messages. */
function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  switch (typeof value) {
    case 'string': {
      const s = value.length > 24 ? value.slice(0, 24) + '…' : value;
      return `the string ${JSON.stringify(s)}`;
    }
    case 'number':
      if (Number.isNaN(value)) return 'NaN';
      if (!Number.isFinite(value)) return `${value} (a number too large for float64, like 1e999)`;
      return String(value);
    case 'object':
      return ArrayBuffer.isView(value) ? `a ${value.constructor.name}` : 'an object';
    default:
      return `a ${typeof value}`;
  }
}

/** Line and column (both 1-based) of character offset `pos` in `text`. */
function lineColumn(text, pos) {
  let line = 1;
  let lineStart = 0;
  const end = Math.min(pos, text.length);
  for (let i = 0; i < end; i++) {
    if (text.charCodeAt(i) === 10) {
      line++;
      lineStart = i + 1;
    }
  }
  return { line, column: end - lineStart + 1 };
}

/**
 * Offset of the first JSON syntax error in `s` (s.length when the text ends too early), or
 * -1 when there is none. Engines word their messages differently and not all give a
 * position, so the location is found here. Iterative, so deep nesting cannot overflow.
 */
function syntaxErrorOffset(s) {
  const n = s.length;
  let i = 0;
  const stack = [];
  const skipSpace = () => {
    for (; i < n; i++) {
      const c = s.charCodeAt(i);
      if (c !== 32 && c !== 9 && c !== 10 && c !== 13) break;
    }
  };
  const isDigit = (k) => k < n && s.charCodeAt(k) >= 48 && s.charCodeAt(k) <= 57;
  // Each reader advances i past a valid token and returns true, or leaves i at the error.
  const readString = () => {
    if (s[i] !== '"') return false;
    for (i++; i < n; i++) {
      const c = s.charCodeAt(i);
      if (c === 34) {
        i++;
        return true;
      }
      if (c < 0x20) return false;
      if (c === 92) {
        i++;
        if (i >= n) return false;
        if (s[i] === 'u') {
          for (let k = 0; k < 4; k++) {
            i++;
            if (!/[0-9a-fA-F]/.test(s[i] ?? '')) return false;
          }
        } else if (!'"\\/bfnrt'.includes(s[i])) return false;
      }
    }
    return false;
  };
  const readNumber = () => {
    if (s[i] === '-') i++;
    if (s[i] === '0') i++;
    else if (isDigit(i)) while (isDigit(i)) i++;
    else return false;
    if (s[i] === '.') {
      i++;
      if (!isDigit(i)) return false;
      while (isDigit(i)) i++;
    }
    if (s[i] === 'e' || s[i] === 'E') {
      i++;
      if (s[i] === '+' || s[i] === '-') i++;
      if (!isDigit(i)) return false;
      while (isDigit(i)) i++;
    }
    return true;
  };
  const readKey = () => {
    skipSpace();
    if (!readString()) return false;
    skipSpace();
    if (s[i] !== ':') return false;
    i++;
    return true;
  };
  for (;;) {
    // A value is expected at i.
    skipSpace();
    if (i >= n) return n;
    const c = s[i];
    if (c === '{' || c === '[') {
      i++;
      skipSpace();
      if (s[i] === (c === '{' ? '}' : ']')) {
        i++;
      } else {
        stack.push(c);
        if (c === '{' && !readKey()) return i;
        continue;
      }
    } else if (c === '"') {
      if (!readString()) return i;
    } else if (c === '-' || isDigit(i)) {
      if (!readNumber()) return i;
    } else {
      const word = ['true', 'false', 'null'].find((w) => s.startsWith(w, i));
      if (!word) {
        // A literal cut short by the end of the text counts as truncation.
        const rest = s.slice(i);
        return ['true', 'false', 'null'].some((w) => w.startsWith(rest)) ? n : i;
      }
      i += word.length;
    }
    // After a value: separators and closing brackets.
    for (;;) {
      skipSpace();
      if (stack.length === 0) return i < n ? i : -1;
      if (i >= n) return n;
      const top = stack[stack.length - 1];
      if (s[i] === ',') {
        i++;
        if (top === '{' && !readKey()) return i;
        break;
      }
      if (s[i] !== (top === '{' ? '}' : ']')) return i;
      i++;
      stack.pop();
    }
  }
}

/** JSON.parse with an error that names the URL and the line and column of the mistake. */
function parseJSONText(text, url) {
  // A UTF-8 byte-order mark is accepted and ignored (JSON.parse would reject it).
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  const head = text.trimStart();
  if (head === '') {
    throw new ModelError(`${url}: the file is empty (expected a JSON object with a "position" array)`, {
      url,
      expected: 'a JSON object',
    });
  }
  if (head[0] === '<') {
    const start = head.slice(0, 40).replace(/\s+/g, ' ');
    throw new ModelError(
      `${url}: expected JSON but got HTML or XML (an error page?): the content starts with ${JSON.stringify(start)}`,
      { url, expected: 'a JSON object' },
    );
  }
  try {
    return JSON.parse(text);
  } catch (err) {
    const reason = err instanceof Error ? err.message : String(err);
    const pos = syntaxErrorOffset(text);
    let where = '';
    if (pos >= text.length) {
      const { line, column } = lineColumn(text, text.length);
      where = ` at the end of the text (line ${line}, column ${column}; is the file truncated?)`;
    } else if (pos >= 0) {
      const { line, column } = lineColumn(text, pos);
      where = ` at line ${line}, column ${column} (offset ${pos})`;
    }
    throw new ModelError(`${url}: invalid JSON${where}: ${reason}`, {
      url,
      expected: 'valid JSON',
      cause: err,
    });
  }
}

/** Checks that `value` is an array (or typed array) of numbers and copies it into a Float32Array. */
function toFloat32(value, field, size, url) {
  const expected = `an array of finite numbers, ${size} per vertex`;
  if (!Array.isArray(value) && !(ArrayBuffer.isView(value) && !(value instanceof DataView))) {
    throw new ModelError(`${url}: ${field}: expected ${expected}, got ${describe(value)}`, {
      url,
      field,
      expected,
    });
  }
  const list = /** @type {ArrayLike<unknown>} */ (value);
  const n = list.length;
  if (n === 0) {
    throw new ModelError(`${url}: ${field}: the array is empty (expected ${expected})`, {
      url,
      field,
      expected,
    });
  }
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    const v = list[i];
    // `!(a <= b)` is also true for NaN.
    if (typeof v !== 'number' || !(Math.abs(v) <= FLOAT32_MAX)) {
      const what =
        typeof v === 'number' && Number.isFinite(v) ? `${v} (beyond the float32 range ±3.4e38)` : describe(v);
      throw new ModelError(`${url}: ${field}[${i}]: expected a finite number, got ${what}`, {
        url,
        field,
        index: i,
        expected: 'a finite number',
      });
    }
    out[i] = v;
  }
  if (n % size !== 0) {
    throw new ModelError(
      `${url}: ${field}: length ${n} is not a multiple of ${size} (expected ${size} numbers per vertex; ` +
        `${field}[${n - (n % size)}] starts an incomplete vertex)`,
      { url, field, index: n - (n % size), expected: `a length that is a multiple of ${size}` },
    );
  }
  return out;
}

/** Checks the index array against the vertex count; Uint16Array when every index fits, else Uint32Array. */
function toIndex(value, vertexCount, url) {
  const field = 'index';
  const expected = `an array of integers from 0 to ${vertexCount - 1}`;
  if (!Array.isArray(value) && !(ArrayBuffer.isView(value) && !(value instanceof DataView))) {
    throw new ModelError(`${url}: index: expected ${expected}, got ${describe(value)}`, {
      url,
      field,
      expected,
    });
  }
  const list = /** @type {ArrayLike<unknown>} */ (value);
  const n = list.length;
  if (n === 0) {
    throw new ModelError(`${url}: index: the array is empty (expected ${expected}, or no "index" field)`, {
      url,
      field,
      expected,
    });
  }
  let max = 0;
  for (let i = 0; i < n; i++) {
    const v = list[i];
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0) {
      throw new ModelError(`${url}: index[${i}]: expected a non-negative integer, got ${describe(v)}`, {
        url,
        field,
        index: i,
        expected: 'a non-negative integer',
      });
    }
    if (v >= vertexCount) {
      throw new ModelError(
        `${url}: index[${i}]: ${v} is out of range (expected less than ${vertexCount}, the vertex count)`,
        { url, field, index: i, expected: `an integer less than ${vertexCount}` },
      );
    }
    if (v > max) max = v;
  }
  const out = max > 0xffff ? new Uint32Array(n) : new Uint16Array(n);
  for (let i = 0; i < n; i++) out[i] = /** @type {number} */ (list[i]);
  return out;
}

/**
 * @typedef {object} ModelAttributes
 * The validated content of a model file, in the shape `new Geometry(gl, attributes)` takes.
 * @property {{size: 3, data: Float32Array}} position
 * @property {{size: 3, data: Float32Array}} [normal]
 * @property {{size: 2, data: Float32Array}} [uv]
 * @property {{size: 1, data: Uint16Array|Uint32Array}} [index] Uint32Array only when an index exceeds 65535
 */

/**
 * Validates a model — JSON text or an already parsed object with flat arrays `position`
 * (3 numbers per vertex, required), `normal` (3), `uv` (2) and optional `index` (integers
 * less than the vertex count) — and returns its attributes as typed arrays. Other fields
 * are ignored. A leading byte-order mark is accepted and ignored. Pure: no DOM, no WebGL.
 *
 * Throws a {@link ModelError} naming `url`, the field and the first bad index for: HTML
 * instead of JSON, a JSON syntax error (with line and column), a top level that is not an
 * object, a missing `position`, a field that is not an array, an empty array, an element
 * that is not a finite number within float32 range, a length that is not a multiple of the
 * item size, vertex counts that disagree, and an index that is not a non-negative integer
 * or is not less than the vertex count.
 *
 * @param {string|object} data JSON text, or the parsed value
 * @param {object} [options]
 * @param {string} [options.url='model'] the name used in error messages
 * @returns {ModelAttributes} new typed arrays; `data` is not modified
 * @throws {ModelError}
 */
export function parseModel(data, { url = 'model' } = {}) {
  url = String(url);
  const model = typeof data === 'string' ? parseJSONText(data, url) : data;
  if (model === null || typeof model !== 'object' || Array.isArray(model)) {
    const expected = 'a JSON object with arrays "position", "normal", "uv", "index"';
    throw new ModelError(`${url}: top level: expected ${expected}, got ${describe(model)}`, {
      url,
      expected,
    });
  }
  if (!('position' in model) || model.position === undefined) {
    const expected = 'an array of finite numbers, 3 per vertex';
    throw new ModelError(`${url}: position: the field is missing (expected ${expected})`, {
      url,
      field: 'position',
      expected,
    });
  }

  /** @type {any} */
  const attributes = {};
  let vertexCount = -1;
  for (const field of Object.keys(MODEL_ATTRIBUTES)) {
    if (!(field in model) || model[field] === undefined) continue;
    const size = MODEL_ATTRIBUTES[field];
    const data = toFloat32(model[field], field, size, url);
    const count = data.length / size;
    if (vertexCount < 0) {
      vertexCount = count;
    } else if (count !== vertexCount) {
      const at = Math.min(count, vertexCount) * size;
      const detail =
        count > vertexCount ? `${field}[${at}] is the first extra value` : `${field}[${at}] is missing`;
      throw new ModelError(
        `${url}: ${field}: ${count} vertices (${data.length} numbers) but position has ${vertexCount} ` +
          `(expected ${vertexCount * size} numbers, the same vertex count in every attribute; ${detail})`,
        { url, field, index: at, expected: `${vertexCount * size} numbers` },
      );
    }
    attributes[field] = { size, data };
  }
  if ('index' in model && model.index !== undefined) {
    attributes.index = { size: 1, data: toIndex(model.index, vertexCount, url) };
  }
  return attributes;
}

/** The error a signal was aborted with (its reason, normally a DOMException named AbortError). */
function abortReason(signal) {
  if (signal.reason !== undefined) return signal.reason;
  return new DOMException('The operation was aborted.', 'AbortError');
}

/** `promise`, or the signal's reason as soon as the signal aborts (the work itself goes on). */
function abortable(promise, signal) {
  if (!signal) return promise;
  return new Promise((resolve, reject) => {
    const onAbort = () => reject(abortReason(signal));
    if (signal.aborted) return onAbort();
    signal.addEventListener('abort', onAbort, { once: true });
    promise.then(
      (value) => {
        signal.removeEventListener('abort', onAbort);
        resolve(value);
      },
      (err) => {
        signal.removeEventListener('abort', onAbort);
        reject(err);
      },
    );
  });
}

/** Stops a body we will not read, without letting a rejection escape. */
function discard(response) {
  try {
    const p = response.body?.cancel();
    if (p) p.catch(() => {});
  } catch {
    // A locked or already consumed body: nothing to release.
  }
}

/** fetch() with errors that name the URL; an abort rejects with the signal's reason. */
async function fetchChecked(fetchImpl, url, signal, ErrorClass) {
  signal?.throwIfAborted();
  let response;
  try {
    response = await fetchImpl(url, signal ? { signal } : {});
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    if (err instanceof Error && err.name === 'AbortError') throw err;
    const reason = err instanceof Error ? err.message : String(err);
    throw new ErrorClass(`${url}: network error: ${reason}`, { url, reason: 'network', cause: err });
  }
  if (signal?.aborted) {
    discard(response);
    throw abortReason(signal);
  }
  if (!response.ok) {
    discard(response);
    const text = response.statusText ? ` ${response.statusText}` : '';
    throw new ErrorClass(`${url}: HTTP ${response.status}${text}`, {
      url,
      reason: 'http',
      expected: 'HTTP 200',
    });
  }
  return response;
}

/** Reads a body as UTF-8 text, stopping as soon as it exceeds `maxBytes` or the signal aborts. */
async function readText(response, url, maxBytes, signal) {
  const tooBig = (bytes, how) =>
    new ModelError(
      `${url}: the file is ${how} ${bytes} bytes, over the limit of ${maxBytes} bytes (option maxBytes)`,
      { url, expected: `at most ${maxBytes} bytes` },
    );
  const declared = response.headers?.get('content-length');
  if (declared !== null && declared !== undefined && declared !== '' && Number(declared) > maxBytes) {
    discard(response);
    throw tooBig(Number(declared), 'declared (Content-Length) as');
  }
  const body = response.body;
  if (!body) return '';

  const reader = body.getReader();
  // fatal: invalid UTF-8 is an error rather than silent U+FFFD; the BOM is stripped.
  const decoder = new TextDecoder('utf-8', { fatal: true });
  const parts = [];
  let total = 0;
  const onAbort = () => {
    reader.cancel(abortReason(signal)).catch(() => {});
  };
  signal?.addEventListener('abort', onAbort, { once: true });
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (signal?.aborted) throw abortReason(signal);
      if (done) break;
      total += value.byteLength;
      if (total > maxBytes) {
        reader.cancel().catch(() => {});
        throw tooBig(total, 'at least');
      }
      parts.push(decoder.decode(value, { stream: true }));
    }
    parts.push(decoder.decode());
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    if (err instanceof ModelError) throw err;
    if (err instanceof TypeError && /decode|encoded|utf/i.test(err.message)) {
      throw new ModelError(`${url}: the file is not valid UTF-8 text (expected JSON)`, {
        url,
        expected: 'UTF-8 JSON text',
        cause: err,
      });
    }
    const reason = err instanceof Error ? err.message : String(err);
    throw new ModelError(`${url}: reading the response failed: ${reason}`, { url, cause: err });
  } finally {
    signal?.removeEventListener('abort', onAbort);
    try {
      reader.releaseLock();
    } catch {
      // Already released after cancel.
    }
  }
  return parts.join('');
}

/**
 * Loads a model file (the JSON format of the lesson and of OGL's samples, see
 * {@link parseModel}) and returns a Geometry with its attributes.
 *
 * The body is read as a stream: the size limit is checked against Content-Length first and
 * again while reading, so an oversized file is abandoned early.
 *
 * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer (OGL-style, with gl.renderer)
 * @param {string|URL} url
 * @param {object} [options]
 * @param {number} [options.maxBytes=DEFAULT_MAX_MODEL_BYTES] largest accepted file size in bytes (64 MiB)
 * @param {AbortSignal} [options.signal] aborts the request and the parsing; the promise then
 *   rejects with the signal's reason (a DOMException named AbortError unless you gave another)
 * @param {typeof fetch} [options.fetch=globalThis.fetch] the fetch implementation (for tests)
 * @returns {Promise<Geometry>}
 * @throws {ModelError} for HTTP, network, size, encoding, syntax and data errors (see parseModel)
 */
export async function loadModel(gl, url, options = {}) {
  const { maxBytes = DEFAULT_MAX_MODEL_BYTES, signal, fetch: fetchImpl = globalThis.fetch } = options;
  const name = String(url);
  if (typeof fetchImpl !== 'function') {
    throw new ModelError(`${name}: no fetch() available (pass options.fetch)`, { url: name });
  }
  const response = await fetchChecked(fetchImpl, name, signal, ModelError);
  const text = await readText(response, name, maxBytes, signal);
  signal?.throwIfAborted();
  const attributes = parseModel(text, { url: name });
  signal?.throwIfAborted();
  return new Geometry(gl, attributes);
}

/** The first bytes of a blob as a short printable string, for error messages. */
async function sniff(blob) {
  try {
    const bytes = new Uint8Array(await blob.slice(0, 12).arrayBuffer());
    let s = '';
    for (const b of bytes) s += b >= 32 && b < 127 ? String.fromCharCode(b) : '.';
    return s;
  } catch {
    return '';
  }
}

/** Decodes a blob into an HTMLImageElement (or, without a DOM, an ImageBitmap). */
async function decodeImage(blob, flipY, premultiplyAlpha) {
  if (typeof Image === 'function' && typeof URL.createObjectURL === 'function') {
    const src = URL.createObjectURL(blob);
    try {
      const img = new Image();
      img.src = src;
      await img.decode();
      return img;
    } finally {
      // The decoded image keeps its pixels; the blob URL is no longer needed.
      URL.revokeObjectURL(src);
    }
  }
  // Workers: WebGL ignores UNPACK_FLIP_Y / PREMULTIPLY for ImageBitmaps, so decode
  // them the way the Texture's pixelStorei settings would have produced.
  return createImageBitmap(blob, {
    imageOrientation: flipY ? 'flipY' : 'from-image',
    premultiplyAlpha: premultiplyAlpha ? 'premultiply' : 'none',
  });
}

/**
 * Loads an image file into a Texture (`new Texture(gl, {...options, image})`), decoded
 * through an HTMLImageElement from a blob URL, so the result is the same as OGL's
 * `texture.image = img` path (flipY and the other Texture options apply as usual).
 *
 * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer (OGL-style, with gl.renderer)
 * @param {string|URL} url
 * @param {object} [options] Texture options (wrapS, minFilter, flipY, generateMipmaps ...), plus:
 * @param {AbortSignal} [options.signal] aborts the request and the decoding; the promise
 *   then rejects with the signal's reason
 * @param {typeof fetch} [options.fetch=globalThis.fetch] the fetch implementation (for tests)
 * @returns {Promise<Texture>}
 * @throws {TextureError} on HTTP or network failure, an image that cannot be decoded, an
 *   image wider or taller than gl.MAX_TEXTURE_SIZE, or a WebGL context that is lost
 */
export async function loadTexture(gl, url, options = {}) {
  const { signal, fetch: fetchImpl = globalThis.fetch, ...rest } = options;
  /** @type {Record<string, any>} */
  const textureOptions = rest;
  const name = String(url);
  if (typeof fetchImpl !== 'function') {
    throw new TextureError(`${name}: no fetch() available (pass options.fetch)`, { url: name });
  }
  const response = await fetchChecked(fetchImpl, name, signal, TextureError);
  let blob;
  try {
    blob = await abortable(response.blob(), signal);
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    const reason = err instanceof Error ? err.message : String(err);
    throw new TextureError(`${name}: reading the response failed: ${reason}`, { url: name, cause: err });
  }
  signal?.throwIfAborted();

  let image;
  try {
    const decoding = decodeImage(
      blob,
      textureOptions.flipY ?? true,
      textureOptions.premultiplyAlpha ?? false,
    );
    image = await abortable(decoding, signal);
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    const start = await sniff(blob);
    const type = blob.type || 'no Content-Type';
    throw new TextureError(
      `${name}: could not decode the image (expected PNG/JPEG/WebP/GIF; got ${blob.size} bytes of ${type}` +
        `${start ? `, starting with ${JSON.stringify(start)}` : ''})`,
      { url: name, reason: 'decode', cause: err },
    );
  }
  signal?.throwIfAborted();

  const width = 'naturalWidth' in image ? image.naturalWidth : image.width;
  const height = 'naturalHeight' in image ? image.naturalHeight : image.height;
  if (!(width > 0 && height > 0)) {
    throw new TextureError(
      `${name}: could not decode the image (expected PNG/JPEG/WebP/GIF; it has no size)`,
      {
        url: name,
        reason: 'decode',
      },
    );
  }
  // A lost context answers getParameter with null: say what is wrong instead of comparing to it.
  // (Optional call: a stub context, as in Node tests, may not have the method.)
  if (gl.isContextLost?.()) {
    throw new TextureError(
      `${name}: the WebGL context is lost, so no texture can be made (load it again after 'webglcontextrestored')`,
      { url: name, reason: 'context' },
    );
  }
  const limit = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  if (width > limit || height > limit) {
    throw new TextureError(
      `${name}: the image is ${width}×${height} pixels, larger than this GPU's MAX_TEXTURE_SIZE of ${limit}`,
      { url: name, reason: 'size' },
    );
  }
  return new Texture(gl, { ...textureOptions, image });
}
