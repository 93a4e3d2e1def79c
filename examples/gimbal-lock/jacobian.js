// How many degrees of freedom an Euler-angle gimbal really has at given angles: the rank of
// the Jacobian of the map (first, second, third angle) → rotation matrix. Pure math, no DOM
// and no WebGL, so it runs (and is tested) in Node.
//
// Why angular velocities: for R(θ) = R_a(θ0)·R_b(θ1)·R_c(θ2) (intrinsic), the derivative of R
// with respect to θi is [ωi]×·R, where ωi is the world direction of the i-th rotation axis:
//   ω0 = e_a,   ω1 = R_a(θ0)·e_b,   ω2 = R_a(θ0)·R_b(θ1)·e_c.
// R is orthogonal, so the 9-vector dR/dθi has length √2·|ωi| and the Gram matrix of the
// three 9-vectors is 2·WᵀW with W = [ω0 ω1 ω2]: the rank of the Jacobian is the rank of W.
// The ring axes of a real gimbal are exactly these ωi, so this is also "how many ring
// axes point in different directions".

const DEG = Math.PI / 180;

/**
 * Singular-value threshold below which a direction counts as lost.
 * For a Tait-Bryan sequence the Gram matrix WᵀW has eigenvalues 1 and 1 ± sin θ1 (the three
 * ωi are unit vectors, ω1 ⟂ ω0, ω1 ⟂ ω2 and ω0·ω2 = ±sin θ1), so the smallest singular value
 * is √(1 − |sin θ1|). It equals √(1 − cos 1°) ≈ 0.01234 exactly 1° away from ±90°; using that
 * value (plus a relative 1e-6 for rounding) makes the numerical rank read 2 on the same
 * ±1° band where the page's lock indicator is lit. Mathematically the rank drops only AT
 * ±90°; the band is the "nearly lost" zone where a real gimbal would need huge ring speeds.
 * @type {number}
 */
export const LOCK_SIGMA = Math.sqrt(1 - Math.cos(1 * DEG)) * (1 + 1e-6);

/** Axis letter → index. */
const AXIS = { x: 0, y: 1, z: 2, X: 0, Y: 1, Z: 2 };

/**
 * Rotates the vector v (3 numbers, overwritten) about coordinate axis `axis` (0 = x, 1 = y,
 * 2 = z) by angle t (radians), right-handed (docs/lesson.md#elementary-rotations).
 * @param {number[]} v  mutated in place
 * @param {number} axis
 * @param {number} t
 */
function rotateAbout(v, axis, t) {
  const c = Math.cos(t);
  const s = Math.sin(t);
  const i = (axis + 1) % 3; // the two other axes, in cyclic order: x→(y,z), y→(z,x), z→(x,y)
  const j = (axis + 2) % 3;
  const a = v[i];
  const b = v[j];
  v[i] = c * a - s * b;
  v[j] = s * a + c * b;
}

/**
 * Checks a sequence string and returns its axis indices and whether it is intrinsic.
 * @param {string} seq
 */
function parse(seq) {
  if (typeof seq !== 'string' || !/^([XYZ]{3}|[xyz]{3})$/.test(seq) || seq[0] === seq[1] || seq[1] === seq[2]) {
    throw new RangeError(
      `gimbal-lock/jacobian.js: seq ${JSON.stringify(seq)} is not an Euler sequence; expected 3 letters x/y/z, ` +
        'all uppercase (intrinsic) or all lowercase (extrinsic), no two neighbours equal',
    );
  }
  return { axes: [AXIS[seq[0]], AXIS[seq[1]], AXIS[seq[2]]], intrinsic: seq === seq.toUpperCase() };
}

/**
 * The world directions of the three rotation axes (the angular velocity per unit rate of
 * each angle), as the columns of a column-major 3x3: out[0..2] = ω0, out[3..5] = ω1,
 * out[6..8] = ω2, each a unit vector.
 * Intrinsic 'ABC' (R = R_A(θ0) R_B(θ1) R_C(θ2)): ω0 = e_A, ω1 = R_A(θ0) e_B, ω2 = R_A(θ0) R_B(θ1) e_C.
 * Extrinsic 'abc' (R = R_c(θ2) R_b(θ1) R_a(θ0)): ω2 = e_c, ω1 = R_c(θ2) e_b, ω0 = R_c(θ2) R_b(θ1) e_a.
 * @param {number[] | Float64Array} out  9 numbers, overwritten
 * @param {string} seq  e.g. 'YXZ' (the lesson's order); any of the 24 Euler sequences
 * @param {ArrayLike<number>} angles  [θ0, θ1, θ2] in radians, in the letter order of seq
 * @returns {number[] | Float64Array} out
 */
