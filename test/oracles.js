// Independent oracles for gyrogl's tests: the lesson's closed forms, written out once.
//
// Plain ESM with no imports at all (no vitest, nothing from src/), so the Node-side unit tests
// (test/unit) and the browser tests (test/browser) share them, and so a bug in src/ can never
// leak into the answer a test compares against.
//
// Conventions: radians; column vectors, right-handed axes; 3x3 rotations are "rows", nested
// arrays read as printed (R[row][col]); quaternions are [x, y, z, w]. gyrogl's own matrices
// are flat column-major arrays: rowsOf() and columnMajor() convert.
//
//   import { Rx, mul, eulerMatrix, quatMatrix, rowsOf } from '../oracles.js';
//   expect(maxDiff(rowsOf(new Mat4().fromQuaternion(q)), quatMatrix(q))).toBeLessThan(1e-15);
//   expect(maxDiff(eulerMatrix([a, b, g], 'YXZ'), mul(Ry(a), Rx(b), Rz(g)))).toBe(0);

// ---- elementary rotations, docs/lesson.md#elementary-rotations ----

/** Rotation by t about x, rows. @param {number} t */
export const Rx = (t) => [
  [1, 0, 0],
  [0, Math.cos(t), -Math.sin(t)],
  [0, Math.sin(t), Math.cos(t)],
];
/** Rotation by t about y, rows. @param {number} t */
export const Ry = (t) => [
  [Math.cos(t), 0, Math.sin(t)],
  [0, 1, 0],
  [-Math.sin(t), 0, Math.cos(t)],
];
/** Rotation by t about z, rows. @param {number} t */
export const Rz = (t) => [
  [Math.cos(t), -Math.sin(t), 0],
  [Math.sin(t), Math.cos(t), 0],
  [0, 0, 1],
];
/** The elementary rotations by axis letter, either case: ELEMENTARY.y(t) = ELEMENTARY.Y(t) = Ry(t). */
export const ELEMENTARY = { x: Rx, y: Ry, z: Rz, X: Rx, Y: Ry, Z: Rz };
/** The unit axes by letter, either case. */
export const AXIS = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1], X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

// ---- matrices as rows ----

/**
 * Product A·B·C·... of square matrices given as rows (3x3, 4x4, any n), left to right.
 * @param {...number[][]} ms
 * @returns {number[][]}
 */
export function mul(...ms) {
  return ms.reduce((A, B) => A.map((row) => B[0].map((_, c) => row.reduce((s, v, k) => s + v * B[k][c], 0))));
}
/** @param {number[][]} A @returns {number[][]} Aᵀ */
export const transpose = (A) => A[0].map((_, c) => A.map((row) => row[c]));
/** A·v for a matrix given as rows. @param {number[][]} A @param {number[]} v */
export const apply = (A, v) => A.map((row) => row.reduce((s, x, k) => s + x * v[k], 0));
/** Largest |A[r][c] - B[r][c]| of two matrices given as rows. */
export const maxDiff = (A, B) => Math.max(...A.flatMap((row, r) => row.map((v, c) => Math.abs(v - B[r][c]))));

/**
 * The upper-left 3x3 of a flat column-major n x n matrix (n = 4 by default, 3 for a Mat3), as rows.
 * @param {ArrayLike<number>} m
 * @param {number} [n=4]
 */
export const rowsOf = (m, n = 4) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c * n + r]));
/** The flat column-major array of a square matrix given as rows (what gyrogl stores). @param {number[][]} A */
export const columnMajor = (A) => A[0].flatMap((_, c) => A.map((row) => row[c]));
/**
 * The 4x4 rows of the affine map x -> R·diag(s)·x + t, for a 3x3 R given as rows.
 * @param {number[][]} R
 * @param {number[]} [t=[0, 0, 0]]
 * @param {number[]} [s=[1, 1, 1]]
 */
export const affineRows = (R, t = [0, 0, 0], s = [1, 1, 1]) => [
  [R[0][0] * s[0], R[0][1] * s[1], R[0][2] * s[2], t[0]],
  [R[1][0] * s[0], R[1][1] * s[1], R[1][2] * s[2], t[1]],
  [R[2][0] * s[0], R[2][1] * s[1], R[2][2] * s[2], t[2]],
  [0, 0, 0, 1],
];

// ---- flat column-major 4x4 (gyrogl's, gl-matrix's and OGL's layout) ----

/**
 * a·b for flat column-major 4x4 matrices, as the sum over k of a[r][k]·b[k][c].
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {number[]}
 */
export function mul4(a, b) {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) for (let k = 0; k < 4; k++) out[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return out;
}
/** M·[x, y, z, 1] for a flat column-major 4x4, all four components. */
export const mat4Point = (m, v) =>
  [0, 1, 2, 3].map((r) => m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r]);

// ---- quaternions, docs/lesson.md#quaternions ----

/**
 * Hamilton product a·b·c·... of [x, y, z, w] quaternions, left to right.
 * @param {...number[]} qs
 * @returns {number[]}
 */
export function hamilton(...qs) {
  return qs.reduce(([ax, ay, az, aw], [bx, by, bz, bw]) => [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ]);
}
/** q / |q| (any length of vector). @param {number[]} q */
export const normalized = (q) => {
  const l = Math.hypot(...q);
  return q.map((v) => v / l);
};
/**
 * The rotation angle of p⁻¹q in degrees, 2·atan2(|vec|, |w|) of conj(p)·q: stable for tiny
 * angles, free of the quaternions' lengths and signs.
 * @param {number[]} p
 * @param {number[]} q
 */
