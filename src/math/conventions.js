// Euler-angle conventions: the 24 axis sequences and the conversions between Euler angles,
// quaternions and rotation matrices. Pure functions. The 12 Tait-Bryan sequences are the six
// closed forms of eulerQuat.js and eulerMatrix.js (an extrinsic one is an intrinsic one
// reversed); the 12 proper ones (first axis repeated) are the product of their elementary
// rotations, computed here.
//
// Conventions (the same as scipy's Rotation.from_euler / as_euler):
// - Angles are radians, given in the order of the sequence letters: angles[0] belongs to
//   seq[0], angles[1] to seq[1], angles[2] to seq[2].
// - Uppercase = intrinsic (each rotation about the axes already moved by the previous ones):
//   R = R_seq[0](angles[0]) · R_seq[1](angles[1]) · R_seq[2](angles[2]).
// - Lowercase = extrinsic (each rotation about the fixed world axes):
//   R = R_seq[2](angles[2]) · R_seq[1](angles[1]) · R_seq[0](angles[0]).
//   So extrinsic 'abc' with [p, q, r] is intrinsic 'CBA' with [r, q, p].
// - Column vectors, right-handed, elementary rotations as in docs/lesson.md#elementary-rotations; quaternions are
//   [x, y, z, w] with the matrix of docs/lesson.md#quaternion-matrix; matrices are column-major 4x4.

import { describe } from './describe.js';
import { normalizeInto } from './rangeSafe.js';
import { checkArray, checkLength, checkUpper3x3 } from './rotationInput.js';
import { quatFromScaledRotation } from './shepperd.js';
import { quatFromHalfAngles, halfAnglesOf } from './eulerQuat.js';
import { rotateAboutAxis } from './quatProduct.js';
import { mat4FromTaitBryan } from './eulerMatrix.js';

const HALF_PI = Math.PI / 2;
const TWO_PI = 2 * Math.PI;

// Below this middle angle (radians, measured in the proper-Euler frame of the method, so
// 0 and π are the singular values) the first and third angles are treated as coupled and
// the third is set to 0. Treating a rotation this close to the singularity as locked
// changes it by at most 2·LOCK_EPSILON rad (≈ 1e-8 degrees), far below the 1e-6 degree
// round-trip goal; scipy uses 1e-7, which costs up to ~1e-5 degrees.
const LOCK_EPSILON = 1e-10;

/** next axis in cyclic order x→y→z→x */
const NEXT = [1, 2, 0];

const INTRINSIC = 'XYZ YZX ZXY XZY ZYX YXZ ZXZ XYX YZY ZYZ XZX YXY';
const EXTRINSIC = INTRINSIC.toLowerCase();

/**
 * One of the 24 Euler sequences: uppercase intrinsic (moving axes), lowercase extrinsic
 * (fixed axes); Tait-Bryan (three different axes) or proper (first axis repeated last).
 * @typedef {'XYZ' | 'YZX' | 'ZXY' | 'XZY' | 'ZYX' | 'YXZ' | 'ZXZ' | 'XYX' | 'YZY' | 'ZYZ' | 'XZX' | 'YXY'
 *   | 'xyz' | 'yzx' | 'zxy' | 'xzy' | 'zyx' | 'yxz' | 'zxz' | 'xyx' | 'yzy' | 'zyz' | 'xzx' | 'yxy'} EulerSequence
 */

/**
 * All 24 Euler sequences: the 12 intrinsic ones (uppercase: 6 Tait-Bryan, then 6 proper)
 * followed by the same 12 in lowercase (extrinsic).
 * @type {ReadonlyArray<EulerSequence>}
 */
export const EULER_SEQUENCES = /* @__PURE__ */ Object.freeze(
  // Pure too, so that a bundle which does not use the list drops it whole.
  /* @__PURE__ */ /** @type {EulerSequence[]} */ ((INTRINSIC + ' ' + EXTRINSIC).split(' ')),
);

