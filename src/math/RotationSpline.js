import { readKeyframes, checkTime } from './keyframes.js';
import { multiplyQuat } from './quatProduct.js';
import { expInto } from './rotationVector.js';
import { notify } from './rotationInput.js';

const E = /* @__PURE__ */ new Float64Array(4);
const R = /* @__PURE__ */ new Float64Array(3);
const RDOT = /* @__PURE__ */ new Float64Array(3);
// The iteration of the angular rates, as scipy's RotationSpline runs it.
const MAX_ITER = 10;
const TOL = 1e-9;

/**
 * A C²-smooth interpolation of keyframe rotations (docs/rotations.md#rotation-spline), the
 * same spline as scipy's `RotationSpline(times, Rotation.from_quat(quats))`: on the interval
 * from key i, q(t) = qᵢ · exp(r(τ)), τ = t − tᵢ, where the rotation vector r is a cubic
 * r(τ) = c₀τ³ + c₁τ² + c₂τ with r(0) = 0 and r(Δtᵢ) = log(qᵢ⁻¹ qᵢ₊₁). The angular
 * velocities at the interior keys are solved for so that the angular velocity and the
 * angular acceleration are continuous across keys (a block-tridiagonal system, iterated
 * for its non-linear term); at the two end keys the angular velocity is that of the first
 * and last step (rotation vector / Δt). Two keys give the constant-speed slerp.
 *
 * Times outside [times[0], times[n − 1]] throw (scipy extrapolates the cubics instead).
 * The constructor allocates; `at` and `angularVelocity` do not.
 *
 * @example
 * const spline = new RotationSpline([0, 1, 2, 4], [q0, q1, q2, q3]);
 * spline.at(1.5, mesh.quaternion);
 * spline.angularVelocity(1.5, omega); // rad/s, body axes
 */
export class RotationSpline {
  /**
   * @param {ArrayLike<number>} times key times, strictly increasing, at least two
   * @param {ArrayLike<ArrayLike<number>>} quats one rotation [x, y, z, w] per time
   * @throws {RangeError} on fewer than two keys, mismatched lengths, times not strictly
   *   increasing or not finite, or a zero or non-finite quaternion
   */
  constructor(times, quats) {
    const { times: t, keys, steps } = readKeyframes('RotationSpline', times, quats);
    /** @type {Float64Array} the key times (a copy) */
    this.times = t;
    /** @private */
    this._keys = keys;
    /** @private the cubics' coefficients c₀, c₁, c₂ (3 numbers each) per interval */
    this._coeffs = splineCoefficients(t, steps);
  }

  /**
   * The rotation at time t. Notifies if `out` is a Quat.
   * @template {{ [index: number]: number }} T
   * @param {number} t in [times[0], times[n − 1]]
   * @param {T} out receives [x, y, z, w]
   * @returns {T} out
   * @throws {RangeError} if t is outside the key times or not finite
   */
  at(t, out) {
    const i = this._interval('RotationSpline.at', t);
    this._rotationVector(i, t - this.times[i], R, null);
    expInto(E, R, 'RotationSpline.at', 'r(t)');
    multiplyQuat(out, this._keys, E, 4 * i);
    notify(out);
    return out;
  }

  /**
   * The angular velocity at time t, in rad/s, in the body (local) axes of the rotation at t:
   * ω = J(r)·ṙ with J(r) = I − (1 − cos θ)/θ² [r]× + (θ − sin θ)/θ³ [r]×², θ = |r| (the
   * right Jacobian of exp). scipy's `spline(t, 1)` reports the same. To get world axes,
   * rotate it by `at(t)`.
   * @template {{ [index: number]: number }} T
   * @param {number} t in [times[0], times[n − 1]]
   * @param {T} out receives (x, y, z)
   * @returns {T} out
   * @throws {RangeError} if t is outside the key times or not finite
   */
  angularVelocity(t, out) {
    const i = this._interval('RotationSpline.angularVelocity', t);
    this._rotationVector(i, t - this.times[i], R, RDOT);
    rateFromRotvecDot(out, R, RDOT);
    return out;
  }

  /**
   * The interval of t: the last key at or before it (the last interval at the end), as
   * scipy evaluates its piecewise polynomial.
   * @private
   * @param {string} fn
   * @param {number} t
   * @returns {number}
   */
  _interval(fn, t) {
    const times = this.times;
    checkTime(fn, t, times);
    let lo = 0;
    let hi = times.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid;
      else hi = mid;
    }
    return lo;
  }

  /**
   * r(τ) into r and, unless rdot is null, ṙ(τ) into rdot, on interval i (Horner's rule).
   * @private
   * @param {number} i
   * @param {number} tau
   * @param {Float64Array} r
   * @param {Float64Array | null} rdot
   */
  _rotationVector(i, tau, r, rdot) {
    const c = this._coeffs;
    const o = 9 * i;
    for (let k = 0; k < 3; k++) {
      const c0 = c[o + k];
      const c1 = c[o + 3 + k];
      const c2 = c[o + 6 + k];
      r[k] = ((c0 * tau + c1) * tau + c2) * tau;
      if (rdot) rdot[k] = (3 * c0 * tau + 2 * c1) * tau + c2;
    }
  }
}

