// Validating a model file: JSON text (or its parsed value) with flat attribute arrays in,
// typed arrays out, or a ModelError naming the file, the field and the first bad index.
import { describe } from '../math/describe.js';
import { ModelError } from './ModelError.js';
import { whereJsonFails } from './jsonErrorPosition.js';

/**
 * The attributes a model file may hold, with the number of values per vertex.
 * `index` is not a per-vertex attribute and is handled separately.
 * @type {Readonly<Record<string, number>>}
 */
export const MODEL_ATTRIBUTES = Object.freeze({ position: 3, normal: 3, uv: 2 });

// The largest finite float32: values beyond it would become Infinity in a Float32Array.
const FLOAT32_MAX = 3.4028234663852886e38;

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
    const where = whereJsonFails(text);
    throw new ModelError(`${url}: invalid JSON${where}: ${reason}`, {
      url,
      expected: 'valid JSON',
      cause: err,
    });
  }
}

/**
 * Checks that a field's value is a non-empty array or typed array.
 * @param {unknown} value
 * @param {string} field
 * @param {string} expected what the field should hold, in words
 * @param {string} url
 * @param {string} alternative added after `expected` in the message about an empty array
 * @returns {ArrayLike<unknown>} value
 */
function nonEmptyArray(value, field, expected, url, alternative) {
  if (!Array.isArray(value) && !(ArrayBuffer.isView(value) && !(value instanceof DataView))) {
    throw new ModelError(`${url}: ${field}: expected ${expected}, got ${describe(value, true)}`, {
      url,
      field,
      expected,
    });
  }
  const list = /** @type {ArrayLike<unknown>} */ (value);
  if (list.length === 0) {
    throw new ModelError(`${url}: ${field}: the array is empty (expected ${expected}${alternative})`, {
      url,
      field,
      expected,
    });
  }
  return list;
}

/** Checks that `value` is an array (or typed array) of numbers and copies it into a Float32Array. */
function toFloat32(value, field, size, url) {
  const expected = `an array of finite numbers, ${size} per vertex`;
  const list = nonEmptyArray(value, field, expected, url, '');
  const n = list.length;
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    const v = list[i];
    // `!(a <= b)` is also true for NaN.
    if (typeof v !== 'number' || !(Math.abs(v) <= FLOAT32_MAX)) {
      const what =
        typeof v === 'number' && Number.isFinite(v)
          ? `${v} (beyond the float32 range ±3.4e38)`
          : describe(v, true);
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
  const list = nonEmptyArray(value, field, expected, url, ', or no "index" field');
  const n = list.length;
  let max = 0;
  for (let i = 0; i < n; i++) {
    const v = list[i];
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0) {
      throw new ModelError(`${url}: index[${i}]: expected a non-negative integer, got ${describe(v, true)}`, {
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
 * @example
 * // In Node or a build script: check a model file without WebGL.
 * const { position, index } = parseModel(readFileSync('airplane.json', 'utf8'), { url: 'airplane.json' });
 * console.log(position.length / 3, 'vertices');
 */
export function parseModel(data, { url = 'model' } = {}) {
  url = String(url);
  const model = typeof data === 'string' ? parseJSONText(data, url) : data;
  if (model === null || typeof model !== 'object' || Array.isArray(model)) {
    const expected = 'a JSON object with arrays "position", "normal", "uv", "index"';
    throw new ModelError(`${url}: top level: expected ${expected}, got ${describe(model, true)}`, {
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
