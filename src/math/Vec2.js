import { SQ_MIN, SQ_MAX, norm2Scaled } from './rangeSafe.js';

// Sums of squares in [SQ_MIN, SQ_MAX] (rangeSafe.js) are used directly; outside that range
// a slow branch divides by the largest |component| first.

/**
 * A 2D vector stored as two float64 numbers: `v[0]`, `v[1]`, also `v.x`, `v.y`.
 * API-compatible with OGL 1.0.11's `Vec2`.
 *
 * Methods mutate the receiver and return it; the receiver may be any of the arguments
 * (aliasing is safe). Arithmetic and transforms do not validate their inputs.
 * `slice`, `map` and friends return plain Arrays.
 *
 * @extends {Array<number>}
 */
export class Vec2 extends Array {
  /**
   * @param {number} [x=0]
   * @param {number} [y=x] defaults to `x`, as in OGL
   */
  constructor(x = 0, y = x) {
    super();
    // Each component declared a number (for the generated types), then set.
    /** @type {number} */
    this[0] = x;
    /** @type {number} */
    this[1] = y;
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

  /**
   * Set the components; an array-like first argument is copied instead.
   * @param {number | ArrayLike<number>} x
   * @param {number} [y=x]
   * @returns {this}
   */
  set(x, y = /** @type {number} */ (x)) {
    if (typeof x !== 'number' && x && x.length !== undefined) return this.copy(x);
    this[0] = /** @type {number} */ (x);
    this[1] = y;
    return this;
  }

  /**
   * @param {ArrayLike<number>} v
   * @returns {this}
   */
  copy(v) {
    this[0] = v[0];
    this[1] = v[1];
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
    return this;
  }

  /**
   * `this = va - vb`, or `this -= va`.
   * @param {ArrayLike<number>} va
   * @param {ArrayLike<number>} [vb]
   * @returns {this}
   */
  sub(va, vb) {
    const a = vb ? va : this;
    const b = vb || va;
    this[0] = a[0] - b[0];
    this[1] = a[1] - b[1];
    return this;
  }

  /**
   * Component-wise product, or scaling by a number.
   * @param {ArrayLike<number> | number} v
   * @returns {this}
   */
  multiply(v) {
    if (typeof v === 'number') return this.scale(v);
    this[0] *= v[0];
    this[1] *= v[1];
    return this;
  }

  /**
   * Component-wise quotient, or division by a number.
   * @param {ArrayLike<number> | number} v
   * @returns {this}
   */
  divide(v) {
    if (typeof v === 'number') return this.scale(1 / v);
    this[0] /= v[0];
    this[1] /= v[1];
    return this;
  }

  /**
   * Component-wise reciprocal.
   * @param {ArrayLike<number>} [v=this]
   * @returns {this}
   */
  inverse(v = this) {
    this[0] = 1 / v[0];
    this[1] = 1 / v[1];
    return this;
  }

  /** @returns {number} the Euclidean length (`length` is the element count), for any finite size */
  len() {
    return length2(this[0], this[1]);
  }

  /**
   * Distance to `v`, or the length without an argument.
   * @param {ArrayLike<number>} [v]
   * @returns {number}
   */
  distance(v) {
    if (!v) return this.len();
    return length2(v[0] - this[0], v[1] - this[1]);
  }

  /** @returns {number} the squared length */
  squaredLen() {
    return this[0] * this[0] + this[1] * this[1];
  }

  /**
   * Squared distance to `v`, or the squared length without an argument.
   * @param {ArrayLike<number>} [v]
   * @returns {number}
   */
  squaredDistance(v) {
    if (!v) return this.squaredLen();
    const dx = v[0] - this[0];
    const dy = v[1] - this[1];
    return dx * dx + dy * dy;
  }

  /**
   * `this = -v`.
   * @param {ArrayLike<number>} [v=this]
   * @returns {this}
   */
  negate(v = this) {
    this[0] = -v[0];
    this[1] = -v[1];
    return this;
  }

  /**
   * The scalar 2D cross product (z of the 3D cross product): `va × vb`, or `this × va`.
   * Returns a number and mutates nothing (as in OGL).
   * @param {ArrayLike<number>} va
   * @param {ArrayLike<number>} [vb]
   * @returns {number}
   */
  cross(va, vb) {
    if (vb) return va[0] * vb[1] - va[1] * vb[0];
    return this[0] * va[1] - this[1] * va[0];
  }

  /**
   * @param {number} s
   * @returns {this}
   */
  scale(s) {
    this[0] *= s;
    this[1] *= s;
    return this;
  }

  /**
   * Scale to unit length, for any finite vector (1e300 and subnormal ones included); a zero
   * vector stays zero, signs of zero included; an infinite or NaN component gives NaN.
   * @returns {this}
   */
  normalize() {
    const x = this[0];
    const y = this[1];
    const l2 = x * x + y * y;
    if (l2 >= SQ_MIN && l2 <= SQ_MAX) {
      const inv = 1 / Math.sqrt(l2);
      this[0] = x * inv;
      this[1] = y * inv;
      return this;
    }
    // Slow branch: divide by the largest |component| m first (the sum of squares is then in [1, 2]).
    const m = Math.max(Math.abs(x), Math.abs(y));
    if (m === 0) return this;
    const u = x / m;
    const w = y / m;
    const inv = 1 / Math.sqrt(u * u + w * w);
    this[0] = u * inv;
    this[1] = w * inv;
    return this;
  }

  /**
   * @param {ArrayLike<number>} v
   * @returns {number}
   */
  dot(v) {
    return this[0] * v[0] + this[1] * v[1];
  }

  /**
   * Exact component-wise equality.
   * @param {ArrayLike<number>} v
   * @returns {boolean}
   */
  equals(v) {
    return this[0] === v[0] && this[1] === v[1];
  }

  /**
   * Transform as a point (z = 1) by a column-major 3x3 matrix.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  applyMatrix3(m) {
    const x = this[0];
    const y = this[1];
    this[0] = m[0] * x + m[3] * y + m[6];
    this[1] = m[1] * x + m[4] * y + m[7];
    return this;
  }

  /**
   * Transform as a point (z = 0, w = 1) by a column-major 4x4 matrix, no perspective divide.
   * @param {ArrayLike<number>} m
   * @returns {this}
   */
  applyMatrix4(m) {
    const x = this[0];
    const y = this[1];
    this[0] = m[0] * x + m[4] * y + m[12];
    this[1] = m[1] * x + m[5] * y + m[13];
    return this;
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
    return this;
  }

  /**
   * Frame-rate independent approach: `this = v + (this - v) e^(-decay dt)`.
   * @param {ArrayLike<number>} v
   * @param {number} decay rate in 1/s
   * @param {number} dt seconds
   * @returns {this}
   */
  smoothLerp(v, decay, dt) {
    const k = Math.exp(-decay * dt);
    this[0] = v[0] + (this[0] - v[0]) * k;
    this[1] = v[1] + (this[1] - v[1]) * k;
    return this;
  }

  /** @returns {Vec2} a new copy (allocates) */
  clone() {
    return new Vec2(this[0], this[1]);
  }

  /**
   * @param {ArrayLike<number>} a
   * @param {number} [o=0]
   * @returns {this}
   */
  fromArray(a, o = 0) {
    this[0] = a[o];
    this[1] = a[o + 1];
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
    return a;
  }
}

/**
 * |(x, y)| for any size: the plain square root of the sum of squares, or, where that would
 * overflow or lose bits to underflow, m·|(x, y)/m| with m the larger |component|.
 * @param {number} x
 * @param {number} y
 * @returns {number}
 */
function length2(x, y) {
  const l2 = x * x + y * y;
  if (l2 >= SQ_MIN && l2 <= SQ_MAX) return Math.sqrt(l2);
  return norm2Scaled(x, y);
}
