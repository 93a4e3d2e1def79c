// Math under fuzz: fast-check over every public function of src/math with extreme finite
// values (±1e-300, ±1e300, -0, subnormals down to Number.MIN_VALUE, powers of two from
// 2^-1000 to 2^1000), angles up to 1e6 rad (and 1e300 rad), and non-orthonormal matrices
// (extreme and mirrored scale, shear, arbitrary entries) fed to eulerFromMat4, Euler,
// Mat4.getRotation and decompose; plus the documented errors for non-finite input.
//
// What "defined" means, per kind of function (finite input throughout):
// - Copies and setters (set, copy, fromArray, toArray, clone, identity, negate, conjugate,
//   transpose, equals, order): defined everywhere; values come back bit-for-bit, -0 included.
// - Inner-loop arithmetic (add, sub, multiply, divide, scale, dot, cross, lerp, smoothLerp,
//   applyMatrix3/4, scaleRotateMatrix4, applyQuaternion, squaredLen, squaredDistance,
//   Mat3/Mat4 multiply, premultiply, add, sub, multiplyScalar, translate, scale, determinant,
//   Quat multiply/dot): the style guide says these do not validate; they are defined where
//   no intermediate product overflows, tested with |x| ≤ 1e75 (four factors stay below
//   1e300) against gl-matrix; beyond that IEEE overflow to ±Infinity is the documented result.
// - Scale-free functions, whose exact result is representable for any finite non-zero
//   input (len, distance, normalize, Vec3.angle, Quat.normalize, Quat.inverse, fromAxisAngle,
//   toAxisAngle, Mat4.rotate, getScaling, getMaxScaleOnAxis, getRotation, decompose,
//   eulerFromQuat, eulerFromMat4, lookAt): defined over the whole finite range, so a vector
//   of 2^1000 or 2^-1000 must normalise to the same unit vector as its mantissa does, and a
//   subnormal one with integer ratios (k·MIN_VALUE) to the exact unit vector of those ratios.
// - Inverses (Mat3/Mat4 inverse, getNormalMatrix): defined when the determinant is a
//   non-zero finite float64 (subnormal included) and the inverse is representable; a zero
//   or non-finite determinant gives the documented zero matrix — never NaN or Infinity.
// - Angles (quatFromEuler, mat4FromEuler, Quat.fromEuler/rotateX/Y/Z, Mat3.rotate,
//   Mat4.rotate, Euler.reorder, isGimbalLocked): any finite angle; up to 1e6 rad the result
//   must match the product of elementary rotations built in this file to 1e-12, and for
//   any angle it must be a rotation (unit quaternion / orthonormal matrix).
// - Projections: fromPerspective for 0 < near < far ≤ 1e300 (or Infinity) and fov in (0, π);
//   fromOrthogonal for bounds within ±1e300 that differ.
//
// Functions that currently fail one of these are listed in KNOWN below with the exact fix;
// their properties run as `it.fails`, so this file stays green now and turns red (telling
// the math owner to move the entry out of KNOWN) as soon as the fix lands.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, vec2, vec3, vec4, mat3, mat4, quat } from 'gl-matrix';
import {
  Vec2,
  Vec3,
  Vec4,
  Mat3,
  Mat4,
  Quat,
  Euler,
  Color,
  quatFromEuler,
  eulerFromQuat,
  mat4FromEuler,
  eulerFromMat4,
  isGimbalLocked,
  parseSequence,
  EULER_SEQUENCES,
} from '../../src/math/index.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

const MIN = Number.MIN_VALUE; // 2^-1074, the smallest subnormal
const RUNS = { numRuns: 300 };
const QUICK = { numRuns: 100 };

// Functions known to break the contract above today; each value is the fix for the owner.
const KNOWN = {};

/** `it`, or `it.fails` for a property listed in KNOWN (see the header). */
const prop = (key) => {
  if (!(key in KNOWN)) return it;
  return it.fails;
};

// ---------------------------------------------------------------- generators

/** A mantissa-like component: zeros of both signs or 2^-20 ≤ |x| ≤ 2, so that 2^e·x stays normal. */
const digit = fc.oneof(
  {
    weight: 6,
    arbitrary: fc.double({ min: -2, max: 2, noNaN: true }).filter((x) => x === 0 || Math.abs(x) >= 2 ** -20),
  },
  { weight: 1, arbitrary: fc.constantFrom(0, -0, 1, -1, 0.5) },
);
/** Exact power-of-two scale 2^e, e in [-1000, 1000]: scaling by it is exact in float64. */
const pow2 = fc.integer({ min: -1000, max: 1000 }).map((e) => 2 ** e);
/** ±2^e, e in [-1000, 1000]. */
const signedPow2 = fc
  .tuple(fc.boolean(), fc.integer({ min: -1000, max: 1000 }))
  .map(([neg, e]) => (neg ? -1 : 1) * 2 ** e);
/** n-vector with at least one component of size ≥ 0.25 (a well-defined direction). */
const dir = (n) =>
  fc.array(digit, { minLength: n, maxLength: n }).filter((d) => d.some((x) => Math.abs(x) >= 0.25));
/** Integer multiples of MIN_VALUE: exact subnormals whose ratios are exact. */
const subnormalInts = (n) =>
  fc
    .array(fc.integer({ min: -(2 ** 20), max: 2 ** 20 }), { minLength: n, maxLength: n })
    .filter((k) => k.some((x) => x !== 0));
/** Moderate values for the inner-loop arithmetic: |x| ≤ 1e75, plus the tiny ones and -0. */
const moderate = fc.oneof(
  { weight: 5, arbitrary: fc.double({ min: -1e75, max: 1e75, noNaN: true }) },
  { weight: 2, arbitrary: fc.double({ min: -10, max: 10, noNaN: true }) },
  {
    weight: 1,
    arbitrary: fc.constantFrom(0, -0, 1e-300, -1e-300, MIN, -MIN, 1e-310, 2.2250738585072014e-308),
  },
);
const mvec = (n) => fc.array(moderate, { minLength: n, maxLength: n });
/** Any finite double, including the extremes. */
const anyFinite = fc.oneof(
  fc.double({ noNaN: true, noDefaultInfinity: true }),
  fc.constantFrom(
    0,
    -0,
    1e-300,
    -1e-300,
    1e300,
    -1e300,
    MIN,
    -MIN,
    1e-310,
    Number.MAX_VALUE,
    -Number.MAX_VALUE,
  ),
);
/** Angles: ordinary, up to ±1e6 rad, exact multiples of π/2 near 1e6, and a few huge ones. */
const angle = fc.oneof(
  { weight: 3, arbitrary: fc.double({ min: -7, max: 7, noNaN: true }) },
  { weight: 3, arbitrary: fc.double({ min: -1e6, max: 1e6, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(1e6, -1e6, 0, -0, 318309 * Math.PI, 1e-300, MIN) },
);
const hugeAngle = fc.oneof(angle, fc.double({ min: -1e300, max: 1e300, noNaN: true }));
/** A unit quaternion (normalised in the test, from a well-defined direction). */
const unitQuat = dir(4).map((d) => {
  const l = Math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2 + d[3] ** 2);
  return d.map((x) => x / l);
});
const seq = fc.constantFrom(...EULER_SEQUENCES);
const order = fc.constantFrom('XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX');

// ---------------------------------------------------------------- closed forms (oracles)

const hyp = (d) => Math.sqrt(d.reduce((s, x) => s + x * x, 0)); // on mantissas only
const unit = (d) => d.map((x) => x / hyp(d));
const allFinite = (a) => Array.from(a).every((x) => Number.isFinite(x));
const maxAbsDiff = (a, b) => Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));

