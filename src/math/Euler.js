import { quatFromEuler, eulerFromQuat, eulerFromMat4 } from './conventions.js';
import { describe } from './describe.js';
import { checkEntries } from './rotationInput.js';

/** The six Tait-Bryan orders OGL and three.js support, all intrinsic. */
const ORDERS = Object.freeze(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);
// Squared column lengths in this range (lengths 2^-300 to 2^300) are safe to take the
// square root of and divide by in fromRotationMatrix. Outside it the general path
// (conventions.js) runs.
const SQUARE_MIN = 2 ** -600;
const SQUARE_MAX = 2 ** 600;
// The largest |sin β| (middle angle β) that fromRotationMatrix reads from the entries.
const LOCK = 0.99999;

/** Scratch (never escapes this module): angles in sequence order, and a quaternion. */
const tmpAngles = [0, 0, 0];
const tmpQuat = [0, 0, 0, 1];

/** The default `onChange`: does nothing. */
function noop() {}

/**
 * @param {unknown} order
 * @param {string} where the method, for the message
 * @returns {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'}
 */
function checkOrder(order, where) {
  if (typeof order === 'string' && ORDERS.includes(order)) return /** @type {any} */ (order);
  throw new Error(
    `${where}: unknown Euler order ${describe(order)}; expected one of ${ORDERS.map((o) => `'${o}'`).join(', ')} ` +
      "(intrinsic Tait-Bryan orders as in OGL and three.js; 'YXZ' means R = Ry·Rx·Rz). " +
      'For other conventions use quatFromEuler/eulerFromQuat from gyrogl/math.',
  );
}

/**
 * Euler angles in radians, stored by axis: `e[0]` = `e.x` (about X), `e[1]` = `e.y`,
 * `e[2]` = `e.z`, plus an `order`, one of the six intrinsic Tait-Bryan sequences exactly as
 * OGL and three.js define them: order 'YXZ' (the default, the lesson's) means
 * R = Ry(y) · Rx(x) · Rz(z) (docs/lesson.md#yxz-matrix); 'XYZ' means Rx · Ry · Rz, and so on.
 * API-compatible with OGL 1.0.11's `Euler`, without its Proxy.
 *
 * Conversions go through conventions.js: the angles, taken in the letter order of `order`,
 * are the intrinsic sequence `order` there (Euler(x, y, z, 'YXZ') is `[y, x, z]`, 'YXZ').
 * Angles read back from a quaternion or matrix are canonical: the middle one in [-π/2, π/2],
 * the others in [-π, π]; at gimbal lock the third is 0.
 *
 * Change notification: every method that changes the angles or the order, and the setters of
 * `x`, `y`, `z` and `order`, call `this.onChange()` exactly once. Writing an index directly
 * (`e[0] = 1`) does NOT notify (docs/differences-from-ogl.md); use `e.x = 1`, or call `e.onChange()`.
 * `fromQuaternion(q, order, true)` skips the notification, for syncing with a quaternion.
 * Setting `e.x` etc. does not validate (it is what sliders drive every frame); conversions
 * throw a RangeError on non-finite input.
 * `slice`, `map` and friends return plain Arrays.
 *
 * @extends {Array<number>}
 */
export class Euler extends Array {
  /** @type {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} */
  #order = 'YXZ';

  /**
   * @param {number} [x=0] angle about X, radians
   * @param {number} [y=x] angle about Y; defaults to `x`, as in OGL
   * @param {number} [z=x] angle about Z; defaults to `x`
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} [order='YXZ']
   * @throws {Error} if `order` is not one of the six; the message lists them
   */
  constructor(x = 0, y = x, z = x, order = 'YXZ') {
    super(x, y, z);
    this.#order = checkOrder(order, 'new Euler');
    /**
     * Called with no arguments after every change made through this class's API.
     * @type {() => void}
     */
    this.onChange = noop;
  }

  /** Array methods that build new arrays build plain Arrays. */
  static get [Symbol.species]() {
    return Array;
  }

  /** The six valid orders. @type {ReadonlyArray<string>} */
  static get ORDERS() {
    return ORDERS;
  }

