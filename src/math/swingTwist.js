import { checkQuat, notify } from './rotationInput.js';
import { unitInto } from './rangeSafe.js';

const U = /* @__PURE__ */ new Float64Array(3);

/**
 * Splits the rotation q into q = swing · twist (docs/rotations.md#swing-twist): `twist` is
 * a rotation about `axis`, `swing` one about an axis perpendicular to it. With q = (v, w)
 * (normalised) and â the unit axis, the twist is the projection of q onto the rotations
 * about â, twist = (â (v · â), w) / |(v · â, w)|, taken with w >= 0 (an angle in [−π, π]);
 * then swing = q · twist⁻¹, whose vector part is perpendicular to â by construction.
 * Applied to a vector, twist turns first (about the body's axis), then swing tilts the axis.
 * Degenerate case: when v · â = 0 and w = 0, q is a half turn about an axis perpendicular to
 * â, and every twist works with a matching swing; then twist is the identity and swing = q.
 * The outputs may be q itself (not both the same object). Notifies outputs that are Quats.
 * @param {ArrayLike<number>} q rotation, finite and non-zero (normalised here)
 * @param {ArrayLike<number>} axis twist axis, any non-zero finite length
 * @param {{ [index: number]: number }} swingOut receives [x, y, z, w]
 * @param {{ [index: number]: number }} twistOut receives [x, y, z, w]
 * @returns {void}
 * @throws {RangeError} if q is zero or not finite, the axis is zero or not finite, or
 *   swingOut and twistOut are the same object
 */
export function swingTwist(q, axis, swingOut, twistOut) {
  if (swingOut === twistOut) {
    throw new RangeError('swingTwist: swingOut and twistOut are the same object; expected two outputs');
  }
  checkQuat('swingTwist', 'q', q);
  unitInto(U, axis, 'swingTwist', 'axis');
  const ax = U[0];
  const ay = U[1];
  const az = U[2];
  // q / |q| (rescaled first when its squares would over- or underflow)
  const m = Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3]));
  let x = q[0] / m;
  let y = q[1] / m;
  let z = q[2] / m;
  let w = q[3] / m;
  const l = Math.sqrt(x * x + y * y + z * z + w * w);
  x /= l;
  y /= l;
  z /= l;
  w /= l;
  const p = x * ax + y * ay + z * az; // v · â
  let tx = 0;
  let ty = 0;
  let tz = 0;
  let tw = 1;
  if (p !== 0 || w !== 0) {
    // (p, w)/|(p, w)|, divided rather than multiplied by 1/|(p, w)|, which overflows when
    // both are subnormal (Math.hypot keeps |(p, w)| exact where the squares underflow).
    const h = Math.hypot(p, w);
    const n = w < 0 ? -h : h;
    const c = p / n;
    tx = ax * c;
    ty = ay * c;
    tz = az * c;
    tw = w / n;
  }
  // swing = q · conj(twist)
  swingOut[0] = -w * tx + x * tw - (y * tz - z * ty);
  swingOut[1] = -w * ty + y * tw - (z * tx - x * tz);
  swingOut[2] = -w * tz + z * tw - (x * ty - y * tx);
  swingOut[3] = w * tw + x * tx + y * ty + z * tz;
  twistOut[0] = tx;
  twistOut[1] = ty;
  twistOut[2] = tz;
  twistOut[3] = tw;
  notify(swingOut);
  notify(twistOut);
}