const VALID_FORMS =
  `expected 3 axis letters, all uppercase (intrinsic: ${INTRINSIC.replace(/ /g, ', ')}) ` +
  `or all lowercase (extrinsic: ${EXTRINSIC.replace(/ /g, ', ')}), no two neighbouring letters equal`;

/**
 * A parsed Euler sequence.
 * @typedef {object} ParsedSequence
 * @property {ReadonlyArray<number>} axes  the three axes in letter order, 0 = x, 1 = y, 2 = z
 * @property {boolean} intrinsic  true for uppercase (moving axes), false for lowercase (fixed axes)
 * @property {boolean} proper  true when the first axis is repeated last (e.g. 'ZXZ'), false for Tait-Bryan
 * @property {EulerSequence} seq  the sequence string itself
 * @property {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX' | null} order  for a Tait-Bryan
 *   sequence, the intrinsic order of the same rotation ('zxy' is 'YXZ' reversed), whose
 *   angles by axis are this sequence's angles; null for a proper sequence
 */

/** @type {Map<string, ParsedSequence>} valid sequences only, so at most 24 entries */
const _cache = new Map();

/**
 * Parses and caches a sequence; errors name `fn`.
 * @param {unknown} seq
 * @param {string} fn
 * @returns {ParsedSequence}
 */
function sequenceOf(seq, fn) {
  const hit = _cache.get(/** @type {string} */ (seq));
  if (hit !== undefined) return hit;
  let problem = '';
  if (typeof seq !== 'string') problem = 'not a string';
  else if (seq.length !== 3) problem = `length ${seq.length}, not 3`;
  else {
    const upper = seq.toUpperCase();
    const lower = seq.toLowerCase();
    if (seq !== upper && seq !== lower) problem = 'mixed case';
    else if (!/^[XYZ]{3}$/.test(upper)) problem = 'letters other than x, y, z';
    else if (upper[0] === upper[1] || upper[1] === upper[2]) problem = 'two neighbouring letters are equal';
    else {
      const axes = Object.freeze([0, 1, 2].map((n) => upper.charCodeAt(n) - 88)); // 'X' = 88
      const proper = axes[0] === axes[2];
      const intrinsic = seq === upper;
      const order = proper ? null : intrinsic ? upper : upper[2] + upper[1] + upper[0];
      const parsed = Object.freeze({
        axes,
        intrinsic,
        proper,
        seq: /** @type {EulerSequence} */ (seq),
        order: /** @type {ParsedSequence['order']} */ (order),
      });
      _cache.set(seq, parsed);
      return parsed;
    }
  }
  const message = `${fn}: seq is ${describe(seq)}, not a valid Euler sequence (${problem}); ${VALID_FORMS}`;
  throw typeof seq === 'string' ? new RangeError(message) : new TypeError(message);
}

/**
 * Parses an Euler axis sequence. Results are cached, so repeated calls with the same
 * string return the same frozen object and do not allocate.
 * @param {EulerSequence} seq  3 letters of x/y/z, all uppercase (intrinsic) or all lowercase
 *   (extrinsic), no two neighbours equal; see {@link EULER_SEQUENCES}
 * @returns {ParsedSequence} a frozen object; do not try to modify it
 * @throws {RangeError} when `seq` is a string but not one of the 24 sequences (the message
 *   names it and lists the valid forms); {TypeError} when it is not a string
 */
export function parseSequence(seq) {
  return sequenceOf(seq, 'parseSequence');
}

const RADIANS = 'a finite number of radians';

// Scratch (module level: no allocation per call): a quaternion, a 3x3 matrix, and angles by
// axis.
const _v = /* @__PURE__ */ new Float64Array(4);
const _m = /* @__PURE__ */ new Float64Array(9);
const _byAxis = /* @__PURE__ */ new Float64Array(3);
const IDENTITY_QUAT = [0, 0, 0, 1];
/** @type {import('./eulerQuat.js').HalfAngles} */
const _half = { sx: 0, cx: 1, sy: 0, cy: 1, sz: 0, cz: 1 };
const IDENTITY_3X3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * A Tait-Bryan sequence's angles (in letter order) by axis, into _byAxis: the angles of its
 * intrinsic order `p.order` (an extrinsic 'abc' with [p, q, r] is the intrinsic 'CBA' with
 * [r, q, p], the same angle about each axis).
 * @param {ParsedSequence} p
 * @param {ArrayLike<number>} angles
 */
