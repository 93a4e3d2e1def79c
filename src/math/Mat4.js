import { quatFromScaledRotation } from './shepperd.js';
import { mat4FromTaitBryan } from './eulerMatrix.js';
import { SQ_MIN, SQ_MAX, normalizeInto, norm3Scaled, unitColumnsScaled } from './rangeSafe.js';

/** Scratch storage so that no method allocates; never escapes this module. */
const tmpRot = /* @__PURE__ */ new Float64Array(9);
const tmpScale = /* @__PURE__ */ new Float64Array(3);
const tmpVec = [0, 0, 0];
const tmpMat = /* @__PURE__ */ new Float64Array(16);

// Sums of squares in [SQ_MIN, SQ_MAX] (rangeSafe.js) are exact enough to use directly; the
// same bounds serve for |det| in `inverse`.
// Narrower bounds for the squared column lengths on decompose's fast path, where products
// of three lengths must stay normal numbers.
const LEN_MIN = 2 ** -300;
const LEN_MAX = 2 ** 300;

/**
 * A 4x4 matrix of float64 numbers in column-major order, as WebGL expects: element (row r,
 * column c) is `m[c * 4 + r]`, the translation is `m[12], m[13], m[14]` (also `m.x`, `m.y`,
 * `m.z`; `m.w` is `m[15]`). API-compatible with OGL 1.0.11's `Mat4`.
 *
 * Every method writes the receiver and returns it; the receiver may also be any input
 * (`a.multiply(a, a)` is safe). Multiplication, transforms and the builders are inner-loop
 * operations and do not validate their inputs. `slice` and `map` return plain Arrays.
 *
 * @extends {Array<number>}
 */
export class Mat4 extends Array {
  /**
   * Arguments in storage (column-major) order; the defaults make the identity.
   * @param {number} [m00=1] column 0, row 0
   * @param {number} [m01=0] column 0, row 1
   * @param {number} [m02=0]
   * @param {number} [m03=0]
   * @param {number} [m10=0] column 1, row 0
   * @param {number} [m11=1]
   * @param {number} [m12=0]
   * @param {number} [m13=0]
   * @param {number} [m20=0]
   * @param {number} [m21=0]
   * @param {number} [m22=1]
   * @param {number} [m23=0]
   * @param {number} [m30=0] translation x
   * @param {number} [m31=0] translation y
   * @param {number} [m32=0] translation z
   * @param {number} [m33=1]
   */
  constructor(
    m00 = 1,
    m01 = 0,
    m02 = 0,
    m03 = 0,
    m10 = 0,
    m11 = 1,
    m12 = 0,
    m13 = 0,
    m20 = 0,
    m21 = 0,
    m22 = 1,
    m23 = 0,
    m30 = 0,
    m31 = 0,
    m32 = 0,
    m33 = 1,
  ) {
    super(m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33);
  }

  /** Array methods that build new arrays build plain Arrays. */
  static get [Symbol.species]() {
    return Array;
  }

  /** Translation x, `m[12]`. @type {number} */
  get x() {
    return this[12];
  }
  set x(v) {
    this[12] = v;
  }

  /** Translation y, `m[13]`. @type {number} */
  get y() {
    return this[13];
  }
  set y(v) {
    this[13] = v;
  }

  /** Translation z, `m[14]`. @type {number} */
  get z() {
    return this[14];
  }
  set z(v) {
    this[14] = v;
  }

  /** `m[15]`. @type {number} */
  get w() {
    return this[15];
  }
  set w(v) {
    this[15] = v;
  }

  /**
   * Set all 16 elements in column-major order (same order as the constructor), or copy an
   * array-like first argument.
   * @param {number | ArrayLike<number>} m00
   * @param {number} [m01]
   * @param {number} [m02]
   * @param {number} [m03]
   * @param {number} [m10]
   * @param {number} [m11]
   * @param {number} [m12]
   * @param {number} [m13]
   * @param {number} [m20]
   * @param {number} [m21]
   * @param {number} [m22]
   * @param {number} [m23]
   * @param {number} [m30]
   * @param {number} [m31]
   * @param {number} [m32]
   * @param {number} [m33]
   * @returns {this}
   */
  set(m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33) {
    if (typeof m00 !== 'number' && m00 && m00.length !== undefined) return this.copy(m00);
    this[0] = /** @type {number} */ (m00);
    this[1] = m01;
    this[2] = m02;
    this[3] = m03;
    this[4] = m10;
    this[5] = m11;
    this[6] = m12;
    this[7] = m13;
    this[8] = m20;
    this[9] = m21;
    this[10] = m22;
    this[11] = m23;
    this[12] = m30;
    this[13] = m31;
    this[14] = m32;
    this[15] = m33;
    return this;
  }

