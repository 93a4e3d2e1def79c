// Euler angles ↔ rotation matrix for the six intrinsic Tait-Bryan orders of OGL and three.js,
// as closed forms (docs/lesson.md#yxz-matrix). Mat4#fromEuler, Euler#fromRotationMatrix and the
// 24-sequence mat4FromEuler of conventions.js come here for these six orders (internal: not
// exported from gyrogl/math). Entries are named by row and column: mRC is row R, column C,
// stored at m[4C + R] in a column-major 4x4.
//
// The elementary rotations (docs/lesson.md#elementary-rotations), c = cos t, s = sin t:
//
//   Rx(t) = | 1  0  0 |    Ry(t) = |  c  0  s |    Rz(t) = | c -s  0 |
//           | 0  c -s |            |  0  1  0 |            | s  c  0 |
//           | 0  s  c |            | -s  0  c |            | 0  0  1 |
//
// An order 'ABC' is the product R = R_A(a)·R_B(b)·R_C(c), with a the angle about axis A, and
// so on. Below, c1, s1 are the cosine and sine of the first letter's angle, c2, s2 of the
// second's and c3, s3 of the third's: for the lesson's 'YXZ', R = Ry(α)·Rx(β)·Rz(γ) with
// α = y, β = x and γ = z.
import { badOrder } from './eulerQuat.js';
import { setAffine } from './mat4Compose.js';

/**
 * Writes the rotation R (given by rows) into the upper 3x3 of a column-major 4x4, with zero
 * translation and last row 0 0 0 1.
 * @param {{ [index: number]: number }} out 16 numbers
 * @param {number} m00 @param {number} m01 @param {number} m02 row 0 of R
 * @param {number} m10 @param {number} m11 @param {number} m12 row 1 of R
 * @param {number} m20 @param {number} m21 @param {number} m22 row 2 of R
 */
function setRotation(out, m00, m01, m02, m10, m11, m12, m20, m21, m22) {
  setAffine(out, m00, m01, m02, m10, m11, m12, m20, m21, m22, 0, 0, 0);
}

/**
 * out = the rotation matrix of Euler angles (x, y, z by axis, radians) in the intrinsic
 * order `order`, the product of its three elementary rotations multiplied out. For 'YXZ'
 * (docs/lesson.md#yxz-matrix):
 *
 *   R = Ry(α)·Rx(β)·Rz(γ) = | c1 c3 + s1 s2 s3   s1 s2 c3 − c1 s3   s1 c2 |
 *                           | c2 s3              c2 c3              −s2   |
 *                           | c1 s2 s3 − s1 c3   s1 s3 + c1 s2 c3   c1 c2 |
 *
 * @param {{ [index: number]: number }} out receives 16 numbers, column-major, zero translation
 * @param {string} order one of 'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'
 * @param {number} x angle about X
 * @param {number} y angle about Y
 * @param {number} z angle about Z
 * @param {string} fn the public function, for the error message
 * @throws {RangeError} if the order is not one of the six (TypeError if not a string)
 */