/** Column-major 3x3 of a unit quaternion (docs/lesson.md#quaternion-matrix). */
function rotOfQuat([x, y, z, w]) {
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y),
  ]; // prettier-ignore
}
/** Elementary rotation about axis k (0 = x) by t, column-major 3x3 (docs/lesson.md#elementary-rotations). */
function elementary(k, t) {
  const c = Math.cos(t);
  const s = Math.sin(t);
  if (k === 0) return [1, 0, 0, 0, c, s, 0, -s, c];
  if (k === 1) return [c, 0, -s, 0, 1, 0, s, 0, c];
  return [c, s, 0, -s, c, 0, 0, 0, 1];
}
function mul3(a, b) {
  const o = new Array(9).fill(0);
  for (let c = 0; c < 3; c++)
    for (let r = 0; r < 3; r++) for (let k = 0; k < 3; k++) o[3 * c + r] += a[3 * k + r] * b[3 * c + k];
  return o;
}
/** R of an Euler sequence: R1·R2·R3 (intrinsic, uppercase) or R3·R2·R1 (extrinsic). */
function eulerMatrix(angles, s) {
  const axes = [...s.toUpperCase()].map((ch) => ch.charCodeAt(0) - 88);
  const R = axes.map((k, i) => elementary(k, angles[i]));
  return s === s.toUpperCase() ? mul3(mul3(R[0], R[1]), R[2]) : mul3(mul3(R[2], R[1]), R[0]);
}
/** Upper 3x3 of a column-major 4x4. */
const upper = (m) => [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
/** max |RᵀR - I| for a column-major 3x3. */
function orthoError(R) {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let d = 0;
      for (let k = 0; k < 3; k++) d += R[3 * i + k] * R[3 * j + k];
      worst = Math.max(worst, Math.abs(d - (i === j ? 1 : 0)));
    }
  }
  return worst;
}
const det3 = (m) =>
  m[0] * (m[4] * m[8] - m[5] * m[7]) -
  m[3] * (m[1] * m[8] - m[2] * m[7]) +
  m[6] * (m[1] * m[5] - m[2] * m[4]);
/** Canonical ranges of eulerFromQuat/eulerFromMat4 for sequence s. */
function inCanonicalRange(a, s) {
  const proper = s[0].toUpperCase() === s[2].toUpperCase();
  const [lo, hi] = proper ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
  return (
    Math.abs(a[0]) <= Math.PI + 1e-15 &&
    Math.abs(a[2]) <= Math.PI + 1e-15 &&
    a[1] >= lo - 1e-15 &&
    a[1] <= hi + 1e-15
  );
}

// ---------------------------------------------------------------- copies and setters

describe('copies and setters keep every finite value bit for bit', () => {
  it('Vec2/Vec3/Vec4/Quat/Euler/Color: set, copy, fromArray, toArray, clone, equals', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 4, maxLength: 4 }), (a) => {
        const same = (x, n) =>
          Array.from(x)
            .slice(0, n)
            .every((v, i) => Object.is(v, a[i]));
        for (const [C, n] of [
          [Vec2, 2],
          [Vec3, 3],
          [Vec4, 4],
          [Quat, 4],
          [Euler, 3],
          [Color, 3],
        ]) {
          const v = new C();
          if (C === Color) v.set(a[0], a[1], a[2]);
          else v.set(...a.slice(0, n));
          expect(same(v, n)).toBe(true);
          expect(same(new C().copy(v), n)).toBe(true);
          expect(same(v.clone(), n)).toBe(true);
          if (C !== Color) {
            expect(same(v.toArray(new Float64Array(n)), n)).toBe(true);
            expect(same(new C().fromArray([...a]), n)).toBe(true);
            expect(v.equals(v.clone())).toBe(true);
          }
        }
      }),
      RUNS,
    );
  });

  it('Mat3/Mat4: set, copy, fromArray, toArray, clone, transpose twice, identity', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 16, maxLength: 16 }), (a) => {
        for (const [C, n] of [
          [Mat3, 9],
          [Mat4, 16],
        ]) {
          const m = new C().fromArray(a);
          expect(Array.from(m).every((v, i) => Object.is(v, a[i]))).toBe(true);
          expect(m.clone().equals(m)).toBe(true);
          expect(new C().copy(m).transpose().transpose().equals(m)).toBe(true);
          expect(Array.from(m.toArray(new Float64Array(n))).every((v, i) => Object.is(v, a[i]))).toBe(true);
          expect(Array.from(new C().identity())).toEqual(
            n === 9 ? [1, 0, 0, 0, 1, 0, 0, 0, 1] : Array.from(mat4.create()),
          );
        }
      }),
      QUICK,
    );
  });

  it('negate, conjugate and Vec inverse are exact; Euler order is kept', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 4, maxLength: 4 }), order, (a, o) => {
        expect(Array.from(new Vec3(...a.slice(0, 3)).negate())).toEqual(a.slice(0, 3).map((x) => -x));
        expect(Array.from(new Quat(...a).conjugate())).toEqual([-a[0], -a[1], -a[2], a[3]]);
        // 1/x is finite wherever |x| ≥ 2^-1024 (below that the reciprocal is not representable).
        const v = new Vec2(a[0], a[1]).inverse();
        for (let i = 0; i < 2; i++)
          if (Math.abs(a[i]) >= 2 ** -1023) expect(Number.isFinite(v[i])).toBe(true);
        const e = new Euler(a[0], a[1], a[2], o);
        expect(e.order).toBe(o);
        expect(Array.from(e)).toEqual(a.slice(0, 3));
      }),
      RUNS,
    );
  });
});

// ---------------------------------------------------------------- inner-loop arithmetic

