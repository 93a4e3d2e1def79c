// The Hamilton product (docs/lesson.md#quaternions), shared by Quat#multiply, Quat#rotateX/Y/Z,
// the integration step, the keyframe paths and the Euler sequences of conventions.js
// (internal: not exported from gyrogl/math). Quaternions are [x, y, z, w]; applied to a
// vector, a · b rotates by b first, then by a.

/** next axis in cyclic order x → y → z → x */
const NEXT = [1, 2, 0];

/**
 * out = a · b: (v1, w1)(v2, w2) = (w1 v2 + w2 v1 + v1 × v2, w1 w2 − v1 · v2). Both are read
 * before out is written, so out may be a or b. No notification.
 * @template {{ [index: number]: number }} T
 * @param {T} out
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @param {number} [o=0] where a starts in its array (a packed list of keys)
 * @returns {T} out
 */
export function multiplyQuat(out, a, b, o = 0) {
  const ax = a[o];
  const ay = a[o + 1];
  const az = a[o + 2];
  const aw = a[o + 3];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const bw = b[3];
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by + ay * bw + az * bx - ax * bz;
  out[2] = aw * bz + az * bw + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/**
 * q = q · (sin(t/2)·e_k, cos(t/2)): q followed, in its own frame, by the turn of t radians
 * about axis k (0 = x, 1 = y, 2 = z). With k1, k2 the next axes in cyclic order,
 * v × e_k has v[k2] at k1 and −v[k1] at k2. No notification.
 * @param {{ [index: number]: number }} q
 * @param {number} k
 * @param {number} t radians
 */
export function rotateAboutAxis(q, k, t) {
  const c = Math.cos(t / 2);
  const s = Math.sin(t / 2);
  const k1 = NEXT[k];
  const k2 = NEXT[k1];
  const vk = q[k];
  const v1 = q[k1];
  const v2 = q[k2];
  const w = q[3];
  q[k] = c * vk + s * w;
  q[k1] = c * v1 + s * v2;
  q[k2] = c * v2 - s * v1;
  q[3] = c * w - s * vk;
}
