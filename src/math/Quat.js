import { describe } from './describe.js';
import { quatFromScaledRotation } from './shepperd.js';
import {
  SQ_MIN,
  SQ_MAX,
  unitInto,
  norm4Scaled,
  normalize4Scaled,
  inverse4Scaled,
  axisAngleScaled,
} from './rangeSafe.js';
import { checkNumber, checkFinite3, checkEntries } from './rotationInput.js';
import { quatFromHalfAngles, halfAnglesOf, badEulerAngle } from './eulerQuat.js';
import { expInto, logInto, productNormalized } from './rotationVector.js';
import { slerpInto, setNormalized, angleBetween, turnTowards } from './quatInterpolation.js';
import { shortestArc } from './shortestArc.js';
import { multiplyQuat, rotateAboutAxis } from './quatProduct.js';

// Sums of squares in [SQ_MIN, SQ_MAX] (rangeSafe.js) are used directly; outside it (huge,
// tiny, zero or non-finite components) a slow branch divides by the largest |component| first.

// Scratch for the rotation toolkit's methods (no allocation per call).
const UA = /* @__PURE__ */ new Float64Array(3);
const UB = /* @__PURE__ */ new Float64Array(3);
const LOG = /* @__PURE__ */ new Float64Array(3);
const STEP = /* @__PURE__ */ new Float64Array(4);
/** @type {import('./eulerQuat.js').HalfAngles} fromEuler's half angles */
const HALF = { sx: 0, cx: 1, sy: 0, cy: 1, sz: 0, cz: 1 };
const UP = Object.freeze([0, 1, 0]);
const PLUS_Z = Object.freeze([0, 0, 1]);

/** The default `onChange`: does nothing. */
function noop() {}

/**
 * A quaternion [x, y, z, w] = w + xi + yj + zk (docs/lesson.md#quaternions), stored as four float64
 * numbers: `q[0..3]`, also `q.x`, `q.y`, `q.z`, `q.w`. Unit quaternions are rotations.
 * API-compatible with OGL 1.0.11's `Quat`, without its Proxy.
 *
 * Change notification: every method that changes the quaternion, and the `x`/`y`/`z`/`w`
 * setters, call `this.onChange()` exactly once, after the new value is in place. Writing an
 * index directly (`q[0] = 1`) does NOT notify (docs/differences-from-ogl.md); call `q.onChange()` yourself
 * or use the setters. `fromEuler(e, true)` skips the notification, to keep an Euler and a
 * quaternion in sync without loops. Values are stored as given: a quaternion that was set
 * reads back bit-for-bit (no renormalisation on set/copy/fromArray).
 *
 * Products and rotations (multiply, rotateX, slerp, ...) are inner-loop operations and do
 * not validate; conversions (fromEuler, fromAxisAngle, fromMatrix3, toAxisAngle) throw a
 * RangeError on non-finite input. The receiver may be any argument (aliasing is safe).
 * `slice`, `map` and friends return plain Arrays.
 *
 * @extends {Array<number>}
 */
export class Quat extends Array {
  /**
   * @param {number} [x=0]
   * @param {number} [y=0]
   * @param {number} [z=0]
   * @param {number} [w=1]
   */
  constructor(x = 0, y = 0, z = 0, w = 1) {
    super(x, y, z, w);
    /**
     * Called with no arguments after every change made through this class's API. Replace it
     * to react (a Transform keeps its Euler `rotation` in sync this way).
     * @type {() => void}
     */
    this.onChange = noop;
  }

  /** Array methods that build new arrays build plain Arrays. */
  static get [Symbol.species]() {
    return Array;
  }

  /** @type {number} setting notifies */
  get x() {
    return this[0];
  }
  /** @param {number} v */
  set x(v) {
    this[0] = v;
    this.onChange();
  }

  /** @type {number} setting notifies */
  get y() {
    return this[1];
  }
  /** @param {number} v */
  set y(v) {
    this[1] = v;
    this.onChange();
  }

