// Three ways to go from one orientation to another, as a function of t in [0, 1]:
//   'euler'  linear interpolation of the three Euler angles (y-x-z, as in the lesson),
//   'nlerp'  normalised linear interpolation of the two quaternions,
//   'slerp'  spherical linear interpolation of the two quaternions (constant speed).
// Pure math on top of gyrogl's math module, no DOM and no WebGL, so it runs in Node.
import { Quat, quatFromEuler } from '../../src/index.js';

const DEG = Math.PI / 180;

/** The three methods, in the order the page shows them (left to right). */
export const METHODS = Object.freeze(['euler', 'nlerp', 'slerp']);

/** Scratch storage: the per-frame functions below allocate nothing. */
const _angles = [0, 0, 0];
const _qa = /* @__PURE__ */ new Quat();
const _qb = /* @__PURE__ */ new Quat();

/**
 * The two key orientations and everything derived from them once (not per frame).
 * @typedef {object} Keys
 * @property {number[]} e1  key 1 as [alpha, beta, gamma] in degrees (y-x-z sequence order)
 * @property {number[]} e2  key 2 as [alpha, beta, gamma] in degrees
 * @property {Quat} q1  unit quaternion of key 1
 * @property {Quat} q2  unit quaternion of key 2, as quatFromEuler returns it
 * @property {Quat} target  q2 or -q2: the one the quaternion methods head for
 * @property {boolean} shortest  whether `target` was chosen for the short way round
 * @property {number} theta  rotation angle between the keys, radians in [0, π] (the short way)
 * @property {number} travel  rotation angle the quaternion methods turn through in total:
 *   theta the short way, 2π − theta the long way (radians)
 */

/**
 * Prepares two keys given as Euler angles in degrees (y-x-z, R = Ry(α)·Rx(β)·Rz(γ)).
 * q2 and −q2 are the same orientation; `shortest` picks the one with q1·target ≥ 0 (the
 * short arc), otherwise the other one, so that switching it off always shows the long way.
 * @param {ArrayLike<number>} e1 [alpha1, beta1, gamma1] degrees
 * @param {ArrayLike<number>} e2 [alpha2, beta2, gamma2] degrees
 * @param {boolean} [shortest=true]
 * @returns {Keys} a new object (allocates; call it when the keys change, not per frame)
 */
export function makeKeys(e1, e2, shortest = true) {
  const q1 = eulerDegToQuat(new Quat(), e1);
  const q2 = eulerDegToQuat(new Quat(), e2);
  const dot = q1.dot(q2);
  const flip = shortest ? dot < 0 : dot >= 0;
  const target = new Quat().copy(q2);
  if (flip) target.set(-q2[0], -q2[1], -q2[2], -q2[3]);
  const theta = rotationDistance(q1, q2);
  return {
    e1: Array.from(e1),
    e2: Array.from(e2),
    q1,
    q2,
    target,
    shortest,
    theta,
    travel: shortest ? theta : 2 * Math.PI - theta,
  };
}

/**
 * Quaternion of y-x-z Euler angles in degrees.
 * @param {Quat} out
 * @param {ArrayLike<number>} e [alpha, beta, gamma] degrees
 * @returns {Quat} out
 */
export function eulerDegToQuat(out, e) {
  _angles[0] = e[0] * DEG;
  _angles[1] = e[1] * DEG;
  _angles[2] = e[2] * DEG;
  quatFromEuler(out, _angles, 'YXZ');
  out.onChange();
  return out;
}

/**
 * The orientation of one method at time t.
 * - 'euler': the angles are interpolated as plain numbers, (1 − t)·e1 + t·e2, then turned
 *   into a quaternion; the sign of the result follows from the angles, so `shortest` has
 *   no effect on this method.
 * - 'nlerp': normalize((1 − t)·q1 + t·target). When target = −q1 (the long way between
 *   equal keys) the sum is 0 at t = ½ and nlerp is undefined; q1 is returned there.
 * - 'slerp': gyrogl's Quat.slerp towards `target`.
 * @param {Quat} out  receives a unit quaternion (notified)
 * @param {'euler' | 'nlerp' | 'slerp'} method
 * @param {Keys} keys
 * @param {number} t  0 gives key 1, 1 gives key 2
 * @returns {Quat} out
 */