  /**
   * The rotation order. Setting it only relabels the angles (like OGL), which changes the
   * orientation; use {@link Euler#reorder} to keep the orientation. Setting validates
   * (throws an Error listing the valid orders) and notifies.
   * @type {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'}
   */
  get order() {
    return this.#order;
  }
  set order(order) {
    this.#order = checkOrder(order, 'Euler.order');
    this.onChange();
  }

  /** Angle about X in radians; setting notifies. @type {number} */
  get x() {
    return this[0];
  }
  set x(v) {
    this[0] = v;
    this.onChange();
  }

  /** Angle about Y in radians; setting notifies. @type {number} */
  get y() {
    return this[1];
  }
  set y(v) {
    this[1] = v;
    this.onChange();
  }

  /** Angle about Z in radians; setting notifies. @type {number} */
  get z() {
    return this[2];
  }
  set z(v) {
    this[2] = v;
    this.onChange();
  }

  /**
   * Set the angles (radians, by axis) and optionally the order; an array-like first argument
   * is copied instead. Notifies once.
   * @param {number | ArrayLike<number>} x
   * @param {number} [y=x]
   * @param {number} [z=x]
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} [order] keeps the current order if omitted
   * @returns {this}
   */
  set(x, y = /** @type {number} */ (x), z = /** @type {number} */ (x), order) {
    if (typeof x !== 'number' && x && x.length !== undefined) return this.copy(x);
    if (order !== undefined) this.#order = checkOrder(order, 'Euler.set');
    this[0] = /** @type {number} */ (x);
    this[1] = y;
    this[2] = z;
    this.onChange();
    return this;
  }

  /**
   * Copy the three angles of `v`, and its order when it has a valid one (an Euler does; so
   * the copy is the same orientation). Notifies once.
   * @param {ArrayLike<number> & {order?: string}} v
   * @returns {this}
   */
  copy(v) {
    const order = /** @type {any} */ (v).order;
    if (order !== undefined) this.#order = checkOrder(order, 'Euler.copy');
    this[0] = v[0];
    this[1] = v[1];
    this[2] = v[2];
    this.onChange();
    return this;
  }