function anglesByAxis(p, angles) {
  const ax = p.axes;
  _byAxis[ax[0]] = angles[0];
  _byAxis[ax[1]] = angles[1];
  _byAxis[ax[2]] = angles[2];
}

/**
 * m := m · R_k(t) (3x3, column-major). R_k turns the plane of the next two axes (k1, k2):
 * its column k1 is (c at k1, s at k2), column k2 is (-s at k1, c at k2).
 * @param {Float64Array} m
 * @param {number} k the axis, 0 = x, 1 = y, 2 = z
 * @param {number} t radians
 */
function matRotateAxis(m, k, t) {
  const c = Math.cos(t);
  const s = Math.sin(t);
  const a = 3 * NEXT[k];
  const b = 3 * NEXT[NEXT[k]];
  for (let r = 0; r < 3; r++) {
    const m1 = m[a + r];
    const m2 = m[b + r];
    m[a + r] = c * m1 + s * m2;
    m[b + r] = c * m2 - s * m1;
  }
}

/**
 * Multiplies `target` on the right by the three elementary turns of a sequence, in product
 * order: R = R_seq[0]·R_seq[1]·R_seq[2] for an intrinsic sequence, R_seq[2]·R_seq[1]·R_seq[0]
 * for an extrinsic one.
 * @param {ParsedSequence} p
 * @param {ArrayLike<number>} angles in letter order
 * @param {(target: Float64Array, axis: number, angle: number) => void} turn target := target · R_axis(angle)
 * @param {Float64Array} target
 */
function multiplyTurns(p, angles, turn, target) {
  const ax = p.axes;
  for (let n = 0; n < 3; n++) {
    const i = p.intrinsic ? n : 2 - n;
    turn(target, ax[i], angles[i]);
  }
}

/**
 * Quaternion of an Euler-angle rotation: for a Tait-Bryan sequence the closed form of its
 * intrinsic order (src/math/eulerQuat.js), for a proper one the product of its three
 * elementary half-angle quaternions.
 * @template {{ [index: number]: number }} T
 * @param {T} out  receives [x, y, z, w] by index assignment (any array-like of length ≥ 4;
 *   the caller does any change notification). May be the same array as `angles`.
 * @param {ArrayLike<number>} angles  [first, second, third] in radians, in the order of the
 *   letters of `seq`; any finite values (no range restriction)
 * @param {EulerSequence} seq  one of {@link EULER_SEQUENCES}: uppercase = intrinsic
 *   (R = R1·R2·R3), lowercase = extrinsic (R = R3·R2·R1)
 * @returns {T} out. The quaternion is the plain product of the three half-angle
 *   quaternions (w is not forced to be ≥ 0).
 * @throws {RangeError} on a bad sequence, fewer than 3 angles, or a non-finite angle
 */
export function quatFromEuler(out, angles, seq) {
  const p = sequenceOf(seq, 'quatFromEuler');
  checkArray('quatFromEuler', 'angles', angles, 3, RADIANS);
  if (p.order !== null) {
    anglesByAxis(p, angles);
    quatFromHalfAngles(out, p.order, halfAnglesOf(_half, _byAxis[0], _byAxis[1], _byAxis[2]));
    return out;
  }
  _v.set(IDENTITY_QUAT);
  multiplyTurns(p, angles, rotateAboutAxis, _v);
  out[0] = _v[0];
  out[1] = _v[1];
  out[2] = _v[2];
  out[3] = _v[3];
  return out;
}

