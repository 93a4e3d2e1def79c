// The checks every part of the glTF reader shares: each failure is a ModelError whose message
// starts with the file's name, then the path of the bad value in the glTF JSON
// (`accessors[3].count`), then what is wrong and what was expected. `field` is the top-level
// property (`accessors`) and `index` the element of it (3), as loadModel's errors name them.
import { describe } from '../math/describe.js';
import { GLTFPath } from './GLTFPath.js';

/**
 * The path of a whole top-level property, or of one of its elements.
 * @param {string} url
 * @param {string} field
 * @param {number | null} [index]
 * @returns {GLTFPath}
 */
export const pathOf = (url, field, index = null) => new GLTFPath(url, field, index);

/**
 * An integer in [min, max] (safe integers only), or `fallback` when the value is undefined
 * and a fallback is given.
 * @param {GLTFPath} path
 * @param {unknown} value
 * @param {{ min?: number, max?: number, fallback?: number }} [range]
 * @returns {number}
 */
export function integer(path, value, { min = 0, max = Number.MAX_SAFE_INTEGER, fallback } = {}) {
  if (value === undefined && fallback !== undefined) return fallback;
  const expected = max === Number.MAX_SAFE_INTEGER ? `an integer ≥ ${min}` : `an integer from ${min} to ${max}`;
  if (value === undefined) path.fail(`the field is missing (expected ${expected})`, expected);
  if (typeof value !== 'number' || !Number.isSafeInteger(value) || value < min || value > max) {
    path.fail(`expected ${expected}, got ${describe(value, true)}`, expected);
  }
  return /** @type {number} */ (value);
}

/**
 * An index into the top-level array `target` of the document (a mesh's material, a node's
 * mesh ...).
 * @param {GLTFPath} path
 * @param {unknown} value
 * @param {string} target e.g. 'materials'
 * @param {number} length how many elements `target` has
 * @returns {number}
 */
export function reference(path, value, target, length) {
  if (length === 0) {
    const expected = `an index into ${target}`;
    path.fail(`refers to ${target}[${describe(value, true)}], but the file has no ${target}`, expected);
  }
  const expected = `an index into ${target}, from 0 to ${length - 1}`;
  if (typeof value !== 'number' || !Number.isSafeInteger(value) || value < 0 || value >= length) {
    const what = typeof value === 'number' ? `${value} is out of range` : `got ${describe(value, true)}`;
    path.fail(`${what} (expected ${expected})`, expected);
  }
  return /** @type {number} */ (value);
}

/**
 * An array of exactly `length` finite numbers (a matrix, a colour, a quaternion), optionally
 * each within [min, max].
 * @param {GLTFPath} path
 * @param {unknown} value
 * @param {number} length
 * @param {{ min?: number, max?: number }} [range]
 * @returns {number[]}
 */
export function numbers(path, value, length, { min = -Infinity, max = Infinity } = {}) {
  const open = min === -Infinity && max === Infinity;
  const bounds = open ? 'finite numbers' : `numbers from ${min} to ${max}`;
  const one = open ? 'a finite number' : `a number from ${min} to ${max}`;
  const expected = `an array of ${length} ${bounds}`;
  if (!Array.isArray(value)) path.fail(`expected ${expected}, got ${describe(value, true)}`, expected);
  const list = /** @type {unknown[]} */ (value);
  if (list.length !== length) path.fail(`expected ${expected}, got an array of length ${list.length}`, expected);
  for (let i = 0; i < length; i++) {
    const v = list[i];
    // `!(a <= b)` is also true for NaN.
    if (typeof v !== 'number' || !Number.isFinite(v) || !(v >= min && v <= max)) {
      path.at(i).fail(`expected ${one}, got ${describe(v, true)}`, expected);
    }
  }
  return /** @type {number[]} */ (list);
}

/**
 * A finite number within [min, max].
 * @param {GLTFPath} path
 * @param {unknown} value
 * @param {{ min?: number, max?: number }} [range]
 * @returns {number}
 */
export function scalar(path, value, { min = -Infinity, max = Infinity } = {}) {
  const expected = min === -Infinity && max === Infinity ? 'a finite number' : max === Infinity ? `a number ≥ ${min}` : `a number from ${min} to ${max}`;
  if (typeof value !== 'number' || !Number.isFinite(value) || !(value >= min && value <= max)) {
    path.fail(`expected ${expected}, got ${describe(value, true)}`, expected);
  }
  return /** @type {number} */ (value);
}

/**
 * A JSON object (not an array, not null), or undefined when absent and `optional`.
 * @param {GLTFPath} path
 * @param {unknown} value
 * @param {boolean} [optional=false]
 * @returns {Record<string, any>}
 */
export function object(path, value, optional = false) {
  if (value === undefined && optional) return /** @type {any} */ (undefined);
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    const got = value === undefined ? 'the field is missing' : `got ${describe(value, true)}`;
    path.fail(`expected an object, ${got}`, 'an object');
  }
  return /** @type {Record<string, any>} */ (value);
}

/**
 * A top-level array of objects (`accessors`, `nodes` ...): [] when absent.
 * @param {string} url
 * @param {Record<string, any>} json
 * @param {string} field
 * @returns {Record<string, any>[]}
 */
export function topList(url, json, field) {
  const value = json[field];
  if (value === undefined) return [];
  if (!Array.isArray(value)) {
    pathOf(url, field).fail(`expected an array of objects, got ${describe(value, true)}`, 'an array of objects');
  }
  value.forEach((item, i) => object(pathOf(url, field, i), item));
  return value;
}

/**
 * An optional string field.
 * @param {GLTFPath} path
 * @param {unknown} value
 * @returns {string | undefined}
 */
export function optionalString(path, value) {
  if (value === undefined || typeof value === 'string') return /** @type {string | undefined} */ (value);
  return path.fail(`expected a string, got ${describe(value, true)}`, 'a string');
}
