// The eigenvector of the largest eigenvalue of a symmetric 4x4 matrix, by the cyclic Jacobi
// method (internal: quatMean and alignVectors share it; not exported from gyrogl/math).
//
// Jacobi's method (docs/rotations.md#mean) repeats plane rotations J(p, q, φ) chosen so that
// Aᵀ ← JᵀAJ has a zero at (p, q); each one lowers the sum of squares of the off-diagonal
// entries by 2·a_pq², so the matrix converges to the diagonal of its eigenvalues, and the
// product of the rotations holds the eigenvectors in its columns. It needs no pivoting,
// keeps the matrix symmetric by construction and finds small eigenvalues to full relative
// accuracy; for a 4x4 a handful of sweeps of the six pairs reaches rounding level.

const MAX_SWEEPS = 50;
// Scratch: the matrix being diagonalised and the accumulated rotations (row-major 4x4).
const A = /* @__PURE__ */ new Float64Array(16);
const V = /* @__PURE__ */ new Float64Array(16);

/**
 * Writes into out[0..3] a unit eigenvector of the symmetric matrix m (16 numbers, row-major)
 * for its largest eigenvalue, and returns that eigenvalue. Allocates nothing.
 * @param {{ [index: number]: number }} out receives 4 numbers
 * @param {ArrayLike<number>} m symmetric 4x4, row-major, finite
 * @returns {number} the largest eigenvalue
 */
export function largestEigenvector4(out, m) {
  let scale = 0;
  for (let i = 0; i < 16; i++) {
    A[i] = m[i];
    V[i] = i % 5 === 0 ? 1 : 0;
    scale = Math.max(scale, Math.abs(m[i]));
  }
  if (scale > 0) {
    for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
      let off = 0;
      for (let p = 0; p < 3; p++) for (let q = p + 1; q < 4; q++) off += A[4 * p + q] * A[4 * p + q];
      // Converged when what is left off the diagonal is rounding of the largest entry.
      if (off <= (1e-17 * scale) ** 2) break;
      for (let p = 0; p < 3; p++) for (let q = p + 1; q < 4; q++) rotatePair(p, q);
    }
  }
  let best = 0;
  for (let i = 1; i < 4; i++) if (A[5 * i] > A[5 * best]) best = i;
  for (let i = 0; i < 4; i++) out[i] = V[4 * i + best];
  return A[5 * best];
}

/**
 * One Jacobi rotation in the (p, q) plane that zeroes A[p][q]: with θ = (a_qq − a_pp)/(2 a_pq),
 * t = tan φ is the smaller root of t² + 2θt − 1 = 0, i.e. sign(θ)/(|θ| + √(θ² + 1)) (the
 * smaller angle, |φ| <= π/4, for stability); c = 1/√(t² + 1), s = t·c.
 * @param {number} p
 * @param {number} q
 */
function rotatePair(p, q) {
  const apq = A[4 * p + q];
  if (apq === 0) return;
  const app = A[5 * p];
  const aqq = A[5 * q];
  const theta = (aqq - app) / (2 * apq);
  // For a huge θ, θ² overflows; then t = 1/(2θ) to rounding.
  const t =
    Math.abs(theta) < 1e150
      ? (theta >= 0 ? 1 : -1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1))
      : 1 / (2 * theta);
  const c = 1 / Math.sqrt(t * t + 1);
  const s = t * c;
  // A ← JᵀAJ: rows and columns p and q mix; the (p, q) entry becomes 0.
  for (let k = 0; k < 4; k++) {
    if (k === p || k === q) continue;
    const akp = A[4 * k + p];
    const akq = A[4 * k + q];
    const np = c * akp - s * akq;
    const nq = s * akp + c * akq;
    A[4 * k + p] = np;
    A[4 * p + k] = np;
    A[4 * k + q] = nq;
    A[4 * q + k] = nq;
  }
  A[5 * p] = app - t * apq;
  A[5 * q] = aqq + t * apq;
  A[4 * p + q] = 0;
  A[4 * q + p] = 0;
  // V ← V·J: the columns p and q of the eigenvector matrix.
  for (let k = 0; k < 4; k++) {
    const vkp = V[4 * k + p];
    const vkq = V[4 * k + q];
    V[4 * k + p] = c * vkp - s * vkq;
    V[4 * k + q] = s * vkp + c * vkq;
  }
}