  /**
   * Copy 16 elements from `m`.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  copy(m) {
    for (let i = 0; i < 16; i++) this[i] = m[i];
    return this;
  }

  /** @returns {this} the identity matrix */
  identity() {
    for (let i = 0; i < 16; i++) this[i] = i % 5 === 0 ? 1 : 0;
    return this;
  }

  /**
   * `this = ma · mb`; `this = this · ma` when `mb` is omitted; if `ma` is a number, scales
   * every element by it (OGL). Inner-loop operation: no validation.
   * @param {ArrayLike<number> | number} ma
   * @param {ArrayLike<number>} [mb]
   * @returns {this}
   */
  multiply(ma, mb) {
    if (typeof ma === 'number') return this.multiplyScalar(ma);
    return mb ? mul4(this, ma, mb) : mul4(this, this, ma);
  }

  /**
   * `this = m · this` (apply `m` after this transform).
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  premultiply(m) {
    return mul4(this, m, this);
  }

  /**
   * Multiply every element by `s`.
   * @param {number} s
   * @returns {this}
   */
  multiplyScalar(s) {
    for (let i = 0; i < 16; i++) this[i] *= s;
    return this;
  }

  /**
   * `this = ma + mb`, or `this += ma`.
   * @param {ArrayLike<number>} ma
   * @param {ArrayLike<number>} [mb]
   * @returns {this}
   */
  add(ma, mb) {
    const a = mb ? ma : this;
    const b = mb || ma;
    for (let i = 0; i < 16; i++) this[i] = a[i] + b[i];
    return this;
  }

  /**
   * `this = ma - mb`, or `this -= ma`.
   * @param {ArrayLike<number>} ma
   * @param {ArrayLike<number>} [mb]
   * @returns {this}
   */
  sub(ma, mb) {
    const a = mb ? ma : this;
    const b = mb || ma;
    for (let i = 0; i < 16; i++) this[i] = a[i] - b[i];
    return this;
  }

  /**
   * `this = m · T(v)`: translate in m's local frame (post-multiply, as OGL and gl-matrix).
   * @param {ArrayLike<number>} v translation (x, y, z)
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  translate(v, m = this) {
    const x = v[0];
    const y = v[1];
    const z = v[2];
    const t0 = m[0] * x + m[4] * y + m[8] * z + m[12];
    const t1 = m[1] * x + m[5] * y + m[9] * z + m[13];
    const t2 = m[2] * x + m[6] * y + m[10] * z + m[14];
    const t3 = m[3] * x + m[7] * y + m[11] * z + m[15];
    if (m !== this) for (let i = 0; i < 12; i++) this[i] = m[i];
    this[12] = t0;
    this[13] = t1;
    this[14] = t2;
    this[15] = t3;
    return this;
  }

  /**
   * `this = m · R(axis, angle)`: rotate in m's local frame. The axis is normalised here.
   * @param {number} angle radians, counter-clockwise looking down the axis towards the origin
   * @param {ArrayLike<number>} axis any non-zero length
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   * @throws {RangeError} if the axis has zero or non-finite length
   */
  rotate(angle, axis, m = this) {
    const ax = axis[0];
    const ay = axis[1];
    const az = axis[2];
    const finite = Number.isFinite(ax) && Number.isFinite(ay) && Number.isFinite(az);
    if (!finite || !normalizeInto(tmpVec, 0, ax, ay, az)) {
      throw new RangeError(`Mat4.rotate: axis must be a finite non-zero vector, got (${ax}, ${ay}, ${az})`);
    }
    const x = tmpVec[0];
    const y = tmpVec[1];
    const z = tmpVec[2];
    const s = Math.sin(angle);
    const c = Math.cos(angle);
    const t = 1 - c;
    // Rodrigues' rotation matrix R = c I + s [u]x + t u uᵀ, entries rRC = row R, column C.
    const r00 = t * x * x + c;
    const r10 = t * x * y + s * z;
    const r20 = t * x * z - s * y;
    const r01 = t * x * y - s * z;
    const r11 = t * y * y + c;
    const r21 = t * y * z + s * x;
    const r02 = t * x * z + s * y;
    const r12 = t * y * z - s * x;
    const r22 = t * z * z + c;
    for (let row = 0; row < 4; row++) {
      const a0 = m[row];
      const a1 = m[4 + row];
      const a2 = m[8 + row];
      this[row] = a0 * r00 + a1 * r10 + a2 * r20;
      this[4 + row] = a0 * r01 + a1 * r11 + a2 * r21;
      this[8 + row] = a0 * r02 + a1 * r12 + a2 * r22;
      this[12 + row] = m[12 + row];
    }
    return this;
  }