// ---- construction (allocates; runs once per spline) ----

/**
 * The cubics' coefficients per interval: with ω₀ the angular velocity at the interval's
 * start key and ṙ₁ the rotation vector's derivative at its end,
 * c₀ = (−2r + Δt ω₀ + Δt ṙ₁)/Δt³, c₁ = (3r − 2Δt ω₀ − Δt ṙ₁)/Δt², c₂ = ω₀ (Hermite form).
 * @param {Float64Array} times
 * @param {Float64Array} steps rotation vectors between keys
 * @returns {Float64Array} 9 numbers per interval
 */
function splineCoefficients(times, steps) {
  const m = times.length - 1; // intervals
  const dt = new Float64Array(m);
  for (let i = 0; i < m; i++) dt[i] = times[i + 1] - times[i];
  const r = (i) => steps.subarray(3 * i, 3 * i + 3);
  // start[i]: angular velocity at key i; endDot[i]: ṙ at the end of interval i
  const start = [];
  const endDot = [];
  if (m === 1) {
    const w = scale3(r(0), 1 / dt[0]);
    start.push(w);
    endDot.push(w);
  } else {
    const rates = solveAngularRates(dt, r);
    for (let i = 0; i < m; i++) {
      start.push(rates[i]);
      endDot.push(mulMat3(rotvecDotFromRateMatrix(r(i)), rates[i + 1]));
    }
  }
  const c = new Float64Array(9 * m);
  for (let i = 0; i < m; i++) {
    const h = dt[i];
    for (let k = 0; k < 3; k++) {
      const rk = r(i)[k];
      c[9 * i + k] = (-2 * rk + h * start[i][k] + h * endDot[i][k]) / h ** 3;
      c[9 * i + 3 + k] = (3 * rk - 2 * h * start[i][k] - h * endDot[i][k]) / h ** 2;
      c[9 * i + 6 + k] = start[i][k];
    }
  }
  return c;
}

/**
 * The angular velocities at all keys (n = m + 1 of them): the two ends fixed at r₀/Δt₀ and
 * r_{m−1}/Δt_{m−1}; the interior ones from continuity of the angular acceleration at each
 * interior key k, which is linear in ω_{k−1}, ω_k, ω_{k+1} but for a term that depends on
 * ṙ at the end of the interval before k. That term is held at the previous estimate and the
 * linear block-tridiagonal system solved again, up to 10 times, until no rate moves by more
 * than 1e-9·(1 + |rate|) — scipy's iteration, step for step.
 * @param {Float64Array} dt
 * @param {(i: number) => Float64Array} r
 * @returns {number[][]} n angular velocities
 */
function solveAngularRates(dt, r) {
  const m = dt.length;
  const A = [];
  const Ainv = [];
  for (let i = 0; i < m; i++) {
    A.push(rotvecDotFromRateMatrix(r(i)));
    Ainv.push(rateFromRotvecDotMatrix(r(i)));
  }
  const first = scale3(r(0), 1 / dt[0]);
  const last = scale3(r(m - 1), 1 / dt[m - 1]);
  // The unknowns: ω at keys 1..m−1, i.e. rows k = 0..m−2 of the system
  //   (2/Δt_k) A⁻¹_k ω_k + 4(1/Δt_k + 1/Δt_{k+1}) ω_{k+1} + (2/Δt_{k+1}) A_{k+1} ω_{k+2}
  //     = 6 (r_k/Δt_k² + r_{k+1}/Δt_{k+1}²) − β(r_k, ṙ at the end of interval k)
  const rows = m - 1;
  const lower = [];
  const diag = [];
  const upper = [];
  const b0 = [];
  for (let k = 0; k < rows; k++) {
    lower.push(scaleMat3(Ainv[k], 2 / dt[k]));
    diag.push(4 * (1 / dt[k] + 1 / dt[k + 1]));
    upper.push(scaleMat3(A[k + 1], 2 / dt[k + 1]));
    b0.push(add3(scale3(r(k), 6 / dt[k] ** 2), scale3(r(k + 1), 6 / dt[k + 1] ** 2)));
  }
  b0[0] = sub3(b0[0], mulMat3(lower[0], first));
  b0[rows - 1] = sub3(b0[rows - 1], mulMat3(upper[rows - 1], last));
  // Initial guess: ω at the end of interval k is r_k/Δt_k.
  let end = [];
  for (let k = 0; k < m; k++) end.push(scale3(r(k), 1 / dt[k]));
  end[m - 1] = last;
  for (let iter = 0; iter < MAX_ITER; iter++) {
    const b = [];
    for (let k = 0; k < rows; k++) {
      const rdot = mulMat3(A[k], end[k]);
      b.push(sub3(b0[k], accelerationNonlinearTerm(r(k), rdot)));
    }
    const x = solveBlockTridiagonal(lower, diag, upper, b);
    let converged = true;
    for (let k = 0; k < rows; k++) {
      for (let j = 0; j < 3; j++) {
        if (!(Math.abs(x[k][j] - end[k][j]) < TOL * (1 + Math.abs(x[k][j])))) converged = false;
      }
    }
    end = x.concat([last]);
    if (converged) break;
  }
  return [first, ...end];
}

