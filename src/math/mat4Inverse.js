// The inverse and the determinant of a 4x4 matrix, the bodies of Mat4#inverse and
// Mat4#determinant (internal: not exported from gyrogl/math). Column-major storage: mRC, the
// entry in row R and column C, is m[4C + R].
import { SQ_MIN, SQ_MAX } from './rangeSafe.js';
import { setAffine } from './mat4Compose.js';

const tmpMat = /* @__PURE__ */ new Float64Array(16);

/**
 * out = m⁻¹ (the body of {@link Mat4#inverse}); out may be m. An affine m takes the shorter
 * path of {@link invAffine}.
 * @template {{ [index: number]: number }} T
 * @param {T} out
 * @param {ArrayLike<number>} m
 * @returns {T}
 */
export function invert4(out, m) {
  if (isAffine(m) && invAffine(out, m)) return out;
  return invGeneral(out, m);
}

/**
 * @param {ArrayLike<number>} m column-major 4x4
 * @returns {number} the determinant; for an affine matrix that of its upper 3x3
 */
export function determinant4(m) {
  return isAffine(m) ? det3(m) : det4(m);
}

/**
 * @param {ArrayLike<number>} m column-major 4x4
 * @returns {boolean} whether the last row is exactly 0 0 0 1
 */
export function isAffine(m) {
  return m[3] === 0 && m[7] === 0 && m[11] === 0 && m[15] === 1;
}

/**
 * out = m⁻¹ for any 4x4 (the body of {@link Mat4#inverse}); out may be m.
 * @template {{ [index: number]: number }} T
 * @param {T} out
 * @param {ArrayLike<number>} m
 * @returns {T}
 */
function invGeneral(out, m) {
  // Laplace expansion by the 2x2 minors of columns 0 and 1 (s0…s5) and of columns 2 and 3
  // (c0…c5): D. Eberly, "The Laplace Expansion Theorem: Computing the Determinants and
  // Inverses of Matrices", Geometric Tools. mRC = row R, column C = m[4C + R].
  const m00 = m[0], m10 = m[1], m20 = m[2], m30 = m[3]; // prettier-ignore
  const m01 = m[4], m11 = m[5], m21 = m[6], m31 = m[7]; // prettier-ignore
  const m02 = m[8], m12 = m[9], m22 = m[10], m32 = m[11]; // prettier-ignore
  const m03 = m[12], m13 = m[13], m23 = m[14], m33 = m[15]; // prettier-ignore
  const s0 = m00 * m11 - m01 * m10;
  const s1 = m00 * m21 - m01 * m20;
  const s2 = m00 * m31 - m01 * m30;
  const s3 = m10 * m21 - m11 * m20;
  const s4 = m10 * m31 - m11 * m30;
  const s5 = m20 * m31 - m21 * m30;
  const c5 = m22 * m33 - m23 * m32;
  const c4 = m12 * m33 - m13 * m32;
  const c3 = m12 * m23 - m13 * m22;
  const c2 = m02 * m33 - m03 * m32;
  const c1 = m02 * m23 - m03 * m22;
  const c0 = m02 * m13 - m03 * m12;
  const det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
  const ad = Math.abs(det);
  if (!(ad >= SQ_MIN && ad <= SQ_MAX)) return invRescaled(out, m, ad);
  // m⁻¹ = adj(m) / det: each entry a cofactor over the determinant.
  const k = 1 / det;
  out[0] = (m11 * c5 - m21 * c4 + m31 * c3) * k;
  out[1] = (m20 * c4 - m10 * c5 - m30 * c3) * k;
  out[2] = (m13 * s5 - m23 * s4 + m33 * s3) * k;
  out[3] = (m22 * s4 - m12 * s5 - m32 * s3) * k;
  out[4] = (m21 * c2 - m01 * c5 - m31 * c1) * k;
  out[5] = (m00 * c5 - m20 * c2 + m30 * c1) * k;
  out[6] = (m23 * s2 - m03 * s5 - m33 * s1) * k;
  out[7] = (m02 * s5 - m22 * s2 + m32 * s1) * k;
  out[8] = (m01 * c4 - m11 * c2 + m31 * c0) * k;
  out[9] = (m10 * c2 - m00 * c4 - m30 * c0) * k;
  out[10] = (m03 * s4 - m13 * s2 + m33 * s0) * k;
  out[11] = (m12 * s2 - m02 * s4 - m32 * s0) * k;
  out[12] = (m11 * c1 - m01 * c3 - m21 * c0) * k;
  out[13] = (m00 * c3 - m10 * c1 + m20 * c0) * k;
  out[14] = (m13 * s1 - m03 * s3 - m23 * s0) * k;
  out[15] = (m02 * s3 - m12 * s1 + m22 * s0) * k;
  return out;
}

/**
 * The slow branch of {@link invGeneral}, for a determinant whose reciprocal would over- or
 * underflow: (s·m)⁻¹ = m⁻¹ / s, with s a power of two (exact scaling) that brings det(s·m) =
 * s⁴·det(m) near 1. A zero or non-finite determinant gives the zero matrix. out may be m.
 * @template {{ [index: number]: number }} T
 * @param {T} out
 * @param {ArrayLike<number>} m
 * @param {number} ad |det m|
 * @returns {T}
 */
