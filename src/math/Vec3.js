import { SQ_MIN, SQ_MAX, norm3Scaled, normalize3Scaled, angle3Scaled } from './rangeSafe.js';

// Sums of squares in [SQ_MIN, SQ_MAX] (rangeSafe.js) are used directly; outside that range
// a slow branch divides by the largest |component| first.
// The same for the product |a|²·|b|² in Vec3#angle: |a|·|b| in [2^-300, 2^300].
const SQ2_MIN = 2 ** -600;
const SQ2_MAX = 2 ** 600;

/**
 * A 3D vector stored as three float64 numbers: `v[0]`, `v[1]`, `v[2]`, also readable and
 * writable as `v.x`, `v.y`, `v.z`. API-compatible with OGL 1.0.11's `Vec3`, plus a few
 * three.js names.
 *
 * Methods mutate the receiver and return it (`return this`) so calls chain; the receiver may
 * be any of the arguments (aliasing is safe everywhere). Arithmetic and transforms are
 * inner-loop operations: they do not validate their inputs.
 *
 * `slice`, `map` and friends return plain Arrays (`Symbol.species` is `Array`).
 *
 * @extends {Array<number>}
 */
export class Vec3 extends Array {
  /**
   * @param {number} [x=0]
   * @param {number} [y=x] defaults to `x`, as in OGL (`new Vec3(1)` is (1, 1, 1))
   * @param {number} [z=x] defaults to `x`
   */
  constructor(x = 0, y = x, z = x) {
    super();
    // Each component declared a number (for the generated types), then set.
    /** @type {number} */
    this[0] = x;
    /** @type {number} */
    this[1] = y;
    /** @type {number} */
    this[2] = z;
  }

  /** Array methods that build new arrays (slice, map, filter) build plain Arrays. */
  static get [Symbol.species]() {
    return Array;
  }

  /** @type {number} */
  get x() {
    return this[0];
  }
  /** @param {number} v */
  set x(v) {
    this[0] = v;
  }

  /** @type {number} */
  get y() {
    return this[1];
  }
  /** @param {number} v */
  set y(v) {
    this[1] = v;
  }

  /** @type {number} */
  get z() {
    return this[2];
  }
  /** @param {number} v */
  set z(v) {
    this[2] = v;
  }

  /**
   * Set the components. Given an array-like first argument, copies it instead.
   * @param {number | ArrayLike<number>} x
   * @param {number} [y=x]
   * @param {number} [z=x]
   * @returns {this}
   */
  set(x, y = /** @type {number} */ (x), z = /** @type {number} */ (x)) {
    if (typeof x !== 'number' && x && x.length !== undefined) return this.copy(x);
    this[0] = /** @type {number} */ (x);
    this[1] = y;
    this[2] = z;
    return this;
  }

  /**
   * Copy the first three components of `v` into this vector.
   * @param {ArrayLike<number>} v
   * @returns {this}
   */
  copy(v) {
    this[0] = v[0];
    this[1] = v[1];
    this[2] = v[2];
    return this;
  }

  /**
   * `this = va + vb`, or `this += va` when `vb` is omitted.
   * @param {ArrayLike<number>} va
   * @param {ArrayLike<number>} [vb]
   * @returns {this}
   */
  add(va, vb) {
    const a = vb ? va : this;
    const b = vb || va;
    this[0] = a[0] + b[0];
    this[1] = a[1] + b[1];
    this[2] = a[2] + b[2];
    return this;
  }

  /**
   * `this = va - vb`, or `this -= va` when `vb` is omitted.
   * @param {ArrayLike<number>} va
   * @param {ArrayLike<number>} [vb]
   * @returns {this}
   */
  sub(va, vb) {
    const a = vb ? va : this;
    const b = vb || va;
    this[0] = a[0] - b[0];
    this[1] = a[1] - b[1];
    this[2] = a[2] - b[2];
    return this;
  }

  /**
   * Component-wise product with a vector, or scaling by a number.
   * @param {ArrayLike<number> | number} v
   * @returns {this}
   */
  multiply(v) {
    if (typeof v === 'number') return this.scale(v);
    this[0] *= v[0];
    this[1] *= v[1];
    this[2] *= v[2];
    return this;
  }

  /**
   * Component-wise quotient by a vector, or division by a number (no check for zero).
   * @param {ArrayLike<number> | number} v
   * @returns {this}
   */
  divide(v) {
    if (typeof v === 'number') return this.scale(1 / v);
    this[0] /= v[0];
    this[1] /= v[1];
    this[2] /= v[2];
    return this;
  }