  /** @type {number} setting notifies */
  get z() {
    return this[2];
  }
  /** @param {number} v */
  set z(v) {
    this[2] = v;
    this.onChange();
  }

  /** @type {number} setting notifies */
  get w() {
    return this[3];
  }
  /** @param {number} v */
  set w(v) {
    this[3] = v;
    this.onChange();
  }

  /**
   * Set to the identity rotation (0, 0, 0, 1). Notifies.
   * @returns {this}
   */
  identity() {
    return this.set(0, 0, 0, 1);
  }

  /**
   * Set the four components as given (no normalisation), or copy an array-like first
   * argument. Notifies.
   * @param {number | ArrayLike<number>} x
   * @param {number} [y]
   * @param {number} [z]
   * @param {number} [w]
   * @returns {this}
   */
  set(x, y, z, w) {
    if (typeof x !== 'number' && x && x.length !== undefined) return this.copy(x);
    this[0] = /** @type {number} */ (x);
    this[1] = y;
    this[2] = z;
    this[3] = w;
    this.onChange();
    return this;
  }

  /**
   * Copy [x, y, z, w] from `q` bit-for-bit. Notifies.
   * @param {ArrayLike<number>} q
   * @returns {this}
   */
  copy(q) {
    this[0] = q[0];
    this[1] = q[1];
    this[2] = q[2];
    this[3] = q[3];
    this.onChange();
    return this;
  }

  /**
   * Hamilton product: `this = qA · qB`, or `this = this · qA` when `qB` is omitted (OGL).
   * Applied to a vector, `qA · qB` rotates by qB first, then by qA. Notifies.
   * Inner-loop operation: no validation.
   * @param {ArrayLike<number>} qA
   * @param {ArrayLike<number>} [qB]
   * @returns {this}
   */
  multiply(qA, qB) {
    if (qB) return this._mul(qA, qB);
    return this._mul(this, qA);
  }

  /**
   * `this = q · this` (rotate by this first, then by q). Notifies.
   * @param {ArrayLike<number>} q
   * @returns {this}
   */
  premultiply(q) {
    return this._mul(q, this);
  }

  /**
   * this = a · b, (v1, w1)(v2, w2) = (w1 v2 + w2 v1 + v1 × v2, w1 w2 − v1 · v2), and notify.
   * @private
   * @param {ArrayLike<number>} a
   * @param {ArrayLike<number>} b
   * @returns {this}
   */
  _mul(a, b) {
    multiplyQuat(this, a, b);
    this.onChange();
    return this;
  }

  /**
   * Rotate about the local X axis: `this = this · (sin(a/2), 0, 0, cos(a/2))`. Notifies.
   * @param {number} a radians
   * @returns {this}
   */
  rotateX(a) {
    rotateAboutAxis(this, 0, a);
    this.onChange();
    return this;
  }

  /**
   * Rotate about the local Y axis: `this = this · (0, sin(a/2), 0, cos(a/2))`. Notifies.
   * @param {number} a radians
   * @returns {this}
   */
  rotateY(a) {
    rotateAboutAxis(this, 1, a);
    this.onChange();
    return this;
  }

  /**
   * Rotate about the local Z axis: `this = this · (0, 0, sin(a/2), cos(a/2))`. Notifies.
   * @param {number} a radians
   * @returns {this}
   */
  rotateZ(a) {
    rotateAboutAxis(this, 2, a);
    this.onChange();
    return this;
  }

  /**
   * `this = q⁻¹ = conj(q) / |q|²`, for any finite q whose inverse is representable (|q| of
   * 1e300 or 1e-300 too); the zero quaternion gives (-0, -0, -0, 0). Notifies.
   * @param {ArrayLike<number>} [q=this]
   * @returns {this}
   */
  inverse(q = this) {
    const x = q[0];
    const y = q[1];
    const z = q[2];
    const w = q[3];
    const d = x * x + y * y + z * z + w * w;
    if (d >= SQ_MIN && d <= SQ_MAX) {
      const k = 1 / d;
      this[0] = -x * k;
      this[1] = -y * k;
      this[2] = -z * k;
      this[3] = w * k;
    } else {
      inverse4Scaled(this, x, y, z, w);
    }
    this.onChange();
    return this;
  }

