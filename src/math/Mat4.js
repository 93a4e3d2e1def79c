import { mat4FromTaitBryan } from './eulerMatrix.js';
import { invert4, determinant4 } from './mat4Inverse.js';
import { rotationScale, decomposeInto, setAffine } from './mat4Compose.js';
import { SQ_MIN, SQ_MAX, normalizeInto, norm3Scaled, unitInto } from './rangeSafe.js';

/** Scratch storage so that no method allocates; never escapes this module. */
const tmpScale = /* @__PURE__ */ new Float64Array(3);
const tmpVec = [0, 0, 0];

// Sums of squares in [SQ_MIN, SQ_MAX] (rangeSafe.js) are exact enough to use directly.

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
   * Arguments in storage (column-major) order, each named by its row and column: mRC is row
   * R, column C. The defaults make the identity.
   * @param {number} [m00=1] row 0, column 0
   * @param {number} [m10=0] row 1, column 0
   * @param {number} [m20=0]
   * @param {number} [m30=0]
   * @param {number} [m01=0] row 0, column 1
   * @param {number} [m11=1]
   * @param {number} [m21=0]
   * @param {number} [m31=0]
   * @param {number} [m02=0]
   * @param {number} [m12=0]
   * @param {number} [m22=1]
   * @param {number} [m32=0]
   * @param {number} [m03=0] row 0, column 3: translation x
   * @param {number} [m13=0] translation y
   * @param {number} [m23=0] translation z
   * @param {number} [m33=1]
   */
  constructor(
    m00 = 1,
    m10 = 0,
    m20 = 0,
    m30 = 0,
    m01 = 0,
    m11 = 1,
    m21 = 0,
    m31 = 0,
    m02 = 0,
    m12 = 0,
    m22 = 1,
    m32 = 0,
    m03 = 0,
    m13 = 0,
    m23 = 0,
    m33 = 1,
  ) {
    super(m00, m10, m20, m30, m01, m11, m21, m31, m02, m12, m22, m32, m03, m13, m23, m33);
  }

  /** Array methods that build new arrays build plain Arrays. */
  static get [Symbol.species]() {
    return Array;
  }

  /** Translation x, `m[12]`. @type {number} */
  get x() {
    return this[12];
  }
  /** @param {number} v */
  set x(v) {
    this[12] = v;
  }

  /** Translation y, `m[13]`. @type {number} */
  get y() {
    return this[13];
  }
  /** @param {number} v */
  set y(v) {
    this[13] = v;
  }

  /** Translation z, `m[14]`. @type {number} */
  get z() {
    return this[14];
  }
  /** @param {number} v */
  set z(v) {
    this[14] = v;
  }

  /** `m[15]`. @type {number} */
  get w() {
    return this[15];
  }
  /** @param {number} v */
  set w(v) {
    this[15] = v;
  }

  /**
   * Set all 16 elements in column-major order (same order and names as the constructor: mRC
   * is row R, column C), or copy an array-like first argument.
   * @param {number | ArrayLike<number>} m00
   * @param {number} [m10]
   * @param {number} [m20]
   * @param {number} [m30]
   * @param {number} [m01]
   * @param {number} [m11]
   * @param {number} [m21]
   * @param {number} [m31]
   * @param {number} [m02]
   * @param {number} [m12]
   * @param {number} [m22]
   * @param {number} [m32]
   * @param {number} [m03]
   * @param {number} [m13]
   * @param {number} [m23]
   * @param {number} [m33]
   * @returns {this}
   */
  set(m00, m10, m20, m30, m01, m11, m21, m31, m02, m12, m22, m32, m03, m13, m23, m33) {
    if (typeof m00 !== 'number' && m00 && m00.length !== undefined) return this.copy(m00);
    this[0] = /** @type {number} */ (m00);
    this[1] = m10;
    this[2] = m20;
    this[3] = m30;
    this[4] = m01;
    this[5] = m11;
    this[6] = m21;
    this[7] = m31;
    this[8] = m02;
    this[9] = m12;
    this[10] = m22;
    this[11] = m32;
    this[12] = m03;
    this[13] = m13;
    this[14] = m23;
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
    unitInto(tmpVec, axis, 'Mat4.rotate', 'axis');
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
    const m10 = m[1];
    const m20 = m[2];
    const m30 = m[3];
    const m21 = m[6];
    const m31 = m[7];
    const m32 = m[11];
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
    this[4] = m10;
    this[8] = m20;
    this[12] = m30;
    this[9] = m21;
    this[13] = m31;
    this[14] = m32;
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
    return invert4(this, m);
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
    return determinant4(this);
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
    decomposeInto(this, q, pos, scale);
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
    // With up nearly parallel to z, the cross product loses digits to cancellation and x leans
    // towards z by about ε/sin θ; one Gram–Schmidt step, x − (x·z)z, takes the lean out.
    const xz0 = tmpVec[0] * zx + tmpVec[1] * zy + tmpVec[2] * zz;
    normalizeInto(tmpVec, 0, tmpVec[0] - xz0 * zx, tmpVec[1] - xz0 * zy, tmpVec[2] - xz0 * zz);
    const xx = tmpVec[0];
    const xy = tmpVec[1];
    const xz = tmpVec[2];
    // y = z × x (unit, since z ⟂ x)
    const yx = zy * xz - zz * xy;
    const yy = zz * xx - zx * xz;
    const yz = zx * xy - zy * xx;
    // the columns are the axes x, y, z; the translation is eye
    setAffine(this, xx, yx, zx, xy, yy, zy, xz, yz, zz, ex, ey, ez);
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