describe('inner-loop arithmetic with |x| ≤ 1e75 is finite and matches gl-matrix', () => {
  // Relative to the largest expected entry, allowing a few units of the subnormal grid.
  const rel = (got, want) => {
    const scale = Math.max(MIN, ...Array.from(want, Math.abs));
    return Math.max(0, maxAbsDiff(got, want) - 8 * MIN) / scale;
  };

  it('Vec2, Vec3, Vec4: add, sub, multiply, divide, scale, dot, cross, lerp, negate, squaredLen, squaredDistance', () => {
    property(
      fc.property(mvec(4), mvec(4), moderate, fc.double({ min: -1, max: 2, noNaN: true }), (a, b, s, t) => {
        for (const [C, gl, n] of [
          [Vec2, vec2, 2],
          [Vec3, vec3, 3],
          [Vec4, vec4, 4],
        ]) {
          const x = a.slice(0, n);
          const y = b.slice(0, n);
          const o = gl.create();
          const checks = [
            [new C(...x).add(y), gl.add(o, x, y)],
            [new C(...x).scale(s), gl.scale(gl.create(), x, s)],
            [new C(...x).lerp(y, t), gl.lerp(gl.create(), x, y, t)],
          ];
          if (C !== Vec4) {
            checks.push([new C(...x).sub(y), gl.subtract(gl.create(), x, y)]);
            checks.push([new C(...x).multiply(y), gl.multiply(gl.create(), x, y)]);
            // Division by components of size ≥ 1e-75 keeps the quotient below 1e150.
            const d = y.map((v) => (Math.abs(v) >= 1e-75 ? v : 1));
            checks.push([new C(...x).divide(d), gl.divide(gl.create(), x, d)]);
          }
          for (const [got, want] of checks) {
            expect(allFinite(got)).toBe(true);
            expect(rel(got, want)).toBeLessThanOrEqual(4e-15);
          }
          const dot = new C(...x).dot(y);
          expect(Number.isFinite(dot)).toBe(true);
          expect(Math.abs(dot - gl.dot(x, y))).toBeLessThanOrEqual(
            1e-15 * Math.max(1e-300, ...x.map((v, i) => Math.abs(v * y[i]))) * n,
          );
          if (C !== Vec4) {
            expect(Number.isFinite(new C(...x).squaredLen())).toBe(true);
            expect(Number.isFinite(new C(...x).squaredDistance(y))).toBe(true);
          }
        }
        const c = new Vec3(a[0], a[1], a[2]).cross(b.slice(0, 3));
        expect(allFinite(c)).toBe(true);
        expect(rel(c, vec3.cross(vec3.create(), a.slice(0, 3), b.slice(0, 3)))).toBeLessThanOrEqual(4e-15);
        expect(Number.isFinite(new Vec2(a[0], a[1]).cross([b[0], b[1]]))).toBe(true);
      }),
      RUNS,
    );
  });

  it('applyMatrix3/4, scaleRotateMatrix4, applyQuaternion, smoothLerp', () => {
    const small = fc.double({ min: -1e50, max: 1e50, noNaN: true });
    property(
      fc.property(
        fc.array(small, { minLength: 3, maxLength: 3 }),
        fc.array(fc.double({ min: -1e20, max: 1e20, noNaN: true }), { minLength: 16, maxLength: 16 }),
        unitQuat,
        fc.double({ min: 0, max: 50, noNaN: true }),
        fc.double({ min: 0, max: 10, noNaN: true }),
        (v, m, q, decay, dt) => {
          const m3 = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
          expect(
            rel(new Vec3(...v).applyMatrix3(m3), vec3.transformMat3(vec3.create(), v, m3)),
          ).toBeLessThanOrEqual(1e-12);
          // The perspective divide by w is defined when w is not vanishingly small (w = 0 counts as 1).
          const w = m[3] * v[0] + m[7] * v[1] + m[11] * v[2] + m[15];
          if (w === 0 || Math.abs(w) >= 1e-200) {
            expect(allFinite(new Vec3(...v).applyMatrix4(m))).toBe(true);
            expect(allFinite(new Vec3(...v).scaleRotateMatrix4(m))).toBe(true);
          }
          expect(allFinite(new Vec4(...v, 1).applyMatrix4(m))).toBe(true);
          expect(allFinite(new Vec2(v[0], v[1]).applyMatrix3(m3))).toBe(true);
          expect(allFinite(new Vec2(v[0], v[1]).applyMatrix4(m))).toBe(true);
          const r = new Vec3(...v).applyQuaternion(q);
          expect(rel(r, vec3.transformQuat(vec3.create(), v, q))).toBeLessThanOrEqual(1e-13);
          // A rotation keeps the length.
          expect(Math.abs(hyp(r.map((x) => x / 1e50)) - hyp(v.map((x) => x / 1e50)))).toBeLessThanOrEqual(
            1e-13 * (1 + hyp(v.map((x) => x / 1e50))),
          );
          const s = new Vec3(...v).smoothLerp([0, 0, 0], decay, dt);
          for (let i = 0; i < 3; i++) expect(Math.abs(s[i])).toBeLessThanOrEqual(Math.abs(v[i]));
        },
      ),
      RUNS,
    );
  });

  it('Mat3 and Mat4: multiply, premultiply, add, sub, multiplyScalar, translate, scale, determinant', () => {
    const entry = fc.double({ min: -1e75, max: 1e75, noNaN: true });
    property(
      fc.property(
        fc.array(entry, { minLength: 16, maxLength: 16 }),
        fc.array(entry, { minLength: 16, maxLength: 16 }),
        fc.array(fc.double({ min: -1e60, max: 1e60, noNaN: true }), { minLength: 3, maxLength: 3 }),
        (a, b, v) => {
          const relM = (got, want) =>
            Math.max(0, maxAbsDiff(got, want) - 8 * MIN) / Math.max(MIN, ...Array.from(want, Math.abs));
          const A = new Mat4().fromArray(a);
          const B = new Mat4().fromArray(b);
          // Products of 1e75 entries reach 1e150 per term: finite, and equal to gl-matrix's.
          expect(relM(new Mat4().multiply(A, B), mat4.multiply(mat4.create(), a, b))).toBeLessThanOrEqual(
            1e-14,
          );
          expect(relM(A.clone().premultiply(B), mat4.multiply(mat4.create(), b, a))).toBeLessThanOrEqual(
            1e-14,
          );
          expect(relM(new Mat4().add(A, B), mat4.add(mat4.create(), a, b))).toBeLessThanOrEqual(4e-15);
          expect(relM(new Mat4().sub(A, B), mat4.subtract(mat4.create(), a, b))).toBeLessThanOrEqual(4e-15);
          expect(allFinite(A.clone().multiplyScalar(1e100))).toBe(true);
          const sv = v.map((x) => x / 1e40); // scale factors up to 1e20 keep entries below 1e95
          expect(relM(A.clone().translate(v), mat4.translate(mat4.create(), a, v))).toBeLessThanOrEqual(
            1e-13,
          );
          expect(relM(A.clone().scale(sv), mat4.scale(mat4.create(), a, sv))).toBeLessThanOrEqual(4e-15);
          expect(Number.isFinite(A.determinant())).toBe(true);
          const a3 = a.slice(0, 9);
          const b3 = b.slice(0, 9);
          const A3 = new Mat3().fromArray(a3);
          expect(relM(new Mat3().multiply(A3, b3), mat3.multiply(mat3.create(), a3, b3))).toBeLessThanOrEqual(
            1e-14,
          );
          expect(relM(A3.clone().premultiply(b3), mat3.multiply(mat3.create(), b3, a3))).toBeLessThanOrEqual(
            1e-14,
          );
          expect(allFinite(new Mat3().add(A3, b3))).toBe(true);
          expect(allFinite(new Mat3().sub(A3, b3))).toBe(true);
          expect(allFinite(A3.clone().multiplyScalar(-1e100))).toBe(true);
          expect(allFinite(A3.clone().translate([v[0], v[1]]))).toBe(true);
          expect(allFinite(A3.clone().scale([sv[0], sv[1]]))).toBe(true);
          expect(Number.isFinite(A3.determinant())).toBe(true);
          expect(allFinite(new Mat3().fromMatrix4(A))).toBe(true);
          expect(allFinite(new Mat3().fromBasis(a3.slice(0, 3), a3.slice(3, 6), a3.slice(6, 9)))).toBe(true);
        },
      ),
      QUICK,
    );
  });

  it('Quat multiply, premultiply and dot of unit quaternions stay unit and match gl-matrix', () => {
    property(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const p = new Quat(...a).multiply(b);
        expect(maxAbsDiff(p, quat.multiply(quat.create(), a, b))).toBeLessThanOrEqual(4e-15);
        expect(Math.abs(p.len() - 1)).toBeLessThanOrEqual(1e-14);
        expect(
          maxAbsDiff(new Quat(...a).premultiply(b), quat.multiply(quat.create(), b, a)),
        ).toBeLessThanOrEqual(4e-15);
        expect(Math.abs(new Quat(...a).dot(b))).toBeLessThanOrEqual(1 + 1e-15);
      }),
      RUNS,
    );
  });
});

// ---------------------------------------------------------------- scale-free functions

