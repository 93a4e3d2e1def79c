// Vec3 (and the smaller Vec2 / Vec4) against gl-matrix, three.js, OGL and docs/lesson.md#quaternion-matrix.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, vec3 as glv, vec2 as glv2, vec4 as glv4 } from 'gl-matrix';
import * as THREE from 'three';
import * as OGL from 'ogl';
import { Vec2 } from '../../src/math/Vec2.js';
import { Vec3 } from '../../src/math/Vec3.js';
import { Vec4 } from '../../src/math/Vec4.js';
import {
  closeTo,
  expectAliasedOperands,
  num,
  nz,
  nzVec3,
  vec3,
  nonZeroVec3,
  unitQuat,
  mat4 as arbMat4,
  mat3 as arbMat3,
} from './helpers/matchers.js';
import { quatMatrix } from '../oracles.js';

glMatrix.setMatrixArrayType(Array);

/**
 * a / |a| written out on a copy rescaled by its largest |component| (zero stays zero): the
 * oracle where gl-matrix's a / √(a·a) is not one, because a·a underflows (|a|² < 2^-1000).
 */
const unitOf = (a) => {
  const m = Math.max(...a.map(Math.abs));
  if (m === 0) return a;
  const u = a.map((x) => x / m);
  const l = Math.sqrt(u.reduce((s, x) => s + x * x, 0));
  return u.map((x) => x / l);
};
/** |m·v|² for the upper 3x3 of a column-major 4x4 (the direction transformDirection normalises). */
const dirLen2 = (m, v) =>
  (m[0] * v[0] + m[4] * v[1] + m[8] * v[2]) ** 2 +
  (m[1] * v[0] + m[5] * v[1] + m[9] * v[2]) ** 2 +
  (m[2] * v[0] + m[6] * v[1] + m[10] * v[2]) ** 2;

/** sin of the angle between a and b, |a × b| / (|a| |b|) (a, b of moderate size). */
const sinAngle = (a, b) => Math.hypot(...glv.cross([], a, b)) / (Math.hypot(...a) * Math.hypot(...b));

const RUNS = { numRuns: 2000 };

describe('Vec3 storage', () => {
  it('defaults, OGL-style y = z = x, accessors, plain-Array slices', () => {
    expect([...new Vec3()]).toEqual([0, 0, 0]);
    expect([...new Vec3(2)]).toEqual([2, 2, 2]);
    const v = new Vec3(1, 2, 3);
    expect([v.x, v.y, v.z]).toEqual([1, 2, 3]);
    v.y = 5;
    expect(v[1]).toBe(5);
    expect(v.length).toBe(3);
    expect(v.slice()).not.toBeInstanceOf(Vec3);
    expect(v.map((a) => a * 2)).toEqual([2, 10, 6]);
    expect([...new Vec3().set(4)]).toEqual([4, 4, 4]);
    expect([...new Vec3().set([7, 8, 9])]).toEqual([7, 8, 9]);
    expect([...new Vec3().fromArray([0, 1, 2, 3], 1)]).toEqual([1, 2, 3]);
    expect(v.toArray([9], 1)).toEqual([9, 1, 5, 3]);
    const c = v.clone();
    expect(c).not.toBe(v);
    expect(c.equals(v)).toBe(true);
  });
});