  /**
   * Component-wise reciprocal: `this = (1/v.x, 1/v.y, 1/v.z)`.
   * @param {ArrayLike<number>} [v=this]
   * @returns {this}
   */
  inverse(v = this) {
    this[0] = 1 / v[0];
    this[1] = 1 / v[1];
    this[2] = 1 / v[2];
    return this;
  }

  /**
   * Euclidean length. (`length` is the Array's element count, 3, hence the name.)
   * @returns {number}
   */
  len() {
    return length3(this[0], this[1], this[2]);
  }

  /**
   * Distance to `v`; without an argument, the length of this vector.
   * @param {ArrayLike<number>} [v]
   * @returns {number}
   */
  distance(v) {
    if (!v) return this.len();
    return length3(v[0] - this[0], v[1] - this[1], v[2] - this[2]);
  }

  /** @returns {number} the squared length */
  squaredLen() {
    return this[0] * this[0] + this[1] * this[1] + this[2] * this[2];
  }

  /**
   * Squared distance to `v`; without an argument, the squared length.
   * @param {ArrayLike<number>} [v]
   * @returns {number}
   */
  squaredDistance(v) {
    if (!v) return this.squaredLen();
    const dx = v[0] - this[0];
    const dy = v[1] - this[1];
    const dz = v[2] - this[2];
    return dx * dx + dy * dy + dz * dz;
  }

  /**
   * `this = -v`.
   * @param {ArrayLike<number>} [v=this]
   * @returns {this}
   */
  negate(v = this) {
    this[0] = -v[0];
    this[1] = -v[1];
    this[2] = -v[2];
    return this;
  }

  /**
   * Cross product: `this = va × vb`, or `this = this × va` when `vb` is omitted.
   * @param {ArrayLike<number>} va
   * @param {ArrayLike<number>} [vb]
   * @returns {this}
   */
  cross(va, vb) {
    let a = /** @type {ArrayLike<number>} */ (this);
    let b = va;
    if (vb) {
      a = va;
      b = vb;
    }
    const ax = a[0];
    const ay = a[1];
    const az = a[2];
    const bx = b[0];
    const by = b[1];
    const bz = b[2];
    this[0] = ay * bz - az * by;
    this[1] = az * bx - ax * bz;
    this[2] = ax * by - ay * bx;
    return this;
  }

  /**
   * Multiply every component by `s`.
   * @param {number} s
   * @returns {this}
   */
  scale(s) {
    this[0] *= s;
    this[1] *= s;
    this[2] *= s;
    return this;
  }

  /**
   * Scale to unit length, for any finite vector: a vector of 1e300 or a subnormal one
   * normalises like its mantissa does. A zero vector stays zero, signs of zero included (as
   * in OGL and gl-matrix); an infinite or NaN component gives NaN.
   * @returns {this}
   */
  normalize() {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const l2 = x * x + y * y + z * z;
    if (l2 >= SQ_MIN && l2 <= SQ_MAX) {
      const inv = 1 / Math.sqrt(l2);
      this[0] = x * inv;
      this[1] = y * inv;
      this[2] = z * inv;
      return this;
    }
    normalize3Scaled(this, x, y, z);
    return this;
  }

  /**
   * @param {ArrayLike<number>} v
   * @returns {number} the dot product
   */
  dot(v) {
    return this[0] * v[0] + this[1] * v[1] + this[2] * v[2];
  }

  /**
   * Exact (===) component-wise equality.
   * @param {ArrayLike<number>} v
   * @returns {boolean}
   */
  equals(v) {
    return this[0] === v[0] && this[1] === v[1] && this[2] === v[2];
  }

  /**
   * `this = m · this` for a column-major 3x3 matrix.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  applyMatrix3(m) {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    this[0] = m[0] * x + m[3] * y + m[6] * z;
    this[1] = m[1] * x + m[4] * y + m[7] * z;
    this[2] = m[2] * x + m[5] * y + m[8] * z;
    return this;
  }

  /**
   * Transform this point by a column-major 4x4 matrix (w = 1), with the perspective divide.
   * A resulting w of 0 is treated as 1, as in OGL.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  applyMatrix4(m) {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const w = m[3] * x + m[7] * y + m[11] * z + m[15] || 1;
    this[0] = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
    this[1] = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
    this[2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) / w;
    return this;
  }

  /**
   * Like {@link Vec3#applyMatrix4} without the translation (OGL's name; useful for rays).
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  scaleRotateMatrix4(m) {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const w = m[3] * x + m[7] * y + m[11] * z + m[15] || 1;
    this[0] = (m[0] * x + m[4] * y + m[8] * z) / w;
    this[1] = (m[1] * x + m[5] * y + m[9] * z) / w;
    this[2] = (m[2] * x + m[6] * y + m[10] * z) / w;
    return this;
  }

  /**
   * Rotate this vector by a unit quaternion [x, y, z, w]: `this = q · this · q*`.
   * @param {ArrayLike<number>} q
   * @returns {this}
   */
  applyQuaternion(q) {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const qx = q[0];
    const qy = q[1];
    const qz = q[2];
    const qw = q[3];
    // v' = v + 2w (u × v) + 2 u × (u × v), with u = (qx, qy, qz): the expanded sandwich product.
    const tx = 2 * (qy * z - qz * y);
    const ty = 2 * (qz * x - qx * z);
    const tz = 2 * (qx * y - qy * x);
    this[0] = x + qw * tx + (qy * tz - qz * ty);
    this[1] = y + qw * ty + (qz * tx - qx * tz);
    this[2] = z + qw * tz + (qx * ty - qy * tx);
    return this;
  }

