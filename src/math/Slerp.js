import { readKeyframes, badTime } from './keyframes.js';
import { notify } from './rotationInput.js';
import { expInto } from './rotationVector.js';
import { multiplyQuat } from './quatProduct.js';

/** exp(α rᵢ), the step from key i (no allocation per call). */
const STEP = /* @__PURE__ */ new Float64Array(4);

/**
 * Piecewise spherical linear interpolation between keyframe rotations
 * (docs/rotations.md#keyframe-slerp), the same as scipy's
 * `Slerp(times, Rotation.from_quat(quats))`: between keys i and i + 1,
 * q(t) = qᵢ · exp(α·rᵢ), with α = (t − tᵢ)/(tᵢ₊₁ − tᵢ) and rᵢ = log(qᵢ⁻¹ qᵢ₊₁) the rotation
 * vector of the step, the shorter way round — constant angular velocity within each interval.
 * The sign of a key does not matter. Times outside [times[0], times[n − 1]] throw (as in
 * scipy). The constructor copies and normalises its input (allocates); `at` does not
 * allocate.
 *
 * @example
 * const path = new Slerp([0, 1, 3], [q0, q1, q2]);
 * path.at(2, mesh.quaternion); // halfway from q1 to q2
 */
export class Slerp {
  /**
   * @param {ArrayLike<number>} times key times, strictly increasing, at least two
   * @param {ArrayLike<ArrayLike<number>>} quats one rotation [x, y, z, w] per time
   * @throws {RangeError} on fewer than two keys, mismatched lengths, times not strictly
   *   increasing or not finite, or a zero or non-finite quaternion
   */
  constructor(times, quats) {
    const { times: t, keys, steps } = readKeyframes('Slerp', times, quats);
    /** @type {Float64Array} the key times (a copy) */
    this.times = t;
    /** @private */
    this._keys = keys;
    /** @private */
    this._steps = steps;
  }

  /**
   * The interpolated rotation at time t. Notifies if `out` is a Quat.
   * @template {{ [index: number]: number }} T
   * @param {number} t in [times[0], times[n − 1]]
   * @param {T} out receives [x, y, z, w]
   * @returns {T} out
   * @throws {RangeError} if t is outside the key times or not finite
   */
  at(t, out) {
    const times = this.times;
    const last = times.length - 1;
    if (!(t >= times[0] && t <= times[last])) badTime('Slerp.at', t, times);
    // i: the last key before t (the first at t = times[0]), as scipy chooses it
    let i = 0;
    let hi = last;
    while (hi - i > 1) {
      const mid = (i + hi) >> 1;
      if (times[mid] < t) i = mid;
      else hi = mid;
    }
    // out = qᵢ · exp(α rᵢ)
    const alpha = (t - times[i]) / (times[i + 1] - times[i]);
    const steps = this._steps;
    STEP[0] = steps[3 * i] * alpha;
    STEP[1] = steps[3 * i + 1] * alpha;
    STEP[2] = steps[3 * i + 2] * alpha;
    expInto(STEP, STEP, 'Slerp.at', 'α·r');
    multiplyQuat(out, this._keys, STEP, 4 * i);
    notify(out);
    return out;
  }
}
