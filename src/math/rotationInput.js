// Checks and unit vectors for the rotation toolkit (internal: not exported from gyrogl/math).
// Every function takes the name of the public function (`fn`) and of its argument (`name`),
// so that a RangeError says where bad data came in: "Quat.fromUnitVectors: from[1] is NaN".

import { describe } from './describe.js';
import { SQ_MIN, SQ_MAX } from './rangeSafe.js';

/**
 * Throws for the first of `a[0..n-1]` that is not a finite number: "fn: name[i] is ...".
 * @param {string} fn the public function, e.g. 'Euler.fromQuaternion'
 * @param {string} name the argument as the message names it, e.g. 'q' or 'm'
 * @param {ArrayLike<unknown>} a
 * @param {number} n how many entries to check
 */
export function checkEntries(fn, name, a, n) {
  for (let i = 0; i < n; i++) {
    if (!Number.isFinite(a[i])) {
      throw new RangeError(`${fn}: ${name}[${i}] is ${describe(a[i])}; expected a finite number`);
    }
  }
}

/**
 * Throws unless `v` has three finite components.
 * @param {string} fn the public function, e.g. 'Quat.integrate'
 * @param {string} name the argument as the message names it, e.g. 'omega' or 'a[3]'
 * @param {ArrayLike<number>} v
 */
export function checkFinite3(fn, name, v) {
  if (!v || typeof v.length !== 'number' || v.length < 3) {
    throw new RangeError(`${fn}: ${name} is ${describe(v)}; expected an array of 3 finite numbers`);
  }
  checkEntries(fn, name, v, 3);
}

/**
 * Throws unless `q` has four finite components, not all zero.
 * @param {string} fn
 * @param {string} name
 * @param {ArrayLike<number>} q
 */
export function checkQuat(fn, name, q) {
  if (!q || typeof q.length !== 'number' || q.length < 4) {
    throw new RangeError(`${fn}: ${name} is ${describe(q)}; expected a quaternion [x, y, z, w]`);
  }
  checkEntries(fn, name, q, 4);
  if (q[0] === 0 && q[1] === 0 && q[2] === 0 && q[3] === 0) {
    throw new RangeError(`${fn}: ${name} is the zero quaternion, which is not a rotation`);
  }
}

/**
 * Throws unless `t` is a finite number.
 * @param {string} fn
 * @param {string} name
 * @param {unknown} t
 */
export function checkNumber(fn, name, t) {
  if (typeof t !== 'number' || !Number.isFinite(t)) {
    throw new RangeError(`${fn}: ${name} is ${describe(t)}; expected a finite number`);
  }
}

/**
 * Writes v / |v| into out[0..2], for any finite non-zero v (huge or subnormal too).
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} v
 * @param {string} fn
 * @param {string} name
 * @throws {RangeError} if a component is not finite, or v is zero
 */
export function unitInto(out, v, fn, name) {
  let x = v[0];
  let y = v[1];
  let z = v[2];
  let l2 = x * x + y * y + z * z;
  if (!(l2 >= SQ_MIN && l2 <= SQ_MAX)) {
    // Not finite, zero, or of a size whose squares over- or underflow: check, then divide
    // by the largest |component| so that l2 is in [1, 3].
    checkFinite3(fn, name, v);
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (m === 0) {
      throw new RangeError(`${fn}: ${name} is (0, 0, 0), which has no direction; expected a non-zero vector`);
    }
    x /= m;
    y /= m;
    z /= m;
    l2 = x * x + y * y + z * z;
  }
  const k = 1 / Math.sqrt(l2);
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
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
    throw new RangeError(`${fn}: weights is ${describe(weights)}; expected an array of ${n} numbers`);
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