export function rotDistDeg(p, q) {
  const w = p[3] * q[3] + p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  const x = p[3] * q[0] - q[3] * p[0] - (p[1] * q[2] - p[2] * q[1]);
  const y = p[3] * q[1] - q[3] * p[1] - (p[2] * q[0] - p[0] * q[2]);
  const z = p[3] * q[2] - q[3] * p[2] - (p[0] * q[1] - p[1] * q[0]);
  return (2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w)) * 180) / Math.PI;
}
/**
 * docs/lesson.md#axis-angle: q = (u sin(t/2), cos(t/2)). The axis is a unit vector, or an axis
 * letter ('x', 'Y', ...), or an index 0 | 1 | 2.
 * @param {number[] | string | number} axis
 * @param {number} t radians
 */
export function axisAngleQuat(axis, t) {
  const u = typeof axis === 'string' ? AXIS[axis] : typeof axis === 'number' ? AXIS['xyz'[axis]] : axis;
  const s = Math.sin(t / 2);
  return [u[0] * s, u[1] * s, u[2] * s, Math.cos(t / 2)];
}
/**
 * docs/lesson.md#quaternion-matrix: the rotation matrix of a unit quaternion, rows.
 * @param {number[]} q [x, y, z, w], |q| = 1
 */
export function quatMatrix([x, y, z, w]) {
  return [
    [1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w],
    [2 * x * y + 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w],
    [2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w, 1 - 2 * x * x - 2 * y * y],
  ];
}
/**
 * Rodrigues' formula, R = I + sin t K + (1 - cos t) K² with K the cross-product matrix of
 * u / |u|: a rotation matrix computed without quaternions, rows.
 * @param {number[]} axis any non-zero vector
 * @param {number} t radians
 */
export function rodrigues(axis, t) {
  const [x, y, z] = normalized(axis);
  const K = [
    [0, -z, y],
    [z, 0, -x],
    [-y, x, 0],
  ];
  const K2 = mul(K, K);
  return [0, 1, 2].map((r) =>
    [0, 1, 2].map((c) => (r === c ? 1 : 0) + Math.sin(t) * K[r][c] + (1 - Math.cos(t)) * K2[r][c]),
  );
}

// ---- Euler angles, docs/lesson.md#euler-conventions ----

/** The 24 sequences: 12 intrinsic (uppercase), then the same 12 extrinsic (lowercase). */
const TWELVE = ['XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX', 'YXZ', 'ZXZ', 'XYX', 'YZY', 'ZYZ', 'XZX', 'YXY'];
export const EULER_SEQUENCES = [...TWELVE, ...TWELVE.map((s) => s.toLowerCase())];
/** @param {string} seq @returns {boolean} uppercase: rotations about the moving (body) axes */
export const isIntrinsic = (seq) => seq === seq.toUpperCase();

/**
 * The rotation of Euler angles as the product of elementary rotations, scipy's rule: angle i
 * turns about letter i; intrinsic 'ABC' is R_A(a1)·R_B(a2)·R_C(a3), extrinsic 'abc' is
 * R_c(a3)·R_b(a2)·R_a(a1). Rows.
 * @param {number[]} angles radians, in the order of the letters
 * @param {string} seq one of EULER_SEQUENCES
 */
export function eulerMatrix(angles, seq) {
  const R = [0, 1, 2].map((i) => ELEMENTARY[seq[i]](angles[i]));
  return isIntrinsic(seq) ? mul(R[0], R[1], R[2]) : mul(R[2], R[1], R[0]);
}
/** The same rotation as eulerMatrix, as the product of axis quaternions (same order). */
export function eulerQuat(angles, seq) {
  const q = [0, 1, 2].map((i) => axisAngleQuat(seq[i], angles[i]));
  return isIntrinsic(seq) ? hamilton(q[0], q[1], q[2]) : hamilton(q[2], q[1], q[0]);
}

/**
 * docs/lesson.md#yxz-matrix: R = Ry(a)·Rx(b)·Rz(g) written out entry by entry as the lesson
 * prints it (c1 = cos a, s2 = sin b, ...). Rows.
 */
export function yxzMatrix(a, b, g) {
  const [c1, s1, c2, s2, c3, s3] = [
    Math.cos(a),
    Math.sin(a),
    Math.cos(b),
    Math.sin(b),
    Math.cos(g),
    Math.sin(g),
  ];
  return [
    [c1 * c3 + s1 * s2 * s3, c3 * s1 * s2 - c1 * s3, c2 * s1],
    [c2 * s3, c2 * c3, -s2],
    [c1 * s2 * s3 - s1 * c3, s1 * s3 + c1 * c3 * s2, c1 * c2],
  ];
}
/** The lesson's YXZ matrix as printed, one string per entry (for symbolic comparisons). */
export const YXZ_TEXT = [
  ['c1c3 + s1s2s3', 'c3s1s2 - c1s3', 'c2s1'],
  ['c2s3', 'c2c3', '-s2'],
  ['c1s2s3 - s1c3', 's1s3 + c1c3s2', 'c1c2'],
];
