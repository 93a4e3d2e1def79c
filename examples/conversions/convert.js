// The conversions playground's model: one orientation held four ways (Euler angles in any
// of the 24 conventions, quaternion, rotation matrix, axis-angle). Editing one group
// re-derives the other three from it through gyrogl's math module. Pure: no DOM, no WebGL.
import {
  Quat,
  Mat3,
  Mat4,
  quatFromEuler,
  eulerFromQuat,
  mat4FromEuler,
  eulerFromMat4,
  isGimbalLocked,
  parseSequence,
  EULER_SEQUENCES,
} from '../../src/index.js';

const DEG = Math.PI / 180;

/** Parameter names of each representation (the matrix entry mRC is row R, column C). */
export const GROUPS = Object.freeze({
  euler: Object.freeze(['alpha', 'beta', 'gamma']),
  quaternion: Object.freeze(['qx', 'qy', 'qz', 'qw']),
  axis: Object.freeze(['ux', 'uy', 'uz', 'angle']),
  matrix: Object.freeze(['m00', 'm01', 'm02', 'm10', 'm11', 'm12', 'm20', 'm21', 'm22']),
});

/** The four sources, in the order the page lists them. */
export const SOURCES = Object.freeze(['euler', 'quaternion', 'axis', 'matrix']);

/** Closer than this to orthonormal (max |RᵀR − I|) and det > 0, a matrix is used as typed. */
export const ROTATION_TOLERANCE = 1e-9;

/** How close (radians) the middle angle must be to its singular value to warn of gimbal lock. */
export const LOCK_TOLERANCE = 0.5 * DEG;

/**
 * @typedef {object} Note  a message for the student about the last edit
 * @property {'normalised' | 'fixed' | 'rejected'} kind
 * @property {{ en: string, zh: string }} text
 */

/**
 * @typedef {object} Derived
 * @property {Record<string, number>} values  every field of every group, consistent
 * @property {number[]} q  the orientation as a unit quaternion [x, y, z, w] with w ≥ 0
 * @property {Note | null} note
 * @property {boolean} rejected  the edit was refused; `values` is the previous orientation
 */

/**
 * Which group a partial edit touches: the explicit `source` if given, else the only group
 * whose fields appear, else (several groups at once, e.g. a shared link) the current source
 * if it is among them, else the first in {@link SOURCES} order. null when no group appears.
 * @param {Record<string, any>} partial
 * @param {string} current
 * @returns {string | null}
 */
export function sourceOf(partial, current) {
  const touched = SOURCES.filter((s) => GROUPS[s].some((k) => k in partial));
  if (partial.source && SOURCES.includes(partial.source)) return partial.source;
  if (touched.length === 0) return null;
  if (touched.length === 1) return touched[0];
  return touched.includes(current) ? current : touched[0];
}

/**
 * Unit quaternion of Euler angles in degrees (letter order of `seq`), with w ≥ 0.
 * @param {ArrayLike<number>} deg
 * @param {string} seq one of EULER_SEQUENCES
 * @returns {number[]}
 */
export function quatFromEulerDeg(deg, seq) {
  const q = quatFromEuler([0, 0, 0, 0], [deg[0] * DEG, deg[1] * DEG, deg[2] * DEG], seq);
  return canonical(q);
}

/**
 * Euler angles in degrees of a quaternion, in the canonical ranges of eulerFromQuat
 * (first and third in [-180, 180]; second in [-90, 90] Tait-Bryan or [0, 180] proper).
 * @param {ArrayLike<number>} q
 * @param {string} seq
 * @returns {number[]}
 */
export function eulerDegFromQuat(q, seq) {
  const e = eulerFromQuat([0, 0, 0], q, seq);
  return [e[0] / DEG, e[1] / DEG, e[2] / DEG];
}

/**
 * The 3x3 rotation matrix of a unit quaternion, row-major [m00, m01, m02, m10, ...].
 * @param {ArrayLike<number>} q
 * @returns {number[]}
 */
