// The input checks of gyrogl/math (internal: not exported). Every function takes the name of
// the public function (`fn`) and of its argument (`name`), so that the error says where bad
// data came in, in one form: "Quat.fromUnitVectors: from[1] is NaN; expected a finite
// number". A value of the wrong type throws a TypeError, a value outside its domain
// (NaN, ±Infinity, zero where a direction is needed, too few entries) a RangeError.

import { describe } from './describe.js';

/**
 * Throws for the first of `a[0..n-1]` that is not a finite number: "fn: name[i] is ...".
 * @param {string} fn the public function, e.g. 'Euler.fromQuaternion'
 * @param {string} name the argument as the message names it, e.g. 'q' or 'm'
 * @param {ArrayLike<unknown>} a
 * @param {number} n the end of the entries to check (exclusive)
 * @param {string} [expected='a finite number'] what each entry should be
 * @param {number} [from=0] the first entry to check
 * @throws {TypeError} for an entry that is not a number; {RangeError} for NaN or ±Infinity
 */
export function checkEntries(fn, name, a, n, expected = 'a finite number', from = 0) {
  for (let i = from; i < n; i++) {
    const v = a[i];
    if (!Number.isFinite(v)) {
      const message = `${fn}: ${name}[${i}] is ${describe(v)}; expected ${expected}`;
      throw typeof v === 'number' ? new RangeError(message) : new TypeError(message);
    }
  }
}

/**
 * Throws unless `a` is an array-like of at least `n` finite numbers.
 * @param {string} fn the public function, e.g. 'quatFromEuler'
 * @param {string} name the argument as the message names it, e.g. 'angles'
 * @param {unknown} a
 * @param {number} n
 * @param {string} [expected='a finite number'] what each entry should be
 * @throws {TypeError} if `a` is not an array-like, or an entry is not a number
 * @throws {RangeError} if `a` is too short, or an entry is NaN or ±Infinity
 */
export function checkArray(fn, name, a, n, expected = 'a finite number') {
  checkLength(fn, name, a, n);
  checkEntries(fn, name, /** @type {ArrayLike<unknown>} */ (a), n, expected);
}

/**
 * Throws unless `a` is an array-like of at least `n` entries (which are not checked).
 * @param {string} fn
 * @param {string} name
 * @param {unknown} a
 * @param {number} n
 * @param {string} [what] the array expected, e.g. 'a column-major 4x4'
 * @throws {TypeError} if `a` is not an array-like; {RangeError} if it is too short
 */
export function checkLength(fn, name, a, n, what = `an array of at least ${n} numbers`) {
  const length = a !== null && typeof a === 'object' ? /** @type {any} */ (a).length : undefined;
  if (!(length >= n)) {
    const message = `${fn}: ${name} is ${describe(a)}; expected ${what}`;
    throw typeof length === 'number' ? new RangeError(message) : new TypeError(message);
  }
}

/**
 * Throws for the first entry of the upper 3x3 of a column-major 4x4 that is not a finite
 * number (the translation and the last row are not read): "fn: m[9] is NaN; ...".
 * @param {string} fn
 * @param {string} name
 * @param {ArrayLike<unknown>} m
 */
export function checkUpper3x3(fn, name, m) {
  for (let c = 0; c < 3; c++) checkEntries(fn, name, m, 4 * c + 3, 'a finite number', 4 * c);
}

/**
 * Throws unless `v` has three finite components.
 * @param {string} fn the public function, e.g. 'Quat.integrate'
 * @param {string} name the argument as the message names it, e.g. 'omega' or 'a[3]'
 * @param {ArrayLike<number>} v
 */
export function checkFinite3(fn, name, v) {
  checkArray(fn, name, v, 3);
}

/**
 * Throws unless `q` has four finite components, not all zero.
 * @param {string} fn
 * @param {string} name
 * @param {ArrayLike<number>} q
 */
export function checkQuat(fn, name, q) {
  checkArray(fn, name, q, 4);
  if (q[0] === 0 && q[1] === 0 && q[2] === 0 && q[3] === 0) {
    throw new RangeError(
      `${fn}: ${name} is the zero quaternion, which is not a rotation; expected a non-zero quaternion`,
    );
  }
}

/**
 * Throws unless `t` is a finite number.
 * @param {string} fn
 * @param {string} name
 * @param {unknown} t
 */
export function checkNumber(fn, name, t) {
  if (!Number.isFinite(t)) {
    const message = `${fn}: ${name} is ${describe(t)}; expected a finite number`;
    throw typeof t === 'number' ? new RangeError(message) : new TypeError(message);
  }
}

/**
 * Checks an optional list of weights against `n` items.
 * @param {string} fn
 * @param {ArrayLike<number> | undefined} weights
 * @param {number} n
 * @returns {number} the sum of the weights (n when there are none)
 * @throws {RangeError} on a wrong length, or a weight that is negative or not finite
 */
export function checkWeights(fn, weights, n) {
  if (weights === undefined || weights === null) return n;
  if (typeof weights.length !== 'number') {
    throw new TypeError(`${fn}: weights is ${describe(weights)}; expected an array of ${n} numbers`);
  }
  if (weights.length !== n) {
    throw new RangeError(`${fn}: weights has ${weights.length} entries; expected ${n}, one per item`);
  }
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const w = weights[i];
    if (!Number.isFinite(w) || w < 0) {
      throw new RangeError(`${fn}: weights[${i}] is ${describe(w)}; expected a finite number >= 0`);
    }
    sum += w;
  }
  return sum;
}

/**
 * Calls `out.onChange()` when `out` has one (a Quat), so that functions writing into a Quat
 * notify as its own methods do; plain arrays are left as they are.
 * @param {any} out
 */
export function notify(out) {
  if (typeof out.onChange === 'function') out.onChange();
}