  /**
   * `this = m · S(v)`: scale in m's local frame.
   * @param {ArrayLike<number> | number} v per-axis factors, or one factor for all three
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  scale(v, m = this) {
    const sx = typeof v === 'number' ? v : v[0];
    const sy = typeof v === 'number' ? v : v[1];
    const sz = typeof v === 'number' ? v : v[2];
    for (let row = 0; row < 4; row++) {
      this[row] = m[row] * sx;
      this[4 + row] = m[4 + row] * sy;
      this[8 + row] = m[8 + row] * sz;
      this[12 + row] = m[12 + row];
    }
    return this;
  }

  /**
   * Transpose of `m`.
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  transpose(m = this) {
    const a01 = m[1];
    const a02 = m[2];
    const a03 = m[3];
    const a12 = m[6];
    const a13 = m[7];
    const a23 = m[11];
    this[0] = m[0];
    this[5] = m[5];
    this[10] = m[10];
    this[15] = m[15];
    this[1] = m[4];
    this[2] = m[8];
    this[3] = m[12];
    this[6] = m[9];
    this[7] = m[13];
    this[11] = m[14];
    this[4] = a01;
    this[8] = a02;
    this[12] = a03;
    this[9] = a12;
    this[13] = a13;
    this[14] = a23;
    return this;
  }

  /**
   * `this = m⁻¹`, also when the determinant is subnormal or huge (each cofactor is then
   * divided by it: its reciprocal would over- or underflow). Entries can still honestly
   * overflow to ±Infinity when the inverse is not representable.
   *
   * A singular matrix (determinant exactly 0) or one whose determinant is not finite (NaN or
   * infinite elements) has no inverse: the result is then the zero matrix (as in three.js),
   * never the previous contents. Check `determinant()` first if
   * you need to tell the cases apart. An affine matrix (last row 0 0 0 1) takes a shorter
   * path: the 3x3 inverse and -A⁻¹·t.
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  inverse(m = this) {
    if (isAffine(m) && invAffine(this, m)) return this;
    return invGeneral(this, m);
  }

  /**
   * Alias of {@link Mat4#inverse} (three.js / gl-matrix name).
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  invert(m = this) {
    return this.inverse(m);
  }

  /**
   * @returns {number} the determinant; for an affine matrix (last row 0 0 0 1, the usual
   *   case) that of its upper 3x3, the same number from a quarter of the products
   */
  determinant() {
    return isAffine(this) ? det3(this) : det4(this);
  }

  /**
   * Rotation matrix of a unit quaternion [x, y, z, w] (docs/lesson.md#quaternion-matrix); translation zero.
   * The quaternion is assumed unit and is not normalised.
   * @param {ArrayLike<number>} q
   * @returns {this}
   */
  fromQuaternion(q) {
    rotationScale(this, q, 1, 1, 1);
    this[12] = 0;
    this[13] = 0;
    this[14] = 0;
    return this;
  }