export function mat4FromTaitBryan(out, order, x, y, z, fn) {
  const cx = Math.cos(x), sx = Math.sin(x); // prettier-ignore
  const cy = Math.cos(y), sy = Math.sin(y); // prettier-ignore
  const cz = Math.cos(z), sz = Math.sin(z); // prettier-ignore
  switch (order) {
    case 'YXZ': {
      const c1 = cy, s1 = sy, c2 = cx, s2 = sx, c3 = cz, s3 = sz; // prettier-ignore
      return setRotation(out,
        c1 * c3 + s1 * s2 * s3, s1 * s2 * c3 - c1 * s3, s1 * c2,
        c2 * s3,                c2 * c3,                -s2,
        c1 * s2 * s3 - s1 * c3, s1 * s3 + c1 * s2 * c3, c1 * c2); // prettier-ignore
    }
    case 'XYZ': {
      const c1 = cx, s1 = sx, c2 = cy, s2 = sy, c3 = cz, s3 = sz; // prettier-ignore
      return setRotation(out,
        c2 * c3,                -c2 * s3,               s2,
        c1 * s3 + s1 * s2 * c3, c1 * c3 - s1 * s2 * s3, -s1 * c2,
        s1 * s3 - c1 * s2 * c3, s1 * c3 + c1 * s2 * s3, c1 * c2); // prettier-ignore
    }
    case 'XZY': {
      const c1 = cx, s1 = sx, c2 = cz, s2 = sz, c3 = cy, s3 = sy; // prettier-ignore
      return setRotation(out,
        c2 * c3,                -s2,     c2 * s3,
        s1 * s3 + c1 * s2 * c3, c1 * c2, c1 * s2 * s3 - s1 * c3,
        s1 * s2 * c3 - c1 * s3, s1 * c2, c1 * c3 + s1 * s2 * s3); // prettier-ignore
    }
    case 'YZX': {
      const c1 = cy, s1 = sy, c2 = cz, s2 = sz, c3 = cx, s3 = sx; // prettier-ignore
      return setRotation(out,
        c1 * c2,  s1 * s3 - c1 * s2 * c3, c1 * s2 * s3 + s1 * c3,
        s2,       c2 * c3,                -c2 * s3,
        -s1 * c2, c1 * s3 + s1 * s2 * c3, c1 * c3 - s1 * s2 * s3); // prettier-ignore
    }
    case 'ZXY': {
      const c1 = cz, s1 = sz, c2 = cx, s2 = sx, c3 = cy, s3 = sy; // prettier-ignore
      return setRotation(out,
        c1 * c3 - s1 * s2 * s3, -s1 * c2, c1 * s3 + s1 * s2 * c3,
        s1 * c3 + c1 * s2 * s3, c1 * c2,  s1 * s3 - c1 * s2 * c3,
        -c2 * s3,               s2,       c2 * c3); // prettier-ignore
    }
    case 'ZYX': {
      const c1 = cz, s1 = sz, c2 = cy, s2 = sy, c3 = cx, s3 = sx; // prettier-ignore
      return setRotation(out,
        c1 * c2, c1 * s2 * s3 - s1 * c3, s1 * s3 + c1 * s2 * c3,
        s1 * c2, c1 * c3 + s1 * s2 * s3, s1 * s2 * c3 - c1 * s3,
        -s2,     c2 * s3,                c2 * c3); // prettier-ignore
    }
    default:
      throw badOrder(fn, 'order', order);
  }
}

// Squared column lengths in this range (lengths 2^-300 to 2^300) are safe to take the square
// root of and divide by; outside it the caller takes the general path of conventions.js.
const SQUARE_MIN = 2 ** -600;
const SQUARE_MAX = 2 ** 600;
// The largest |sin| of the middle angle that is read from the entries: beyond, near the
// gimbal lock (docs/lesson.md#gimbal-lock), the entries lose their digits.
const LOCK = 0.99999;

/**
 * The Euler angles (by axis, into out[0], out[1], out[2]) of the rotation in the upper 3x3 of
 * a column-major 4x4, in the intrinsic Tait-Bryan order `order`, read from its entries
 * (docs/lesson.md#yxz-matrix): the middle angle is the arcsine of one entry, the outer angles
 * are atan2 of two entries each. For 'YXZ': β = asin(−m12), α = atan2(m02, m22),
 * γ = atan2(m10, m11). Columns are divided by their lengths first (any scale), and an exact
 * rotation's unit columns are used as they are.
 *
 * Returns false, writing nothing, where these entries do not determine the angles well: near
 * the gimbal lock (|sin| of the middle angle ≥ 0.99999) and for columns too long, too short
 * or not finite to square. Away from the lock (cos ≥ 0.0045) atan2 of the entries loses at
 * most ~1e-13 rad to their rounding.
 * @param {{ [index: number]: number }} out receives the angles x, y, z (radians; −0 as 0)
 * @param {ArrayLike<number>} m 16 numbers, column-major
 * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} order
 * @returns {boolean} whether the angles were written
 */