export function matrixFromQuat(q) {
  const m = new Mat3().fromQuaternion(q); // column-major
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/**
 * Axis-angle of a unit quaternion: unit axis and angle in degrees in [0, 180] (the sign of
 * q chosen so that w ≥ 0). With no rotation the axis is undefined; `fallbackAxis`
 * (normalised) is returned then, so that a slider does not jump.
 * @param {ArrayLike<number>} q
 * @param {ArrayLike<number>} [fallbackAxis=[0, 1, 0]]
 * @returns {{ axis: number[], angle: number }}
 */
export function axisAngleFromQuat(q, fallbackAxis = [0, 1, 0]) {
  const axis = [0, 0, 0];
  const angle = new Quat(q[0], q[1], q[2], q[3]).toAxisAngle(axis) / DEG;
  if (Math.hypot(q[0], q[1], q[2]) < 1e-15) {
    const l = Math.hypot(fallbackAxis[0], fallbackAxis[1], fallbackAxis[2]);
    return { axis: l > 0 ? [fallbackAxis[0] / l, fallbackAxis[1] / l, fallbackAxis[2] / l] : [0, 1, 0], angle: 0 };
  }
  return { axis, angle };
}

/**
 * What a 3x3 matrix is, as a candidate rotation.
 * @param {ArrayLike<number>} m row-major 9 numbers
 * @returns {{ kind: 'rotation' | 'fixable' | 'reflection' | 'singular', det: number, orthoError: number, nearest: number[] | null }}
 *   orthoError = max |(MᵀM − I)ij|; nearest = the closest rotation (polar decomposition) when
 *   det > 0, otherwise null
 */
export function checkRotation(m) {
  const det = det3(m);
  let orthoError = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let s = 0;
      for (let k = 0; k < 3; k++) s += m[3 * k + i] * m[3 * k + j];
      orthoError = Math.max(orthoError, Math.abs(s - (i === j ? 1 : 0)));
    }
  }
  const scale = Math.max(...Array.from(m, Math.abs));
  if (!(Math.abs(det) > 1e-9 * Math.max(1, scale ** 3))) return { kind: 'singular', det, orthoError, nearest: null };
  if (det < 0) return { kind: 'reflection', det, orthoError, nearest: null };
  if (orthoError <= ROTATION_TOLERANCE) return { kind: 'rotation', det, orthoError, nearest: Array.from(m) };
  return { kind: 'fixable', det, orthoError, nearest: nearestRotation(m) };
}

/**
 * The rotation closest to M in the Frobenius norm (the orthogonal factor of the polar
 * decomposition M = R·S), by Newton's iteration X ← (X + X⁻ᵀ)/2, which converges
 * quadratically for any non-singular M (N. J. Higham, "Computing the polar decomposition —
 * with applications", SIAM J. Sci. Stat. Comput. 7(4), 1986). det M must be > 0.
 * @param {ArrayLike<number>} m row-major 9 numbers
 * @returns {number[]} row-major
 */
export function nearestRotation(m) {
  let x = Array.from(m);
  for (let it = 0; it < 100; it++) {
    const d = det3(x);
    // X⁻ᵀ = cofactor(X) / det X
    const c = [
      x[4] * x[8] - x[5] * x[7],
      x[5] * x[6] - x[3] * x[8],
      x[3] * x[7] - x[4] * x[6],
      x[2] * x[7] - x[1] * x[8],
      x[0] * x[8] - x[2] * x[6],
      x[1] * x[6] - x[0] * x[7],
      x[1] * x[5] - x[2] * x[4],
      x[2] * x[3] - x[0] * x[5],
      x[0] * x[4] - x[1] * x[3],
    ];
    let change = 0;
    const next = x.map((v, i) => {
      const n = 0.5 * (v + c[i] / d);
      change = Math.max(change, Math.abs(n - v));
      return n;
    });
    x = next;
    if (change < 1e-15) break;
  }
  return x;
}

/** Unit quaternion (w ≥ 0) of a rotation matrix, row-major. */
function quatFromMatrix(m) {
  const q = new Quat().fromMatrix3([m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]);
  return canonical(Array.from(q));
}

/**
 * Re-derives every field from one edited group.
 * @param {string} source one of SOURCES
 * @param {Record<string, number>} values the edited group's fields (others are ignored)
 * @param {string} order the Euler convention, one of EULER_SEQUENCES
 * @param {Record<string, number>} current the current consistent values (kept on rejection)
 * @returns {Derived}
 */