function invRescaled(out, m, ad) {
  // s = 0 for a zero or non-finite determinant, whose scaled determinant is then 0 or NaN.
  const s = ad > 0 && Number.isFinite(ad) ? 2 ** -Math.round(Math.log2(ad) / 4) : 0;
  for (let i = 0; i < 16; i++) tmpMat[i] = m[i] * s;
  const scaledDet = Math.abs(det4(tmpMat));
  // No inverse, or scaling under- or overflowed an entry: the zero matrix.
  if (!(scaledDet >= SQ_MIN && scaledDet <= SQ_MAX)) {
    for (let i = 0; i < 16; i++) out[i] = 0;
    return out;
  }
  invGeneral(out, tmpMat);
  for (let i = 0; i < 16; i++) out[i] *= s;
  return out;
}

/**
 * out = m⁻¹ for an affine m = [A t; 0 1] (the caller checked the last row): [A⁻¹, -A⁻¹·t;
 * 0 1], about half the products of the general inverse. Returns false, writing nothing, when
 * det A is outside [SQ_MIN, SQ_MAX] (zero, subnormal, huge or not finite) or t is not finite:
 * the general path then handles it. out may be m.
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} m
 * @returns {boolean}
 */
function invAffine(out, m) {
  // A⁻¹ = adj(A) / det A for the upper 3x3 A (mRC = row R, column C = m[4C + R]; nRC the
  // same entry of A⁻¹), det A expanded along column 0 with the cofactors c00, c10, c20.
  const m00 = m[0], m10 = m[1], m20 = m[2]; // prettier-ignore
  const m01 = m[4], m11 = m[5], m21 = m[6]; // prettier-ignore
  const m02 = m[8], m12 = m[9], m22 = m[10]; // prettier-ignore
  const t0 = m[12], t1 = m[13], t2 = m[14]; // prettier-ignore
  const c00 = m11 * m22 - m21 * m12;
  const c10 = m21 * m02 - m01 * m22;
  const c20 = m01 * m12 - m11 * m02;
  const det = m00 * c00 + m10 * c10 + m20 * c20;
  const ad = Math.abs(det);
  if (!(ad >= SQ_MIN && ad <= SQ_MAX)) return false;
  if (!Number.isFinite(t0) || !Number.isFinite(t1) || !Number.isFinite(t2)) return false;
  const k = 1 / det;
  const n00 = c00 * k;
  const n10 = (m20 * m12 - m10 * m22) * k;
  const n20 = (m10 * m21 - m20 * m11) * k;
  const n01 = c10 * k;
  const n11 = (m00 * m22 - m20 * m02) * k;
  const n21 = (m20 * m01 - m00 * m21) * k;
  const n02 = c20 * k;
  const n12 = (m10 * m02 - m00 * m12) * k;
  const n22 = (m00 * m11 - m10 * m01) * k;
  // [A t; 0 1]⁻¹ = [A⁻¹  −A⁻¹·t; 0 1]
  const tx = -(n00 * t0 + n01 * t1 + n02 * t2);
  const ty = -(n10 * t0 + n11 * t1 + n12 * t2);
  const tz = -(n20 * t0 + n21 * t1 + n22 * t2);
  setAffine(out, n00, n01, n02, n10, n11, n12, n20, n21, n22, tx, ty, tz);
  return true;
}

/**
 * The determinant of the upper 3x3 of a column-major 4x4 (that of an affine matrix).
 * @param {ArrayLike<number>} m
 * @returns {number}
 */
function det3(m) {
  return (
    m[0] * (m[5] * m[10] - m[6] * m[9]) -
    m[4] * (m[1] * m[10] - m[2] * m[9]) +
    m[8] * (m[1] * m[6] - m[2] * m[5])
  );
}

/**
 * The determinant of any column-major 4x4, by 2x2 minors of its first two and last two columns.
 * @param {ArrayLike<number>} m
 * @returns {number}
 */
function det4(m) {
  const m00 = m[0], m10 = m[1], m20 = m[2], m30 = m[3]; // prettier-ignore
  const m01 = m[4], m11 = m[5], m21 = m[6], m31 = m[7]; // prettier-ignore
  const m02 = m[8], m12 = m[9], m22 = m[10], m32 = m[11]; // prettier-ignore
  const m03 = m[12], m13 = m[13], m23 = m[14], m33 = m[15]; // prettier-ignore
  return (
    (m00 * m11 - m01 * m10) * (m22 * m33 - m23 * m32) -
    (m00 * m21 - m01 * m20) * (m12 * m33 - m13 * m32) +
    (m00 * m31 - m01 * m30) * (m12 * m23 - m13 * m22) +
    (m10 * m21 - m11 * m20) * (m02 * m33 - m03 * m32) -
    (m10 * m31 - m11 * m30) * (m02 * m23 - m03 * m22) +
    (m20 * m31 - m21 * m30) * (m02 * m13 - m03 * m12)
  );
}