/**
 * Solves the block-tridiagonal system L_k x_{k−1} + d_k x_k + U_k x_{k+1} = b_k (3x3 blocks,
 * d_k a scalar times I; L_0 and U_last unused) by block Gaussian elimination without
 * pivoting (the Thomas algorithm). The system is block diagonally dominant (|A⁻¹| <= 1 and
 * |A| <= π/2 for steps of at most π, against the diagonal 4(1/Δt_k + 1/Δt_{k+1})), so no
 * pivoting is needed.
 * @param {number[][][]} lower
 * @param {number[]} diag
 * @param {number[][][]} upper
 * @param {number[][]} b
 * @returns {number[][]}
 */
function solveBlockTridiagonal(lower, diag, upper, b) {
  const n = b.length;
  const cPrime = [];
  const gPrime = [];
  for (let k = 0; k < n; k++) {
    let S = scaleMat3(IDENTITY, diag[k]);
    let rhs = b[k];
    if (k > 0) {
      S = subMat3(S, mulMatMat3(lower[k], cPrime[k - 1]));
      rhs = sub3(rhs, mulMat3(lower[k], gPrime[k - 1]));
    }
    const Si = invertMat3(S);
    cPrime.push(k < n - 1 ? mulMatMat3(Si, upper[k]) : null);
    gPrime.push(mulMat3(Si, rhs));
  }
  const x = new Array(n);
  x[n - 1] = gPrime[n - 1];
  for (let k = n - 2; k >= 0; k--) x[k] = sub3(gPrime[k], mulMat3(cPrime[k], x[k + 1]));
  return x;
}

// ---- the kinematics of rotation vectors (docs/rotations.md#rotation-spline) ----
// For q(t) = qᵢ·exp(r(t)), the body angular velocity is ω = J(r)·ṙ, J(r) the right Jacobian
// I − (1 − cos θ)/θ² [r]× + (θ − sin θ)/θ³ [r]×²; its inverse is
// J⁻¹(r) = I + ½[r]× + (1 − (θ/2)·cot(θ/2))/θ² [r]×². Each coefficient switches to its Taylor
// series below θ = 1e-4, where the closed form would cancel.

const IDENTITY = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * J(r): ṙ ↦ ω.
 * @param {ArrayLike<number>} r
 * @returns {number[][]}
 */
function rateFromRotvecDotMatrix(r) {
  const t = Math.hypot(r[0], r[1], r[2]);
  const k1 = t > 1e-4 ? (1 - Math.cos(t)) / t ** 2 : 0.5 - t ** 2 / 24;
  const k2 = t > 1e-4 ? (t - Math.sin(t)) / t ** 3 : 1 / 6 - t ** 2 / 120;
  return skewPolynomial(r, -k1, k2);
}

/**
 * J⁻¹(r): ω ↦ ṙ.
 * @param {ArrayLike<number>} r
 * @returns {number[][]}
 */
function rotvecDotFromRateMatrix(r) {
  const t = Math.hypot(r[0], r[1], r[2]);
  const k = t > 1e-4 ? (1 - (0.5 * t) / Math.tan(0.5 * t)) / t ** 2 : 1 / 12 + t ** 2 / 720;
  return skewPolynomial(r, 0.5, k);
}

/**
 * ω = J(r)·ṙ into out, without allocating (for angularVelocity).
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} r
 * @param {ArrayLike<number>} rdot
 */