export function rotationAxes(out, seq, angles) {
  const { axes, intrinsic } = parse(seq);
  const v = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    v[0] = v[1] = v[2] = 0;
    v[axes[i]] = 1;
    if (intrinsic) {
      // apply the earlier rotations, innermost first: R_0 ... R_{i-1} e
      for (let k = i - 1; k >= 0; k--) rotateAbout(v, axes[k], angles[k]);
    } else {
      // extrinsic: the later rotations act after this one: R_2 ... R_{i+1} e
      for (let k = i + 1; k <= 2; k++) rotateAbout(v, axes[k], angles[k]);
    }
    out[i * 3] = v[0];
    out[i * 3 + 1] = v[1];
    out[i * 3 + 2] = v[2];
  }
  return out;
}

/**
 * Singular values of a 3x3 matrix (column-major), largest first: the square roots of the
 * eigenvalues of the symmetric MᵀM, found by cyclic Jacobi rotations.
 * @param {ArrayLike<number>} m  9 numbers, column-major (any layout works: MᵀM and MMᵀ share eigenvalues)
 * @returns {number[]} [σ1 ≥ σ2 ≥ σ3 ≥ 0]
 */
export function singularValues3(m) {
  // G = MᵀM; G[r][c] = column r · column c
  const g = [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
  ];
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) {
      g[r][c] = m[r * 3] * m[c * 3] + m[r * 3 + 1] * m[c * 3 + 1] + m[r * 3 + 2] * m[c * 3 + 2];
    }
  }
  for (let sweep = 0; sweep < 50; sweep++) {
    const off = g[0][1] * g[0][1] + g[0][2] * g[0][2] + g[1][2] * g[1][2];
    const scale = g[0][0] * g[0][0] + g[1][1] * g[1][1] + g[2][2] * g[2][2];
    if (off <= 1e-32 * scale || off === 0) break;
    for (const [p, q] of [
      [0, 1],
      [0, 2],
      [1, 2],
    ]) {
      if (g[p][q] === 0) continue;
      // Jacobi rotation that zeroes g[p][q] (Golub & Van Loan, Matrix Computations, §8.5.2)
      const theta = (g[q][q] - g[p][p]) / (2 * g[p][q]);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1);
      const s = t * c;
      for (let k = 0; k < 3; k++) {
        const gkp = g[k][p];
        const gkq = g[k][q];
        g[k][p] = c * gkp - s * gkq;
        g[k][q] = s * gkp + c * gkq;
      }
      for (let k = 0; k < 3; k++) {
        const gpk = g[p][k];
        const gqk = g[q][k];
        g[p][k] = c * gpk - s * gqk;
        g[q][k] = s * gpk + c * gqk;
      }
    }
  }
  return [g[0][0], g[1][1], g[2][2]].map((l) => Math.sqrt(Math.max(0, l))).sort((a, b) => b - a);
}

/**
 * The degrees of freedom an Euler-angle gimbal really has at the given angles: the
 * numerical rank of its Jacobian, i.e. how many singular values of W = [ω0 ω1 ω2] exceed
 * `tolerance`.
 * @param {string} seq  Euler sequence, e.g. 'YXZ'
 * @param {ArrayLike<number>} angles  [θ0, θ1, θ2] in radians, letter order of seq
 * @param {number} [tolerance=LOCK_SIGMA]  singular values ≤ this count as zero
 * @returns {{ dof: number, sigma: number[], axes: number[] }}  dof ∈ {1, 2, 3} (a Jacobian of
 *   three unit vectors never has rank 0), the singular values largest first, and the
 *   three world axes as a column-major 3x3 (see {@link rotationAxes})
 */
export function degreesOfFreedom(seq, angles, tolerance = LOCK_SIGMA) {
  const axes = rotationAxes(new Array(9), seq, angles);
  const sigma = singularValues3(axes);
  let dof = 0;
  for (const s of sigma) if (s > tolerance) dof++;
  return { dof, sigma, axes };
}
