// Interpolation and distance between rotations, the bodies of Quat#slerp, Quat#nlerp,
// Quat#rotateTowards and Quat#angleTo (docs/lesson.md#interpolation, docs/rotations.md). The
// functions write plain [x, y, z, w] arrays and do not notify; the Quat methods do.
import { SQ_MIN, norm3Scaled } from './rangeSafe.js';

/**
 * out = slerp(out, q, t) (the body of {@link Quat#slerp}), normalised; no notification.
 * @param {{ [index: number]: number }} out holds the start rotation
 * @param {ArrayLike<number>} q
 * @param {number} t
 * @param {boolean} shortest
 */
export function slerpInto(out, q, t, shortest) {
  const ax = out[0];
  const ay = out[1];
  const az = out[2];
  const aw = out[3];
  let cos = ax * q[0] + ay * q[1] + az * q[2] + aw * q[3];
  let sign = 1; // -1: interpolate towards -q, the shorter arc
  if (shortest && cos < 0) {
    cos = -cos;
    sign = -1;
  }
  if (cos < -1 + 1e-6) {
    // Nearly or exactly opposite: only without `shortest` (or for non-unit input).
    slerpOpposite(out, q, t);
    return;
  }
  // Nearly parallel (cos > 1 - 1e-6): sin θ → 0 and the slerp weights lose precision;
  // lerp is exact enough.
  let s0 = 1 - t;
  let s1 = t;
  if (cos <= 1 - 1e-6) {
    // The slerp weights are sin((1 - t)θ) / sin θ and sin(tθ) / sin θ; the common factor
    // 1 / sin θ is left out, since the result is normalised below anyway.
    const theta = Math.acos(cos);
    s0 = Math.sin(s0 * theta);
    s1 = Math.sin(t * theta);
  }
  s1 *= sign;
  const x = s0 * ax + s1 * q[0];
  const y = s0 * ay + s1 * q[1];
  const z = s0 * az + s1 * q[2];
  const w = s0 * aw + s1 * q[3];
  // For unit inputs the length is about sin θ (1 on the lerp branch), at least ~0.0014;
  // only a zero input gives 0 (and then 0 · Infinity is NaN, as it should be for an
  // undefined interpolation).
  const k = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = w * k;
}

/**
 * The nearly-opposite branch of {@link slerpInto} (a · b < -1 + 1e-6, reached only without
 * `shortest`): out = slerp(out, b, t), normalised; no notification.
 * The angle θ between a and b is 2·atan2(|a - b|, |a + b|), accurate next to π (acos of a
 * cosine near -1 loses half the digits). The result is then as good as the input allows:
 * near π the arc itself moves by ε/|a + b| when a or b moves by one rounding error ε.
 * For a + b = 0 exactly the great circle is not unique: the path goes through
 * p = (-ay, ax, -aw, az) ⟂ a, along a → p → -a (K. Shoemake's construction).
 * @param {{ [index: number]: number }} out holds a
 * @param {ArrayLike<number>} b
 * @param {number} t
 */
function slerpOpposite(out, b, t) {
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  let bw = b[3];
  const ax = out[0];
  const ay = out[1];
  const az = out[2];
  const aw = out[3];
  const px = ax + bx;
  const py = ay + by;
  const pz = az + bz;
  const pw = aw + bw;
  const sum = Math.sqrt(px * px + py * py + pz * pz + pw * pw);
  let s0;
  let s1;
  if (sum === 0) {
    s0 = Math.cos(Math.PI * t);
    s1 = Math.sin(Math.PI * t);
    bx = -ay;
    by = ax;
    bz = -aw;
    bw = az;
  } else {
    const mx = ax - bx;
    const my = ay - by;
    const mz = az - bz;
    const mw = aw - bw;
    const theta = 2 * Math.atan2(Math.sqrt(mx * mx + my * my + mz * mz + mw * mw), sum);
    const sin = Math.sin(theta);
    s0 = Math.sin((1 - t) * theta) / sin;
    s1 = Math.sin(t * theta) / sin;
  }
  const x = s0 * ax + s1 * bx;
  const y = s0 * ay + s1 * by;
  const z = s0 * az + s1 * bz;
  const w = s0 * aw + s1 * bw;
  setNormalized(out, x, y, z, w);
}