/**
 * Rotation matrix (4x4, column-major) of an Euler-angle rotation, the product of the three
 * elementary rotation matrices: for a Tait-Bryan sequence the closed form of its intrinsic
 * order (src/math/eulerMatrix.js), for a proper one multiplied here.
 * @template {{ [index: number]: number }} T
 * @param {T} out  receives 16 numbers by index assignment: the rotation in the upper 3x3,
 *   zero translation and zero bottom row, out[15] = 1. May be the same array as `angles`.
 * @param {ArrayLike<number>} angles  [first, second, third] in radians, in letter order
 * @param {EulerSequence} seq  one of {@link EULER_SEQUENCES}
 * @returns {T} out
 * @throws {RangeError} on a bad sequence, fewer than 3 angles, or a non-finite angle
 */
export function mat4FromEuler(out, angles, seq) {
  const p = sequenceOf(seq, 'mat4FromEuler');
  checkArray('mat4FromEuler', 'angles', angles, 3, RADIANS);
  if (p.order !== null) {
    anglesByAxis(p, angles);
    mat4FromTaitBryan(out, p.order, _byAxis[0], _byAxis[1], _byAxis[2], 'mat4FromEuler');
    return out;
  }
  _m.set(IDENTITY_3X3);
  multiplyTurns(p, angles, matRotateAxis, _m);
  for (let c = 0; c < 3; c++) {
    out[4 * c] = _m[3 * c];
    out[4 * c + 1] = _m[3 * c + 1];
    out[4 * c + 2] = _m[3 * c + 2];
    out[4 * c + 3] = 0;
  }
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/** @param {number} a wraps an angle in [-2π, 2π] into [-π, π] */
function wrap(a) {
  if (a > Math.PI) return a - TWO_PI;
  if (a < -Math.PI) return a + TWO_PI;
  return a;
}

/**
 * Euler angles from quaternion components (finite, not all zero; any scale).
 *
 * Direct method of E. Bernardes and S. Viollet, "Quaternion to Euler angles conversion:
 * A direct, general and computationally efficient method", PLoS ONE 17(11): e0276302
 * (2022), doi:10.1371/journal.pone.0276302 — derived again here:
 *
 * Work extrinsically: q = q_k(γ) ⊗ q_j(β) ⊗ q_i(α), α about axis i applied first.
 * Proper case (i = k; let k' be the remaining axis and e = ±1 the sign of the permutation
 * (i, j, k')): multiplying out gives
 *   w = cos(β/2)cos((α+γ)/2),  q_i = cos(β/2)sin((α+γ)/2),
 *   q_j = sin(β/2)cos((γ-α)/2), e·q_k' = sin(β/2)sin((γ-α)/2),
 * so with (a, b, c, d) = (w, q_i, q_j, e·q_k'):
 *   β = 2·atan2(|(c, d)|, |(a, b)|) in [0, π], (α+γ)/2 = atan2(b, a), (γ-α)/2 = atan2(d, c).
 * The middle angle comes from atan2 of two norms, accurate at 0 and π alike (acos would
 * lose half the digits there).
 * Tait-Bryan case (i, j, k distinct, sign e): since R_j(-π/2)·R_i(t)·R_j(π/2) = R_k(e·t),
 *   R_j(π/2)·R = R_i(e·γ)·R_j(β + π/2)·R_i(α),
 * a proper sequence (i, j, i). Its quaternion q_j(π/2) ⊗ q is, up to the factor 1/√2,
 *   (a, b, c, d) = (w - q_j, q_i + e·q_k, q_j + w, e·q_k - q_i),
 * and then β = β' - π/2, γ = e·γ'.
 * An intrinsic sequence IJK with [a1, a2, a3] is the extrinsic (K, J, I) with [a3, a2, a1].
 *
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 * @param {ParsedSequence} p
 */
function eulerFromQuatParts(out, x, y, z, w, p) {
  // Scale by the largest component: atan2/hypot are scale-free, and this keeps the sums
  // below away from overflow and underflow for any finite non-zero input.
  const big = Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w));
  x /= big;
  y /= big;
  z /= big;
  w /= big;
  const ax = p.axes;
  // extrinsic axes, first applied first
  const i = p.intrinsic ? ax[2] : ax[0];
  const j = ax[1];
  const k = p.proper ? 3 - i - j : p.intrinsic ? ax[0] : ax[2];
  const e = NEXT[i] === j ? 1 : -1; // (i, j, k) is a cyclic (even) permutation or not
  const qi = i === 0 ? x : i === 1 ? y : z;
  const qj = j === 0 ? x : j === 1 ? y : z;
  const qk = k === 0 ? x : k === 1 ? y : z;
  let a, b, c, d;
  if (p.proper) {
    a = w;
    b = qi;
    c = qj;
    d = e * qk;
  } else {
    a = w - qj;
    b = qi + e * qk;
    c = qj + w;
    d = e * qk - qi;
  }
  // |a|..|d| ≤ 2 here and (a, b, c, d) is not small, so plain square roots serve (no
  // allocation, unlike Math.hypot): a pair below ~1e-154, whose squares underflow, means a
  // middle angle within ~1e-154 of 0 or π, which the lock tests below treat the same way.
  const middle = 2 * Math.atan2(Math.sqrt(c * c + d * d), Math.sqrt(a * a + b * b));
  let alpha; // extrinsic first (applied first)
  let gamma; // extrinsic last
  if (middle <= LOCK_EPSILON) {
    // only α + γ is defined; the user's third angle gets 0
    const sum = 2 * Math.atan2(b, a);
    if (p.intrinsic) {
      alpha = 0;
      gamma = sum;
    } else {
      alpha = sum;
      gamma = 0;
    }
  } else if (middle >= Math.PI - LOCK_EPSILON) {
    // only γ - α is defined
    const diff = 2 * Math.atan2(d, c);
    if (p.intrinsic) {
      alpha = 0;
      gamma = diff;
    } else {
      alpha = -diff;
      gamma = 0;
    }
  } else {
    const halfSum = Math.atan2(b, a);
    const halfDiff = Math.atan2(d, c);
    alpha = halfSum - halfDiff;
    gamma = halfSum + halfDiff;
  }
  let beta = middle;
  if (!p.proper) {
    beta -= HALF_PI;
    gamma *= e;
  }
  alpha = wrap(alpha);
  gamma = wrap(gamma);
  // + 0 turns a -0 from the sign flips into +0 for the locked angle
  if (p.intrinsic) {
    out[0] = gamma + 0;
    out[1] = beta;
    out[2] = alpha + 0;
  } else {
    out[0] = alpha + 0;
    out[1] = beta;
    out[2] = gamma + 0;
  }
}