describe('scale-free functions are defined over the whole finite range', () => {
  prop('Vec2/Vec3/Vec4.len, distance')('Vec2/Vec3/Vec4.len, distance of 2^e·d equal 2^e·|d|', () => {
    property(
      fc.property(dir(4), pow2, (d, s) => {
        for (const [C, n] of [
          [Vec2, 2],
          [Vec3, 3],
          [Vec4, 4],
        ]) {
          const x = d.slice(0, n);
          if (!x.some((c) => Math.abs(c) >= 0.25)) continue;
          const want = hyp(x) * s;
          const v = new C(...x.map((c) => c * s));
          expect(Math.abs(v.len() - want) / want).toBeLessThanOrEqual(1e-15);
          if (C !== Vec4) {
            expect(Math.abs(v.distance(new C()) - want) / want).toBeLessThanOrEqual(1e-15);
          }
        }
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 1, 1], 2 ** 1000],
          [[1, 1, 1, 1], 2 ** -1000],
        ],
      },
    );
  });

  prop('Vec2/Vec3/Vec4.normalize')('Vec2/Vec3/Vec4.normalize of 2^e·d is the unit vector of d', () => {
    property(
      fc.property(dir(4), pow2, (d, s) => {
        for (const [C, n] of [
          [Vec2, 2],
          [Vec3, 3],
          [Vec4, 4],
        ]) {
          const x = d.slice(0, n);
          if (!x.some((c) => Math.abs(c) >= 0.25)) continue;
          const v = new C(...x.map((c) => c * s)).normalize();
          expect(maxAbsDiff(v, unit(x))).toBeLessThanOrEqual(1e-15);
        }
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 1, 1], 2 ** 1000],
          [[1, 1, 1, 1], 2 ** -1000],
        ],
      },
    );
  });

  prop('Vec2/Vec3/Vec4.normalize')('normalize of subnormal k·MIN vectors is the unit vector of k', () => {
    property(
      fc.property(subnormalInts(3), (k) => {
        const v = new Vec3(...k.map((x) => x * MIN)).normalize();
        expect(maxAbsDiff(v, unit(k))).toBeLessThanOrEqual(1e-15);
      }),
      { ...RUNS, examples: [[[3, 4, 0]]] },
    );
  });

  it('normalize keeps a zero vector zero (both signs of zero)', () => {
    expect(Array.from(new Vec3(0, -0, 0).normalize())).toEqual([0, -0, 0]);
    expect(Array.from(new Vec2(-0, 0).normalize())).toEqual([-0, 0]);
    expect(Array.from(new Vec4(0, 0, 0, 0).normalize())).toEqual([0, 0, 0, 0]);
  });

  prop('Vec3.transformDirection')('Vec3.transformDirection of a 2^e direction is unit', () => {
    property(
      fc.property(dir(3), pow2, unitQuat, (d, s, q) => {
        const m = mat4.fromQuat(mat4.create(), q);
        const v = new Vec3(...d.map((c) => c * s)).transformDirection(m);
        expect(maxAbsDiff(v, vec3.transformQuat(vec3.create(), unit(d), q))).toBeLessThanOrEqual(1e-14);
      }),
      { ...RUNS, examples: [[[1, 1, 1], 2 ** 1000, [0, 0, 0, 1]]] },
    );
  });

  prop('Vec3.angle')('Vec3.angle of 2^e1·a and 2^e2·b is the angle of a and b', () => {
    property(
      fc.property(dir(3), dir(3), pow2, pow2, (a, b, s1, s2) => {
        const c = vec3.cross(vec3.create(), a, b);
        const want = Math.atan2(hyp(Array.from(c)), vec3.dot(a, b));
        const got = new Vec3(...a.map((x) => x * s1)).angle(b.map((x) => x * s2));
        expect(Math.abs(got - want)).toBeLessThanOrEqual(1e-14);
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 0], [1, 1, 0], 2 ** 1000, 2 ** 1000],
          [[1, 0, 0], [0, 1, 0], 2 ** -700, 2 ** -700],
        ],
      },
    );
  });

  prop('Quat.normalize')(
    'Quat.normalize of 2^e·d is the unit quaternion of d; zero gives the identity',
    () => {
      property(
        fc.property(dir(4), pow2, (d, s) => {
          const q = new Quat(...d.map((c) => c * s)).normalize();
          expect(maxAbsDiff(q, unit(d))).toBeLessThanOrEqual(1e-15);
          expect(
            Math.abs(new Quat(...d.map((c) => c * s)).len() - hyp(d) * s) / (hyp(d) * s),
          ).toBeLessThanOrEqual(1e-15);
        }),
        { ...RUNS, examples: [[[1, 1, 1, 1], 2 ** 1000]] },
      );
      expect(Array.from(new Quat(0, 0, 0, 0).normalize())).toEqual([0, 0, 0, 1]);
    },
  );

  prop('Quat.inverse')('Quat.inverse of 2^e·d: q·q⁻¹ = 1', () => {
    property(
      fc.property(dir(4), fc.integer({ min: -1000, max: 1000 }), (d, e) => {
        const q = new Quat(...d.map((c) => c * 2 ** e));
        const inv = new Quat().inverse(q);
        expect(allFinite(inv)).toBe(true);
        // Expected: conj(d) / |d|² · 2^-e, computed on the mantissa.
        const l2 = d.reduce((s, x) => s + x * x, 0);
        const want = [-d[0], -d[1], -d[2], d[3]].map((x) => (x / l2) * 2 ** -e);
        expect(
          maxAbsDiff(
            inv.map((x) => x * 2 ** e),
            want.map((x) => x * 2 ** e),
          ),
        ).toBeLessThanOrEqual(1e-14);
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 1, 1], 1000],
          [[1, 1, 1, 1], -1000],
        ],
      },
    );
    expect(Array.from(new Quat(0, 0, 0, 0).inverse())).toEqual([-0, -0, -0, 0]);
  });

  prop('Quat.fromAxisAngle')('Quat.fromAxisAngle with an axis of any size, subnormal included', () => {
    property(
      fc.property(
        fc.oneof(
          dir(3).chain((d) => pow2.map((s) => [d, d.map((c) => c * s)])),
          subnormalInts(3).map((k) => [k, k.map((c) => c * MIN)]),
        ),
        angle,
        ([d, axis], a) => {
          const q = new Quat().fromAxisAngle(axis, a);
          const u = unit(d);
          const want = [...u.map((c) => c * Math.sin(a / 2)), Math.cos(a / 2)];
          expect(maxAbsDiff(q, want)).toBeLessThanOrEqual(1e-15);
        },
      ),
      {
        ...RUNS,
        examples: [
          [
            [
              [1, 1, 0],
              [MIN, MIN, 0],
            ],
            1,
          ],
        ],
      },
    );
  });

  prop('Quat.toAxisAngle')('Quat.toAxisAngle of any finite quaternion: unit axis, angle in [0, π]', () => {
    property(
      fc.property(
        fc.oneof(
          dir(4).chain((d) => pow2.map((s) => [d, d.map((c) => c * s)])),
          subnormalInts(4).map((k) => [k, k.map((c) => c * MIN)]),
        ),
        ([d, q]) => {
          const axis = [0, 0, 0];
          const a = new Quat(...q).toAxisAngle(axis);
          expect(a).toBeGreaterThanOrEqual(0);
          expect(a).toBeLessThanOrEqual(Math.PI);
          const v = d.slice(0, 3);
          if (v.every((c) => c === 0)) {
            expect(axis).toEqual([1, 0, 0]);
            return;
          }
          const sign = d[3] < 0 ? -1 : 1;
          expect(
            maxAbsDiff(
              axis,
              unit(v).map((c) => c * sign),
            ),
          ).toBeLessThanOrEqual(1e-15);
          expect(Math.abs(a - 2 * Math.atan2(hyp(v), Math.abs(d[3])))).toBeLessThanOrEqual(1e-14);
        },
      ),
      {
        ...RUNS,
        examples: [
          [
            [
              [1, 1, 0, 1],
              [MIN, MIN, 0, MIN],
            ],
          ],
        ],
      },
    );
  });

  prop('Mat4.rotate')('Mat4.rotate: any axis size, angles to 1e6 rad, equals Rodrigues', () => {
    property(
      fc.property(
        fc.oneof(
          dir(3).chain((d) => pow2.map((s) => [d, d.map((c) => c * s)])),
          subnormalInts(3).map((k) => [k, k.map((c) => c * MIN)]),
        ),
        angle,
        ([d, axis], a) => {
          const m = new Mat4().rotate(a, axis);
          const want = mat4.fromRotation(mat4.create(), a, unit(d));
          expect(maxAbsDiff(m, want)).toBeLessThanOrEqual(4e-15);
          expect(orthoError(upper(m))).toBeLessThanOrEqual(4e-15);
        },
      ),
      {
        ...RUNS,
        examples: [
          [
            [
              [1, 1, 0],
              [MIN, MIN, 0],
            ],
            1,
          ],
        ],
      },
    );
  });

  /** R·diag(s) as a column-major 4x4 with translation t, from a unit quaternion. */
  const rotScale = (q, s, t = [0, 0, 0]) => {
    const R = rotOfQuat(q);
    return [
      R[0] * s[0],
      R[1] * s[0],
      R[2] * s[0],
      0,
      R[3] * s[1],
      R[4] * s[1],
      R[5] * s[1],
      0,
      R[6] * s[2],
      R[7] * s[2],
      R[8] * s[2],
      0,
      ...t,
      1,
    ];
  };
  /** The rotation decompose/getRotation must find for R·diag(s): the x column absorbs a mirror. */
  const expectedRotation = (q, s) => {
    const R = rotOfQuat(q);
    const sign = s.map(Math.sign);
    const mirror = sign[0] * sign[1] * sign[2] < 0;
    const f = [mirror ? -sign[0] : sign[0], sign[1], sign[2]];
    return R.map((x, i) => x * f[Math.floor(i / 3)]);
  };

  prop('Mat4.getRotation, decompose')(
    'getRotation and decompose of R·S with scales ±2^-1000 … ±2^1000, mirrors included',
    () => {
      property(
        fc.property(unitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
          const M = new Mat4().fromArray(rotScale(q, s, [1e300, -5, MIN]));
          const r = new Quat();
          M.getRotation(r);
          expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
          expect(maxAbsDiff(rotOfQuat(r), expectedRotation(q, s))).toBeLessThanOrEqual(1e-12);
          const r2 = new Quat();
          const pos = [0, 0, 0];
          const scale = [0, 0, 0];
          M.decompose(r2, pos, scale);
          expect(pos).toEqual([1e300, -5, MIN]);
          expect(maxAbsDiff(rotOfQuat(r2), expectedRotation(q, s))).toBeLessThanOrEqual(1e-12);
          const mirror = Math.sign(s[0]) * Math.sign(s[1]) * Math.sign(s[2]) < 0; // the product may underflow
          for (let i = 0; i < 3; i++) {
            const want = Math.abs(s[i]) * (i === 0 && mirror ? -1 : 1);
            expect(Math.abs(scale[i] - want) / Math.abs(want)).toBeLessThanOrEqual(1e-15);
          }
        }),
        { ...RUNS, examples: [[unit([1, 2, 3, 4]), [-(2 ** 600), 2 ** 600, 2 ** 600]]] },
      );
    },
  );

  prop('Mat4.getRotation, decompose')(
    'getRotation of a matrix with a subnormal column is a unit quaternion',
    () => {
      property(
        fc.property(unitQuat, fc.integer({ min: 1, max: 2 ** 30 }), (q, k) => {
          const r = new Quat();
          new Mat4().fromArray(rotScale(q, [k * MIN, 1, 1])).getRotation(r);
          expect(allFinite(r)).toBe(true);
          expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
        }),
        QUICK,
      );
    },
  );

  it('getRotation of a sheared or arbitrary finite matrix is a finite unit quaternion', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 16, maxLength: 16 }), (a) => {
        // Columns scaled into a moderate range first, so that this property is about shape, not size.
        const m = a.map((x, i) => (i % 4 === 3 || i >= 12 ? x : x / 1e300));
        const r = new Quat();
        try {
          new Mat4().fromArray(m).getRotation(r);
        } catch (err) {
          // Only the subnormal-column case (listed in KNOWN) may throw.
          expect(String(err)).toMatch(/fromMatrix3: m\[\d\] is (Infinity|-Infinity|NaN)/);
          return;
        }
        expect(allFinite(r)).toBe(true);
        if (r.some((x) => x !== 0)) expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
      }),
      RUNS,
    );
  });

  prop('Mat4.getMaxScaleOnAxis')(
    'getScaling and getMaxScaleOnAxis are the column lengths, for any scale',
    () => {
      property(
        fc.property(unitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
          const M = new Mat4().fromArray(rotScale(q, s));
          const sc = [0, 0, 0];
          M.getScaling(sc);
          for (let i = 0; i < 3; i++)
            expect(Math.abs(sc[i] - Math.abs(s[i])) / Math.abs(s[i])).toBeLessThanOrEqual(4e-15);
          const want = Math.max(...s.map(Math.abs));
          expect(Math.abs(M.getMaxScaleOnAxis() - want) / want).toBeLessThanOrEqual(4e-15);
        }),
        {
          ...RUNS,
          examples: [
            [
              [0, 0, 0, 1],
              [2 ** 600, 1, 1],
            ],
          ],
        },
      );
    },
  );

  prop('Mat4.lookAt')('lookAt: orthonormal for far-apart eye/target and an up of any size', () => {
    const far = fc.array(fc.double({ min: -1e300, max: 1e300, noNaN: true }), { minLength: 3, maxLength: 3 });
    property(
      fc.property(
        far,
        far,
        fc.oneof(
          dir(3).chain((d) => pow2.map((s) => d.map((c) => c * s))),
          subnormalInts(3).map((k) => k.map((c) => c * MIN)),
        ),
        (eye, target, up) => {
          const m = new Mat4().lookAt(eye, target, up);
          expect(allFinite(m)).toBe(true);
          expect(orthoError(upper(m))).toBeLessThanOrEqual(1e-13);
          expect(det3(upper(m))).toBeGreaterThan(0);
          const back = eye.map((x, i) => x - target[i]); // within ±1e300 the difference cannot overflow
          if (back.some((x) => x !== 0)) {
            expect(
              maxAbsDiff([m[8], m[9], m[10]], unit(back.map((x) => x / Math.max(...back.map(Math.abs))))),
            ).toBeLessThanOrEqual(1e-14);
          }
        },
      ),
      {
        ...RUNS,
        examples: [
          [
            [0, 0, 5],
            [0, 0, 0],
            [MIN, MIN, 0],
          ],
        ],
      },
    );
  });
});

