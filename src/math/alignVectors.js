import { Quat } from './Quat.js';
import { checkFinite3, checkWeights, notify } from './rotationInput.js';
import { describe } from './describe.js';
import { largestEigenvector4 } from './symmetricEigen4.js';
import { canonicalSign } from './quatMean.js';

const K = /* @__PURE__ */ new Float64Array(16);
const Q = /* @__PURE__ */ new Float64Array(4);
const ARC = /* @__PURE__ */ new Quat();

/**
 * The rotation R that best maps the vectors `b` onto the vectors `a`
 * (docs/rotations.md#align-vectors), as scipy's `Rotation.align_vectors(a, b, weights)`:
 * it minimises Σ wᵢ ‖aᵢ − R bᵢ‖² (Wahba's problem). Solved by Davenport's q-method: with
 * B = Σ wᵢ aᵢ bᵢᵀ, σ = tr B, S = B + Bᵀ and z = Σ wᵢ bᵢ × aᵢ, the optimal unit quaternion
 * [x, y, z, w] is the eigenvector of the largest eigenvalue of the symmetric 4x4
 * K = [[S − σI, z], [zᵀ, σ]], since Σ wᵢ aᵢ · R bᵢ = qᵀKq (a Jacobi solver,
 * src/math/symmetricEigen4.js). The vectors are used as given (their lengths act as
 * weights), as scipy does.
 * - One pair: the shortest arc from b[0] to a[0] (`Quat#fromUnitVectors`), as scipy; any
 *   rotation about a[0] after it would do as well, so the problem is not unique there.
 * - All pairs parallel, or fewer than two independent directions: the optimum is not unique
 *   either; one of the optimal rotations is returned.
 * The quaternion's sign makes w >= 0. Notifies if `out` is a Quat. Infinite weights
 * (scipy's "primary" vector) are not supported.
 * @param {{ [index: number]: number }} out receives [x, y, z, w]
 * @param {ArrayLike<ArrayLike<number>>} a target vectors
 * @param {ArrayLike<ArrayLike<number>>} b vectors to rotate, as many as a
 * @param {ArrayLike<number>} [weights] one per pair, finite, >= 0 (default all 1)
 * @returns {number} the residual √(Σ wᵢ ‖aᵢ − R bᵢ‖²), computed from the rotated vectors
 * @throws {RangeError} if a and b differ in length or are empty, a vector is zero or not
 *   finite, or the weights are bad
 */
export function alignVectors(out, a, b, weights) {
  const n = a && typeof a.length === 'number' ? a.length : -1;
  const nb = b && typeof b.length === 'number' ? b.length : -1;
  if (n < 1)
    throw new RangeError(`alignVectors: a is ${describe(a)}; expected an array of at least one 3-vector`);
  if (nb !== n) {
    throw new RangeError(
      `alignVectors: b has ${nb < 0 ? describe(b) : nb + ' vectors'}; expected ${n}, as many as a`,
    );
  }
  checkWeights('alignVectors', weights, n);
  for (let i = 0; i < n; i++) {
    checkVector('a', i, a[i]);
    checkVector('b', i, b[i]);
  }
  if (n === 1) {
    shortestArc(Q, b[0], a[0]);
  } else {
    davenportMatrix(a, b, weights, n);
    largestEigenvector4(Q, K);
  }
  canonicalSign(Q);
  out[0] = Q[0];
  out[1] = Q[1];
  out[2] = Q[2];
  out[3] = Q[3];
  notify(out);
  return residual(Q, a, b, weights, n);
}

/**
 * @param {string} name
 * @param {number} i
 * @param {ArrayLike<number>} v
 */
function checkVector(name, i, v) {
  checkFinite3('alignVectors', `${name}[${i}]`, v);
  if (v[0] === 0 && v[1] === 0 && v[2] === 0) {
    throw new RangeError(
      `alignVectors: ${name}[${i}] is (0, 0, 0), which has no direction; expected a non-zero vector`,
    );
  }
}