  /**
   * Alias of {@link Quat#inverse} (three.js / gl-matrix name).
   * @param {ArrayLike<number>} [q=this]
   * @returns {this}
   */
  invert(q = this) {
    return this.inverse(q);
  }

  /**
   * `this = (-x, -y, -z, w)` of `q`; the inverse of a unit quaternion. Notifies.
   * @param {ArrayLike<number>} [q=this]
   * @returns {this}
   */
  conjugate(q = this) {
    this[0] = -q[0];
    this[1] = -q[1];
    this[2] = -q[2];
    this[3] = q[3];
    this.onChange();
    return this;
  }

  /**
   * `this = q / |q|`, for any finite q (|q| of 1e300 or subnormal too). The zero quaternion
   * becomes the identity (it has no direction); a non-finite component gives NaN. Notifies.
   * @param {ArrayLike<number>} [q=this]
   * @returns {this}
   */
  normalize(q = this) {
    const x = q[0];
    const y = q[1];
    const z = q[2];
    const w = q[3];
    const l2 = x * x + y * y + z * z + w * w;
    if (l2 >= SQ_MIN && l2 <= SQ_MAX) {
      const l = Math.sqrt(l2);
      this[0] = x / l;
      this[1] = y / l;
      this[2] = z / l;
      this[3] = w / l;
    } else if (!normalize4Scaled(this, x, y, z, w)) {
      // The zero quaternion has no direction: the identity.
      this[0] = 0;
      this[1] = 0;
      this[2] = 0;
      this[3] = 1;
    }
    this.onChange();
    return this;
  }

  /**
   * @param {ArrayLike<number>} q
   * @returns {number} the 4D dot product; for unit quaternions cos(θ/2) of the angle θ between
   *   the two rotations (up to sign)
   */
  dot(q) {
    return this[0] * q[0] + this[1] * q[1] + this[2] * q[2] + this[3] * q[3];
  }

  /**
   * @returns {number} the norm √(x² + y² + z² + w²) (`length` is the element count, 4), for
   *   any finite size
   */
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
   * Exact (===) component-wise equality. q and -q are the same rotation but not equal here.
   * @param {ArrayLike<number>} q
   * @returns {boolean}
   */
  equals(q) {
    return this[0] === q[0] && this[1] === q[1] && this[2] === q[2] && this[3] === q[3];
  }

  /**
   * The rotation of a 3x3 rotation matrix (column-major, 9 numbers), normalised.
   * Shepperd's method (src/math/shepperd.js): no component is found by cancellation.
   * Notifies.
   * @param {ArrayLike<number>} m an orthonormal matrix with determinant +1
   * @returns {this}
   * @throws {RangeError} if an element is not a finite number
   */
  fromMatrix3(m) {
    checkEntries('Quat.fromMatrix3', 'm', m, 9);
    // mRC = row R, column C = m[3C + R]
    const m00 = m[0];
    const m10 = m[1];
    const m20 = m[2];
    const m01 = m[3];
    const m11 = m[4];
    const m21 = m[5];
    const m02 = m[6];
    const m12 = m[7];
    const m22 = m[8];
    quatFromScaledRotation(this, m00, m10, m20, m01, m11, m21, m02, m12, m22, 1);
    this.onChange();
    return this;
  }

