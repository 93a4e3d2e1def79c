// Small plain-array formulas for the exercises: the references (through the library, as a
// user would call it) and the building blocks of the known mistakes (written out, because a
// mistake is a formula the library does not have). Matrices are arrays of three rows,
// quaternions [x, y, z, w], angles in radians (docs/lesson.md#elementary-rotations).
import { Quat, Mat3, Mat4, Vec3, Euler } from '../../src/math/index.js';

/** @typedef {number[][]} Rows a 3×3 matrix as three rows */

const UNIT = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
export const DEG = Math.PI / 180;

/**
 * The rows of the rotation of quaternion q (the library's Mat3, column-major, read by rows).
 * @param {ArrayLike<number>} q
 * @returns {Rows}
 */
export function rowsOfQuat(q) {
  const m = new Mat3().fromQuaternion(q);
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c * 3 + r]));
}

/** The rotation by `angle` radians about the unit axis 'x', 'y' or 'z', by the library. */
export function referenceRotation(axis, angle) {
  return rowsOfQuat(new Quat().fromAxisAngle(UNIT[axis], angle));
}

/** R = Ry(α)·Rx(β)·Rz(γ) by the library (an Euler 'YXZ' takes its angles by axis: x = β, y = α, z = γ). */
export function referenceYXZ(alpha, beta, gamma) {
  return rowsOfQuat(new Quat().fromEuler([beta, alpha, gamma]));
}

/** The quaternion qy(α)·qx(β)·qz(γ) by the library, [x, y, z, w]. */
export function referenceQuatYXZ(alpha, beta, gamma) {
  return [...new Quat().fromEuler([beta, alpha, gamma])];
}

/** The quaternion of `radians` about `axis` (any non-zero length), by the library. */
export function referenceAxisAngle(axis, radians) {
  return [...new Quat().fromAxisAngle(axis, radians)];
}

/** The Hamilton product a·b, by the library. */
export function referenceProduct(a, b) {
  return [...new Quat().multiply(a, b)];
}

/** The Hamilton product that the mistakes multiply with: the library's, as the reference's. */
export const qmul = referenceProduct;

/** v turned by the unit quaternion q, by the library. */
export function referenceRotate(q, v) {
  return [...new Vec3(v[0], v[1], v[2]).applyQuaternion(q)];
}

/** [α, β, γ] of R = Ry(α)·Rx(β)·Rz(γ) read back from the rows m, by the library. */
export function referenceAnglesYXZ(m) {
  const m4 = new Mat4().set(m[0][0], m[1][0], m[2][0], 0, m[0][1], m[1][1], m[2][1], 0, m[0][2], m[1][2], m[2][2], 0, 0, 0, 0, 1);
  const e = new Euler().fromRotationMatrix(m4, 'YXZ');
  return [e.y, e.x, e.z];
}

/** The slerp from a to b at t along the shorter arc, by the library. */
export function referenceSlerp(a, b, t) {
  return [...new Quat(a[0], a[1], a[2], a[3]).slerp(b, t)];
}

// ---- written-out building blocks (for the mistakes and the cases) ----

/** The elementary rotation as the lesson writes it: Rx, Ry or Rz with c = cos, s = sin. */
export function elementary(axis, angle) {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}

/** @param {Rows} a @param {Rows} b @returns {Rows} a·b */
export function mul3(a, b) {
  return a.map((row) => [0, 1, 2].map((c) => row[0] * b[0][c] + row[1] * b[1][c] + row[2] * b[2][c]));
}

/** @param {Rows} m @returns {Rows} */
export function transpose(m) {
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c][r]));
}

/** The quaternion of `angle` radians about a unit axis, written out. */
export function quatAxis(u, angle) {
  const s = Math.sin(angle / 2);
  return [u[0] * s, u[1] * s, u[2] * s, Math.cos(angle / 2)];
}

export const qx = (a) => quatAxis(UNIT.x, a);
export const qy = (a) => quatAxis(UNIT.y, a);
export const qz = (a) => quatAxis(UNIT.z, a);

/** @param {number[]} q */
export const conjugate = (q) => [-q[0], -q[1], -q[2], q[3]];

/** @param {number[]} q */
export function normalize(q) {
  const l = Math.hypot(...q);
  return q.map((c) => c / l);
}

/** The slerp formula without the flip to the shorter arc (the long way when a·b < 0). */
export function slerpNoFlip(a, b, t) {
  const cos = Math.min(1, Math.max(-1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]));
  const theta = Math.acos(cos);
  const s = Math.sin(theta);
  if (s < 1e-9) return normalize(a.map((c, i) => c + t * (b[i] - c)));
  const wa = Math.sin((1 - t) * theta) / s;
  const wb = Math.sin(t * theta) / s;
  return a.map((c, i) => wa * c + wb * b[i]);
}

/** b turned to the hemisphere of a (q and −q are one rotation). */
export function sameHemisphere(a, b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? b.map((c) => -c) : b;
}
