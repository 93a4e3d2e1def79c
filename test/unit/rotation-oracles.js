// Independent closed forms for the rotation-toolkit tests (test/unit/rotation-*.test.js):
// written out here from the formulas, never calling the code under test. A shared
// test/oracles.js may absorb these later.
import fc from 'fast-check';
import { quatMatrix as lessonQuatMatrix, hamilton, axisAngleQuat } from '../oracles.js';
// matchers.js also registers toEqualRotation and toBeCloseToArray for the rotation tests.
import { quatDistance } from './helpers/matchers.js';

export { lessonQuatMatrix, hamilton, axisAngleQuat };
/** Seeded generator (mulberry32) for deterministic sampling in the tests (test/rng.js). */
export { rng } from '../rng.js';

/** v / |v| (plain Math.hypot). */
export const unit = (v) => {
  const l = Math.hypot(...v);
  return v.map((c) => c / l);
};
export const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross3 = (a, b) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const sub3 = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const dist3 = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** Row-major 3x3 times a vector. */
export const apply = (M, v) => M.map((r) => r[0] * v[0] + r[1] * v[1] + r[2] * v[2]);

/** The rotation matrix (rows) of any non-zero quaternion, normalised first. */
export const matrixOf = (q) => lessonQuatMatrix(unit([...q].slice(0, 4)));

/** Rotate v by the quaternion q, through its matrix (docs/lesson.md#quaternion-matrix closed form). */
export const rotate = (q, v) => apply(matrixOf(q), v);

/** Rodrigues: R = I + sin θ K + (1 − cos θ) K², K the cross-product matrix of the unit axis u. */
export function rodrigues(u, theta) {
  const K = [
    [0, -u[2], u[1]],
    [u[2], 0, -u[0]],
    [-u[1], u[0], 0],
  ];
  const K2 = K.map((row) => [0, 1, 2].map((j) => row[0] * K[0][j] + row[1] * K[1][j] + row[2] * K[2][j]));
  const s = Math.sin(theta);
  const c = 1 - Math.cos(theta);
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => (i === j ? 1 : 0) + s * K[i][j] + c * K2[i][j]));
}

/** Largest entry-wise difference of two 3x3 row matrices. */
export const matDiff = (A, B) =>
  Math.max(...[0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => Math.abs(A[i][j] - B[i][j]))));

/** Distance between quaternions as rotations (q ~ −q), after normalising both. */
export const rotDist = (a, b) => quatDistance(unit([...a].slice(0, 4)), unit([...b].slice(0, 4)));

/** Rotation angle of the unit quaternion r: 2·atan2(|v|, |w|). */
export const angleOf = (r) => 2 * Math.atan2(Math.hypot(r[0], r[1], r[2]), Math.abs(r[3]));

/** conj(a)·b, the rotation from a to b in a's frame. */
export const relative = (a, b) => hamilton([-a[0], -a[1], -a[2], a[3]], b);

// ---- fast-check arbitraries ----
const num = (r) => fc.double({ min: -r, max: r, noNaN: true, noDefaultInfinity: true });
/** A 3-vector with length in roughly [1e-3, 10]. */
export const vecArb = () => fc.tuple(num(10), num(10), num(10)).filter((v) => Math.hypot(...v) > 1e-3);
/** A unit axis. */
export const axisArb = () => vecArb().map(unit);
/** A unit quaternion. */
export const quatArb = () =>
  fc
    .tuple(num(1), num(1), num(1), num(1))
    .filter((q) => Math.hypot(...q) > 1e-3)
    .map(unit);
/** Any finite double, extremes included (±1e300, subnormals, -0). */
export const anyFinite = () => fc.double({ noNaN: true, noDefaultInfinity: true });