export function orientationAt(out, method, keys, t) {
  if (method === 'euler') {
    const { e1, e2 } = keys;
    _angles[0] = ((1 - t) * e1[0] + t * e2[0]) * DEG;
    _angles[1] = ((1 - t) * e1[1] + t * e2[1]) * DEG;
    _angles[2] = ((1 - t) * e1[2] + t * e2[2]) * DEG;
    quatFromEuler(out, _angles, 'YXZ');
    out.onChange();
    return out;
  }
  if (method === 'nlerp') {
    const { q1, target } = keys;
    let n = 0;
    for (let i = 0; i < 4; i++) {
      const v = (1 - t) * q1[i] + t * target[i];
      n += v * v;
    }
    if (n < 1e-24) return out.copy(q1);
    out.copy(q1);
    return out.nlerp(target, t, false);
  }
  if (method === 'slerp') {
    out.copy(keys.q1);
    return out.slerp(keys.target, t, false);
  }
  throw new RangeError(`interpolate.js orientationAt: method is ${JSON.stringify(method)}; expected one of ${METHODS.join(', ')}`);
}

/**
 * Angle turned along the quaternion path from qa to qb, in radians in [0, 2π]: 2·∠(qa, qb)
 * on the unit 4-sphere. Unlike {@link rotationDistance} it tells q from −q, so it keeps
 * growing past 180° on the long way round. Computed as 4·atan2(|qa − qb|, |qa + qb|)
 * (|qa ∓ qb| = 2 sin, 2 cos of half the 4D angle), which stays accurate near 0 where acos
 * of the dot product loses half the digits.
 * @param {ArrayLike<number>} qa unit
 * @param {ArrayLike<number>} qb unit
 * @returns {number}
 */
export function turnedAngle(qa, qb) {
  let d = 0;
  let s = 0;
  for (let i = 0; i < 4; i++) {
    d += (qa[i] - qb[i]) ** 2;
    s += (qa[i] + qb[i]) ** 2;
  }
  return 4 * Math.atan2(Math.sqrt(d), Math.sqrt(s));
}

/**
 * The rotation angle between two orientations (the smallest turn from one to the other),
 * radians in [0, π]; q and −q count as the same orientation.
 * @param {ArrayLike<number>} qa unit
 * @param {ArrayLike<number>} qb unit
 * @returns {number}
 */
export function rotationDistance(qa, qb) {
  const a = turnedAngle(qa, qb);
  return a > Math.PI ? 2 * Math.PI - a : a;
}

/**
 * Angular speed of a method at time t: how fast the orientation turns, in radians per unit
 * of t, by a central difference of the rotation distance (one-sided at the ends).
 * @param {'euler' | 'nlerp' | 'slerp'} method
 * @param {Keys} keys
 * @param {number} t in [0, 1]
 * @param {number} [h=1e-5] difference step
 * @returns {number}
 */
export function angularSpeed(method, keys, t, h = 1e-5) {
  const t0 = Math.max(0, t - h);
  const t1 = Math.min(1, t + h);
  orientationAt(_qa, method, keys, t0);
  orientationAt(_qb, method, keys, t1);
  return rotationDistance(_qa, _qb) / (t1 - t0);
}

/**
 * Where the nose of the airplane points, scaled to `radius`: the model's nose is +z, so this
 * is radius times the third column of R(q) (docs/lesson.md#quaternion-matrix).
 * @param {number[] | Float32Array} out receives [x, y, z]
 * @param {ArrayLike<number>} q unit [x, y, z, w]
 * @param {number} radius
 * @returns {typeof out} out
 */
export function nosePoint(out, q, radius) {
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  out[0] = radius * (2 * x * z + 2 * y * w);
  out[1] = radius * (2 * y * z - 2 * x * w);
  out[2] = radius * (1 - 2 * x * x - 2 * y * y);
  return out;
}

/**
 * Fills `points` (n + 1 arrays of 3) with the nose path of a method for t = 0, 1/n, ..., 1.
 * @param {Array<number[]>} points
 * @param {'euler' | 'nlerp' | 'slerp'} method
 * @param {Keys} keys
 * @param {number} radius
 * @returns {Array<number[]>} points
 */
export function fillNosePath(points, method, keys, radius) {
  const n = points.length - 1;
  for (let i = 0; i <= n; i++) {
    orientationAt(_qa, method, keys, i / n);
    nosePoint(points[i], _qa, radius);
  }
  return points;
}

/**
 * Samples the angular speed of every method on t = 0, 1/n, ..., 1, in degrees per unit t.
 * @param {Keys} keys
 * @param {number} n
 * @returns {Record<string, Float64Array>} one array of n + 1 values per method
 */
export function speedCurves(keys, n) {
  /** @type {Record<string, Float64Array>} */
  const out = {};
  for (const m of METHODS) {
    const a = new Float64Array(n + 1);
    for (let i = 0; i <= n; i++) a[i] = angularSpeed(m, keys, i / n) / DEG;
    out[m] = a;
  }
  return out;
}