  /**
   * The rotation matrix of Euler angles, translation zero (docs/lesson.md#yxz-matrix): an
   * Euler (x, y, z by axis, radians, and an `order`; a plain array is read in order 'YXZ') is
   * the product of the elementary rotations in the order of its letters. For the lesson's
   * 'YXZ', α = y, β = x, γ = z, with c1 = cos α, s1 = sin α, c2 = cos β, … :
   *
   *     R = Ry(α)·Rx(β)·Rz(γ) = | c1 c3 + s1 s2 s3   s1 s2 c3 − c1 s3   s1 c2 |
   *                             | c2 s3              c2 c3              −s2   |
   *                             | c1 s2 s3 − s1 c3   s1 s3 + c1 s2 c3   c1 c2 |
   *
   * (the six orders: src/math/eulerMatrix.js). Angles are not validated.
   * @param {ArrayLike<number> & {order?: string}} euler
   * @returns {this}
   * @throws {RangeError} if the order is not one of the six (TypeError if not a string)
   */
  fromEuler(euler) {
    const order = euler.order === undefined ? 'YXZ' : euler.order;
    mat4FromTaitBryan(this, order, euler[0], euler[1], euler[2], 'Mat4.fromEuler');
    return this;
  }

  /**
   * `this = T(pos) · R(q) · S(scale)`: the model matrix of a translation, a unit quaternion
   * rotation and a per-axis scale.
   * @param {ArrayLike<number>} q unit quaternion [x, y, z, w]
   * @param {ArrayLike<number>} pos translation
   * @param {ArrayLike<number>} scale per-axis scale
   * @returns {this}
   */
  compose(q, pos, scale) {
    rotationScale(this, q, scale[0], scale[1], scale[2]);
    this[12] = pos[0];
    this[13] = pos[1];
    this[14] = pos[2];
    return this;
  }

  /**
   * Split this affine matrix (last row 0 0 0 1, no shear) into translation, rotation and
   * scale so that `compose(q, pos, scale)` rebuilds it, for column lengths of any finite
   * size (subnormal ones included). When the upper 3x3 is a mirror (negative triple product
   * of its columns), `scale.x` is negative, as in three.js. Writes `q`, `pos` and `scale`
   * (and calls `q.onChange()` once when `q` has one, as a `Quat` does); leaves this matrix
   * unchanged.
   * @param {ArrayLike<number>} q receives the unit quaternion [x, y, z, w]
   * @param {ArrayLike<number>} pos receives the translation
   * @param {ArrayLike<number>} scale receives the scale
   * @returns {this}
   * @throws {RangeError} if an entry of the upper 3x3 is not a finite number
   */
  decompose(q, pos, scale) {
    const o = /** @type {any} */ (q);
    const p = /** @type {any} */ (pos);
    const s = /** @type {any} */ (scale);
    // mRC = row R, column C
    let m00 = this[0], m10 = this[1], m20 = this[2]; // prettier-ignore
    let m01 = this[4], m11 = this[5], m21 = this[6]; // prettier-ignore
    let m02 = this[8], m12 = this[9], m22 = this[10]; // prettier-ignore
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
      unitColumnsScaled(tmpRot, tmpScale, this);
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
    p[0] = this[12];
    p[1] = this[13];
    p[2] = this[14];
    s[0] = s0;
    s[1] = s1;
    s[2] = s2;
    // Anything with an onChange is notified, so that Mat4 needs no import of Quat.
    if (o.onChange) o.onChange();
    return this;
  }

  /**
   * The rotation of this matrix as a unit quaternion, correct under non-uniform scale: each
   * column is divided by its length first, for column lengths of any finite size. For a
   * mirror (negative triple product of the columns) the x column is negated first,
   * consistent with {@link Mat4#decompose}. The result is normalised; a zero column is left
   * zero, which still gives a finite unit quaternion.
   * Calls `q.onChange()` once when `q` has one (a `Quat`).
   * @param {ArrayLike<number>} q receives [x, y, z, w]
   * @returns {this}
   * @throws {RangeError} (from decompose, which it runs) if an entry of the upper 3x3 is not
   *   a finite number
   */
  getRotation(q) {
    return this.decompose(q, tmpVec, tmpScale);
  }

  /**
   * Write the translation into `pos`.
   * @param {ArrayLike<number>} pos
   * @returns {this}
   */
  getTranslation(pos) {
    const p = /** @type {any} */ (pos);
    p[0] = this[12];
    p[1] = this[13];
    p[2] = this[14];
    return this;
  }