export function derive(source, values, order, current) {
  parseSequence(order); // throws a clear RangeError on a bad convention
  let q = null;
  let note = null;
  const keep = {};
  if (source === 'euler') {
    const e = GROUPS.euler.map((k) => values[k]);
    q = quatFromEulerDeg(e, order);
    GROUPS.euler.forEach((k, i) => (keep[k] = e[i]));
  } else if (source === 'quaternion') {
    const raw = GROUPS.quaternion.map((k) => values[k]);
    const n = Math.hypot(...raw);
    note = lengthNote(
      n,
      {
        en: 'q = (0, 0, 0, 0) has no direction, so it is no rotation; kept the previous orientation.',
        zh: 'q = (0, 0, 0, 0) 没有方向，不表示任何旋转；保留了之前的朝向。',
      },
      (l) => ({
        en: `|q| = ${l}, not 1: the quaternion is divided by its length before use (the sliders keep what you set).`,
        zh: `|q| = ${l}，不等于 1：使用前先除以它的长度（滑块保留你设的值）。`,
      }),
    );
    if (hasDirection(n)) {
      q = canonical(raw.map((v) => v / n));
      GROUPS.quaternion.forEach((k, i) => (keep[k] = raw[i]));
    }
  } else if (source === 'axis') {
    const u = [values.ux, values.uy, values.uz];
    const n = Math.hypot(...u);
    note = lengthNote(
      n,
      {
        en: 'The axis (0, 0, 0) has no direction; kept the previous orientation.',
        zh: '轴 (0, 0, 0) 没有方向；保留了之前的朝向。',
      },
      (l) => ({
        en: `|axis| = ${l}: the axis is normalised before use, u = axis / |axis|.`,
        zh: `|轴| = ${l}：使用前先归一化，u = 轴 / |轴|。`,
      }),
    );
    if (hasDirection(n)) {
      q = canonical(Array.from(new Quat().fromAxisAngle(u, values.angle * DEG)));
      GROUPS.axis.forEach((k) => (keep[k] = values[k]));
    }
  } else if (source === 'matrix') {
    const m = GROUPS.matrix.map((k) => values[k]);
    const check = checkRotation(m);
    if (check.kind === 'singular' || check.kind === 'reflection') {
      note = rejectNote(
        check.kind === 'singular'
          ? {
              en: `Not a rotation: det = ${check.det.toFixed(4)}, the matrix squashes space flat. Kept the previous orientation.`,
              zh: `不是旋转矩阵：det = ${check.det.toFixed(4)}，它把空间压扁了。保留了之前的朝向。`,
            }
          : {
              en: `Not a rotation: det = ${check.det.toFixed(4)} < 0, the matrix is a mirror image (a reflection). Kept the previous orientation.`,
              zh: `不是旋转矩阵：det = ${check.det.toFixed(4)} < 0，它是镜像（反射）。保留了之前的朝向。`,
            },
      );
    } else {
      const r = /** @type {number[]} */ (check.nearest);
      q = quatFromMatrix(r);
      if (check.kind === 'fixable') {
        note = {
          kind: 'fixed',
          text: {
            en: `Not exactly a rotation (largest entry of RᵀR − I: ${check.orthoError.toExponential(2)}, det = ${check.det.toFixed(4)}); replaced by the nearest rotation (polar decomposition), shown in the grid.`,
            zh: `不完全是旋转矩阵（RᵀR − I 的最大元素：${check.orthoError.toExponential(2)}，det = ${check.det.toFixed(4)}）；已换成最接近的旋转矩阵（极分解），见表格。`,
          },
        };
      }
    }
  } else {
    throw new RangeError(`convert.js derive: source is ${JSON.stringify(source)}; expected one of ${SOURCES.join(', ')}`);
  }

  if (!q) return { values: { ...current }, q: currentQuat(current), note, rejected: true };
  const out = fill(q, order, current);
  Object.assign(out, keep);
  return { values: out, q, note, rejected: false };
}

/**
 * All fields from a unit quaternion (Euler angles in `order`, quaternion, axis-angle, matrix).
 * @param {ArrayLike<number>} q unit, w ≥ 0
 * @param {string} order
 * @param {Record<string, number>} [current] supplies the axis to keep when q is the identity
 * @returns {Record<string, number>}
 */
export function fill(q, order, current = {}) {
  const out = {};
  const e = eulerDegFromQuat(q, order);
  GROUPS.euler.forEach((k, i) => (out[k] = e[i]));
  GROUPS.quaternion.forEach((k, i) => (out[k] = q[i]));
  const prevAxis = current.ux !== undefined ? [current.ux, current.uy, current.uz] : undefined;
  const aa = axisAngleFromQuat(q, prevAxis);
  [out.ux, out.uy, out.uz] = aa.axis;
  out.angle = aa.angle;
  const m = matrixFromQuat(q);
  GROUPS.matrix.forEach((k, i) => (out[k] = m[i]));
  return out;
}