// ---------------------------------------------------------------- inverses

describe('inverses are finite, and right when the determinant is representable', () => {
  /** T·R·S with scales 2^e (e in [lo, hi]); its inverse S⁻¹·Rᵀ·T⁻¹ in closed form. */
  const affine = (lo, hi) =>
    fc.tuple(
      unitQuat,
      fc.array(fc.integer({ min: lo, max: hi }), { minLength: 3, maxLength: 3 }),
      fc.array(fc.double({ min: -1e3, max: 1e3, noNaN: true }), { minLength: 3, maxLength: 3 }),
    );
  /** `tol`: relative accuracy expected (a subnormal determinant carries fewer bits). */
  const check4 =
    (tol) =>
    ([q, e, t]) => {
      const s = e.map((k) => 2 ** k);
      const R = rotOfQuat(q);
      const M = [
        R[0] * s[0],
        R[1] * s[0],
        R[2] * s[0],
        0,
        R[3] * s[1],
        R[4] * s[1],
        R[5] * s[1],
        0,
        R[6] * s[2],
        R[7] * s[2],
        R[8] * s[2],
        0,
        ...t,
        1,
      ];
      const inv = new Mat4().inverse(M);
      expect(allFinite(inv)).toBe(true);
      // Row i of S⁻¹Rᵀ is column i of R divided by s_i; compare row by row, relative to 1/s_i.
      for (let i = 0; i < 3; i++) {
        const wantRow = [R[3 * i], R[3 * i + 1], R[3 * i + 2]].map((x) => x / s[i]);
        const gotRow = [inv[i], inv[4 + i], inv[8 + i]];
        expect(maxAbsDiff(gotRow, wantRow) * s[i]).toBeLessThanOrEqual(tol);
        const tw = -(wantRow[0] * t[0] + wantRow[1] * t[1] + wantRow[2] * t[2]);
        expect(Math.abs(inv[12 + i] - tw) * s[i]).toBeLessThanOrEqual(tol * (1 + hyp(t)));
      }
      const M3 = [
        R[0] * s[0],
        R[1] * s[0],
        R[2] * s[0],
        R[3] * s[1],
        R[4] * s[1],
        R[5] * s[1],
        R[6] * s[2],
        R[7] * s[2],
        R[8] * s[2],
      ];
      const inv3 = new Mat3().inverse(M3);
      const nm = new Mat3().getNormalMatrix(M);
      expect(allFinite(inv3)).toBe(true);
      expect(allFinite(nm)).toBe(true);
      for (let i = 0; i < 3; i++) {
        const wantRow = [R[3 * i], R[3 * i + 1], R[3 * i + 2]].map((x) => x / s[i]);
        expect(maxAbsDiff([inv3[i], inv3[3 + i], inv3[6 + i]], wantRow) * s[i]).toBeLessThanOrEqual(tol);
        // The normal matrix is (M⁻¹)ᵀ: its column i is row i of M⁻¹.
        expect(maxAbsDiff([nm[3 * i], nm[3 * i + 1], nm[3 * i + 2]], wantRow) * s[i]).toBeLessThanOrEqual(
          tol,
        );
      }
    };

  it('scales 2^-330 … 2^330 (normal determinant): the closed-form inverse', () => {
    property(fc.property(affine(-330, 330), check4(1e-9)), RUNS);
  });

  prop('Mat3/Mat4.inverse, getNormalMatrix')(
    'scales near 2^-345 (subnormal determinant): still the inverse',
    () => {
      // det = 2^-1026 … 2^-1056 keeps 18 to 48 bits: relative accuracy 1e-5 at worst.
      property(fc.property(affine(-352, -342), check4(1e-5)), QUICK);
    },
  );

  it('a determinant that under- or overflows gives the documented zero matrix, never NaN', () => {
    for (const s of [1e-300, 1e-120, 1e120, 1e300]) {
      const M = new Mat4().scale([s, s, s]);
      const inv = new Mat4().inverse(M);
      expect(allFinite(inv), String(s)).toBe(true);
      const M3 = new Mat3().scale([s, s]).multiply(new Mat3(s, 0, 0, 0, 1, 0, 0, 0, s));
      expect(allFinite(new Mat3().inverse(M3)), String(s)).toBe(true);
    }
    expect(Array.from(new Mat4().inverse(new Array(16).fill(0)))).toEqual(new Array(16).fill(0));
  });

  // Entries ≤ 1e75 keep every cofactor finite; the inverse itself may honestly overflow to
  // ±Infinity (a nearly singular matrix), but NaN is never a right answer.
  prop('Mat3/Mat4.inverse, getNormalMatrix')(
    'arbitrary 4x4 and 3x3 matrices with entries ≤ 1e75 never invert to NaN',
    () => {
      property(
        fc.property(fc.array(moderate, { minLength: 16, maxLength: 16 }), (a) => {
          const inv = new Mat4().inverse(a);
          expect(inv.some(Number.isNaN)).toBe(false);
          expect(new Mat3().inverse(a.slice(0, 9)).some(Number.isNaN)).toBe(false);
        }),
        {
          ...QUICK,
          examples: [
            [
              [
                4.7168991209119284e-14, 0, 0, 0, 0, -5.888991277050576e-64, 0, 0, 0, 0, 0, 1e75, 0, 0, 9e-323,
                0,
              ],
            ],
          ],
        },
      );
    },
  );
});