  /**
   * Write the lengths of the three basis columns (always ≥ 0, any finite size) into `scale`.
   * @param {ArrayLike<number>} scale
   * @returns {this}
   */
  getScaling(scale) {
    const s = /** @type {any} */ (scale);
    s[0] = len3(this[0], this[1], this[2]);
    s[1] = len3(this[4], this[5], this[6]);
    s[2] = len3(this[8], this[9], this[10]);
    return this;
  }

  /** @returns {number} the largest basis-column length (any finite size) */
  getMaxScaleOnAxis() {
    const x = this[0] * this[0] + this[1] * this[1] + this[2] * this[2];
    const y = this[4] * this[4] + this[5] * this[5] + this[6] * this[6];
    const z = this[8] * this[8] + this[9] * this[9] + this[10] * this[10];
    // A sum in the safe range means a largest square within a factor of 3 of it, safe too.
    const sum = x + y + z;
    if (sum >= SQ_MIN && sum <= SQ_MAX) return Math.sqrt(Math.max(x, y, z));
    return maxColumnLength(this);
  }

  /**
   * Set the translation column.
   * @param {ArrayLike<number>} v
   * @returns {this}
   */
  setPosition(v) {
    this[12] = v[0];
    this[13] = v[1];
    this[14] = v[2];
    return this;
  }

  /**
   * OpenGL perspective projection (clip z in [-1, 1]); `far` may be `Infinity`.
   * @param {{fov: number, aspect: number, near: number, far: number}} options `fov` is the
   *   vertical field of view in RADIANS here (OGL's Camera converts its degrees before calling
   *   this); `aspect` = width / height; `near`, `far` > 0 distances
   * @returns {this}
   */
  fromPerspective({ fov, aspect, near, far } = /** @type {any} */ ({})) {
    const f = 1 / Math.tan(fov / 2);
    this.identity();
    this[0] = f / aspect;
    this[5] = f;
    this[11] = -1;
    this[15] = 0;
    if (far === Infinity) {
      this[10] = -1;
      this[14] = -2 * near;
    } else {
      const nf = 1 / (near - far);
      this[10] = (far + near) * nf;
      // near · (far / (near - far)), not (far · near) / (near - far): the product of two
      // distances above ~1e154 overflows even when the quotient is ordinary.
      this[14] = 2 * near * (far * nf);
    }
    return this;
  }

  /**
   * OpenGL orthographic projection of the box [left, right] x [bottom, top] x [-near, -far].
   * @param {{left: number, right: number, bottom: number, top: number, near: number, far: number}} options
   * @returns {this}
   */
  fromOrthogonal({ left, right, bottom, top, near, far }) {
    const w = 1 / (right - left);
    const h = 1 / (top - bottom);
    const d = 1 / (far - near);
    this.identity();
    this[0] = 2 * w;
    this[5] = 2 * h;
    this[10] = -2 * d;
    this[12] = -(right + left) * w;
    this[13] = -(top + bottom) * h;
    this[14] = -(far + near) * d;
    return this;
  }

