// Four keyframes at t = 0, ⅓, ⅔, 1 and two paths through them: piecewise slerp (gyrogl's
// Slerp, one constant-speed arc per interval) and the rotation spline (gyrogl's
// RotationSpline, whose angular velocity is continuous through the keys). Pure math on top
// of gyrogl's math module, no DOM and no WebGL, so it runs in Node.
import { Quat, Slerp, RotationSpline } from '../../src/index.js';
import { eulerDegToQuat, rotationDistance } from './interpolate.js';

const DEG = Math.PI / 180;

/** The two paths of the four-key view, in the order the page shows them (left to right). */
export const PATHS = Object.freeze(['piecewise', 'spline']);

/** The key times: evenly spaced on [0, 1], so that t still runs from the first key to the last. */
export const KEY_TIMES = Object.freeze([0, 1 / 3, 2 / 3, 1]);

const _omega = /* @__PURE__ */ new Float64Array(3);

/**
 * The four keys and both paths through them, built once per change of the keys.
 * @typedef {object} Keyframes
 * @property {number[][]} eulers  the keys as [alpha, beta, gamma] degrees (y-x-z)
 * @property {Quat[]} quats  their unit quaternions
 * @property {readonly number[]} times  KEY_TIMES
 * @property {number[]} steps  rotation angle from each key to the next, radians in [0, π]
 * @property {Slerp} slerp
 * @property {RotationSpline} spline
 */

/**
 * Prepares four keys given as y-x-z Euler angles in degrees.
 * @param {ArrayLike<ArrayLike<number>>} eulers four [alpha, beta, gamma] in degrees
 * @returns {Keyframes} a new object (allocates; call it when the keys change, not per frame)
 * @throws {RangeError} unless there are exactly four keys of finite angles
 */
export function makeKeyframes(eulers) {
  if (!eulers || eulers.length !== KEY_TIMES.length) {
    throw new RangeError(`keyframes.js makeKeyframes: expected ${KEY_TIMES.length} keys, got ${eulers?.length}`);
  }
  const list = Array.from(eulers, (e, i) => {
    const a = Array.from(e);
    if (a.length !== 3 || !a.every(Number.isFinite)) {
      throw new RangeError(`keyframes.js makeKeyframes: key ${i + 1} is ${JSON.stringify(a)}; expected three finite angles in degrees`);
    }
    return a;
  });
  const quats = list.map((e) => eulerDegToQuat(new Quat(), e));
  const steps = quats.slice(1).map((q, i) => rotationDistance(quats[i], q));
  return {
    eulers: list,
    quats,
    times: KEY_TIMES,
    steps,
    slerp: new Slerp(KEY_TIMES, quats),
    spline: new RotationSpline(KEY_TIMES, quats),
  };
}

/**
 * The orientation of one path at time t.
 * @param {Quat} out receives a unit quaternion (notified)
 * @param {'piecewise' | 'spline'} path
 * @param {Keyframes} k
 * @param {number} t in [0, 1]
 * @returns {Quat} out
 */
export function pathAt(out, path, k, t) {
  if (path === 'piecewise') return k.slerp.at(t, out);
  if (path === 'spline') return k.spline.at(t, out);
  throw new RangeError(`keyframes.js pathAt: path is ${JSON.stringify(path)}; expected one of ${PATHS.join(', ')}`);
}

/**
 * The interval of t: i with times[i] <= t <= times[i + 1]; at a key, the one that starts
 * there (`side` > 0) or ends there (`side` < 0).
 * @param {readonly number[]} times
 * @param {number} t
 * @param {number} side
 * @returns {number}
 */
function intervalOf(times, t, side) {
  const last = times.length - 2;
  for (let i = 0; i <= last; i++) {
    if (side < 0 ? t <= times[i + 1] : t < times[i + 1]) return i;
  }
  return last;
}

/**
 * Angular speed |ω| of a path at t, radians per unit of t, from the closed forms: piecewise
 * slerp turns through the step angle θᵢ in Δtᵢ at a constant rate, θᵢ/Δtᵢ; the spline's is
 * the length of RotationSpline.angularVelocity. At a key slerp has two speeds, the one of
 * the interval that ends there (`side` < 0) and of the one that starts there (`side` > 0).
 * @param {'piecewise' | 'spline'} path
 * @param {Keyframes} k
 * @param {number} t in [0, 1]
 * @param {number} [side=1]
 * @returns {number}
 */
export function pathSpeed(path, k, t, side = 1) {
  if (path === 'piecewise') {
    const i = intervalOf(k.times, t, side);
    return k.steps[i] / (k.times[i + 1] - k.times[i]);
  }
  if (path === 'spline') {
    k.spline.angularVelocity(t, _omega);
    return Math.hypot(_omega[0], _omega[1], _omega[2]);
  }
  throw new RangeError(`keyframes.js pathSpeed: path is ${JSON.stringify(path)}; expected one of ${PATHS.join(', ')}`);
}

/**
 * Samples both paths' angular speed on each interval, ends included, so that every interior
 * key time appears twice: once as the end of the interval before it and once as the start of
 * the one after it, and the chart draws slerp's jump there as a vertical step.
 * @param {Keyframes} k
 * @param {number} perInterval samples per interval (at least 2)
 * @returns {{ t: Float64Array, speeds: Record<string, Float64Array> }} degrees per unit of t
 */
export function keyframeSpeedCurves(k, perInterval) {
  const m = k.times.length - 1;
  const n = m * perInterval;
  const t = new Float64Array(n);
  /** @type {Record<string, Float64Array>} */
  const speeds = {};
  for (const p of PATHS) speeds[p] = new Float64Array(n);
  for (let i = 0; i < m; i++) {
    const t0 = k.times[i];
    const t1 = k.times[i + 1];
    for (let j = 0; j < perInterval; j++) {
      const u = j / (perInterval - 1);
      const s = i * perInterval + j;
      // the two ends exactly, so that both sides of a key are sampled at the key
      t[s] = j === perInterval - 1 ? t1 : t0 + u * (t1 - t0);
      const side = j === perInterval - 1 ? -1 : 1;
      for (const p of PATHS) speeds[p][s] = pathSpeed(p, k, t[s], side) / DEG;
    }
  }
  return { t, speeds };
}