describe('Vec3 arithmetic (gl-matrix oracle), with every aliasing', () => {
  it('add / sub (two-argument forms with this as either input) / multiply / divide / scale', () => {
    property(
      fc.property(vec3(), vec3(), num(), (a, b, s) => {
        for (const [name, gl] of [
          ['add', glv.add],
          ['sub', glv.subtract],
        ]) {
          const want = gl([], a, b);
          const A = new Vec3(...a);
          const B = new Vec3(...b);
          const out = new Vec3();
          expect(out[name](A, B)).toBe(out);
          expect(closeTo(out, want)).toBe(true);
          expect([...A, ...B]).toEqual([...a, ...b]);
          expectAliasedOperands((v) => new Vec3(...v), name, a, b, want); // this = this op b, out = a, out = b
        }
        expect(closeTo(new Vec3(...a).multiply(b), glv.multiply([], a, b))).toBe(true);
        expect(closeTo(new Vec3(...a).multiply(s), glv.scale([], a, s))).toBe(true);
        expect(closeTo(new Vec3(...a).scale(s), glv.scale([], a, s))).toBe(true);
      }),
      { numRuns: 1000 },
    );
    property(
      fc.property(vec3(), nzVec3(), nz(), (a, b, s) => {
        expect(closeTo(new Vec3(...a).divide(b), glv.divide([], a, b))).toBe(true);
        expect(closeTo(new Vec3(...a).divide(s), glv.scale([], a, 1 / s))).toBe(true);
      }),
      RUNS,
    );
  });

  it('cross (all aliasings) / dot / len / distance / negate / inverse / normalize / lerp', () => {
    property(
      fc.property(vec3(), vec3(), fc.double({ min: -1, max: 2, noNaN: true }), (a, b, t) => {
        const want = glv.cross([], a, b);
        expect(closeTo(new Vec3().cross(a, b), want)).toBe(true);
        expectAliasedOperands((v) => new Vec3(...v), 'cross', a, b, want);
        const S = new Vec3(...a);
        expect([...S.cross(S, S)].map(Math.abs)).toEqual([0, 0, 0]);
        const V = new Vec3(...a);
        expect(V.dot(b)).toBeCloseTo(glv.dot(a, b), 10);
        expect(V.len()).toBeCloseTo(glv.length(a), 12);
        expect(V.squaredLen()).toBeCloseTo(glv.squaredLength(a), 10);
        expect(V.distance(b)).toBeCloseTo(glv.distance(a, b), 12);
        expect(V.distance()).toBeCloseTo(glv.length(a), 12);
        expect(V.squaredDistance(b)).toBeCloseTo(glv.squaredDistance(a, b), 10);
        expect([...new Vec3().negate(V)]).toEqual(glv.negate([], a));
        expect([...new Vec3(...a).negate()]).toEqual(glv.negate([], a));
        expect([...new Vec3().inverse(V)]).toEqual(glv.inverse([], a));
        expect([...new Vec3(...a).inverse()]).toEqual(glv.inverse([], a));
        const wantUnit = glv.squaredLength(a) >= 2 ** -1000 ? glv.normalize([], a) : unitOf(a);
        expect(closeTo(new Vec3(...a).normalize(), wantUnit)).toBe(true);
        expect(closeTo(new Vec3(...a).lerp(b, t), glv.lerp([], a, b, t))).toBe(true);
        expect([...V]).toEqual(a);
      }),
      { numRuns: 1000 },
    );
    expect([...new Vec3(0, 0, 0).normalize()]).toEqual([0, 0, 0]);
  });

  it('angle is accurate for nearly parallel vectors and matches gl-matrix elsewhere', () => {
    property(
      fc.property(nonZeroVec3(), nonZeroVec3(), (a, b) => {
        const r = new Vec3(...a).angle(b);
        expect(r).toBeGreaterThanOrEqual(0);
        expect(r).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(r - glv.angle(a, b))).toBeLessThan(1e-6);
      }),
      RUNS,
    );
    // atan(1e-10) = 1e-10 to double precision; an acos-based angle returns 0 or ~1.5e-8 here.
    expect(new Vec3(1, 0, 0).angle([1, 1e-10, 0])).toBeCloseTo(1e-10, 22);
    expect(new Vec3(1, 0, 0).angle([-1, 0, 0])).toBe(Math.PI);
  });
});

