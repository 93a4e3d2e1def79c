/**
 * A 3x3 matrix of float64 numbers in column-major order: element (row r, column c) is
 * `m[c * 3 + r]`. Used for 3D rotations / normal matrices and for 2D affine transforms
 * (`translate`, `rotate`, `scale` act on the 2D homogeneous form). API-compatible with
 * OGL 1.0.11's `Mat3`.
 *
 * Every method writes the receiver and returns it; the receiver may also be any input.
 * Products and transforms are inner-loop operations and do not validate their inputs.
 * `slice` and `map` return plain Arrays.
 *
 * @extends {Array<number>}
 */
export class Mat3 extends Array {
  /**
   * Arguments in storage (column-major) order; the defaults make the identity.
   * @param {number} [m00=1] column 0, row 0
   * @param {number} [m01=0] column 0, row 1
   * @param {number} [m02=0] column 0, row 2
   * @param {number} [m10=0] column 1, row 0
   * @param {number} [m11=1]
   * @param {number} [m12=0]
   * @param {number} [m20=0] column 2, row 0
   * @param {number} [m21=0]
   * @param {number} [m22=1]
   */
  constructor(m00 = 1, m01 = 0, m02 = 0, m10 = 0, m11 = 1, m12 = 0, m20 = 0, m21 = 0, m22 = 1) {
    super(m00, m01, m02, m10, m11, m12, m20, m21, m22);
  }

  /** Array methods that build new arrays build plain Arrays. */
  static get [Symbol.species]() {
    return Array;
  }

  /**
   * Set the 9 elements in column-major order, or copy an array-like first argument.
   * @param {number | ArrayLike<number>} m00
   * @param {number} [m01]
   * @param {number} [m02]
   * @param {number} [m10]
   * @param {number} [m11]
   * @param {number} [m12]
   * @param {number} [m20]
   * @param {number} [m21]
   * @param {number} [m22]
   * @returns {this}
   */
  set(m00, m01, m02, m10, m11, m12, m20, m21, m22) {
    if (typeof m00 !== 'number' && m00 && m00.length !== undefined) return this.copy(m00);
    this[0] = /** @type {number} */ (m00);
    this[1] = m01;
    this[2] = m02;
    this[3] = m10;
    this[4] = m11;
    this[5] = m12;
    this[6] = m20;
    this[7] = m21;
    this[8] = m22;
    return this;
  }

  /**
   * Copy 9 elements from `m`.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  copy(m) {
    for (let i = 0; i < 9; i++) this[i] = m[i];
    return this;
  }

  /** @returns {this} the identity matrix */
  identity() {
    for (let i = 0; i < 9; i++) this[i] = i % 4 === 0 ? 1 : 0;
    return this;
  }

  /**
   * 2D: `this = m · T(v)`, translation by (v[0], v[1]) in m's local frame.
   * @param {ArrayLike<number>} v
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  translate(v, m = this) {
    const x = v[0];
    const y = v[1];
    const t0 = x * m[0] + y * m[3] + m[6];
    const t1 = x * m[1] + y * m[4] + m[7];
    const t2 = x * m[2] + y * m[5] + m[8];
    if (m !== this) for (let i = 0; i < 6; i++) this[i] = m[i];
    this[6] = t0;
    this[7] = t1;
    this[8] = t2;
    return this;
  }

  /**
   * 2D: `this = m · R(angle)`, counter-clockwise rotation in m's local frame.
   * @param {number} angle radians
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  rotate(angle, m = this) {
    const s = Math.sin(angle);
    const c = Math.cos(angle);
    for (let row = 0; row < 3; row++) {
      const a0 = m[row];
      const a1 = m[3 + row];
      this[row] = c * a0 + s * a1;
      this[3 + row] = c * a1 - s * a0;
      this[6 + row] = m[6 + row];
    }
    return this;
  }

  /**
   * 2D: `this = m · S(v)`, scaling by (v[0], v[1]) in m's local frame.
   * @param {ArrayLike<number>} v
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  scale(v, m = this) {
    const x = v[0];
    const y = v[1];
    for (let row = 0; row < 3; row++) {
      this[row] = m[row] * x;
      this[3 + row] = m[3 + row] * y;
      this[6 + row] = m[6 + row];
    }
    return this;
  }

  /**
   * `this = ma · mb`; `this = this · ma` when `mb` is omitted; a number scales every element.
   * Inner-loop operation: no validation.
   * @param {ArrayLike<number> | number} ma
   * @param {ArrayLike<number>} [mb]
   * @returns {this}
   */
  multiply(ma, mb) {
    if (typeof ma === 'number') return this.multiplyScalar(ma);
    if (mb) return mul3(this, ma, mb);
    return mul3(this, this, ma);
  }

