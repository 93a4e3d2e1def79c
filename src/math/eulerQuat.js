// Euler angles → quaternion for the six intrinsic Tait-Bryan orders of OGL and three.js, as
// closed forms (docs/lesson.md#conversions). Quat#fromEuler, the Transform's rotation sync and
// the 24-sequence quatFromEuler of conventions.js all come here for these six orders
// (internal: not exported from gyrogl/math).
import { describe } from './describe.js';

/** The six orders, as the error message lists them. */
const ORDERS = "'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'";

/**
 * The sines and cosines of the halves of three Euler angles x, y, z (by axis, radians):
 * sx = sin(x/2), cx = cos(x/2), and so on.
 * @typedef {{ sx: number, cx: number, sy: number, cy: number, sz: number, cz: number }} HalfAngles
 */

/**
 * The half-angle record of the angles x, y, z.
 * @param {HalfAngles} h receives the sines and cosines
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {HalfAngles} h
 */
export function halfAnglesOf(h, x, y, z) {
  h.sx = Math.sin(x / 2);
  h.cx = Math.cos(x / 2);
  h.sy = Math.sin(y / 2);
  h.cy = Math.cos(y / 2);
  h.sz = Math.sin(z / 2);
  h.cz = Math.cos(z / 2);
  return h;
}

/**
 * out = the rotation of Euler angles (x, y, z by axis) in the intrinsic order `order`, from
 * the sines and cosines of their halves: sx = sin(x/2), cx = cos(x/2), and so on.
 *
 * Order 'YXZ' is the lesson's R = Ry(α)·Rx(β)·Rz(γ), so q = qy(α)·qx(β)·qz(γ), with the
 * elementary quaternions q_a(t) = (sin(t/2)·e_a, cos(t/2)). In the lesson's half-angle names
 * (s_α = sin(α/2), …) and the code's, α = y, β = x, γ = z:
 *
 *   x = c_α s_β c_γ + s_α c_β s_γ  =  cy·sx·cz + sy·cx·sz
 *   y = s_α c_β c_γ − c_α s_β s_γ  =  sy·cx·cz − cy·sx·sz
 *   z = c_α c_β s_γ − s_α s_β c_γ  =  cy·cx·sz − sy·sx·cz
 *   w = c_α c_β c_γ + s_α s_β s_γ  =  cy·cx·cz + sy·sx·sz
 *
 * Every order has the same eight triple products; only the signs of the cross terms change:
 * + where the two axes come in cyclic order in the product (e_i × e_j = +e_k for cyclic
 * i, j, k), − otherwise.
 * @param {{ [index: number]: number }} out receives [x, y, z, w] (no notification)
 * @param {string} order one of 'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'
 * @param {HalfAngles} h the sines and cosines of the half angles
 * @throws {RangeError} if the order is not one of the six (TypeError if not a string)
 */
export function quatFromHalfAngles(out, order, h) {
  const { sx, cx, sy, cy, sz, cz } = h;
  const sxCyCz = sx * cy * cz;
  const cxSySz = cx * sy * sz;
  const cxSyCz = cx * sy * cz;
  const sxCySz = sx * cy * sz;
  const cxCySz = cx * cy * sz;
  const sxSyCz = sx * sy * cz;
  const cxCyCz = cx * cy * cz;
  const sxSySz = sx * sy * sz;
  switch (order) {
    case 'YXZ': // qy·qx·qz, the lesson's
      return setQuat(out, sxCyCz + cxSySz, cxSyCz - sxCySz, cxCySz - sxSyCz, cxCyCz + sxSySz);
    case 'XYZ': // qx·qy·qz
      return setQuat(out, sxCyCz + cxSySz, cxSyCz - sxCySz, cxCySz + sxSyCz, cxCyCz - sxSySz);
    case 'XZY': // qx·qz·qy
      return setQuat(out, sxCyCz - cxSySz, cxSyCz - sxCySz, cxCySz + sxSyCz, cxCyCz + sxSySz);
    case 'YZX': // qy·qz·qx
      return setQuat(out, sxCyCz + cxSySz, cxSyCz + sxCySz, cxCySz - sxSyCz, cxCyCz - sxSySz);
    case 'ZXY': // qz·qx·qy
      return setQuat(out, sxCyCz - cxSySz, cxSyCz + sxCySz, cxCySz + sxSyCz, cxCyCz - sxSySz);
    case 'ZYX': // qz·qy·qx
      return setQuat(out, sxCyCz - cxSySz, cxSyCz + sxCySz, cxCySz - sxSyCz, cxCyCz + sxSySz);
    default:
      throw badOrder('Quat.fromEuler', 'euler.order', order);
  }
}

/**
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 */
function setQuat(out, x, y, z, w) {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
}

/**
 * @param {string} fn the public function, e.g. 'Euler.set'
 * @param {string} arg the argument as the message names it, e.g. 'order'
 * @param {unknown} order
 * @returns {Error} a TypeError for an order that is not a string, else a RangeError
 */
export function badOrder(fn, arg, order) {
  const message = `${fn}: ${arg} is ${describe(order)}; expected one of ${ORDERS}`;
  return typeof order === 'string' ? new RangeError(message) : new TypeError(message);
}

/**
 * Throws the error for the first non-finite angle of an Euler-like `euler` (by axis).
 * @param {ArrayLike<number>} euler
 * @param {string} [fn='Quat.fromEuler']
 */
export function badEulerAngle(euler, fn = 'Quat.fromEuler') {
  for (let i = 0; i < 3; i++) {
    if (!Number.isFinite(euler[i])) {
      throw new RangeError(
        `${fn}: euler.${'xyz'[i]} (euler[${i}]) is ${describe(euler[i])}; expected a finite number of radians`,
      );
    }
  }
}