describe('Vec3 transforms', () => {
  it('applyQuaternion = R(q)·v (docs/lesson.md#quaternion-matrix), gl-matrix transformQuat, three.js applyQuaternion', () => {
    property(
      fc.property(vec3(), unitQuat(), (v, q) => {
        const R = quatMatrix(q);
        const want = R.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
        const got = new Vec3(...v).applyQuaternion(q);
        expect(closeTo(got, want, 1e-13)).toBe(true);
        expect(closeTo(got, glv.transformQuat([], v, q), 1e-13)).toBe(true);
        const t = new THREE.Vector3(...v).applyQuaternion(new THREE.Quaternion(...q));
        expect(closeTo(got, [t.x, t.y, t.z], 1e-13)).toBe(true);
      }),
      RUNS,
    );
  });

  it('applyMatrix4 / applyMatrix3 / transformDirection / scaleRotateMatrix4', () => {
    property(
      fc.property(vec3(), arbMat4(), arbMat3(), (v, m, m3) => {
        const w = m[3] * v[0] + m[7] * v[1] + m[11] * v[2] + m[15];
        fc.pre(Math.abs(w) > 1e-3);
        expect(closeTo(new Vec3(...v).applyMatrix4(m), glv.transformMat4([], v, m), 1e-9)).toBe(true);
        const t = new THREE.Vector3(...v).applyMatrix4(new THREE.Matrix4().fromArray(m));
        expect(closeTo(new Vec3(...v).applyMatrix4(m), [t.x, t.y, t.z], 1e-9)).toBe(true);
        expect(closeTo(new Vec3(...v).applyMatrix3(m3), glv.transformMat3([], v, m3))).toBe(true);
        const d = new THREE.Vector3(...v).transformDirection(new THREE.Matrix4().fromArray(m));
        // three.js squares the components: below |m·v|² = 2^-1000 its result is not unit.
        fc.pre(d.length() > 0.5 && dirLen2(m, v) >= 2 ** -1000);
        expect(closeTo(new Vec3(...v).transformDirection(m), [d.x, d.y, d.z], 1e-9)).toBe(true);
        const o = new OGL.Vec3(...v).scaleRotateMatrix4(m);
        expect(closeTo(new Vec3(...v).scaleRotateMatrix4(m), o, 1e-12)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('Vec2 / Vec3 / Vec4 run OGL code unchanged', () => {
  it("every OGL Vec3 method gives OGL's numbers", () => {
    property(
      fc.property(nzVec3(), nzVec3(), arbMat4(1), unitQuat(), num(1), (a, b, m, q, t) => {
        // OGL squares the components: below |m·a|² = 2^-1000 its transformDirection is not unit
        // (dirLen2 is the very sum OGL forms, so this is exact; the boundary has its own test).
        fc.pre(dirLen2(m, a) >= 2 ** -1000);
        const run = (V) => {
          const out = [];
          const v = () => new V(...a);
          out.push(...v().add(b), ...v().sub(b), ...new V().add(a, b), ...new V().sub(a, b));
          out.push(
            ...v().multiply(b),
            ...v().multiply(t),
            ...v().divide(b),
            ...v().divide(2),
            ...v().inverse(),
          );
          out.push(v().len(), v().distance(b), v().squaredLen(), v().squaredDistance(b), v().dot(b));
          out.push(
            ...v().negate(),
            ...v().cross(b),
            ...new V().cross(a, b),
            ...v().scale(t),
            ...v().normalize(),
          );
          out.push(...v().applyMatrix4(m), ...v().scaleRotateMatrix4(m), ...v().applyQuaternion(q));
          out.push(...v().lerp(b, t), ...v().smoothLerp(b, 5, 0.016), ...v().transformDirection(m));
          out.push(Number(v().equals(a)), ...v().clone(), ...v().toArray());
          return out;
        };
        expect(closeTo(run(Vec3), run(OGL.Vec3), 1e-9)).toBe(true);
        // OGL's angle is acos(â·b̂): an error of k·ε in the cosine moves it by k·ε / sin θ, and
        // by √(2kε) ≈ 1.5e-8 at θ = 0. Compare where sin θ >= 1e-6 keeps that below 1e-9.
        if (sinAngle(a, b) >= 1e-6)
          expect(new Vec3(...a).angle(b)).toBeCloseTo(new OGL.Vec3(...a).angle(b), 9);
      }),
      { numRuns: 500 },
    );
  });

  it("angle of (nearly) parallel vectors is exact where OGL's acos is off by 2^-26", () => {
    // The cases the property above leaves out: OGL rounds the cosine of equal directions to
    // 1 - 2^-53 and returns acos of it, 2^-26; the atan2 form returns the true angle.
    expect(new Vec3(0.001, 0.001, 0.001).angle([0.001, 0.001, 0.001])).toBe(0);
    expect(new Vec3(0.001, 0.001, 0.001).angle([2, 2, 2])).toBe(0);
    const a = [0.0010000000000000009, 0.001, 0.001];
    const b = [0.001000000000000001, 0.0010000000000000018, 0.001];
    expect(new OGL.Vec3(...a).angle(b)).toBe(2 ** -26);
    expect(new Vec3(...a).angle(b)).toBeCloseTo(sinAngle(a, b), 30); // θ = sin θ here
    expect(new Vec3(1, 0, 0).angle([-1, 1e-12, 0])).toBeCloseTo(Math.PI - 1e-12, 15);
  });

  it("transformDirection at the 2^-1000 boundary of OGL's squared length stays unit", () => {
    // |m·a|² just below 2^-1000: OGL's 1/√(x²+y²+z²) still works here, but below ~2^-1074 the
    // squares underflow to 0 and OGL returns the unnormalised vector; the rescaled form does not.
    for (const s of [2 ** -500, 2 ** -501, 2 ** -537, 2 ** -560, 2 ** -1074]) {
      const m = [s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0, 0, 0, 0, 1];
      const got = new Vec3(3, 4, 0).transformDirection(m);
      expect(closeTo(got, [0.6, 0.8, 0], 1e-15)).toBe(true);
    }
    const m = [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3.0549363634996047e-148, 0, 0, 0, 0, 0];
    expect([...new Vec3(0.001, 0.001, 0.001).transformDirection(m)]).toEqual([0, 0, 1]);
    expect([...new OGL.Vec3(0.001, 0.001, 0.001).transformDirection(m)]).toEqual([0, 0, 1]);
  });

  it("every OGL Vec2 method gives OGL's numbers, and matches gl-matrix", () => {
    property(
      fc.property(fc.tuple(nz(), nz()), fc.tuple(nz(), nz()), num(1), arbMat4(1), (a, b, t, m) => {
        const m3 = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
        const run = (V) => {
          const v = () => new V(...a);
          return [
            ...v().add(b),
            ...v().sub(b),
            ...new V().add(a, b),
            ...v().multiply(b),
            ...v().multiply(t),
            ...v().divide(b),
            ...v().inverse(),
            v().len(),
            v().distance(b),
            v().squaredLen(),
            v().squaredDistance(b),
            ...v().negate(),
            v().cross(b),
            new V().cross(a, b),
            ...v().scale(t),
            ...v().normalize(),
            v().dot(b),
            ...v().applyMatrix3(m3),
            ...v().applyMatrix4(m),
            ...v().lerp(b, t),
            ...v().smoothLerp(b, 3, 0.1),
            ...v().clone(),
          ];
        };
        expect(closeTo(run(Vec2), run(OGL.Vec2), 1e-12)).toBe(true);
        expect(closeTo(new Vec2(...a).applyMatrix3(m3), glv2.transformMat3([], a, m3))).toBe(true);
        expect(new Vec2(...a).cross(b)).toBeCloseTo(glv2.cross([], a, b)[2], 10);
        const A = new Vec2(...a);
        expect(closeTo(A.add(A, b), glv2.add([], a, b))).toBe(true);
      }),
      { numRuns: 1000 },
    );
    const v = new Vec2(3);
    expect([v.x, v.y]).toEqual([3, 3]);
    v.x = 1;
    expect([...v]).toEqual([1, 3]);
    expect(v.toArray()).toEqual([1, 3]);
    expect([...new Vec2().fromArray([5, 6, 7], 1)]).toEqual([6, 7]);
    expect(v.equals([1, 3])).toBe(true);
  });

  it("Vec4: OGL's methods plus add / lerp / applyMatrix4 (gl-matrix)", () => {
    property(
      fc.property(
        fc.tuple(num(), num(), num(), num()),
        fc.tuple(num(), num(), num(), num()),
        num(1),
        arbMat4(),
        (a, b, t, m) => {
          fc.pre(Math.hypot(...a) > 1e-3);
          const run = (V) => [
            ...new V(...a).normalize(),
            ...new V(...a).multiply(t),
            new V(...a).dot(b),
            ...new V().set(a),
            ...new V().copy(b),
          ];
          expect(closeTo(run(Vec4), run(OGL.Vec4), 1e-12)).toBe(true);
          expect(closeTo(new Vec4(...a).add(b), glv4.add([], a, b))).toBe(true);
          expect(closeTo(new Vec4().add(a, b), glv4.add([], a, b))).toBe(true);
          expect(closeTo(new Vec4(...a).lerp(b, t), glv4.lerp([], a, b, t))).toBe(true);
          expect(closeTo(new Vec4(...a).applyMatrix4(m), glv4.transformMat4([], a, m))).toBe(true);
          expect(new Vec4(...a).len()).toBeCloseTo(glv4.length(a), 12);
        },
      ),
      { numRuns: 1000 },
    );
    const v = new Vec4(1, 2, 3, 4);
    expect([v.x, v.y, v.z, v.w]).toEqual([1, 2, 3, 4]);
    v.w = 9;
    expect(v.toArray([], 0)).toEqual([1, 2, 3, 9]);
    expect([...new Vec4().fromArray([0, 1, 2, 3, 4], 1)]).toEqual([1, 2, 3, 4]);
    expect(v.clone().equals(v)).toBe(true);
    expect([...new Vec4(2)]).toEqual([2, 2, 2, 2]);
  });
});