/**
 * K = [[S − σI, z], [zᵀ, σ]] into the scratch K (row-major, [x, y, z, w] order).
 * @param {ArrayLike<ArrayLike<number>>} a
 * @param {ArrayLike<ArrayLike<number>>} b
 * @param {ArrayLike<number> | undefined} weights
 * @param {number} n
 */
function davenportMatrix(a, b, weights, n) {
  // B = Σ w a bᵀ (row-major 3x3) and z = Σ w b × a
  let b00 = 0, b01 = 0, b02 = 0, b10 = 0, b11 = 0, b12 = 0, b20 = 0, b21 = 0, b22 = 0; // prettier-ignore
  let zx = 0;
  let zy = 0;
  let zz = 0;
  for (let i = 0; i < n; i++) {
    const w = weights ? weights[i] : 1;
    const ax = w * a[i][0];
    const ay = w * a[i][1];
    const az = w * a[i][2];
    const bx = b[i][0];
    const by = b[i][1];
    const bz = b[i][2];
    b00 += ax * bx;
    b01 += ax * by;
    b02 += ax * bz;
    b10 += ay * bx;
    b11 += ay * by;
    b12 += ay * bz;
    b20 += az * bx;
    b21 += az * by;
    b22 += az * bz;
    zx += by * az - bz * ay;
    zy += bz * ax - bx * az;
    zz += bx * ay - by * ax;
  }
  const sigma = b00 + b11 + b22;
  K[0] = 2 * b00 - sigma;
  K[1] = b01 + b10;
  K[2] = b02 + b20;
  K[3] = zx;
  K[5] = 2 * b11 - sigma;
  K[6] = b12 + b21;
  K[7] = zy;
  K[10] = 2 * b22 - sigma;
  K[11] = zz;
  K[15] = sigma;
  K[4] = K[1];
  K[8] = K[2];
  K[9] = K[6];
  K[12] = K[3];
  K[13] = K[7];
  K[14] = K[11];
}

/**
 * The shortest arc from `from` to `to` into q (the one-pair case), as Quat#fromUnitVectors
 * computes it, without a Quat.
 * @param {{ [index: number]: number }} q
 * @param {ArrayLike<number>} from
 * @param {ArrayLike<number>} to
 */
function shortestArc(q, from, to) {
  ARC.fromUnitVectors(from, to);
  q[0] = ARC[0];
  q[1] = ARC[1];
  q[2] = ARC[2];
  q[3] = ARC[3];
}

/**
 * √(Σ wᵢ ‖aᵢ − R bᵢ‖²), R the matrix of the unit quaternion q.
 * @param {ArrayLike<number>} q
 * @param {ArrayLike<ArrayLike<number>>} a
 * @param {ArrayLike<ArrayLike<number>>} b
 * @param {ArrayLike<number> | undefined} weights
 * @param {number} n
 * @returns {number}
 */
function residual(q, a, b, weights, n) {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  // the rotation matrix of a unit quaternion (docs/lesson.md#quaternion-matrix)
  const r00 = 1 - 2 * (y * y + z * z);
  const r01 = 2 * (x * y - z * w);
  const r02 = 2 * (x * z + y * w);
  const r10 = 2 * (x * y + z * w);
  const r11 = 1 - 2 * (x * x + z * z);
  const r12 = 2 * (y * z - x * w);
  const r20 = 2 * (x * z - y * w);
  const r21 = 2 * (y * z + x * w);
  const r22 = 1 - 2 * (x * x + y * y);
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const bi = b[i];
    const dx = a[i][0] - (r00 * bi[0] + r01 * bi[1] + r02 * bi[2]);
    const dy = a[i][1] - (r10 * bi[0] + r11 * bi[1] + r12 * bi[2]);
    const dz = a[i][2] - (r20 * bi[0] + r21 * bi[1] + r22 * bi[2]);
    sum += (weights ? weights[i] : 1) * (dx * dx + dy * dy + dz * dz);
  }
  return Math.sqrt(sum);
}