  /**
   * Transform this direction by the upper 3x3 of a column-major 4x4 matrix, then normalise
   * (three.js and OGL name).
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  transformDirection(m) {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    this[0] = m[0] * x + m[4] * y + m[8] * z;
    this[1] = m[1] * x + m[5] * y + m[9] * z;
    this[2] = m[2] * x + m[6] * y + m[10] * z;
    return this.normalize();
  }

  /**
   * Angle between this vector and `v`, in radians in [0, π]. Computed as
   * atan2(|a × b|, a · b), which stays accurate for nearly parallel vectors. 0 if either is zero.
   * Defined for any finite vectors (1e300 or subnormal ones too).
   * @param {ArrayLike<number>} v
   * @returns {number}
   */
  angle(v) {
    const ax = this[0];
    const ay = this[1];
    const az = this[2];
    const bx = v[0];
    const by = v[1];
    const bz = v[2];
    // With |a|·|b| in [2^-300, 2^300] no product below overflows, and none underflows enough
    // to matter; otherwise the angle is taken between the rescaled vectors.
    const p = (ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz);
    if (!(p >= SQ2_MIN && p <= SQ2_MAX)) return angle3Scaled(ax, ay, az, bx, by, bz);
    // atan2(|a × b|, a · b): accurate at 0 and π alike, where acos of the cosine is not.
    const cx = ay * bz - az * by;
    const cy = az * bx - ax * bz;
    const cz = ax * by - ay * bx;
    return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
  }

  /**
   * Linear interpolation: `this = this + t (v - this)`.
   * @param {ArrayLike<number>} v
   * @param {number} t 0 gives this, 1 gives v
   * @returns {this}
   */
  lerp(v, t) {
    this[0] += t * (v[0] - this[0]);
    this[1] += t * (v[1] - this[1]);
    this[2] += t * (v[2] - this[2]);
    return this;
  }

  /**
   * Frame-rate independent exponential approach towards `v`:
   * `this = v + (this - v) · e^(-decay · dt)`.
   * @param {ArrayLike<number>} v
   * @param {number} decay rate in 1/s (about 1 slow to 25 fast)
   * @param {number} dt elapsed time in seconds
   * @returns {this}
   */
  smoothLerp(v, decay, dt) {
    const k = Math.exp(-decay * dt);
    this[0] = v[0] + (this[0] - v[0]) * k;
    this[1] = v[1] + (this[1] - v[1]) * k;
    this[2] = v[2] + (this[2] - v[2]) * k;
    return this;
  }

  /**
   * A new Vec3 with the same components (allocates).
   * @returns {Vec3}
   */
  clone() {
    return new Vec3(this[0], this[1], this[2]);
  }

  /**
   * Read three components from `a` starting at `o`.
   * @param {ArrayLike<number>} a
   * @param {number} [o=0]
   * @returns {this}
   */
  fromArray(a, o = 0) {
    this[0] = a[o];
    this[1] = a[o + 1];
    this[2] = a[o + 2];
    return this;
  }

  /**
   * Write the three components into `a` starting at `o`.
   * @template {number[] | Float32Array | Float64Array} T
   * @param {T} [a=[]]
   * @param {number} [o=0]
   * @returns {T} `a`
   */
  toArray(a = /** @type {T} */ ([]), o = 0) {
    a[o] = this[0];
    a[o + 1] = this[1];
    a[o + 2] = this[2];
    return a;
  }
}

/**
 * |(x, y, z)| for any size: the plain square root of the sum of squares, or, where that
 * would overflow or lose bits to underflow, the components divided by the largest
 * |component| m first, so |v| = m·|v/m|.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {number}
 */
function length3(x, y, z) {
  const l2 = x * x + y * y + z * z;
  if (l2 >= SQ_MIN && l2 <= SQ_MAX) return Math.sqrt(l2);
  return norm3Scaled(x, y, z);
}