  /**
   * `this = m · this`.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  premultiply(m) {
    return mul3(this, m, this);
  }

  /**
   * @param {number} s
   * @returns {this}
   */
  multiplyScalar(s) {
    for (let i = 0; i < 9; i++) this[i] *= s;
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
    for (let i = 0; i < 9; i++) this[i] = a[i] + b[i];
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
    for (let i = 0; i < 9; i++) this[i] = a[i] - b[i];
    return this;
  }

  /**
   * The upper-left 3x3 of a column-major 4x4 matrix.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  fromMatrix4(m) {
    this[0] = m[0];
    this[1] = m[1];
    this[2] = m[2];
    this[3] = m[4];
    this[4] = m[5];
    this[5] = m[6];
    this[6] = m[8];
    this[7] = m[9];
    this[8] = m[10];
    return this;
  }

  /**
   * Rotation matrix of a unit quaternion [x, y, z, w] (docs/lesson.md#quaternion-matrix); not normalised here.
   * @param {ArrayLike<number>} q
   * @returns {this}
   */
  fromQuaternion(q) {
    const x = q[0];
    const y = q[1];
    const z = q[2];
    const w = q[3];
    this[0] = 1 - 2 * (y * y + z * z);
    this[1] = 2 * (x * y + z * w);
    this[2] = 2 * (x * z - y * w);
    this[3] = 2 * (x * y - z * w);
    this[4] = 1 - 2 * (x * x + z * z);
    this[5] = 2 * (y * z + x * w);
    this[6] = 2 * (x * z + y * w);
    this[7] = 2 * (y * z - x * w);
    this[8] = 1 - 2 * (x * x + y * y);
    return this;
  }

  /**
   * The matrix whose columns are the three given vectors.
   * @param {ArrayLike<number>} a column 0
   * @param {ArrayLike<number>} b column 1
   * @param {ArrayLike<number>} c column 2
   * @returns {this}
   */
  fromBasis(a, b, c) {
    return this.set(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]);
  }

  /**
   * Transpose of `m`.
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  transpose(m = this) {
    const m1 = m[1];
    const m2 = m[2];
    const m5 = m[5];
    this[0] = m[0];
    this[4] = m[4];
    this[8] = m[8];
    this[1] = m[3];
    this[2] = m[6];
    this[5] = m[7];
    this[3] = m1;
    this[6] = m2;
    this[7] = m5;
    return this;
  }

  /** @returns {number} the determinant */
  determinant() {
    // det = c0 · (c1 × c2), the triple product of the columns.
    return (
      this[0] * (this[4] * this[8] - this[5] * this[7]) +
      this[1] * (this[5] * this[6] - this[3] * this[8]) +
      this[2] * (this[3] * this[7] - this[4] * this[6])
    );
  }

  /**
   * `this = m⁻¹`, also for a subnormal or huge determinant (the cofactors are then divided by
   * it). A singular matrix (determinant exactly 0) or a non-finite determinant gives the zero
   * matrix, never the previous contents (documented, as in three.js).
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  inverse(m = this) {
    return inverseTransposed(this, m).transpose();
  }

  /**
   * Alias of {@link Mat3#inverse}.
   * @param {ArrayLike<number>} [m=this]
   * @returns {this}
   */
  invert(m = this) {
    return this.inverse(m);
  }

  /**
   * The normal matrix of a column-major 4x4 model(-view) matrix: the inverse transpose of its
   * upper-left 3x3 (for affine matrices this equals gl-matrix's `normalFromMat4`). A
   * singular upper 3x3 gives the zero matrix.
   * @param {ArrayLike<number>} m 16 numbers
   * @returns {this}
   */
  getNormalMatrix(m) {
    this.fromMatrix4(m);
    return inverseTransposed(this, this);
  }

  /**
   * Exact (===) element-wise equality.
   * @param {ArrayLike<number>} m
   * @returns {boolean}
   */
  equals(m) {
    for (let i = 0; i < 9; i++) if (this[i] !== m[i]) return false;
    return true;
  }

  /** @returns {Mat3} a new copy (allocates) */
  clone() {
    return new Mat3().copy(this);
  }

  /**
   * @param {ArrayLike<number>} a
   * @param {number} [o=0]
   * @returns {this}
   */
  fromArray(a, o = 0) {
    for (let i = 0; i < 9; i++) this[i] = a[o + i];
    return this;
  }

  /**
   * @template {number[] | Float32Array | Float64Array} T
   * @param {T} [a=[]]
   * @param {number} [o=0]
   * @returns {T} `a`
   */
  toArray(a = /** @type {T} */ ([]), o = 0) {
    for (let i = 0; i < 9; i++) a[o + i] = this[i];
    return a;
  }
}