  /**
   * Change the order while keeping the orientation: the angles are recomputed (three.js
   * semantics; assign `order` to relabel). Notifies once.
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} order
   * @returns {this}
   * @throws {Error} on an unknown order; {RangeError} if an angle is not finite
   */
  reorder(order) {
    const next = checkOrder(order, 'Euler.reorder');
    if (next !== this.#order) {
      checkEntries('Euler.reorder', 'this', this, 3);
      this._toSequence(tmpAngles);
      quatFromEuler(tmpQuat, tmpAngles, this.#order);
      eulerFromQuat(tmpAngles, tmpQuat, next);
      this._fromSequence(tmpAngles, next);
    }
    this.onChange();
    return this;
  }

  /**
   * Set from the rotation in the upper 3x3 of a column-major 4x4 matrix (columns are
   * normalised, so scale is ignored), in `order`, which becomes this Euler's order
   * (as three.js). Notifies once.
   * @param {ArrayLike<number>} m 16 numbers, column-major
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} [order=this.order]
   * @returns {this}
   * @throws {Error} on an unknown order; {RangeError} on a non-finite entry or a zero column
   */
  fromRotationMatrix(m, order = this.#order) {
    // The current order was checked when it was set.
    const next = order === this.#order ? this.#order : checkOrder(order, 'Euler.fromRotationMatrix');
    // Column c of m is column c of the rotation R times its length: Rrc = m[4c + r] / lc.
    // A pure rotation's columns are unit to rounding, and then R is m's 3×3 itself.
    const s0 = columnSquare(m, 0);
    const s1 = columnSquare(m, 1);
    const s2 = columnSquare(m, 2);
    let k0 = 1;
    let k1 = 1;
    let k2 = 1;
    if (!(isUnitSquare(s0) && isUnitSquare(s1) && isUnitSquare(s2))) {
      if (!(isSafeSquare(s0) && isSafeSquare(s1) && isSafeSquare(s2))) return this._fromMatrixExact(m, next);
      k0 = 1 / Math.sqrt(s0);
      k1 = 1 / Math.sqrt(s1);
      k2 = 1 / Math.sqrt(s2);
    }
    // Each order's product of elementary rotations, multiplied out: the middle angle's
    // sine is one entry, the outer angles are atan2 of two entries each. For the lesson's
    // 'YXZ', R = Ry(y)·Rx(x)·Rz(z) (docs/lesson.md#yxz-matrix): R12 = -sin x,
    // R02 = sin y cos x, R22 = cos y cos x, R10 = cos x sin z, R11 = cos x cos z.
    // Away from the gimbal lock (|sin| < 0.99999, cos ≥ 0.0045) atan2 of the entries
    // loses at most ~1e-13 rad to their rounding. Each case reads only its five entries.
    switch (next) {
      case 'YXZ': {
        const r12 = m[9] * k2, r02 = m[8] * k2, r22 = m[10] * k2, r10 = m[1] * k0, r11 = m[5] * k1; // prettier-ignore
        if (isNearLock(r12)) break;
        return this._setPlain(Math.asin(-r12), Math.atan2(r02, r22), Math.atan2(r10, r11), next);
      }
      case 'XYZ': {
        const r02 = m[8] * k2, r12 = m[9] * k2, r22 = m[10] * k2, r00 = m[0] * k0, r01 = m[4] * k1; // prettier-ignore
        if (isNearLock(r02)) break;
        return this._setPlain(Math.atan2(-r12, r22), Math.asin(r02), Math.atan2(-r01, r00), next);
      }
      case 'XZY': {
        const r01 = m[4] * k1, r21 = m[6] * k1, r11 = m[5] * k1, r02 = m[8] * k2, r00 = m[0] * k0; // prettier-ignore
        if (isNearLock(r01)) break;
        return this._setPlain(Math.atan2(r21, r11), Math.atan2(r02, r00), Math.asin(-r01), next);
      }
      case 'YZX': {
        const r10 = m[1] * k0, r12 = m[9] * k2, r11 = m[5] * k1, r20 = m[2] * k0, r00 = m[0] * k0; // prettier-ignore
        if (isNearLock(r10)) break;
        return this._setPlain(Math.atan2(-r12, r11), Math.atan2(-r20, r00), Math.asin(r10), next);
      }
      case 'ZXY': {
        const r21 = m[6] * k1, r20 = m[2] * k0, r22 = m[10] * k2, r01 = m[4] * k1, r11 = m[5] * k1; // prettier-ignore
        if (isNearLock(r21)) break;
        return this._setPlain(Math.asin(r21), Math.atan2(-r20, r22), Math.atan2(-r01, r11), next);
      }
      default: {
        // 'ZYX'
        const r20 = m[2] * k0, r21 = m[6] * k1, r22 = m[10] * k2, r10 = m[1] * k0, r00 = m[0] * k0; // prettier-ignore
        if (isNearLock(r20)) break;
        return this._setPlain(Math.atan2(r21, r22), Math.asin(-r20), Math.atan2(r10, r00), next);
      }
    }
    return this._fromMatrixExact(m, next);
  }

  /**
   * {@link Euler#fromRotationMatrix} near the gimbal lock (docs/lesson.md#gimbal-lock), where
   * the first and third angles turn about nearly the same axis and the entries lose their
   * digits: the quaternion path of eulerFromMat4 stays exact up to the lock and sets the
   * third angle to 0 there. It also takes columns too long or too short to square, and
   * reports non-finite entries.
   * @private
   * @param {ArrayLike<number>} m
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} order
   * @returns {this}
   */
  _fromMatrixExact(m, order) {
    badMatrix(m);
    eulerFromMat4(tmpAngles, m, order);
    this._fromSequence(tmpAngles, order);
    this.onChange();
    return this;
  }

  /**
   * Set from a quaternion [x, y, z, w] (need not be unit) in `order`, which becomes this
   * Euler's order. Notifies unless `isInternal` is true (OGL's flag, used by the
   * quaternion → Euler sync so that it does not loop back).
   * @param {ArrayLike<number>} q
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} [order=this.order]
   * @param {boolean} [isInternal=false]
   * @returns {this}
   * @throws {Error} on an unknown order; {RangeError} on a non-finite or zero quaternion
   */
  fromQuaternion(q, order = this.#order, isInternal = false) {
    const next = checkOrder(order, 'Euler.fromQuaternion');
    checkEntries('Euler.fromQuaternion', 'q', q, 4);
    eulerFromQuat(tmpAngles, q, next);
    this._fromSequence(tmpAngles, next);
    if (!isInternal) this.onChange();
    return this;
  }

  /**
   * Exact equality of the three angles and the order.
   * @param {ArrayLike<number> & {order?: string}} e
   * @returns {boolean}
   */
  equals(e) {
    return this[0] === e[0] && this[1] === e[1] && this[2] === e[2] && this.#order === e.order;
  }

  /**
   * Read the angles x, y, z from `a` at offset `o` (the order is unchanged). Notifies once.
   * @param {ArrayLike<number>} a
   * @param {number} [o=0]
   * @returns {this}
   */
  fromArray(a, o = 0) {
    this[0] = a[o];
    this[1] = a[o + 1];
    this[2] = a[o + 2];
    this.onChange();
    return this;
  }

  /**
   * Write the angles x, y, z into `a` at offset `o`.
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

  /** @returns {Euler} a new Euler with the same angles and order, no-op onChange (allocates) */
  clone() {
    return new Euler(this[0], this[1], this[2], this.#order);
  }

  /**
   * Store angles x, y, z (-0 becomes 0), take `order`, notify.
   * @private
   * @param {number} x
   * @param {number} y
   * @param {number} z
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} order
   * @returns {this}
   */
  _setPlain(x, y, z, order) {
    this[0] = x + 0;
    this[1] = y + 0;
    this[2] = z + 0;
    this.#order = order;
    this.onChange();
    return this;
  }

  /**
   * Write this Euler's angles in the letter order of its sequence into `out`.
   * @private
   * @param {number[]} out
   */
  _toSequence(out) {
    const o = this.#order;
    // 'X' is char code 88: code - 88 is the axis index.
    out[0] = this[o.charCodeAt(0) - 88];
    out[1] = this[o.charCodeAt(1) - 88];
    out[2] = this[o.charCodeAt(2) - 88];
  }

  /**
   * Store angles given in the letter order of `order` by axis, and take `order`.
   * @private
   * @param {ArrayLike<number>} angles
   * @param {'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'} order
   */
  _fromSequence(angles, order) {
    this[order.charCodeAt(0) - 88] = angles[0];
    this[order.charCodeAt(1) - 88] = angles[1];
    this[order.charCodeAt(2) - 88] = angles[2];
    this.#order = order;
  }
}

/**
 * @param {number} sine the middle angle's sine, an entry of a rotation matrix
 * @returns {boolean} whether |sine| ≥ 0.99999, too close to the gimbal lock for
 *   {@link Euler#fromRotationMatrix} to read the angles from the entries
 */
function isNearLock(sine) {
  return !(Math.abs(sine) < LOCK);
}

/**
 * @param {ArrayLike<number>} m a column-major 4x4 matrix
 * @param {number} c 0, 1 or 2
 * @returns {number} the squared length of column c of the upper 3x3
 */
function columnSquare(m, c) {
  const x = m[4 * c];
  const y = m[4 * c + 1];
  const z = m[4 * c + 2];
  return x * x + y * y + z * z;
}

/**
 * @param {number} s a squared length
 * @returns {boolean} whether it is in [SQUARE_MIN, SQUARE_MAX] (false for NaN and ±Infinity)
 */
function isSafeSquare(s) {
  return s >= SQUARE_MIN && s <= SQUARE_MAX;
}

/**
 * @param {number} s a squared length
 * @returns {boolean} whether it is 1 to rounding (a unit column of a rotation matrix)
 */
function isUnitSquare(s) {
  return s > 1 - 1e-14 && s < 1 + 1e-14;
}

/**
 * Throws the error for the first non-finite entry of the upper 3x3 of `m`, if there is one
 * (out of line: only reached off the fast path of {@link Euler#fromRotationMatrix}).
 * @param {ArrayLike<number>} m
 */
function badMatrix(m) {
  for (let i = 0; i < 11; i++) {
    if ((i & 3) !== 3 && !Number.isFinite(m[i])) {
      throw new RangeError(
        `Euler.fromRotationMatrix: m[${i}] is ${describe(m[i])}; expected a finite number`,
      );
    }
  }
}