export function taitBryanFromMat4(out, m, order) {
  // Column c of m is column c of the rotation times its length: mRC / |column C|.
  const l0 = columnSquare(m, 0);
  const l1 = columnSquare(m, 1);
  const l2 = columnSquare(m, 2);
  let k0 = 1;
  let k1 = 1;
  let k2 = 1;
  if (!(isUnitSquare(l0) && isUnitSquare(l1) && isUnitSquare(l2))) {
    if (!(isSafeSquare(l0) && isSafeSquare(l1) && isSafeSquare(l2))) return false;
    k0 = 1 / Math.sqrt(l0);
    k1 = 1 / Math.sqrt(l1);
    k2 = 1 / Math.sqrt(l2);
  }
  // Each case reads only its five entries.
  switch (order) {
    case 'YXZ': {
      const m12 = m[9] * k2, m02 = m[8] * k2, m22 = m[10] * k2, m10 = m[1] * k0, m11 = m[5] * k1; // prettier-ignore
      if (isNearLock(m12)) return false;
      return setAngles(out, Math.asin(-m12), Math.atan2(m02, m22), Math.atan2(m10, m11));
    }
    case 'XYZ': {
      const m02 = m[8] * k2, m12 = m[9] * k2, m22 = m[10] * k2, m00 = m[0] * k0, m01 = m[4] * k1; // prettier-ignore
      if (isNearLock(m02)) return false;
      return setAngles(out, Math.atan2(-m12, m22), Math.asin(m02), Math.atan2(-m01, m00));
    }
    case 'XZY': {
      const m01 = m[4] * k1, m21 = m[6] * k1, m11 = m[5] * k1, m02 = m[8] * k2, m00 = m[0] * k0; // prettier-ignore
      if (isNearLock(m01)) return false;
      return setAngles(out, Math.atan2(m21, m11), Math.atan2(m02, m00), Math.asin(-m01));
    }
    case 'YZX': {
      const m10 = m[1] * k0, m12 = m[9] * k2, m11 = m[5] * k1, m20 = m[2] * k0, m00 = m[0] * k0; // prettier-ignore
      if (isNearLock(m10)) return false;
      return setAngles(out, Math.atan2(-m12, m11), Math.atan2(-m20, m00), Math.asin(m10));
    }
    case 'ZXY': {
      const m21 = m[6] * k1, m20 = m[2] * k0, m22 = m[10] * k2, m01 = m[4] * k1, m11 = m[5] * k1; // prettier-ignore
      if (isNearLock(m21)) return false;
      return setAngles(out, Math.asin(m21), Math.atan2(-m20, m22), Math.atan2(-m01, m11));
    }
    default: {
      // 'ZYX'
      const m20 = m[2] * k0, m21 = m[6] * k1, m22 = m[10] * k2, m10 = m[1] * k0, m00 = m[0] * k0; // prettier-ignore
      if (isNearLock(m20)) return false;
      return setAngles(out, Math.atan2(m21, m22), Math.asin(-m20), Math.atan2(m10, m00));
    }
  }
}

/**
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {true}
 */
function setAngles(out, x, y, z) {
  // + 0 turns -0 into 0
  out[0] = x + 0;
  out[1] = y + 0;
  out[2] = z + 0;
  return true;
}

/**
 * @param {number} sine the middle angle's sine, an entry of a rotation matrix
 * @returns {boolean} whether |sine| ≥ 0.99999 (or it is NaN)
 */
function isNearLock(sine) {
  return !(Math.abs(sine) < LOCK);
}

/**
 * @param {ArrayLike<number>} m a column-major 4x4 matrix
 * @param {number} c 0, 1 or 2
 * @returns {number} the squared length of column c of the upper 3x3
 */
function columnSquare(m, c) {
  const x = m[4 * c];
  const y = m[4 * c + 1];
  const z = m[4 * c + 2];
  return x * x + y * y + z * z;
}

/**
 * @param {number} s a squared length
 * @returns {boolean} whether it is in [SQUARE_MIN, SQUARE_MAX] (false for NaN and ±Infinity)
 */
function isSafeSquare(s) {
  return s >= SQUARE_MIN && s <= SQUARE_MAX;
}

/**
 * @param {number} s a squared length
 * @returns {boolean} whether it is 1 to rounding (a unit column of a rotation matrix)
 */
function isUnitSquare(s) {
  return s > 1 - 1e-14 && s < 1 + 1e-14;
}
