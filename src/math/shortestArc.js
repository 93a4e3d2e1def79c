// The shortest-arc rotation between two directions for inputs of any length and angle, the
// body of Quat#fromUnitVectors (docs/rotations.md#shortest-arc). Writes plain
// [x, y, z, w] arrays; does not notify.
import { SQ_MIN, SQ_MAX, unitInto, norm3Scaled } from './rangeSafe.js';

const UA = /* @__PURE__ */ new Float64Array(3);
const UB = /* @__PURE__ */ new Float64Array(3);

/**
 * The body of {@link Quat#fromUnitVectors}: the shortest-arc rotation from the direction of
 * `from` to that of `to`, q = (a × b, |a||b| + a · b) normalised up to 172°, where it loses
 * at most a few ulps to cancellation; beyond, and for lengths whose squares over- or
 * underflow, the half-way form. Does not notify.
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} from
 * @param {ArrayLike<number>} to
 * @throws {RangeError} if either vector is zero or has a non-finite component
 */
export function shortestArc(out, from, to) {
  const ax = from[0];
  const ay = from[1];
  const az = from[2];
  const bx = to[0];
  const by = to[1];
  const bz = to[2];
  const x = ay * bz - az * by;
  const y = az * bx - ax * bz;
  const z = ax * by - ay * bx;
  const c = ax * bx + ay * by + az * bz;
  // Unit vectors (the usual input): |a||b| = 1, so q = (a × b, 1 + a · b). Its squared length
  // is |a|²|b|² − 1 + 2(1 + a · b), which tells whether the inputs were unit.
  const w = 1 + c;
  const n2 = x * x + y * y + z * z + w * w;
  const lengthError = n2 - 2 * w; // |a|²|b|² − 1
  if (w > 0.01 && lengthError > -1e-14 && lengthError < 1e-14) return setUnit(out, x, y, z, w);
  // Other lengths: |a||b| itself.
  const l2 = (ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz);
  if (l2 >= SQ_MIN && l2 <= SQ_MAX) {
    const l = Math.sqrt(l2);
    if (c > -0.99 * l) return setUnit(out, x, y, z, l + c);
  }
  shortestArcHalfway(out, from, to);
}

/**
 * {@link Quat#fromUnitVectors} beyond 172°, or for lengths whose squares over- or underflow
 * (and the checks): the half-way form. Does not notify.
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} from
 * @param {ArrayLike<number>} to
 */
function shortestArcHalfway(out, from, to) {
  unitInto(UA, from, 'Quat.fromUnitVectors', 'from');
  unitInto(UB, to, 'Quat.fromUnitVectors', 'to');
  const ax = UA[0];
  const ay = UA[1];
  const az = UA[2];
  const hx = ax + UB[0];
  const hy = ay + UB[1];
  const hz = az + UB[2];
  const x = ay * hz - az * hy;
  const y = az * hx - ax * hz;
  const z = ax * hy - ay * hx;
  const vv = x * x + y * y + z * z;
  const hh = hx * hx + hy * hy + hz * hz;
  const c = ax * UB[0] + ay * UB[1] + az * UB[2];
  // w = 1 + cos θ in whichever exact form has no cancellation: |h|²/2 up to 90°, and
  // |â × h|² / (1 − cos θ) beyond, where h is small and 1 + â · b̂ would cancel.
  let w;
  if (c >= 0) {
    w = hh / 2;
  } else if (vv >= SQ_MIN && vv > 1e-30 * hh) {
    w = vv / (1 - c);
  } else {
    // â × h is rounding noise, 0, or so small that its square underflows.
    nearlyOpposite(out, ax, ay, az, x, y, z, hx, hy, hz, c);
    return;
  }
  setUnit(out, x, y, z, w);
}

/**
 * The nearly-opposite branch of {@link Quat#fromUnitVectors} where |v|² = |â × h|² would
 * underflow or v is rounding noise (|v| <= 1e-15·|h|): measured with rescaling, a v that is
 * not noise gives q = (v/|v|, |v|/(1 − cos θ)) (the fast branch's q, whose length is 1 to
 * rounding here); noise means opposite to within 1e-15, see {@link oppositeArc}.
 * Does not notify.
 * @param {{ [index: number]: number }} out
 * @param {number} ax unit from
 * @param {number} ay
 * @param {number} az
 * @param {number} x â × h
 * @param {number} y
 * @param {number} z
 * @param {number} hx h = â + b̂
 * @param {number} hy
 * @param {number} hz
 * @param {number} c cos θ = â · b̂ (< 0)
 */
function nearlyOpposite(out, ax, ay, az, x, y, z, hx, hy, hz, c) {
  const vn = norm3Scaled(x, y, z);
  if (!(vn > 1e-15 * norm3Scaled(hx, hy, hz))) {
    oppositeArc(out, ax, ay, az);
    return;
  }
  // The direction from v divided by its largest component: vn itself may be subnormal, and
  // dividing by it would carry its rounding (up to ~1e-4 relative) into the axis.
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  const ux = x / m;
  const uy = y / m;
  const uz = z / m;
  const k = 1 / Math.sqrt(ux * ux + uy * uy + uz * uz);
  out[0] = ux * k;
  out[1] = uy * k;
  out[2] = uz * k;
  out[3] = vn / (1 - c);
}

/**
 * The opposite branch of {@link Quat#fromUnitVectors} (â × (â + b̂) is rounding noise, so
 * b̂ = −â to within 1e-15): the half turn about normalize(â × e), e the coordinate axis of
 * â's smallest |component| (x first on ties). Does not notify.
 * @param {{ [index: number]: number }} out
 * @param {number} ax unit from
 * @param {number} ay
 * @param {number} az
 */
function oppositeArc(out, ax, ay, az) {
  const bx = Math.abs(ax);
  const by = Math.abs(ay);
  const bz = Math.abs(az);
  let x;
  let y;
  let z;
  if (bx <= by && bx <= bz) {
    // â × (1, 0, 0)
    x = 0;
    y = az;
    z = -ay;
  } else if (by <= bz) {
    // â × (0, 1, 0)
    x = -az;
    y = 0;
    z = ax;
  } else {
    // â × (0, 0, 1)
    x = ay;
    y = -ax;
    z = 0;
  }
  setUnit(out, x, y, z, 0);
}

/**
 * out = (x, y, z, w) · (1 / |(x, y, z, w)|), for a non-zero vector whose squares neither
 * overflow nor underflow. Does not notify.
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 */
function setUnit(out, x, y, z, w) {
  const k = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = w * k;
}