function rateFromRotvecDot(out, r, rdot) {
  const t2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const t = Math.sqrt(t2);
  const k1 = t > 1e-4 ? (1 - Math.cos(t)) / t2 : 0.5 - t2 / 24;
  const k2 = t > 1e-4 ? (t - Math.sin(t)) / (t2 * t) : 1 / 6 - t2 / 120;
  // [r]× ṙ = r × ṙ, [r]×² ṙ = r × (r × ṙ)
  const cx = r[1] * rdot[2] - r[2] * rdot[1];
  const cy = r[2] * rdot[0] - r[0] * rdot[2];
  const cz = r[0] * rdot[1] - r[1] * rdot[0];
  const ccx = r[1] * cz - r[2] * cy;
  const ccy = r[2] * cx - r[0] * cz;
  const ccz = r[0] * cy - r[1] * cx;
  out[0] = rdot[0] - k1 * cx + k2 * ccx;
  out[1] = rdot[1] - k1 * cy + k2 * ccy;
  out[2] = rdot[2] - k1 * cz + k2 * ccz;
}

/**
 * The part of the angular acceleration that is not J(r)·r̈: the derivative of J(r) along ṙ,
 * applied to ṙ. With θ = |r|, d = r · ṙ, c = r × ṙ:
 * (dJ/dt)ṙ = d·(k₁ c + k₂ r × c) + k₃ ṙ × c, where k₁ = (2(1 − cos θ) − θ sin θ)/θ⁴,
 * k₂ = (3 sin θ − θ cos θ − 2θ)/θ⁵, k₃ = (θ − sin θ)/θ³. k₂ cancels worst, so its series
 * −1/60 + θ²/1260 − θ⁴/60480 is used up to θ = 0.05 (the next term is under 1e-14 there).
 * @param {ArrayLike<number>} r
 * @param {ArrayLike<number>} rdot
 * @returns {number[]}
 */
function accelerationNonlinearTerm(r, rdot) {
  const t = Math.hypot(r[0], r[1], r[2]);
  const t2 = t * t;
  const d = r[0] * rdot[0] + r[1] * rdot[1] + r[2] * rdot[2];
  const c = cross3(r, rdot);
  const rc = cross3(r, c);
  const rdc = cross3(rdot, c);
  const k1 = t > 1e-4 ? (2 * (1 - Math.cos(t)) - t * Math.sin(t)) / t2 ** 2 : 1 / 12 - t2 / 180;
  const k2 =
    t > 0.05
      ? (3 * Math.sin(t) - t * Math.cos(t) - 2 * t) / (t2 ** 2 * t)
      : -1 / 60 + t2 / 1260 - t2 ** 2 / 60480;
  const k3 = t > 1e-4 ? (t - Math.sin(t)) / (t2 * t) : 1 / 6 - t2 / 120;
  return [0, 1, 2].map((j) => d * (k1 * c[j] + k2 * rc[j]) + k3 * rdc[j]);
}

// ---- small 3x3 helpers for the construction ----

/**
 * I + a[r]× + b[r]×².
 * @param {ArrayLike<number>} r
 * @param {number} a
 * @param {number} b
 * @returns {number[][]}
 */
function skewPolynomial(r, a, b) {
  const K = [
    [0, -r[2], r[1]],
    [r[2], 0, -r[0]],
    [-r[1], r[0], 0],
  ];
  const K2 = mulMatMat3(K, K);
  return IDENTITY.map((row, i) => row.map((v, j) => v + a * K[i][j] + b * K2[i][j]));
}
/** @param {ArrayLike<number>} a @param {ArrayLike<number>} b @returns {number[]} */
const cross3 = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** @param {ArrayLike<number>} v @param {number} s @returns {number[]} */
const scale3 = (v, s) => [v[0] * s, v[1] * s, v[2] * s];
/** @param {ArrayLike<number>} a @param {ArrayLike<number>} b @returns {number[]} */
const add3 = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
/** @param {ArrayLike<number>} a @param {ArrayLike<number>} b @returns {number[]} */
const sub3 = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
/** @param {number[][]} M @param {ArrayLike<number>} v @returns {number[]} */
const mulMat3 = (M, v) => M.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
/** @param {number[][]} A @param {number[][]} B @returns {number[][]} */
const mulMatMat3 = (A, B) =>
  A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
/** @param {number[][]} M @param {number} s @returns {number[][]} */
const scaleMat3 = (M, s) => M.map((row) => row.map((v) => v * s));
/** @param {number[][]} A @param {number[][]} B @returns {number[][]} */
const subMat3 = (A, B) => A.map((row, i) => row.map((v, j) => v - B[i][j]));

/**
 * The inverse by the adjugate (the blocks here are well conditioned).
 * @param {number[][]} M
 * @returns {number[][]}
 */
function invertMat3(M) {
  const [[a, b, c], [d, e, f], [g, h, i]] = M;
  const A = e * i - f * h;
  const B = f * g - d * i;
  const C = d * h - e * g;
  const det = a * A + b * B + c * C;
  return [
    [A / det, (c * h - b * i) / det, (b * f - c * e) / det],
    [B / det, (a * i - c * g) / det, (c * d - a * f) / det],
    [C / det, (b * g - a * h) / det, (a * e - b * d) / det],
  ];
}
