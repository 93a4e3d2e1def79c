import { quatFromEuler, eulerFromQuat, eulerFromMat4 } from './conventions.js';
import { checkEntries, checkUpper3x3 } from './rotationInput.js';
import { badOrder } from './eulerQuat.js';
import { taitBryanFromMat4 } from './eulerMatrix.js';

/** The six Tait-Bryan orders OGL and three.js support, all intrinsic. */
const ORDERS = Object.freeze(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);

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
  const error = badOrder(where, 'order', order);
  error.message +=
    " (intrinsic Tait-Bryan orders as in OGL and three.js; 'YXZ' means R = Ry·Rx·Rz). " +
    'For other conventions use quatFromEuler/eulerFromQuat from gyrogl/math.';
  throw error;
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
   * @throws {RangeError} if `order` is not one of the six (TypeError if not a string); the
   *   message lists them
   */
  constructor(x = 0, y = x, z = x, order = 'YXZ') {
    super(x, y, z);
    this.#order = checkOrder(order, 'Euler.constructor');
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
   * (throws a RangeError listing the valid orders) and notifies.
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
  /** @param {number} v */
  set x(v) {
    this[0] = v;
    this.onChange();
  }

  /** Angle about Y in radians; setting notifies. @type {number} */
  get y() {
    return this[1];
  }
  /** @param {number} v */
  set y(v) {
    this[1] = v;
    this.onChange();
  }

  /** Angle about Z in radians; setting notifies. @type {number} */
  get z() {
    return this[2];
  }
  /** @param {number} v */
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
   * @throws {RangeError} on an unknown order (TypeError if not a string); {RangeError} if an angle is not finite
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
   * @throws {RangeError} on an unknown order (TypeError if not a string); {RangeError} on a non-finite entry or a zero column
   */
  fromRotationMatrix(m, order = this.#order) {
    // The current order was checked when it was set.
    const next = order === this.#order ? this.#order : checkOrder(order, 'Euler.fromRotationMatrix');
    // The closed form of the order (eulerMatrix.js), or near the lock the exact path.
    if (!taitBryanFromMat4(this, m, next)) return this._fromMatrixExact(m, next);
    this.#order = next;
    this.onChange();
    return this;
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
    checkUpper3x3('Euler.fromRotationMatrix', 'm', m);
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
   * @throws {RangeError} on an unknown order (TypeError if not a string); {RangeError} on a non-finite or zero quaternion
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