/**
 * out = (x, y, z, w) / |(x, y, z, w)|; a zero vector stays zero. Does not notify.
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 */
export function setNormalized(out, x, y, z, w) {
  const l = Math.sqrt(x * x + y * y + z * z + w * w) || 1;
  out[0] = x / l;
  out[1] = y / l;
  out[2] = z / l;
  out[3] = w / l;
}

/**
 * The angle of the rotation between p and q (the body of {@link Quat#angleTo}).
 * @param {ArrayLike<number>} p
 * @param {ArrayLike<number>} q
 * @returns {number} in [0, π]
 */
export function angleBetween(p, q) {
  const px = p[0];
  const py = p[1];
  const pz = p[2];
  const pw = p[3];
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  const d = Math.abs(qw * pw + qx * px + qy * py + qz * pz); // |w r| = cos(θ/2)
  // Beyond 90° (cos(θ/2) < √½) acos is well conditioned and as accurate as the atan2 form
  // below, and cheaper: a fast path the bench keeps (docs/performance.md#angleto).
  if (d < Math.SQRT1_2) return 2 * Math.acos(d);
  // conj(q)·p = (qw pv − pw qv − qv × pv, qw pw + qv · pv)
  const x = qw * px - pw * qx - (qy * pz - qz * py);
  const y = qw * py - pw * qy - (qz * px - qx * pz);
  const z = qw * pz - pw * qz - (qx * py - qy * px);
  const s2 = x * x + y * y + z * z;
  // Below 2^-1000 the squares lose digits (angles under ~1e-150 rad): rescale first.
  if (!(s2 >= SQ_MIN)) return 2 * Math.atan2(norm3Scaled(x, y, z), d);
  // Up to 90°: 2·atan2(s, |w|) = 2·asin(s/|r|), well conditioned there.
  return 2 * Math.asin(Math.sqrt(s2 / (s2 + d * d)));
}

/**
 * The step of {@link Quat#rotateTowards}: out (holding p) turned towards q by at most
 * maxStep radians, normalised; no notification.
 * @param {{ [index: number]: number }} out holds p
 * @param {ArrayLike<number>} q
 * @param {number} maxStep radians, >= 0
 * @returns {boolean} false (out untouched) when q is within reach: the caller copies q
 */
export function turnTowards(out, q, maxStep) {
  const px = out[0];
  const py = out[1];
  const pz = out[2];
  const pw = out[3];
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  const x = qw * px - pw * qx - (qy * pz - qz * py);
  const y = qw * py - pw * qy - (qz * px - qx * pz);
  const z = qw * pz - pw * qz - (qx * py - qy * px);
  const c = qw * pw + qx * px + qy * py + qz * pz;
  const s2 = x * x + y * y + z * z;
  const s = s2 >= SQ_MIN ? Math.sqrt(s2) : norm3Scaled(x, y, z); // sin Ω
  const ac = Math.abs(c); // cos Ω
  const phi = maxStep / 2;
  const sinPhi = Math.sin(phi);
  const cosPhi = Math.cos(phi);
  // Within reach when Ω <= φ: φ >= π/2, or sin(φ − Ω) = sin φ cos Ω − cos φ sin Ω >= 0.
  if (phi >= Math.PI / 2 || ac * sinPhi >= s * cosPhi) return false;
  // The slerp weights sin(Ω − φ)/sin Ω = cos φ − cos Ω·sin φ/sin Ω and sin φ/sin Ω; out of
  // reach, sin φ/sin Ω < cos φ/cos Ω, so neither overflows even for a subnormal sin Ω (and
  // φ = 0 gives 0, where cos Ω/sin Ω alone would be Infinity).
  const s0 = cosPhi - (ac * sinPhi) / s;
  const s1 = (c < 0 ? -sinPhi : sinPhi) / s;
  const rx = s0 * px + s1 * qx;
  const ry = s0 * py + s1 * qy;
  const rz = s0 * pz + s1 * qz;
  const rw = s0 * pw + s1 * qw;
  const k = 1 / Math.sqrt(rx * rx + ry * ry + rz * rz + rw * rw);
  out[0] = rx * k;
  out[1] = ry * k;
  out[2] = rz * k;
  out[3] = rw * k;
  return true;
}
