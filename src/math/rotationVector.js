// The exponential and logarithm maps between rotation vectors and unit quaternions
// (docs/rotations.md#rotation-vectors), and the normalised product of Quat#integrate's step.
// Internal: Quat#fromRotationVector, Quat#toRotationVector, Quat#pow, Quat#integrate, Slerp
// and RotationSpline share them.
import { checkQuat } from './rotationInput.js';
import { SQ_MIN, SQ_MAX, expScaled } from './rangeSafe.js';
import { multiplyQuat } from './quatProduct.js';

/**
 * exp: writes into out[0..3] the unit quaternion of the rotation vector v = (x, y, z), i.e.
 * the rotation by θ = |v| radians about v / θ:
 * q = (v · sin(θ/2)/θ, cos(θ/2)). Below θ = 1e-3 the factor sin(θ/2)/θ is its Taylor series
 * 1/2 − θ²/48 + θ⁴/3840 (the next term, θ⁶/645120, is under 2e-24), so θ = 0 needs no
 * division.
 * @param {{ [index: number]: number }} out receives [x, y, z, w]; may be v
 * @param {ArrayLike<number>} v the rotation vector
 * @param {string} fn the public function, for the error message
 * @param {string} name its argument
 * @throws {RangeError} if a component is not finite
 */
export function expInto(out, v, fn, name) {
  const x = v[0];
  const y = v[1];
  const z = v[2];
  const t2 = x * x + y * y + z * z;
  if (!(t2 <= SQ_MAX)) {
    expScaled(out, v, fn, name);
    return;
  }
  const theta = Math.sqrt(t2);
  const k = theta < 1e-3 ? 0.5 - t2 / 48 + (t2 * t2) / 3840 : Math.sin(theta / 2) / theta;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = Math.cos(theta / 2);
}

/**
 * log: writes into out[0..2] the rotation vector θ·u of the rotation q = (x, y, z, w), with
 * the angle θ = 2·atan2(|v|, |w|) in [0, π] (q and −q give the same vector) and u the unit
 * axis. q need not be unit: its length is ignored. With r = |v|/|w| below 1e-3 the factor
 * θ/|v| is (2/|w|)·(1 − r²/3 + r⁴/5), the series of 2·atan(r)/(r·|w|) (next term r⁶/7, under
 * 1.5e-19), so the identity needs no division by |v| = 0.
 * @param {{ [index: number]: number }} out receives (x, y, z); may be q
 * @param {ArrayLike<number>} q [x, y, z, w]
 * @param {string} fn the public function, for the error message
 * @param {string} name its argument
 * @throws {RangeError} if a component is not finite, or q is zero
 */
export function logInto(out, q, fn, name) {
  let x = q[0];
  let y = q[1];
  let z = q[2];
  let w = q[3];
  let s2 = x * x + y * y + z * z;
  let n2 = s2 + w * w;
  if (!(n2 >= SQ_MIN && n2 <= SQ_MAX)) {
    // Not finite, zero, or huge or tiny: check, then divide all four by the largest |one|
    // (the rotation does not change).
    checkQuat(fn, name, q);
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w));
    x /= m;
    y /= m;
    z /= m;
    w /= m;
    s2 = x * x + y * y + z * z;
    n2 = s2 + w * w;
  }
  const s = Math.sqrt(s2);
  const aw = Math.abs(w);
  let k;
  if (s < 1e-3 * aw) {
    const r2 = s2 / (w * w);
    k = (2 / aw) * (1 - r2 / 3 + (r2 * r2) / 5);
  } else {
    k = (2 * Math.atan2(s, aw)) / s;
  }
  // The sign of −q, if w < 0, so that the angle is at most π.
  if (w < 0) k = -k;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
}

/**
 * out = normalize(a · b) (Hamilton product), read before written so that out may be a or b.
 * Does not notify.
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 */
export function productNormalized(out, a, b) {
  multiplyQuat(out, a, b);
  const k = 1 / Math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
  out[0] *= k;
  out[1] *= k;
  out[2] *= k;
  out[3] *= k;
}