/**
 * The orientation held by consistent values, as a unit quaternion with w ≥ 0 (from the
 * quaternion fields, which are always either the source or derived).
 * @param {Record<string, number>} values
 * @returns {number[]}
 */
export function currentQuat(values) {
  const raw = GROUPS.quaternion.map((k) => values[k]);
  const n = Math.hypot(...raw);
  return n > 1e-9 ? canonical(raw.map((v) => v / n)) : [0, 0, 0, 1];
}

/**
 * Round trips in one convention, each error measured on the rotation itself:
 * - quatError: angle (degrees) between q and quatFromEuler(eulerFromQuat(q))
 * - matrixError: largest entry of |R − mat4FromEuler(eulerFromMat4(R))|
 * - eulerBack: the Euler angles (degrees) that come back from the displayed ones via the
 *   quaternion, and whether they are the same numbers (they differ at gimbal lock, or when
 *   the displayed ones are outside the canonical ranges, yet the rotation is the same)
 * @param {ArrayLike<number>} q unit
 * @param {ArrayLike<number>} eulerDeg the Euler angles shown (letter order of `seq`)
 * @param {string} seq
 */
export function roundTrip(q, eulerDeg, seq) {
  const e = eulerFromQuat([0, 0, 0], q, seq);
  const back = quatFromEuler([0, 0, 0, 0], e, seq);
  const quatError = rotationAngleDeg(q, back);
  const m4 = new Mat4().fromQuaternion(q);
  const e2 = eulerFromMat4([0, 0, 0], m4, seq);
  const m4b = mat4FromEuler(new Array(16).fill(0), e2, seq);
  let matrixError = 0;
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) matrixError = Math.max(matrixError, Math.abs(m4[4 * c + r] - m4b[4 * c + r]));
  const qe = quatFromEuler([0, 0, 0, 0], [eulerDeg[0] * DEG, eulerDeg[1] * DEG, eulerDeg[2] * DEG], seq);
  const eulerBack = eulerDegFromQuat(qe, seq);
  const same = eulerBack.every((v, i) => Math.abs(wrap180(v - eulerDeg[i])) < 1e-6);
  return { quatError, matrixError, eulerBack, same };
}

/**
 * The same orientation in all 24 conventions.
 * @param {ArrayLike<number>} q unit
 * @returns {Array<{ seq: string, angles: number[], intrinsic: boolean, proper: boolean, locked: boolean }>}
 */
export function allConventions(q) {
  return EULER_SEQUENCES.map((seq) => {
    const p = parseSequence(seq);
    const angles = eulerDegFromQuat(q, seq);
    const locked = isGimbalLocked(angles.map((a) => a * DEG), seq, LOCK_TOLERANCE);
    return { seq, angles, intrinsic: p.intrinsic, proper: p.proper, locked };
  });
}

/** Whether a typed quaternion or axis of length `n` has a direction (is not about zero). */
const hasDirection = (n) => n > 1e-9;

/**
 * The note on a typed quaternion's or axis's length `n`: a rejection (`zero`) when it has no
 * direction, `normalised(|v| to 4 digits)` when it is not 1 and so is divided by it, else null.
 * @param {number} n
 * @param {{ en: string, zh: string }} zero
 * @param {(length: string) => { en: string, zh: string }} normalised
 */
function lengthNote(n, zero, normalised) {
  if (!hasDirection(n)) return rejectNote(zero);
  return Math.abs(n - 1) > 1e-9 ? { kind: 'normalised', text: normalised(n.toFixed(4)) } : null;
}

/**
 * Rotation angle (degrees, in [0, 180]) between two unit quaternions, q and −q equal:
 * 4·atan2(|a − b|, |a + b|) with b's sign chosen towards a (accurate near 0).
 */
export function rotationAngleDeg(a, b) {
  const s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  let d = 0;
  let p = 0;
  for (let i = 0; i < 4; i++) {
    d += (a[i] - s * b[i]) ** 2;
    p += (a[i] + s * b[i]) ** 2;
  }
  return (4 * Math.atan2(Math.sqrt(d), Math.sqrt(p))) / DEG;
}

function canonical(q) {
  const s = q[3] < 0 ? -1 : 1;
  // + 0 turns -0 into 0, so that readouts and URLs do not show "-0".
  return [s * q[0] + 0, s * q[1] + 0, s * q[2] + 0, s * q[3] + 0];
}

function det3(m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

function wrap180(a) {
  return a - 360 * Math.round(a / 360);
}

function rejectNote(text) {
  return { kind: 'rejected', text };
}