  /**
   * An object (or camera) matrix placed at `eye` whose -Z axis points at `target` and whose
   * +Y is as close to `up` as possible (OGL's `lookAt`, gl-matrix's `targetTo`; the inverse of
   * a view matrix). If eye equals target, +Z is used as the backward axis; if `up` is parallel
   * to the view direction (or zero), another up is chosen. `eye - target` and `up` may have
   * any finite size, subnormal included; the basis is orthonormal either way.
   * @param {ArrayLike<number>} eye
   * @param {ArrayLike<number>} target
   * @param {ArrayLike<number>} up
   * @returns {this}
   */
  lookAt(eye, target, up) {
    const ex = eye[0];
    const ey = eye[1];
    const ez = eye[2];
    // z: backward axis, from target towards eye.
    let zx = 0;
    let zy = 0;
    let zz = 1;
    if (normalizeInto(tmpVec, 0, ex - target[0], ey - target[1], ez - target[2])) {
      zx = tmpVec[0];
      zy = tmpVec[1];
      zz = tmpVec[2];
    }
    let ux = up[0];
    let uy = up[1];
    let uz = up[2];
    // A huge or tiny up is made unit first (its length does not matter), so that up × z
    // neither overflows nor underflows component by component.
    const u2 = ux * ux + uy * uy + uz * uz;
    if (!(u2 >= SQ_MIN && u2 <= SQ_MAX) && normalizeInto(tmpVec, 0, ux, uy, uz)) {
      ux = tmpVec[0];
      uy = tmpVec[1];
      uz = tmpVec[2];
    }
    // x = up × z
    if (!normalizeInto(tmpVec, 0, uy * zz - uz * zy, uz * zx - ux * zz, ux * zy - uy * zx)) {
      // up is parallel to z (or zero): take the world axis least aligned with z as up instead.
      const ax = Math.abs(zx);
      const ay = Math.abs(zy);
      const az = Math.abs(zz);
      ux = ax <= ay && ax <= az ? 1 : 0;
      uy = ux === 0 && ay <= az ? 1 : 0;
      uz = ux === 0 && uy === 0 ? 1 : 0;
      normalizeInto(tmpVec, 0, uy * zz - uz * zy, uz * zx - ux * zz, ux * zy - uy * zx);
    }
    const xx = tmpVec[0];
    const xy = tmpVec[1];
    const xz = tmpVec[2];
    this[0] = xx;
    this[1] = xy;
    this[2] = xz;
    this[3] = 0;
    // y = z × x (unit, since z ⟂ x)
    this[4] = zy * xz - zz * xy;
    this[5] = zz * xx - zx * xz;
    this[6] = zx * xy - zy * xx;
    this[7] = 0;
    this[8] = zx;
    this[9] = zy;
    this[10] = zz;
    this[11] = 0;
    this[12] = ex;
    this[13] = ey;
    this[14] = ez;
    this[15] = 1;
    return this;
  }

  /**
   * Exact (===) element-wise equality.
   * @param {ArrayLike<number>} m
   * @returns {boolean}
   */
  equals(m) {
    for (let i = 0; i < 16; i++) if (this[i] !== m[i]) return false;
    return true;
  }

  /** @returns {Mat4} a new copy (allocates) */
  clone() {
    return new Mat4().copy(this);
  }

  /**
   * Read 16 elements from `a` starting at `o`.
   * @param {ArrayLike<number>} a
   * @param {number} [o=0]
   * @returns {this}
   */
  fromArray(a, o = 0) {
    for (let i = 0; i < 16; i++) this[i] = a[o + i];
    return this;
  }

  /**
   * Write the 16 elements into `a` starting at `o`.
   * @template {number[] | Float32Array | Float64Array} T
   * @param {T} [a=[]]
   * @param {number} [o=0]
   * @returns {T} `a`
   */
  toArray(a = /** @type {T} */ ([]), o = 0) {
    for (let i = 0; i < 16; i++) a[o + i] = this[i];
    return a;
  }
}

/**
 * Writes R(q) · S(sx, sy, sz) into the upper 3x3 of out and 0 0 0 1 into its last row
 * (docs/lesson.md#quaternion-matrix, the columns scaled; the doubled products once). The
 * scale comes as numbers, so that fromQuaternion passes no arrays of its own: compose's
 * loads then see only the caller's kinds of array.
 * @param {Mat4} out
 * @param {ArrayLike<number>} q unit quaternion [x, y, z, w]
 * @param {number} sx
 * @param {number} sy
 * @param {number} sz
 */
