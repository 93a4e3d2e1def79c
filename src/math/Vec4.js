import { SQ_MIN, SQ_MAX, norm4Scaled, normalize4Scaled } from './rangeSafe.js';

// Sums of squares in [SQ_MIN, SQ_MAX] (rangeSafe.js) are used directly; outside that range
// a slow branch divides by the largest |component| first.

/**
 * A 4D vector stored as four float64 numbers, also `.x .y .z .w`. API-compatible with
 * OGL 1.0.11's `Vec4` (a small set), plus `add`, `scale`, `len`, `lerp`, `applyMatrix4`,
 * `equals` and `clone`. Methods mutate the receiver and return it; aliasing is safe.
 * `slice`, `map` and friends return plain Arrays.
 *
 * @extends {Array<number>}
 */
export class Vec4 extends Array {
  /**
   * @param {number} [x=0]
   * @param {number} [y=x]
   * @param {number} [z=x]
   * @param {number} [w=x]
   */
  constructor(x = 0, y = x, z = x, w = x) {
    super();
    // Each component declared a number (for the generated types), then set.
    /** @type {number} */
    this[0] = x;
    /** @type {number} */
    this[1] = y;
    /** @type {number} */
    this[2] = z;
    /** @type {number} */
    this[3] = w;
  }

  /** Array methods that build new arrays build plain Arrays. */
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

  /** @type {number} */
  get w() {
    return this[3];
  }
  /** @param {number} v */
  set w(v) {
    this[3] = v;
  }

  /**
   * Set the components; an array-like first argument is copied instead.
   * @param {number | ArrayLike<number>} x
   * @param {number} [y=x]
   * @param {number} [z=x]
   * @param {number} [w=x]
   * @returns {this}
   */
  set(x, y = /** @type {number} */ (x), z = /** @type {number} */ (x), w = /** @type {number} */ (x)) {
    if (typeof x !== 'number' && x && x.length !== undefined) return this.copy(x);
    this[0] = /** @type {number} */ (x);
    this[1] = y;
    this[2] = z;
    this[3] = w;
    return this;
  }

  /**
   * @param {ArrayLike<number>} v
   * @returns {this}
   */
  copy(v) {
    this[0] = v[0];
    this[1] = v[1];
    this[2] = v[2];
    this[3] = v[3];
    return this;
  }

  /**
   * `this = va + vb`, or `this += va`.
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
    this[3] = a[3] + b[3];
    return this;
  }

  /**
   * @param {number} s
   * @returns {this}
   */
  scale(s) {
    this[0] *= s;
    this[1] *= s;
    this[2] *= s;
    this[3] *= s;
    return this;
  }

  /**
   * Scale by a number (OGL's `Vec4.multiply` takes only a number).
   * @param {number} s
   * @returns {this}
   */
  multiply(s) {
    return this.scale(s);
  }

  /** @returns {number} the Euclidean length, for any finite size */
  len() {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const w = this[3];
    const l2 = x * x + y * y + z * z + w * w;
    if (l2 >= SQ_MIN && l2 <= SQ_MAX) return Math.sqrt(l2);
    return norm4Scaled(x, y, z, w);
  }

  /**
   * Scale to unit length, for any finite vector (1e300 and subnormal ones included); a zero
   * vector stays zero, signs of zero included; an infinite or NaN component gives NaN.
   * @returns {this}
   */
  normalize() {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const w = this[3];
    const l2 = x * x + y * y + z * z + w * w;
    if (l2 >= SQ_MIN && l2 <= SQ_MAX) {
      const inv = 1 / Math.sqrt(l2);
      this[0] = x * inv;
      this[1] = y * inv;
      this[2] = z * inv;
      this[3] = w * inv;
      return this;
    }
    normalize4Scaled(this, x, y, z, w);
    return this;
  }

  /**
   * @param {ArrayLike<number>} v
   * @returns {number}
   */
  dot(v) {
    return this[0] * v[0] + this[1] * v[1] + this[2] * v[2] + this[3] * v[3];
  }

  /**
   * `this = this + t (v - this)`.
   * @param {ArrayLike<number>} v
   * @param {number} t
   * @returns {this}
   */
  lerp(v, t) {
    this[0] += t * (v[0] - this[0]);
    this[1] += t * (v[1] - this[1]);
    this[2] += t * (v[2] - this[2]);
    this[3] += t * (v[3] - this[3]);
    return this;
  }

  /**
   * `this = m · this` for a column-major 4x4 matrix (no divide).
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  applyMatrix4(m) {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const w = this[3];
    this[0] = m[0] * x + m[4] * y + m[8] * z + m[12] * w;
    this[1] = m[1] * x + m[5] * y + m[9] * z + m[13] * w;
    this[2] = m[2] * x + m[6] * y + m[10] * z + m[14] * w;
    this[3] = m[3] * x + m[7] * y + m[11] * z + m[15] * w;
    return this;
  }

  /**
   * Exact component-wise equality.
   * @param {ArrayLike<number>} v
   * @returns {boolean}
   */
  equals(v) {
    return this[0] === v[0] && this[1] === v[1] && this[2] === v[2] && this[3] === v[3];
  }

  /** @returns {Vec4} a new copy (allocates) */
  clone() {
    return new Vec4(this[0], this[1], this[2], this[3]);
  }

  /**
   * @param {ArrayLike<number>} a
   * @param {number} [o=0]
   * @returns {this}
   */
  fromArray(a, o = 0) {
    this[0] = a[o];
    this[1] = a[o + 1];
    this[2] = a[o + 2];
    this[3] = a[o + 3];
    return this;
  }

  /**
   * @template {number[] | Float32Array | Float64Array} T
   * @param {T} [a=[]]
   * @param {number} [o=0]
   * @returns {T} `a`
   */
  toArray(a = /** @type {T} */ ([]), o = 0) {
    a[o] = this[0];
    a[o + 1] = this[1];
    a[o + 2] = this[2];
    a[o + 3] = this[3];
    return a;
  }
}
