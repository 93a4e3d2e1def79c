// The fallbacks for huge, tiny, zero and non-finite input, in one place (internal: not
// exported from gyrogl/math). Each textbook method of the math classes computes its formula
// first, on sums of squares in [SQ_MIN, SQ_MAX]; outside that range it calls one of these,
// which divide by the largest |component| m before squaring: |v| = m·|v/m|, and v/m has
// squares in [1, n] that neither overflow nor underflow.
import { checkEntries, checkFinite3 } from './rotationInput.js';

// Sums of squares in [SQ_MIN, SQ_MAX] are exact enough to use directly: no overflow, their
// reciprocals are normal numbers, and subnormal rounding of a smaller square costs under
// 2^-75 relative.
export const SQ_MIN = 2 ** -1000;
export const SQ_MAX = 2 ** 1000;

/**
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 * @returns {number} the largest absolute value of the four (NaN if one is NaN)
 */
export function maxAbs4(x, y, z, w) {
  return Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w));
}

/**
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 * @param {number} m the largest |component|, not 0
 * @returns {number} |(x, y, z, w) / m|², in [1, 4]
 */
export function sumSquaresOver(x, y, z, w, m) {
  x /= m;
  y /= m;
  z /= m;
  w /= m;
  return x * x + y * y + z * z + w * w;
}

/**
 * |(x, y)| for any input: m·|(x, y)/m|; 0 for zero; for a non-finite component Math.hypot's
 * answer (Infinity wins over NaN, as in IEEE 754).
 * @param {number} x
 * @param {number} y
 * @returns {number}
 */
export function norm2Scaled(x, y) {
  const m = Math.max(Math.abs(x), Math.abs(y));
  if (m === 0) return 0;
  if (!Number.isFinite(m)) return Math.hypot(x, y);
  x /= m;
  y /= m;
  return m * Math.sqrt(x * x + y * y);
}

/**
 * |(x, y, z)| for any input, as {@link norm2Scaled}.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {number}
 */
export function norm3Scaled(x, y, z) {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0) return 0;
  if (!Number.isFinite(m)) return Math.hypot(x, y, z);
  x /= m;
  y /= m;
  z /= m;
  return m * Math.sqrt(x * x + y * y + z * z);
}

/**
 * |(x, y, z, w)| for any input, as {@link norm2Scaled}.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 * @returns {number}
 */
export function norm4Scaled(x, y, z, w) {
  const m = maxAbs4(x, y, z, w);
  if (m === 0) return 0;
  if (!Number.isFinite(m)) return Math.hypot(x, y, z, w);
  return m * Math.sqrt(sumSquaresOver(x, y, z, w, m));
}

/**
 * out[o..o + 2] = (x, y, z) / |(x, y, z)|, for any finite size (a subnormal vector keeps its
 * direction, which its length rounded to the subnormal grid would not).
 * @param {{ [index: number]: number }} out
 * @param {number} o
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {boolean} false (out untouched) for a zero vector
 */
export function normalizeInto(out, o, x, y, z) {
  let l2 = x * x + y * y + z * z;
  if (!(l2 >= SQ_MIN && l2 <= SQ_MAX)) {
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (m === 0) return false;
    x /= m;
    y /= m;
    z /= m;
    l2 = x * x + y * y + z * z;
  }
  const l = Math.sqrt(l2);
  out[o] = x / l;
  out[o + 1] = y / l;
  out[o + 2] = z / l;
  return true;
}

/**
 * out[0..2] = v / |v|, for any finite non-zero v (huge or subnormal too), with the checks of
 * a conversion: the error names the public function and its argument.
 * @param {{ [index: number]: number }} out
 * @param {ArrayLike<number>} v
 * @param {string} fn the public function, e.g. 'Quat.fromAxisAngle'
 * @param {string} name its argument
 * @returns {{ [index: number]: number }} out
 * @throws {RangeError} if a component is not finite, or v is zero
 */
export function unitInto(out, v, fn, name) {
  const x = v[0];
  const y = v[1];
  const z = v[2];
  const l2 = x * x + y * y + z * z;
  if (l2 >= SQ_MIN && l2 <= SQ_MAX) {
    const k = 1 / Math.sqrt(l2);
    out[0] = x * k;
    out[1] = y * k;
    out[2] = z * k;
    return out;
  }
  // Not finite, zero, or of a size whose squares over- or underflow.
  checkFinite3(fn, name, v);
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0) {
    throw new RangeError(`${fn}: ${name} is (0, 0, 0), which has no direction; expected a non-zero vector`);
  }
  normalize3Scaled(out, x, y, z);
  return out;
}

/**
 * The slow branch of Vec3#normalize: v = (x, y, z)/m, then normalised. Zero stays as it is.
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 */
export function normalize3Scaled(out, x, y, z) {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0) return;
  x /= m;
  y /= m;
  z /= m;
  const inv = 1 / Math.sqrt(x * x + y * y + z * z);
  out[0] = x * inv;
  out[1] = y * inv;
  out[2] = z * inv;
}

/**
 * The slow branch of Quat#normalize and Vec4#normalize: u = q/m, then u/|u|.
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 * @returns {boolean} false (out untouched) for the zero vector
 */
export function normalize4Scaled(out, x, y, z, w) {
  const m = maxAbs4(x, y, z, w);
  if (m === 0) return false;
  const l = Math.sqrt(sumSquaresOver(x, y, z, w, m));
  out[0] = x / m / l;
  out[1] = y / m / l;
  out[2] = z / m / l;
  out[3] = w / m / l;
  return true;
}