function rotationScale(out, q, sx, sy, sz) {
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
 * @param {ArrayLike<number>} m column-major 4x4
 * @returns {boolean} whether the last row is exactly 0 0 0 1
 */
function isAffine(m) {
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
  // Laplace expansion by 2x2 minors of rows (0,1) and (2,3): D. Eberly, "The Laplace
  // Expansion Theorem: Computing the Determinants and Inverses of Matrices", Geometric Tools.
  // The identity holds for the transpose too, so reading column-major storage as if it were
  // row-major and writing back the same way yields the inverse directly.
  const a00 = m[0], a01 = m[1], a02 = m[2], a03 = m[3]; // prettier-ignore
  const a10 = m[4], a11 = m[5], a12 = m[6], a13 = m[7]; // prettier-ignore
  const a20 = m[8], a21 = m[9], a22 = m[10], a23 = m[11]; // prettier-ignore
  const a30 = m[12], a31 = m[13], a32 = m[14], a33 = m[15]; // prettier-ignore
  const s0 = a00 * a11 - a10 * a01;
  const s1 = a00 * a12 - a10 * a02;
  const s2 = a00 * a13 - a10 * a03;
  const s3 = a01 * a12 - a11 * a02;
  const s4 = a01 * a13 - a11 * a03;
  const s5 = a02 * a13 - a12 * a03;
  const c5 = a22 * a33 - a32 * a23;
  const c4 = a21 * a33 - a31 * a23;
  const c3 = a21 * a32 - a31 * a22;
  const c2 = a20 * a33 - a30 * a23;
  const c1 = a20 * a32 - a30 * a22;
  const c0 = a20 * a31 - a30 * a21;
  const det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
  const ad = Math.abs(det);
  if (!(ad >= SQ_MIN && ad <= SQ_MAX)) return invRescaled(out, m, ad);
  // m⁻¹ = adj(m) / det: each entry a cofactor over the determinant.
  const k = 1 / det;
  out[0] = (a11 * c5 - a12 * c4 + a13 * c3) * k;
  out[1] = (a02 * c4 - a01 * c5 - a03 * c3) * k;
  out[2] = (a31 * s5 - a32 * s4 + a33 * s3) * k;
  out[3] = (a22 * s4 - a21 * s5 - a23 * s3) * k;
  out[4] = (a12 * c2 - a10 * c5 - a13 * c1) * k;
  out[5] = (a00 * c5 - a02 * c2 + a03 * c1) * k;
  out[6] = (a32 * s2 - a30 * s5 - a33 * s1) * k;
  out[7] = (a20 * s5 - a22 * s2 + a23 * s1) * k;
  out[8] = (a10 * c4 - a11 * c2 + a13 * c0) * k;
  out[9] = (a01 * c2 - a00 * c4 - a03 * c0) * k;
  out[10] = (a30 * s4 - a31 * s2 + a33 * s0) * k;
  out[11] = (a21 * s2 - a20 * s4 - a23 * s0) * k;
  out[12] = (a11 * c1 - a10 * c3 - a12 * c0) * k;
  out[13] = (a00 * c3 - a01 * c1 + a02 * c0) * k;
  out[14] = (a31 * s1 - a30 * s3 - a32 * s0) * k;
  out[15] = (a20 * s3 - a21 * s1 + a22 * s0) * k;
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
 * @param {Mat4} out
 * @param {ArrayLike<number>} m
 * @returns {boolean}
 */
function invAffine(out, m) {
  // Storage read as a row-major B = Aᵀ, whose inverse written back row-major is A⁻¹ in
  // column-major order (as in Mat4#inverse). Adjugate: cofactors over the determinant.
  const b00 = m[0], b01 = m[1], b02 = m[2]; // prettier-ignore
  const b10 = m[4], b11 = m[5], b12 = m[6]; // prettier-ignore
  const b20 = m[8], b21 = m[9], b22 = m[10]; // prettier-ignore
  const t0 = m[12], t1 = m[13], t2 = m[14]; // prettier-ignore
  const c00 = b11 * b22 - b12 * b21;
  const c10 = b12 * b20 - b10 * b22;
  const c20 = b10 * b21 - b11 * b20;
  const det = b00 * c00 + b01 * c10 + b02 * c20;
  const ad = Math.abs(det);
  if (!(ad >= SQ_MIN && ad <= SQ_MAX)) return false;
  if (!Number.isFinite(t0) || !Number.isFinite(t1) || !Number.isFinite(t2)) return false;
  const k = 1 / det;
  const i00 = c00 * k;
  const i01 = (b02 * b21 - b01 * b22) * k;
  const i02 = (b01 * b12 - b02 * b11) * k;
  const i10 = c10 * k;
  const i11 = (b00 * b22 - b02 * b20) * k;
  const i12 = (b02 * b10 - b00 * b12) * k;
  const i20 = c20 * k;
  const i21 = (b01 * b20 - b00 * b21) * k;
  const i22 = (b00 * b11 - b01 * b10) * k;
  out[0] = i00;
  out[1] = i01;
  out[2] = i02;
  out[3] = 0;
  out[4] = i10;
  out[5] = i11;
  out[6] = i12;
  out[7] = 0;
  out[8] = i20;
  out[9] = i21;
  out[10] = i22;
  out[11] = 0;
  out[12] = -(i00 * t0 + i10 * t1 + i20 * t2);
  out[13] = -(i01 * t0 + i11 * t1 + i21 * t2);
  out[14] = -(i02 * t0 + i12 * t1 + i22 * t2);
  out[15] = 1;
  return true;
}

/**
 * out = a · b for column-major 4x4 arrays (docs/lesson.md#affine-transforms):
 * (a·b)[r][c] = Σ over k of a[r][k]·b[k][c], so column c of the product is a applied to
 * column c of b. a is read whole first and each column of b before that column of out is
 * written, so out may alias a or b.
 * @template {ArrayLike<number>} T
 * @param {T} out
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {T}
 */
function mul4(out, a, b) {
  const o = /** @type {any} */ (out);
  // aRC = row R, column C = a[4C + R]
  const a00 = a[0], a10 = a[1], a20 = a[2], a30 = a[3]; // prettier-ignore
  const a01 = a[4], a11 = a[5], a21 = a[6], a31 = a[7]; // prettier-ignore
  const a02 = a[8], a12 = a[9], a22 = a[10], a32 = a[11]; // prettier-ignore
  const a03 = a[12], a13 = a[13], a23 = a[14], a33 = a[15]; // prettier-ignore
  for (let c = 0; c < 16; c += 4) {
    const b0c = b[c], b1c = b[c + 1], b2c = b[c + 2], b3c = b[c + 3]; // prettier-ignore
    o[c] = a00 * b0c + a01 * b1c + a02 * b2c + a03 * b3c;
    o[c + 1] = a10 * b0c + a11 * b1c + a12 * b2c + a13 * b3c;
    o[c + 2] = a20 * b0c + a21 * b1c + a22 * b2c + a23 * b3c;
    o[c + 3] = a30 * b0c + a31 * b1c + a32 * b2c + a33 * b3c;
  }
  return out;
}

/**
 * |(x, y, z)| for any finite components: the plain sum of squares when it is in the safe
 * range, else m·|(x, y, z)/m| with m the largest |component|.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {number}
 */
function len3(x, y, z) {
  const l2 = x * x + y * y + z * z;
  if (l2 >= SQ_MIN && l2 <= SQ_MAX) return Math.sqrt(l2);
  return norm3Scaled(x, y, z);
}

/**
 * The slow branch of {@link Mat4#getMaxScaleOnAxis}: the largest of the three column
 * lengths, each found by {@link len3} (no squares that over- or underflow).
 * @param {ArrayLike<number>} m
 * @returns {number}
 */
function maxColumnLength(m) {
  return Math.max(len3(m[0], m[1], m[2]), len3(m[4], m[5], m[6]), len3(m[8], m[9], m[10]));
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
  const a00 = m[0], a01 = m[1], a02 = m[2], a03 = m[3]; // prettier-ignore
  const a10 = m[4], a11 = m[5], a12 = m[6], a13 = m[7]; // prettier-ignore
  const a20 = m[8], a21 = m[9], a22 = m[10], a23 = m[11]; // prettier-ignore
  const a30 = m[12], a31 = m[13], a32 = m[14], a33 = m[15]; // prettier-ignore
  return (
    (a00 * a11 - a10 * a01) * (a22 * a33 - a32 * a23) -
    (a00 * a12 - a10 * a02) * (a21 * a33 - a31 * a23) +
    (a00 * a13 - a10 * a03) * (a21 * a32 - a31 * a22) +
    (a01 * a12 - a11 * a02) * (a20 * a33 - a30 * a23) -
    (a01 * a13 - a11 * a03) * (a20 * a32 - a30 * a22) +
    (a02 * a13 - a12 * a03) * (a20 * a31 - a30 * a21)
  );
}
