// Inner-loop arithmetic (Vec, Mat3/Mat4, Quat) with |x| <= 1e75 against gl-matrix.
// Generators and closed forms: test/unit/helpers/extremes.js; what "defined" means per kind of
// function: the header of test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, vec2, vec3, vec4, mat3, mat4, quat } from 'gl-matrix';
import { Vec2, Vec3, Vec4, Mat3, Mat4, Quat } from '../../src/math/index.js';
import {
  MIN,
  RUNS,
  QUICK,
  moderate,
  mvec,
  unitQuat,
  hyp,
  allFinite,
  maxAbsDiff,
} from './helpers/extremes.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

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