/**
 * The slow branch of Quat#inverse: with u = q/m, q⁻¹ = conj(u) / (|u|²·m), divided in that
 * order so that nothing overflows before the end. Zero gives (-0, -0, -0, 0).
 * @param {{ [index: number]: number }} out
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} w
 */
export function inverse4Scaled(out, x, y, z, w) {
  const m = maxAbs4(x, y, z, w);
  if (m === 0) {
    out[0] = -x;
    out[1] = -y;
    out[2] = -z;
    out[3] = w;
    return;
  }
  const d = sumSquaresOver(x, y, z, w, m);
  out[0] = -(x / m / d) / m;
  out[1] = -(y / m / d) / m;
  out[2] = -(z / m / d) / m;
  out[3] = w / m / d / m;
}

/**
 * The slow branch of Quat#toAxisAngle: checks that the components are finite, then
 * axis = (v/mv) / |v/mv| with mv the largest of |x|, |y|, |z|, and angle =
 * 2·atan2(|v|/M, |w|/M) with M the largest of all four, so that neither a huge nor a
 * subnormal quaternion loses the direction or the angle. v = 0 gives axis (1, 0, 0), angle 0.
 * @param {{ [index: number]: number }} outAxis
 * @param {ArrayLike<number>} q [x, y, z, w]
 * @returns {number} the angle in [0, π]
 * @throws {RangeError} if a component is not finite
 */
export function axisAngleScaled(outAxis, q) {
  checkEntries('Quat.toAxisAngle', 'this', q, 4);
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const mv = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (mv === 0) {
    outAxis[0] = 1;
    outAxis[1] = 0;
    outAxis[2] = 0;
    return 0;
  }
  const ux = x / mv;
  const uy = y / mv;
  const uz = z / mv;
  const ul = Math.sqrt(ux * ux + uy * uy + uz * uz); // in [1, √3]
  const l = w < 0 ? -ul : ul;
  outAxis[0] = ux / l;
  outAxis[1] = uy / l;
  outAxis[2] = uz / l;
  const aw = Math.abs(w);
  const big = Math.max(mv, aw);
  return 2 * Math.atan2(ul * (mv / big), aw / big);
}

/**
 * The slow branch of Vec3#angle: each vector divided by its largest |component| (the angle
 * does not depend on the lengths), then atan2(|a × b|, a · b). 0 if either vector is zero.
 * @param {number} ax
 * @param {number} ay
 * @param {number} az
 * @param {number} bx
 * @param {number} by
 * @param {number} bz
 * @returns {number} the angle between a and b, in [0, π]
 */
export function angle3Scaled(ax, ay, az, bx, by, bz) {
  const ma = Math.max(Math.abs(ax), Math.abs(ay), Math.abs(az));
  const mb = Math.max(Math.abs(bx), Math.abs(by), Math.abs(bz));
  if (ma === 0 || mb === 0) return 0;
  ax /= ma;
  ay /= ma;
  az /= ma;
  bx /= mb;
  by /= mb;
  bz /= mb;
  const cx = ay * bz - az * by;
  const cy = az * bx - ax * bz;
  const cz = ax * by - ay * bx;
  return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
}

/**
 * The slow branch of the exponential map (rotationVector.js), for NaN, ±Infinity or a vector
 * whose squared length overflows: checks, then takes θ/2 = (m/2)·|v/m|, which is finite even
 * where θ itself would overflow.
 * @param {{ [index: number]: number }} out receives [x, y, z, w]
 * @param {ArrayLike<number>} v
 * @param {string} fn
 * @param {string} name
 */
export function expScaled(out, v, fn, name) {
  checkFinite3(fn, name, v);
  const x = v[0];
  const y = v[1];
  const z = v[2];
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  const ux = x / m;
  const uy = y / m;
  const uz = z / m;
  const l = Math.sqrt(ux * ux + uy * uy + uz * uz);
  const half = (m / 2) * l;
  const k = Math.sin(half) / l;
  out[0] = ux * k;
  out[1] = uy * k;
  out[2] = uz * k;
  out[3] = Math.cos(half);
}

/**
 * The slow branch of Mat4#decompose: the unit columns of the upper 3x3 of m into `rot`
 * (column-major 3x3) and the column lengths into `scale`, for columns of any finite size
 * (each is divided by its largest |component| first: 1/length itself overflows for a
 * subnormal column). A zero column stays zero with length 0.
 * @param {{ [index: number]: number }} rot 9 numbers
 * @param {{ [index: number]: number }} scale 3 numbers
 * @param {ArrayLike<number>} m column-major 4x4
 * @throws {RangeError} if an entry is not a finite number
 */
export function unitColumnsScaled(rot, scale, m) {
  for (let c = 0; c < 3; c++) {
    checkEntries('Mat4.decompose', 'm', m, 4 * c + 3, 'a finite number', 4 * c);
    const x = m[4 * c];
    const y = m[4 * c + 1];
    const z = m[4 * c + 2];
    const big = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    let l = 0;
    if (big > 0) {
      const ux = x / big;
      const uy = y / big;
      const uz = z / big;
      l = Math.sqrt(ux * ux + uy * uy + uz * uz); // in [1, √3]
      rot[3 * c] = ux / l;
      rot[3 * c + 1] = uy / l;
      rot[3 * c + 2] = uz / l;
    } else {
      rot[3 * c] = rot[3 * c + 1] = rot[3 * c + 2] = 0;
    }
    scale[c] = big * l;
  }
}
