// Shared input handling for Slerp and RotationSpline (internal: not exported).
import { checkQuat } from './rotationInput.js';
import { describe } from './describe.js';
import { logInto } from './rotationVector.js';
import { multiplyQuat } from './quatProduct.js';

/**
 * Checks keyframe times and quaternions and copies them: times strictly increasing and
 * finite, at least two keys, one quaternion per time, each finite and non-zero (normalised
 * here). Also returns the rotation vectors rᵢ = log(q̂ᵢ⁻¹ q̂ᵢ₊₁) of the steps between keys, the
 * shorter way round (angle at most π), as scipy's Slerp and RotationSpline take them.
 * @param {string} fn 'Slerp' or 'RotationSpline'
 * @param {ArrayLike<number>} times
 * @param {ArrayLike<ArrayLike<number>>} quats
 * @returns {{ times: Float64Array, keys: Float64Array, steps: Float64Array }} keys: 4 per key;
 *   steps: 3 per interval
 */
export function readKeyframes(fn, times, quats) {
  const n = times && typeof times.length === 'number' ? times.length : -1;
  if (n < 2) {
    throw new RangeError(
      `${fn}: times is ${n < 0 ? describe(times) : `of length ${n}`}; expected at least two key times`,
    );
  }
  const nq = quats && typeof quats.length === 'number' ? quats.length : -1;
  if (nq !== n) {
    throw new RangeError(
      `${fn}: quats has ${nq < 0 ? describe(quats) : nq + ' entries'}; expected ${n}, one per time`,
    );
  }
  const t = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const ti = times[i];
    if (typeof ti !== 'number' || !Number.isFinite(ti)) {
      throw new RangeError(`${fn}: times[${i}] is ${describe(ti)}; expected a finite number`);
    }
    if (i > 0 && !(ti > t[i - 1])) {
      throw new RangeError(
        `${fn}: times[${i}] = ${ti} is not greater than times[${i - 1}] = ${t[i - 1]}; expected strictly increasing times`,
      );
    }
    t[i] = ti;
  }
  const keys = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    const q = quats[i];
    checkQuat(fn, `quats[${i}]`, q);
    const m = Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3]));
    const l = Math.hypot(q[0] / m, q[1] / m, q[2] / m, q[3] / m);
    for (let c = 0; c < 4; c++) keys[4 * i + c] = q[c] / m / l;
  }
  const steps = new Float64Array(3 * (n - 1));
  const step = new Float64Array(3);
  for (let i = 0; i < n - 1; i++) {
    const a = 4 * i;
    const b = 4 * i + 4;
    // conj(qᵢ)·qᵢ₊₁
    const conj = [-keys[a], -keys[a + 1], -keys[a + 2], keys[a + 3]];
    const relative = multiplyQuat([0, 0, 0, 1], conj, keys.subarray(b, b + 4));
    logInto(step, relative, fn, `quats[${i}]⁻¹·quats[${i + 1}]`);
    steps.set(step, 3 * i);
  }
  return { times: t, keys, steps };
}

/**
 * Checks an interpolation time against the key times.
 * @param {string} fn e.g. 'Slerp.at'
 * @param {number} t
 * @param {Float64Array} times
 * @throws {RangeError} if t is not finite or outside [times[0], times[n − 1]]
 */
export function checkTime(fn, t, times) {
  if (!(t >= times[0] && t <= times[times.length - 1])) badTime(fn, t, times);
}

/**
 * Throws the error of {@link checkTime} (out of line, off the fast path).
 * @param {string} fn
 * @param {number} t
 * @param {Float64Array} times
 */
export function badTime(fn, t, times) {
  throw new RangeError(
    `${fn}: t is ${describe(t)}; expected a number in [${times[0]}, ${times[times.length - 1]}], the range of the key times`,
  );
}