  /**
   * The rotation of Euler angles (docs/lesson.md#conversions): an Euler (x, y, z, order) is
   * the intrinsic sequence `order` with angles taken in the order of its letters. A plain
   * array is read as [x, y, z] in order 'YXZ'. Notifies unless `isInternal`.
   *
   * The quaternion is the product of the elementary quaternions (sin(t/2)·axis, cos(t/2)) in
   * that order. For the lesson's 'YXZ', R = Ry(α)·Rx(β)·Rz(γ) with α = y (about y), β = x
   * (about x) and γ = z (about z), so q = qy(α)·qx(β)·qz(γ) and, with s_α = sin(α/2) = sy,
   * c_α = cos(α/2) = cy and so on:
   *
   *   x = c_α s_β c_γ + s_α c_β s_γ,   y = s_α c_β c_γ − c_α s_β s_γ,
   *   z = c_α c_β s_γ − s_α s_β c_γ,   w = c_α c_β c_γ + s_α s_β s_γ.
   *
   * The other five orders have the same eight products with other signs (all six are in
   * src/math/eulerQuat.js; other conventions: `quatFromEuler` of conventions.js).
   * @param {ArrayLike<number> & {order?: string}} euler angles by axis, radians
   * @param {boolean} [isInternal=false] true skips `onChange` (used by an Euler's own sync)
   * @returns {this}
   * @throws {RangeError} if an angle is not a finite number, or the order is not valid
   * @throws {TypeError} if the order is not a string
   */
  fromEuler(euler, isInternal = false) {
    const order = euler.order === undefined ? 'YXZ' : euler.order;
    const x = euler[0];
    const y = euler[1];
    const z = euler[2];
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) badEulerAngle(euler);
    // sx = sin(x/2), cx = cos(x/2), and so on
    quatFromHalfAngles(this, order, halfAnglesOf(HALF, x, y, z));
    if (!isInternal) this.onChange();
    return this;
  }

  /**
   * The rotation by `angle` about `axis` (docs/lesson.md#axis-angle):
   * q = (u·sin(θ/2), cos(θ/2)) with u = axis / |axis|. Notifies.
   * @param {ArrayLike<number>} axis any non-zero finite length (normalised here)
   * @param {number} angle radians, right-handed (counter-clockwise looking against the axis)
   * @returns {this}
   * @throws {RangeError} if the axis is zero-length or not finite, or the angle is not finite
   */
  fromAxisAngle(axis, angle) {
    const u = unitInto(UA, axis, 'Quat.fromAxisAngle', 'axis');
    checkNumber('Quat.fromAxisAngle', 'angle', angle);
    const s = Math.sin(angle / 2);
    this[0] = u[0] * s;
    this[1] = u[1] * s;
    this[2] = u[2] * s;
    this[3] = Math.cos(angle / 2);
    this.onChange();
    return this;
  }

  /**
   * The axis and angle of this rotation: writes the unit axis into `outAxis` and returns the
   * angle in [0, π] radians (the sign of the quaternion is chosen so the angle is at most π).
   * Computed as 2·atan2(|v|, |w|), which cannot return NaN for a w a hair above 1 (acos would)
   * and is accurate for tiny angles. The identity (and any quaternion with v = 0) gives axis
   * (1, 0, 0) and angle 0. Need not be unit length. Does not modify this quaternion.
   * @param {ArrayLike<number>} outAxis receives (x, y, z)
   * @returns {number} angle in radians, in [0, π]
   * @throws {RangeError} if a component is not finite
   */
  toAxisAngle(outAxis) {
    const x = this[0];
    const y = this[1];
    const z = this[2];
    const w = this[3];
    const v2 = x * x + y * y + z * z;
    // Outside this range (or with a non-finite w) the slow branch checks and rescales.
    if (!(v2 >= SQ_MIN && v2 <= SQ_MAX) || !Number.isFinite(w)) {
      return axisAngleScaled(/** @type {any} */ (outAxis), this);
    }
    const out = /** @type {any} */ (outAxis);
    const vl = Math.sqrt(v2);
    // q and -q are the same rotation; use the one with w >= 0 so that the angle is <= π.
    const l = w < 0 ? -vl : vl;
    out[0] = x / l;
    out[1] = y / l;
    out[2] = z / l;
    return 2 * Math.atan2(vl, Math.abs(w));
  }

  /**
   * Spherical linear interpolation from this rotation to `q`: `this = slerp(this, q, t)`,
   * constant angular speed, result normalised. With `shortest` (the default, OGL's
   * behaviour) the shorter of the two arcs is taken (q is negated if the dot product is
   * negative). Nearly equal quaternions (cos > 1 - 1e-6) fall back to normalised lerp.
   * Without `shortest`, nearly opposite ones (cos < -1 + 1e-6) take the angle from
   * 2·atan2(|a - q|, |a + q|), which stays accurate next to π where acos does not, and
   * exactly opposite ones (a + q = 0) turn through a perpendicular quaternion. Notifies.
   * Inner-loop operation: inputs are assumed unit and are not validated.
   * @param {ArrayLike<number>} q target rotation
   * @param {number} t 0 gives this, 1 gives q (or -q on the short path)
   * @param {boolean} [shortest=true]
   * @returns {this}
   */
  slerp(q, t, shortest = true) {
    slerpInto(this, q, t, shortest);
    this.onChange();
    return this;
  }

  /**
   * Normalised linear interpolation: `this = normalize((1 - t) this + t q)`, on the shorter
   * arc by default. Cheaper than slerp; same path, non-constant speed. Notifies.
   * @param {ArrayLike<number>} q
   * @param {number} t
   * @param {boolean} [shortest=true]
   * @returns {this}
   */
  nlerp(q, t, shortest = true) {
    const k = shortest && this.dot(q) < 0 ? -t : t;
    const x = (1 - t) * this[0] + k * q[0];
    const y = (1 - t) * this[1] + k * q[1];
    const z = (1 - t) * this[2] + k * q[2];
    const w = (1 - t) * this[3] + k * q[3];
    setNormalized(this, x, y, z, w);
    this.onChange();
    return this;
  }

  /**
   * Read [x, y, z, w] from `a` at offset `o`, bit-for-bit. Notifies.
   * @param {ArrayLike<number>} a
   * @param {number} [o=0]
   * @returns {this}
   */
  fromArray(a, o = 0) {
    this[0] = a[o];
    this[1] = a[o + 1];
    this[2] = a[o + 2];
    this[3] = a[o + 3];
    this.onChange();
    return this;
  }

  /**
   * Write [x, y, z, w] into `a` at offset `o`.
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

  /** @returns {Quat} a new Quat with the same components and a no-op onChange (allocates) */
  clone() {
    return new Quat(this[0], this[1], this[2], this[3]);
  }

  // ---- The rotation toolkit (docs/rotations.md) ----

  /**
   * The shortest-arc rotation that turns the direction of `from` onto the direction of `to`
   * (docs/rotations.md#shortest-arc). Both are normalised first (any non-zero finite length).
   * Up to 172° this is the textbook q = (a × b, |a||b| + a · b) normalised. Beyond, where
   * |a||b| + a · b cancels, it is the half-way form: with â, b̂ the unit vectors and
   * h = â + b̂ (twice the half-way vector), q is (â × h, 1 + cos θ) normalised, the product
   * ĥ·â* of the two pure quaternions; the sum h is exact where â and b̂ nearly cancel and
   * 1 + cos θ is taken as |â × h|²/(1 − cos θ), so nearly opposite directions keep full
   * accuracy.
   * - Parallel (b̂ = â after normalisation): the identity, exactly.
   * - Opposite (b̂ = −â to within 1e-15): the half turn about normalize(â × e), e the
   *   coordinate axis along which â has its smallest |component| (x first on ties): from +z
   *   that is a half turn about +y, from +x one about +z.
   * Notifies.
   * @param {ArrayLike<number>} from any non-zero finite length
   * @param {ArrayLike<number>} to any non-zero finite length
   * @returns {this}
   * @throws {RangeError} if either vector is zero or has a non-finite component
   */
  fromUnitVectors(from, to) {
    shortestArc(this, from, to);
    this.onChange();
    return this;
  }

  /**
   * The angle in radians, in [0, π], of the rotation that takes `q` to this one
   * (docs/rotations.md#angle-between): with r = q⁻¹·this, 2·atan2(|vec r|, |w r|), evaluated
   * as 2·asin(|vec r|/|r|) up to 90° and as 2·acos(|w r|) = 2·acos(|q · this|) beyond, each
   * where it is well conditioned. Accurate for tiny angles, where 2·acos(|dot|) alone loses
   * half the digits, and never NaN from finite input. q and −q give the same angle. Does not
   * modify this. Inner-loop operation: unit quaternions assumed, no validation.
   * @param {ArrayLike<number>} q
   * @returns {number}
   */
  angleTo(q) {
    return angleBetween(this, q);
  }

  /**
   * Turn this rotation towards `q` by at most `maxStep` radians, along the shortest arc
   * (docs/rotations.md#rotate-towards); once within `maxStep` it becomes a copy of `q`
   * (and stays there). The step is the slerp from this (p) to ±q (the nearer sign) by the
   * half-angle φ = maxStep/2: (sin(Ω − φ)·p ± sin(φ)·q) / sin Ω, Ω half the angle between
   * them (cos Ω = |p · q|, sin Ω = |vec(q⁻¹p)|, so no inverse trigonometry is needed), then
   * normalised. Notifies. Inputs are assumed unit (not validated).
   * @param {ArrayLike<number>} q target rotation
   * @param {number} maxStep radians, >= 0 (Infinity: jump to q)
   * @returns {this}
   * @throws {RangeError} if maxStep is negative or NaN
   */
  rotateTowards(q, maxStep) {
    if (!(maxStep >= 0)) {
      const message = `Quat.rotateTowards: maxStep is ${describe(maxStep)}; expected a number of radians >= 0`;
      throw typeof maxStep === 'number' ? new RangeError(message) : new TypeError(message);
    }
    if (!turnTowards(this, q, maxStep)) return this.copy(q);
    this.onChange();
    return this;
  }

  /**
   * The exponential map (docs/rotations.md#rotation-vectors): the rotation by θ = |v| radians
   * about v / |v|, q = (v · sin(θ/2)/θ, cos(θ/2)), with the Taylor series of sin(θ/2)/θ below
   * θ = 1e-3 (so v = 0 gives the identity, without dividing by 0). Notifies.
   * @param {ArrayLike<number>} v rotation vector, radians
   * @returns {this}
   * @throws {RangeError} if a component is not finite
   */
  fromRotationVector(v) {
    expInto(this, v, 'Quat.fromRotationVector', 'v');
    this.onChange();
    return this;
  }

  /**
   * The logarithm map (docs/rotations.md#rotation-vectors): writes into `out` the rotation
   * vector θ·u of this rotation, the angle θ = 2·atan2(|v|, |w|) in [0, π] (q and −q give the
   * same vector; at exactly π the sign of v is kept), with a series for tiny angles. The
   * length of this quaternion is ignored. Does not modify this.
   * @template {{ [index: number]: number }} T
   * @param {T} out receives (x, y, z); may be any 3-array
   * @returns {T} out
   * @throws {RangeError} if a component is not finite, or this is the zero quaternion
   */
  toRotationVector(out) {
    logInto(out, this, 'Quat.toRotationVector', 'this');
    return out;
  }

  /**
   * `this = exp(t · log this)` (docs/rotations.md#pow): the rotation by t·θ about the same
   * axis, θ in [0, π] the angle of this rotation (so q and −q give the same result, and
   * t = 0.5 is the half-way rotation of the shorter arc). The length of this is ignored; the
   * result is unit. Notifies.
   * @param {number} t any finite exponent
   * @returns {this}
   * @throws {RangeError} if t is not finite, or this is zero or not finite
   */
  pow(t) {
    checkNumber('Quat.pow', 't', t);
    logInto(LOG, this, 'Quat.pow', 'this');
    LOG[0] *= t;
    LOG[1] *= t;
    LOG[2] *= t;
    expInto(this, LOG, 'Quat.pow', 't · log(this)');
    this.onChange();
    return this;
  }

  /**
   * One exact step of the rotation's motion under the constant angular velocity `omega`
   * (rad/s) for `dt` seconds (docs/rotations.md#integrate): Δq = exp(omega·dt), then
   * `this = Δq · this` for an `omega` in world axes, or `this = this · Δq` in body (local)
   * axes. Exact for a constant omega, so one step of dt and n steps of dt/n agree (to
   * rounding). The product is renormalised, so that rounding does not drift off unit length
   * over a long run. Notifies.
   * @param {ArrayLike<number>} omega angular velocity, rad/s
   * @param {number} dt seconds (negative steps back)
   * @param {'world' | 'body'} [frame='world'] the axes omega is given in
   * @returns {this}
   * @throws {RangeError} if omega or dt is not finite, or frame is not 'world' or 'body'
   */
  integrate(omega, dt, frame = 'world') {
    if (frame !== 'world' && frame !== 'body') {
      throw new RangeError(`Quat.integrate: frame is ${describe(frame)}; expected 'world' or 'body'`);
    }
    checkNumber('Quat.integrate', 'dt', dt);
    const ox = omega[0];
    const oy = omega[1];
    const oz = omega[2];
    if (!(Number.isFinite(ox) && Number.isFinite(oy) && Number.isFinite(oz))) {
      checkFinite3('Quat.integrate', 'omega', omega);
    }
    STEP[0] = ox * dt;
    STEP[1] = oy * dt;
    STEP[2] = oz * dt;
    expInto(STEP, STEP, 'Quat.integrate', 'omega · dt');
    if (frame === 'world') productNormalized(this, STEP, this);
    else productNormalized(this, this, STEP);
    this.onChange();
    return this;
  }

  /**
   * The rotation whose +z axis points along `forward` and whose +y axis leans towards `up`
   * (docs/rotations.md#look-rotation), as Unity's LookRotation: z = forward/|forward|,
   * x = (up × z)/|up × z|, y = z × x, and this is the rotation with columns (x, y, z). (A
   * camera looks along its −z: OGL's and three.js's lookAt matrices differ from this by a
   * half turn about y.)
   * When up is parallel to forward (|û × ẑ| < 1e-12: no direction left for x) the result is
   * the shortest arc from +z to forward, `fromUnitVectors([0, 0, 1], forward)`. Notifies.
   * @param {ArrayLike<number>} forward any non-zero finite length
   * @param {ArrayLike<number>} [up=[0, 1, 0]] any non-zero finite length
   * @returns {this}
   * @throws {RangeError} if forward or up is zero or not finite
   */
  lookRotation(forward, up = UP) {
    unitInto(UA, forward, 'Quat.lookRotation', 'forward');
    unitInto(UB, up, 'Quat.lookRotation', 'up');
    const zx = UA[0];
    const zy = UA[1];
    const zz = UA[2];
    const ux = UB[0];
    const uy = UB[1];
    const uz = UB[2];
    let xx = uy * zz - uz * zy;
    let xy = uz * zx - ux * zz;
    let xz = ux * zy - uy * zx;
    const xl2 = xx * xx + xy * xy + xz * xz;
    if (!(xl2 >= 1e-24)) return this.fromUnitVectors(PLUS_Z, forward);
    const k = 1 / Math.sqrt(xl2);
    xx *= k;
    xy *= k;
    xz *= k;
    // y = z × x, unit since z ⟂ x
    const yx = zy * xz - zz * xy;
    const yy = zz * xx - zx * xz;
    const yz = zx * xy - zy * xx;
    quatFromScaledRotation(this, xx, xy, xz, yx, yy, yz, zx, zy, zz, 1);
    this.onChange();
    return this;
  }
}
