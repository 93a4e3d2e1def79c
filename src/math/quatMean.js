import { checkQuat, checkWeights, notify } from './rotationInput.js';
import { describe } from './describe.js';
import { largestEigenvector4 } from './symmetricEigen4.js';

const M = /* @__PURE__ */ new Float64Array(16);
const SIGN_ORDER = [3, 0, 1, 2];

/**
 * The weighted mean rotation of `quats` (docs/rotations.md#mean), as scipy's
 * `Rotation.mean`: the unit q maximising Σ wᵢ (qᵢ · q)², i.e. the eigenvector of
 * M = Σ wᵢ q̂ᵢ q̂ᵢᵀ (4x4, q̂ᵢ = qᵢ/|qᵢ|) with the largest eigenvalue. It minimises the weighted
 * sum of squared chordal distances ‖Rᵢ − R‖² between rotation matrices. Sign-blind: qᵢ and
 * −qᵢ count alike (both give the same q̂ᵢq̂ᵢᵀ). The eigenvector comes from a Jacobi solver
 * (src/math/symmetricEigen4.js); its sign is chosen so that w >= 0 (for w = 0, the first
 * non-zero component is positive). When the largest eigenvalue is repeated (e.g. two
 * rotations a half turn apart, equally weighted) the mean is not unique and one of them is
 * returned. Notifies if `out` is a Quat.
 * @template {{ [index: number]: number }} T
 * @param {T} out receives [x, y, z, w]; may be one of `quats`
 * @param {ArrayLike<ArrayLike<number>>} quats at least one, each finite and non-zero
 * @param {ArrayLike<number>} [weights] one per quaternion, finite, >= 0, not all 0
 *   (default: all 1)
 * @returns {T} out
 * @throws {RangeError} on an empty list, a zero or non-finite quaternion, or bad weights
 */
export function quatMean(out, quats, weights) {
  const n = quats && typeof quats.length === 'number' ? quats.length : 0;
  if (n < 1) {
    throw new RangeError(
      `quatMean: quats is ${describe(quats)}; expected an array of at least one quaternion`,
    );
  }
  const sum = checkWeights('quatMean', weights, n);
  if (!(sum > 0)) throw new RangeError('quatMean: the weights are all 0; expected at least one > 0');
  M.fill(0);
  for (let i = 0; i < n; i++) {
    const q = quats[i];
    checkQuat('quatMean', `quats[${i}]`, q);
    const w = weights ? weights[i] : 1;
    const l2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    // w·q̂q̂ᵀ = (w/|q|²)·qqᵀ; a length whose square over- or underflows is rescaled first.
    const m =
      l2 > 1e-300 && l2 < 1e300
        ? 1
        : Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3]));
    const k = m === 1 ? w / l2 : w / ((q[0] / m) ** 2 + (q[1] / m) ** 2 + (q[2] / m) ** 2 + (q[3] / m) ** 2);
    for (let r = 0; r < 4; r++) {
      const qr = q[r] / m;
      for (let c = r; c < 4; c++) M[4 * r + c] += k * qr * (q[c] / m);
    }
  }
  for (let r = 1; r < 4; r++) for (let c = 0; c < r; c++) M[4 * r + c] = M[4 * c + r];
  largestEigenvector4(out, M);
  canonicalSign(out);
  notify(out);
  return out;
}

/**
 * Negates q in place unless its w > 0 (or, for w = 0, its first non-zero component > 0).
 * @param {{ [index: number]: number }} q
 */
export function canonicalSign(q) {
  for (const i of SIGN_ORDER) {
    if (q[i] > 0) return;
    if (q[i] < 0) {
      q[0] = -q[0];
      q[1] = -q[1];
      q[2] = -q[2];
      q[3] = -q[3];
      return;
    }
  }
}