// |det| in [DET_MIN, DET_MAX]: its reciprocal is a normal number, so multiplying by it is as
// good as dividing.
const DET_MIN = 2 ** -1000;
const DET_MAX = 2 ** 1000;

/**
 * out = a · b for column-major 3x3 arrays; out may alias a or b.
 * @template {ArrayLike<number>} T
 * @param {T} out
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {T}
 */
function mul3(out, a, b) {
  const o = /** @type {any} */ (out);
  const a00 = a[0], a01 = a[1], a02 = a[2]; // prettier-ignore
  const a10 = a[3], a11 = a[4], a12 = a[5]; // prettier-ignore
  const a20 = a[6], a21 = a[7], a22 = a[8]; // prettier-ignore
  for (let c = 0; c < 9; c += 3) {
    const b0 = b[c];
    const b1 = b[c + 1];
    const b2 = b[c + 2];
    o[c] = a00 * b0 + a10 * b1 + a20 * b2;
    o[c + 1] = a01 * b0 + a11 * b1 + a21 * b2;
    o[c + 2] = a02 * b0 + a12 * b1 + a22 * b2;
  }
  return out;
}

/**
 * out = (m⁻¹)ᵀ, the normal matrix of m. For columns c0, c1, c2 the rows of m⁻¹ are
 * (c1 × c2, c2 × c0, c0 × c1) / det, det = c0 · (c1 × c2), so these cross products are the
 * columns of (m⁻¹)ᵀ. out may be m.
 * @template {ArrayLike<number>} T
 * @param {T} out
 * @param {ArrayLike<number>} m
 * @returns {T}
 */
function inverseTransposed(out, m) {
  const o = /** @type {any} */ (out);
  const ax = m[0], ay = m[1], az = m[2]; // prettier-ignore
  const bx = m[3], by = m[4], bz = m[5]; // prettier-ignore
  const cx = m[6], cy = m[7], cz = m[8]; // prettier-ignore
  // r0 = b × c, r1 = c × a, r2 = a × b
  const r0x = by * cz - bz * cy;
  const r0y = bz * cx - bx * cz;
  const r0z = bx * cy - by * cx;
  const r1x = cy * az - cz * ay;
  const r1y = cz * ax - cx * az;
  const r1z = cx * ay - cy * ax;
  const r2x = ay * bz - az * by;
  const r2y = az * bx - ax * bz;
  const r2z = ax * by - ay * bx;
  const det = ax * r0x + ay * r0y + az * r0z;
  const ad = Math.abs(det);
  let k = 1 / det;
  // Outside [DET_MIN, DET_MAX] (a subnormal or huge determinant) write the cofactors and
  // divide them by det at the end.
  const rare = !(ad >= DET_MIN && ad <= DET_MAX);
  if (rare) {
    if (ad === 0 || !Number.isFinite(ad)) {
      for (let i = 0; i < 9; i++) o[i] = 0;
      return out;
    }
    k = 1;
  }
  o[0] = r0x * k;
  o[1] = r0y * k;
  o[2] = r0z * k;
  o[3] = r1x * k;
  o[4] = r1y * k;
  o[5] = r1z * k;
  o[6] = r2x * k;
  o[7] = r2y * k;
  o[8] = r2z * k;
  if (rare) for (let i = 0; i < 9; i++) o[i] /= det;
  return out;
}
