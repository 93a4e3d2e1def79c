// T·R·S and back: the rotation-and-scale block of Mat4#compose and Mat4#fromQuaternion, and
// the body of Mat4#decompose (internal: not exported from gyrogl/math). Column-major storage:
// mRC, the entry in row R and column C, is m[4C + R].
import { quatFromScaledRotation } from './shepperd.js';
import { unitColumnsScaled } from './rangeSafe.js';

const tmpRot = /* @__PURE__ */ new Float64Array(9);
const tmpScale = /* @__PURE__ */ new Float64Array(3);
// Bounds for the squared column lengths on decompose's direct path, where products of three
// lengths must stay normal numbers.
const LEN_MIN = 2 ** -300;
const LEN_MAX = 2 ** 300;

/**
 * Writes R(q) · S(sx, sy, sz) into the upper 3x3 of out and 0 0 0 1 into its last row
 * (docs/lesson.md#quaternion-matrix, the columns scaled; the doubled products once). The
 * scale comes as numbers, so that fromQuaternion passes no arrays of its own: compose's
 * loads then see only the caller's kinds of array.
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} q unit quaternion [x, y, z, w]
 * @param {number} sx
 * @param {number} sy
 * @param {number} sz
 */
export function rotationScale(out, q, sx, sy, sz) {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const xy = x * y2;
  const xz = x * z2;
  const yy = y * y2;
  const yz = y * z2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  out[0] = (1 - (yy + zz)) * sx;
  out[1] = (xy + wz) * sx;
  out[2] = (xz - wy) * sx;
  out[3] = 0;
  out[4] = (xy - wz) * sy;
  out[5] = (1 - (xx + zz)) * sy;
  out[6] = (yz + wx) * sy;
  out[7] = 0;
  out[8] = (xz + wy) * sz;
  out[9] = (yz - wx) * sz;
  out[10] = (1 - (xx + yy)) * sz;
  out[11] = 0;
  out[15] = 1;
}

/**
 * The body of {@link Mat4#decompose}: m = T(pos)·R(q)·S(scale) split into its parts, for
 * column lengths of any finite size; a mirror goes into scale.x. Calls `q.onChange()` once
 * when q has one.
 * @param {ArrayLike<number>} m affine, column-major
 * @param {ArrayLike<number>} q receives the unit quaternion
 * @param {ArrayLike<number>} pos receives the translation
 * @param {ArrayLike<number>} scale receives the scale
 * @throws {RangeError} if an entry of the upper 3x3 is not a finite number
 */
export function decomposeInto(m, q, pos, scale) {
  const o = /** @type {any} */ (q);
  const p = /** @type {any} */ (pos);
  const s = /** @type {any} */ (scale);
  // mRC = row R, column C
  let m00 = m[0], m10 = m[1], m20 = m[2]; // prettier-ignore
  let m01 = m[4], m11 = m[5], m21 = m[6]; // prettier-ignore
  let m02 = m[8], m12 = m[9], m22 = m[10]; // prettier-ignore
  const l0 = m00 * m00 + m10 * m10 + m20 * m20;
  const l1 = m01 * m01 + m11 * m11 + m21 * m21;
  const l2 = m02 * m02 + m12 * m12 + m22 * m22;
  let s0 = 1;
  let s1 = 1;
  let s2 = 1;
  let k0 = 1;
  let k1 = 1;
  let k2 = 1;
  let one = 1;
  if (l0 >= LEN_MIN && l0 <= LEN_MAX && l1 >= LEN_MIN && l1 <= LEN_MAX && l2 >= LEN_MIN && l2 <= LEN_MAX) {
    s0 = Math.sqrt(l0);
    s1 = Math.sqrt(l1);
    s2 = Math.sqrt(l2);
    // The rotation is R = M·diag(1/s). Rather than divide, scale R by s0·s1·s2 (> 0): column
    // c of M times the product of the other two lengths. The quaternion is normalised at the
    // end, so that common factor drops out; in this range it neither over- nor underflows.
    k0 = s1 * s2;
    k1 = s0 * s2;
    k2 = s0 * s1;
    one = s0 * k0;
  } else {
    // Subnormal, huge, zero or non-finite columns: unit columns (and lengths) computed
    // with a rescaling first, out of line.
    unitColumnsScaled(tmpRot, tmpScale, m);
    m00 = tmpRot[0], m10 = tmpRot[1], m20 = tmpRot[2]; // prettier-ignore
    m01 = tmpRot[3], m11 = tmpRot[4], m21 = tmpRot[5]; // prettier-ignore
    m02 = tmpRot[6], m12 = tmpRot[7], m22 = tmpRot[8]; // prettier-ignore
    s0 = tmpScale[0];
    s1 = tmpScale[1];
    s2 = tmpScale[2];
  }
  // A mirror (negative triple product c0 · (c1 × c2)) goes into column 0 and scale.x.
  if (m00 * (m11 * m22 - m21 * m12) + m10 * (m21 * m02 - m01 * m22) + m20 * (m01 * m12 - m11 * m02) < 0) {
    k0 = -k0;
    s0 = -s0;
  }
  const r00 = m00 * k0, r10 = m10 * k0, r20 = m20 * k0; // prettier-ignore
  const r01 = m01 * k1, r11 = m11 * k1, r21 = m21 * k1; // prettier-ignore
  const r02 = m02 * k2, r12 = m12 * k2, r22 = m22 * k2; // prettier-ignore
  // Shepperd's method on r, whose common factor is `one` (src/math/shepperd.js).
  quatFromScaledRotation(o, r00, r10, r20, r01, r11, r21, r02, r12, r22, one);
  p[0] = m[12];
  p[1] = m[13];
  p[2] = m[14];
  s[0] = s0;
  s[1] = s1;
  s[2] = s2;
  // Anything with an onChange is notified, so that Mat4 needs no import of Quat.
  if (o.onChange) o.onChange();
  return this;
}

/**
 * out = [R t; 0 0 0 1], a column-major 4x4 from the 3x3 R given by rows (mRC is row R,
 * column C) and the translation t.
 * @param {{ [index: number]: number }} out 16 numbers
 * @param {number} m00 @param {number} m01 @param {number} m02 row 0 of R
 * @param {number} m10 @param {number} m11 @param {number} m12 row 1 of R
 * @param {number} m20 @param {number} m21 @param {number} m22 row 2 of R
 * @param {number} tx @param {number} ty @param {number} tz the translation
 */
export function setAffine(out, m00, m01, m02, m10, m11, m12, m20, m21, m22, tx, ty, tz) {
  setColumn(out, 0, m00, m10, m20, 0);
  setColumn(out, 4, m01, m11, m21, 0);
  setColumn(out, 8, m02, m12, m22, 0);
  setColumn(out, 12, tx, ty, tz, 1);
}

/**
 * @param {{ [index: number]: number }} out a column-major 4x4
 * @param {number} o where the column starts: 4 × its index
 * @param {number} r0 @param {number} r1 @param {number} r2 @param {number} r3 its rows 0 to 3
 */
function setColumn(out, o, r0, r1, r2, r3) {
  out[o] = r0;
  out[o + 1] = r1;
  out[o + 2] = r2;
  out[o + 3] = r3;
}