// ---------------------------------------------------------------- angles and conventions

describe('Euler conventions with angles to 1e6 rad and beyond', () => {
  it('quatFromEuler and mat4FromEuler equal the product of elementary rotations (24 sequences)', () => {
    property(
      fc.property(fc.array(angle, { minLength: 3, maxLength: 3 }), seq, (a, s) => {
        const want = eulerMatrix(a, s);
        const m = mat4FromEuler(new Array(16), a, s);
        expect(maxAbsDiff(upper(m), want)).toBeLessThanOrEqual(1e-13);
        expect([m[3], m[7], m[11], m[12], m[13], m[14], m[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
        const q = quatFromEuler([0, 0, 0, 0], a, s);
        expect(Math.abs(hyp(q) - 1)).toBeLessThanOrEqual(1e-14);
        // quatFromEuler halves the angles; at 1e6 rad, a/2 and a differ by a few ulp of 1e6.
        expect(maxAbsDiff(rotOfQuat(q), want)).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });

  it('angles up to 1e300 rad still give a rotation', () => {
    property(
      fc.property(fc.array(hugeAngle, { minLength: 3, maxLength: 3 }), seq, (a, s) => {
        const m = mat4FromEuler(new Array(16), a, s);
        expect(allFinite(m)).toBe(true);
        expect(orthoError(upper(m))).toBeLessThanOrEqual(1e-14);
        expect(det3(upper(m))).toBeCloseTo(1, 13);
        const q = quatFromEuler([0, 0, 0, 0], a, s);
        expect(Math.abs(hyp(q) - 1)).toBeLessThanOrEqual(1e-14);
        expect(typeof isGimbalLocked(a, s)).toBe('boolean');
      }),
      RUNS,
    );
  });

  it('eulerFromQuat of 2^e·q and of subnormal quaternions: canonical angles of the same rotation', () => {
    property(
      fc.property(
        fc.oneof(
          unitQuat.chain((q) => pow2.map((s) => [q, q.map((c) => c * s)])),
          subnormalInts(4).map((k) => [unit(k), k.map((c) => c * MIN)]),
        ),
        seq,
        ([q, scaled], s) => {
          const a = eulerFromQuat([0, 0, 0], scaled, s);
          expect(allFinite(a)).toBe(true);
          expect(inCanonicalRange(a, s)).toBe(true);
          expect(maxAbsDiff(eulerMatrix(a, s), rotOfQuat(q))).toBeLessThanOrEqual(1e-9);
        },
      ),
      RUNS,
    );
  });

  it('eulerFromMat4 of R·S with scales ±2^-1000 … 2^1000 (positive determinant): the angles of R', () => {
    property(
      fc.property(unitQuat, fc.array(pow2, { minLength: 3, maxLength: 3 }), seq, (q, s, sq) => {
        const R = rotOfQuat(q);
        const M = [
          R[0] * s[0],
          R[1] * s[0],
          R[2] * s[0],
          0,
          R[3] * s[1],
          R[4] * s[1],
          R[5] * s[1],
          0,
          R[6] * s[2],
          R[7] * s[2],
          R[8] * s[2],
          0,
          7,
          8,
          9,
          1,
        ];
        const a = eulerFromMat4([0, 0, 0], M, sq);
        expect(inCanonicalRange(a, sq)).toBe(true);
        expect(maxAbsDiff(eulerMatrix(a, sq), R)).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });

  prop('eulerFromMat4, Euler.fromRotationMatrix')(
    'eulerFromMat4 of a rotation with subnormal columns (k·MIN)',
    () => {
      // k·MIN·Rz(45°) with the 45° entries written as k·MIN each: the columns (k, k, 0)·MIN have
      // an exact direction, but their length k·√2·MIN is not on the subnormal grid.
      property(
        fc.property(fc.integer({ min: 1, max: 2 ** 20 }), seq, (k, sq) => {
          const c = k * MIN;
          const M = [c, c, 0, 0, -c, c, 0, 0, 0, 0, c, 0, 0, 0, 0, 1];
          const a = eulerFromMat4([0, 0, 0], M, sq);
          const h = Math.SQRT1_2;
          expect(maxAbsDiff(eulerMatrix(a, sq), [h, h, 0, -h, h, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-12);
        }),
        QUICK,
      );
    },
  );

  it('eulerFromMat4 of arbitrary finite matrices (shear, mirror, extremes): finite canonical angles', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 16, maxLength: 16 }), seq, (m, sq) => {
        const cols = [0, 4, 8].map((c) => [m[c], m[c + 1], m[c + 2]]);
        if (cols.some((col) => col.every((x) => x === 0))) {
          expect(() => eulerFromMat4([0, 0, 0], m, sq)).toThrow(RangeError);
          return;
        }
        const a = eulerFromMat4([0, 0, 0], m, sq);
        expect(allFinite(a)).toBe(true);
        expect(inCanonicalRange(a, sq)).toBe(true);
      }),
      RUNS,
    );
  });

  it('eulerFromMat4 of a sheared rotation: finite, canonical, and exact for zero shear', () => {
    property(
      fc.property(unitQuat, fc.double({ min: -1e6, max: 1e6, noNaN: true }), seq, (q, k, sq) => {
        const R = rotOfQuat(q);
        // R·H with H the shear x += k·y: column 1 becomes R·(k, 1, 0).
        const c1 = [R[3] + k * R[0], R[4] + k * R[1], R[5] + k * R[2]];
        const M = [R[0], R[1], R[2], 0, ...c1, 0, R[6], R[7], R[8], 0, 0, 0, 0, 1];
        const a = eulerFromMat4([0, 0, 0], M, sq);
        expect(allFinite(a)).toBe(true);
        expect(inCanonicalRange(a, sq)).toBe(true);
        if (k === 0) expect(maxAbsDiff(eulerMatrix(a, sq), R)).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });

  it('isGimbalLocked at the singular value plus 2πk for angles near 1e6 rad', () => {
    property(
      fc.property(
        seq,
        fc.integer({ min: -159000, max: 159000 }),
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        (s, k, other) => {
          const proper = parseSequence(s).proper;
          const singular = (proper ? 0 : Math.PI / 2) + 2 * Math.PI * k;
          expect(isGimbalLocked([other, singular, -other], s, 1e-6)).toBe(true);
          expect(isGimbalLocked([other, singular + 1e-3, other], s, 1e-6)).toBe(false);
        },
      ),
      RUNS,
    );
  });

  it('Euler: reorder, fromQuaternion, fromRotationMatrix keep the rotation for any finite input', () => {
    property(
      fc.property(
        fc.array(angle, { minLength: 3, maxLength: 3 }),
        order,
        order,
        unitQuat,
        pow2,
        (a, o1, o2, q, s) => {
          const e = new Euler(a[0], a[1], a[2], o1);
          const before = eulerMatrix(
            [...o1].map((ch) => a[ch.charCodeAt(0) - 88]),
            o1,
          );
          e.reorder(o2);
          expect(e.order).toBe(o2);
          const after = eulerMatrix(
            [...o2].map((ch) => e[ch.charCodeAt(0) - 88]),
            o2,
          );
          expect(maxAbsDiff(after, before)).toBeLessThanOrEqual(1e-9);
          const f = new Euler().fromQuaternion(
            q.map((c) => c * s),
            o1,
          );
          expect(
            maxAbsDiff(
              eulerMatrix(
                [...o1].map((ch) => f[ch.charCodeAt(0) - 88]),
                o1,
              ),
              rotOfQuat(q),
            ),
          ).toBeLessThanOrEqual(1e-9);
          const R = rotOfQuat(q);
          const M = [
            R[0] * s,
            R[1] * s,
            R[2] * s,
            0,
            R[3],
            R[4],
            R[5],
            0,
            R[6] / s,
            R[7] / s,
            R[8] / s,
            0,
            0,
            0,
            0,
            1,
          ];
          const g = new Euler().fromRotationMatrix(M, o2);
          expect(
            maxAbsDiff(
              eulerMatrix(
                [...o2].map((ch) => g[ch.charCodeAt(0) - 88]),
                o2,
              ),
              R,
            ),
          ).toBeLessThanOrEqual(1e-9);
        },
      ),
      RUNS,
    );
  });

  it('Quat.fromEuler, rotateX/Y/Z and Mat3.rotate with angles to 1e6 rad (and 1e300) stay rotations', () => {
    property(
      fc.property(
        fc.array(angle, { minLength: 3, maxLength: 3 }),
        order,
        unitQuat,
        hugeAngle,
        (a, o, q, big) => {
          const e = new Euler(a[0], a[1], a[2], o);
          const fromE = new Quat().fromEuler(e);
          expect(
            maxAbsDiff(
              rotOfQuat(fromE),
              eulerMatrix(
                [...o].map((ch) => a[ch.charCodeAt(0) - 88]),
                o,
              ),
            ),
          ).toBeLessThanOrEqual(1e-9);
          for (const [k, name] of [
            [0, 'rotateX'],
            [1, 'rotateY'],
            [2, 'rotateZ'],
          ]) {
            const r = new Quat(...q)[name](a[k]);
            expect(maxAbsDiff(rotOfQuat(r), mul3(rotOfQuat(q), elementary(k, a[k])))).toBeLessThanOrEqual(
              1e-9,
            );
            const rb = new Quat(...q)[name](big);
            expect(Math.abs(rb.len() - 1)).toBeLessThanOrEqual(1e-14);
          }
          const m = new Mat3().rotate(big);
          expect(allFinite(m)).toBe(true);
          expect(Math.abs(m[0] * m[4] - m[1] * m[3] - 1)).toBeLessThanOrEqual(1e-15);
          const m2 = new Mat3().rotate(a[0]);
          expect(maxAbsDiff(m2, mat3.fromRotation(mat3.create(), a[0]))).toBeLessThanOrEqual(1e-15);
        },
      ),
      RUNS,
    );
  });

  it('Quat.slerp and nlerp of unit quaternions: unit, finite, endpoints right (equal and opposite inputs too)', () => {
    const pair = fc.oneof(
      fc.tuple(unitQuat, unitQuat),
      unitQuat.map((q) => [q, q]),
      unitQuat.map((q) => [q, q.map((x) => -x)]),
      unitQuat.map((q) => [q, unit(q.map((x, i) => x + (i === 0 ? 1e-9 : 0)))]),
    );
    property(
      fc.property(pair, fc.double({ min: 0, max: 1, noNaN: true }), fc.boolean(), ([a, b], t, shortest) => {
        const s = new Quat(...a).slerp(b, t, shortest);
        const n = new Quat(...a).nlerp(b, t, shortest);
        for (const r of [s, n]) {
          expect(allFinite(r)).toBe(true);
          expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
        }
        const s0 = new Quat(...a).slerp(b, 0, shortest);
        expect(maxAbsDiff(rotOfQuat(s0), rotOfQuat(a))).toBeLessThanOrEqual(1e-12);
        // (Nearly opposite inputs without `shortest` are the KNOWN slerp case, tested below.)
        const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        if (shortest || dot > -1 + 1e-6 || dot === -1) {
          const s1 = new Quat(...a).slerp(b, 1, shortest);
          expect(maxAbsDiff(rotOfQuat(s1), rotOfQuat(b))).toBeLessThanOrEqual(1e-9);
        }
      }),
      RUNS,
    );
  });

  prop('Quat.slerp')('Quat.slerp(a, b, 1, false) is b for nearly opposite a and b', () => {
    property(
      fc.property(unitQuat, dir(4), fc.double({ min: 1e-7, max: 1e-3, noNaN: true }), (a, d, eps) => {
        const b = unit(a.map((x, i) => -x + eps * d[i]));
        const s1 = new Quat(...a).slerp(b, 1, false);
        expect(maxAbsDiff(s1, b)).toBeLessThanOrEqual(1e-9);
      }),
      { ...QUICK, examples: [[[0, 0, 0, 1], [1, 0, 0, 0], 1e-7]] },
    );
  });

  it('Quat.fromMatrix3, Mat4.fromQuaternion, compose, Mat3.fromQuaternion of rotations', () => {
    property(
      fc.property(unitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
        const R = rotOfQuat(q);
        const back = new Quat().fromMatrix3(R);
        expect(maxAbsDiff(rotOfQuat(back), R)).toBeLessThanOrEqual(1e-14);
        expect(maxAbsDiff(upper(new Mat4().fromQuaternion(q)), R)).toBeLessThanOrEqual(1e-15);
        expect(maxAbsDiff(new Mat3().fromQuaternion(q), R)).toBeLessThanOrEqual(1e-15);
        const C = new Mat4().compose(q, [1e300, -1e300, MIN], s);
        expect(allFinite(C)).toBe(true);
        for (let c = 0; c < 3; c++) {
          for (let r = 0; r < 3; r++)
            expect(Math.abs(C[4 * c + r] / s[c] - R[3 * c + r])).toBeLessThanOrEqual(1e-15);
        }
      }),
      RUNS,
    );
  });
});

// ---------------------------------------------------------------- projections

describe('projections', () => {
  prop('Mat4.fromPerspective')(
    'fromPerspective for 0 < near < far ≤ 1e300 is finite and maps near to -1, far to +1',
    () => {
      property(
        fc.property(
          fc.double({ min: 1e-6, max: Math.PI - 1e-6, noNaN: true }),
          fc.double({ min: 1e-6, max: 1e6, noNaN: true }),
          fc.integer({ min: -300, max: 299 }),
          fc.integer({ min: 1, max: 300 }),
          (fov, aspect, ne, span) => {
            const near = 10 ** ne;
            const far = 10 ** Math.min(300, ne + span);
            const m = new Mat4().fromPerspective({ fov, aspect, near, far });
            expect(allFinite(m)).toBe(true);
            // z_ndc(d) = (m10·(-d) + m14) / d for a point at distance d in front of the camera.
            const ndc = (d) => (m[10] * -d + m[14]) / d;
            expect(ndc(near)).toBeCloseTo(-1, 9);
            expect(ndc(far)).toBeCloseTo(1, 6);
          },
        ),
        { ...RUNS, examples: [[1, 1, 299, 1]] },
      );
    },
  );

  it('fromPerspective with far = Infinity and fromOrthogonal within ±1e300 are finite', () => {
    property(
      fc.property(
        fc.double({ min: 1e-300, max: 1e300, noNaN: true }),
        fc.array(fc.double({ min: -1e300, max: 1e300, noNaN: true }), { minLength: 6, maxLength: 6 }),
        (near, b) => {
          expect(allFinite(new Mat4().fromPerspective({ fov: 1, aspect: 1.5, near, far: Infinity }))).toBe(
            true,
          );
          const [left, right, bottom, top, n, f] = b;
          // 2/(right - left) and friends must be representable: differences of at least 2^-1020.
          if (Math.abs(right - left) < 1e-300 || Math.abs(top - bottom) < 1e-300 || Math.abs(f - n) < 1e-300)
            return;
          const m = new Mat4().fromOrthogonal({ left, right, bottom, top, near: n, far: f });
          expect(allFinite(m)).toBe(true);
          const o = mat4.ortho(mat4.create(), left, right, bottom, top, n, f);
          expect(maxAbsDiff(m, o)).toBeLessThanOrEqual(1e-12 * Math.max(1, ...Array.from(o, Math.abs)));
        },
      ),
      RUNS,
    );
  });
});

// ---------------------------------------------------------------- non-finite input

describe('the documented errors for non-finite input', () => {
  const BAD = [NaN, Infinity, -Infinity];
  const withBad = (n) =>
    fc
      .tuple(
        fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: n, maxLength: n }),
        fc.integer({ min: 0, max: n - 1 }),
        fc.constantFrom(...BAD),
      )
      .map(([a, i, v]) => {
        a[i] = v;
        return { a, i, v };
      });

  it('quatFromEuler, mat4FromEuler, isGimbalLocked: RangeError naming angles[i]; out untouched', () => {
    property(
      fc.property(withBad(3), seq, ({ a, i }, s) => {
        const out = [9, 9, 9, 9];
        expect(() => quatFromEuler(out, a, s)).toThrow(new RegExp(`^quatFromEuler: angles\\[${i}\\] is`));
        expect(out).toEqual([9, 9, 9, 9]);
        const m = new Array(16).fill(9);
        expect(() => mat4FromEuler(m, a, s)).toThrow(RangeError);
        expect(() => mat4FromEuler(m, a, s)).toThrow(`angles[${i}]`);
        expect(m).toEqual(new Array(16).fill(9));
        expect(() => isGimbalLocked(a, s)).toThrow(RangeError);
      }),
      QUICK,
    );
    for (const t of [NaN, Infinity, -1])
      expect(() => isGimbalLocked([0, 0, 0], 'YXZ', t)).toThrow(/toleranceRad/);
  });

  it('eulerFromQuat and eulerFromMat4: RangeError naming q[i] / m[k]; translation is not read', () => {
    property(
      fc.property(withBad(4), withBad(16), seq, (q, m, s) => {
        const out = [7, 7, 7];
        expect(() => eulerFromQuat(out, q.a, s)).toThrow(new RegExp(`^eulerFromQuat: q\\[${q.i}\\] is`));
        expect(out).toEqual([7, 7, 7]);
        const inUpper = m.i < 12 && m.i % 4 !== 3;
        if (inUpper) {
          expect(() => eulerFromMat4(out, m.a, s)).toThrow(new RegExp(`^eulerFromMat4: m\\[${m.i}\\] is`));
          expect(out).toEqual([7, 7, 7]);
        } else if (m.a.slice(0, 12).some((x, k) => k % 4 !== 3 && x !== 0)) {
          // Translation and last row are ignored: a non-finite value there is harmless.
          const cols = [0, 4, 8].map((c) => m.a.slice(c, c + 3));
          if (cols.every((col) => col.some((x) => x !== 0)))
            expect(allFinite(eulerFromMat4(out, m.a, s))).toBe(true);
        }
      }),
      QUICK,
    );
    expect(() => eulerFromQuat([0, 0, 0], [0, 0, 0, 0], 'YXZ')).toThrow(/zero quaternion/);
    expect(() => eulerFromMat4([0, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 'YXZ')).toThrow(
      /column 1/,
    );
  });

  it('Quat conversions: fromEuler, fromAxisAngle, fromMatrix3, toAxisAngle throw RangeError and notify nothing', () => {
    property(
      fc.property(withBad(3), withBad(9), withBad(4), order, (e, m, q, o) => {
        const r = new Quat(1, 2, 3, 4);
        let notified = 0;
        r.onChange = () => notified++;
        expect(() => r.fromEuler(new Euler(e.a[0], e.a[1], e.a[2], o))).toThrow(
          new RegExp(`euler\\[${e.i}\\]`),
        );
        expect(() => r.fromAxisAngle(e.a, 1)).toThrow(/Quat\.fromAxisAngle: axis .* is not finite/);
        expect(() => r.fromAxisAngle([1, 0, 0], e.v)).toThrow(/Quat\.fromAxisAngle: angle is/);
        expect(() => r.fromMatrix3(m.a)).toThrow(new RegExp(`^Quat\\.fromMatrix3: m\\[${m.i}\\] is`));
        expect(() => new Quat(...q.a).toAxisAngle([0, 0, 0])).toThrow(
          /Quat\.toAxisAngle: quaternion .* is not finite/,
        );
        expect(Array.from(r)).toEqual([1, 2, 3, 4]);
        expect(notified).toBe(0);
      }),
      QUICK,
    );
    expect(() => new Quat().fromAxisAngle([0, 0, 0], 1)).toThrow(/zero length/);
    expect(() => new Quat().fromEuler({ 0: 0, 1: 0, 2: 0, order: 'XXY' })).toThrow(/euler\.order/);
  });

  it('Euler: reorder, fromRotationMatrix, fromQuaternion throw RangeError naming the index', () => {
    property(
      fc.property(withBad(3), withBad(16), withBad(4), (e, m, q) => {
        expect(() => new Euler(e.a[0], e.a[1], e.a[2], 'YXZ').reorder('XYZ')).toThrow(
          new RegExp(`^Euler\\.reorder: this\\[${e.i}\\]`),
        );
        const inUpper = m.i < 12 && m.i % 4 !== 3;
        if (inUpper)
          expect(() => new Euler().fromRotationMatrix(m.a)).toThrow(
            new RegExp(`^Euler\\.fromRotationMatrix: m\\[${m.i}\\]`),
          );
        expect(() => new Euler().fromQuaternion(q.a)).toThrow(
          new RegExp(`^Euler\\.fromQuaternion: q\\[${q.i}\\]`),
        );
      }),
      QUICK,
    );
    expect(() => new Euler(0, 0, 0, /** @type {any} */ ('XXY'))).toThrow(/unknown Euler order/);
  });

  it('Mat4.rotate: a non-finite or zero axis throws RangeError', () => {
    for (const v of BAD) {
      expect(() => new Mat4().rotate(1, [v, 0, 0])).toThrow(
        /Mat4\.rotate: axis must be a finite non-zero vector/,
      );
      expect(() => new Mat4().rotate(1, [0, 1, v])).toThrow(RangeError);
    }
    expect(() => new Mat4().rotate(1, [0, 0, 0])).toThrow(RangeError);
    expect(() => new Mat4().rotate(1, [0, -0, 0])).toThrow(RangeError);
  });

  it('Color: non-finite or out-of-range numbers throw RangeError; bad strings throw', () => {
    for (const v of [...BAD, -1, 0x1000000, 1.5]) expect(() => new Color(v)).toThrow(RangeError);
    expect(() => new Color('#12345g')).toThrow(/cannot parse colour/);
    expect(() => new Color().set('NaN')).toThrow(/cannot parse colour/);
    // Components are stored as given (three-number form does not validate; getHex clamps).
    expect(new Color(1e300, -1e300, 0.5).getHex()).toBe(0xff0080);
  });

  it('sequences: parseSequence names the bad sequence', () => {
    for (const s of ['', 'XX', 'XXY', 'xYz', 'ABC', null, 42]) {
      expect(() => parseSequence(/** @type {any} */ (s))).toThrow(RangeError);
    }
  });
});