/**
 * Euler angles of a quaternion, in scipy's canonical form.
 * @template {{ [index: number]: number }} T
 * @param {T} out  receives [first, second, third] in radians (letter order of `seq`) by
 *   index assignment. May be the same array as `q`.
 * @param {ArrayLike<number>} q  [x, y, z, w]; need not be unit length (only its direction
 *   matters); q and -q give the same angles
 * @param {EulerSequence} seq  one of {@link EULER_SEQUENCES}
 * @returns {T} out, with first and third in [-π, π] and second in [-π/2, π/2] (Tait-Bryan)
 *   or [0, π] (proper). At gimbal lock (second within ~1e-10 rad of ±π/2, resp. 0 or π) the
 *   third angle is 0 and the first carries the whole turn, as in scipy.
 * @throws {RangeError} on a bad sequence, a non-finite component, or the zero quaternion
 */
export function eulerFromQuat(out, q, seq) {
  const p = sequenceOf(seq, 'eulerFromQuat');
  checkArray('eulerFromQuat', 'q', q, 4);
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  if (x === 0 && y === 0 && z === 0 && w === 0) {
    throw new RangeError(
      'eulerFromQuat: q is the zero quaternion [0, 0, 0, 0]; expected a non-zero quaternion',
    );
  }
  eulerFromQuatParts(out, x, y, z, w, p);
  return out;
}

