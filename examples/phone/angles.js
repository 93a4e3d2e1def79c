// The W3C DeviceOrientation angles as the lesson reads them, DOM-free (test/unit/phone-angles.test.js).
//
// The event's alpha, beta, gamma (degrees) turn the device's frame (x to the right of the
// screen, y to its top, z out of the screen) into the Earth's (x east, y north, z up) by
// intrinsic rotations about z, then the new x, then the newest y (Z-X'-Y''):
// R = Rz(α)·Rx(β)·Ry(γ), the library's sequence 'ZXY' (docs/lesson.md#euler-conventions).
// The event's ranges are α in [0, 360), β in [-180, 180), γ in [-90, 90).
import { quatFromEuler } from '../../src/math/index.js';

const DEG = Math.PI / 180;

/** The library's name for the W3C sequence Z-X'-Y'' (uppercase: intrinsic). */
export const W3C_SEQUENCE = 'ZXY';

/** d reduced into [lo, lo + 360). */
const wrap = (d, lo) => d - 360 * Math.floor((d - lo) / 360);

/**
 * The same rotation with its angles in the event's ranges. On a slider's end (α = 360,
 * β = 180, γ = 90) the angles change, the rotation does not: Rz(α)·Rx(β)·Ry(γ) equals
 * Rz(α + 180°)·Rx(180° − β)·Ry(γ − 180°), which brings γ = 90° to −90°.
 * @param {number} alpha degrees, finite
 * @param {number} beta degrees, finite
 * @param {number} gamma degrees, in [-90, 90]
 * @returns {[number, number, number]} [α, β, γ] in [0, 360) × [-180, 180) × [-90, 90)
 */
export function w3cRanges(alpha, beta, gamma) {
  let a = alpha;
  let b = beta;
  let g = gamma;
  if (g >= 90) {
    a += 180;
    b = 180 - b;
    g -= 180;
  }
  return [wrap(a, 0), wrap(b, -180), g];
}

/**
 * The device's orientation in the Earth frame as a quaternion, from the event's angles.
 * @template {{ [index: number]: number }} T
 * @param {T} out receives [x, y, z, w]
 * @param {number} alpha degrees
 * @param {number} beta degrees
 * @param {number} gamma degrees
 * @returns {T} out
 */
export function deviceQuaternion(out, alpha, beta, gamma) {
  return quatFromEuler(out, [alpha * DEG, beta * DEG, gamma * DEG], W3C_SEQUENCE);
}

/**
 * The screen's frame from the device's: a page turned to landscape draws its content turned by
 * screen.orientation.angle (counter-clockwise, degrees) from the device's natural
 * orientation, so the screen's axes are the device's turned by −angle about its z:
 * q_screen = q_device · Rz(−angle).
 * @template {{ [index: number]: number }} T
 * @param {T} out receives [x, y, z, w]; may be `q`
 * @param {ArrayLike<number>} q the device's quaternion [x, y, z, w]
 * @param {number} angle degrees (0, 90, 180 or 270)
 * @returns {T} out
 */
export function screenQuaternion(out, q, angle) {
  const h = (-angle * DEG) / 2;
  const s = Math.sin(h);
  const c = Math.cos(h);
  // q · (0, 0, s, c): the product with a rotation about z, written out.
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  out[0] = x * c + y * s;
  out[1] = y * c - x * s;
  out[2] = z * c + w * s;
  out[3] = w * c - z * s;
  return out;
}

/**
 * Gimbal lock of the W3C angles: with the device upright (β = ±90°) the first and last turns
 * are about the same axis, Earth's z: Rz(α)·Rx(±90°)·Ry(γ) = Rz(α ± γ)·Rx(±90°), so only
 * α + γ (β = 90°) or α − γ (β = −90°) is defined.
 * @param {number} beta degrees
 * @param {number} [toleranceDeg=1]
 * @returns {0 | 1 | -1} 0 when free, else the sign of β at the lock
 */
export function lockSign(beta, toleranceDeg = 1) {
  const b = wrap(beta, -180);
  if (Math.abs(b - 90) <= toleranceDeg) return 1;
  if (Math.abs(b + 90) <= toleranceDeg) return -1;
  return 0;
}