/**
 * Euler angles of the rotation in the upper 3x3 of a column-major 4x4 matrix, in the same
 * canonical form as {@link eulerFromQuat}.
 *
 * The three columns are normalised first, so a matrix with (non-uniform) scale still gives
 * the angles of its rotation. Shear or a reflection (negative determinant) has no exact
 * answer; the result is then finite but unspecified. The rotation becomes a quaternion by
 * Shepperd's method (src/math/shepperd.js), then angles as {@link eulerFromQuat} reads them.
 * @template {{ [index: number]: number }} T
 * @param {T} out  receives [first, second, third] in radians. May be the same array as `m`
 *   (only its upper 3x3 is read, before anything is written).
 * @param {ArrayLike<number>} m  16 numbers, column-major; translation and last row ignored
 * @param {EulerSequence} seq  one of {@link EULER_SEQUENCES}
 * @returns {T} out
 * @throws {RangeError} on a bad sequence, fewer than 16 entries, a non-finite entry in the
 *   upper 3x3, or a zero column
 */
export function eulerFromMat4(out, m, seq) {
  const p = sequenceOf(seq, 'eulerFromMat4');
  checkLength('eulerFromMat4', 'm', m, 16, 'an array of 16 numbers (a column-major 4x4)');
  checkUpper3x3('eulerFromMat4', 'm', m);
  // normalised columns into _m (column-major 3x3: mRC = row R, column C at _m[3C + R])
  for (let c = 0; c < 3; c++) {
    // normalizeInto keeps the direction of a subnormal column too.
    if (!normalizeInto(_m, 3 * c, m[4 * c], m[4 * c + 1], m[4 * c + 2])) {
      throw new RangeError(
        `eulerFromMat4: column ${c} of m (m[${4 * c}..${4 * c + 2}]) is (0, 0, 0); expected a rotation, whose columns are unit vectors`,
      );
    }
  }
  // The rotation as a quaternion by Shepperd's method (shepperd.js): no component comes
  // from a cancelling difference of nearly equal entries.
  quatFromScaledRotation(_v, _m[0], _m[1], _m[2], _m[3], _m[4], _m[5], _m[6], _m[7], _m[8], 1);
  eulerFromQuatParts(out, _v[0], _v[1], _v[2], _v[3], p);
  return out;
}

/**
 * Whether Euler angles sit at their gimbal lock, where the first and third rotations turn
 * about the same axis and one degree of freedom is lost (docs/lesson.md#gimbal-lock).
 * @param {ArrayLike<number>} angles  [first, second, third] in radians, letter order of `seq`;
 *   only the second angle decides, taken modulo 2π (so 3π/2 counts as -π/2)
 * @param {EulerSequence} seq  one of {@link EULER_SEQUENCES}
 * @param {number} [toleranceRad=1e-6]  how close (radians, ≥ 0) the second angle must be to
 *   the singular value: ±π/2 for Tait-Bryan, 0 or π for proper sequences
 * @returns {boolean}
 * @throws {RangeError} on a bad sequence, fewer than 3 or non-finite angles, or a negative or
 *   non-finite tolerance; {TypeError} for a value of the wrong type
 */
export function isGimbalLocked(angles, seq, toleranceRad = 1e-6) {
  const p = sequenceOf(seq, 'isGimbalLocked');
  checkArray('isGimbalLocked', 'angles', angles, 3, RADIANS);
  if (typeof toleranceRad !== 'number' || !(toleranceRad >= 0 && toleranceRad < Infinity)) {
    const message = `isGimbalLocked: toleranceRad is ${describe(toleranceRad)}; expected a finite number of radians ≥ 0`;
    throw typeof toleranceRad === 'number' ? new RangeError(message) : new TypeError(message);
  }
  // The singular values repeat every π: kπ (proper) or π/2 + kπ (Tait-Bryan).
  const t = p.proper ? angles[1] : angles[1] - HALF_PI;
  const r = t - Math.PI * Math.round(t / Math.PI);
  return Math.abs(r) <= toleranceRad;
}
