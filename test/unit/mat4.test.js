import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import * as THREE from 'three';
import * as OGL from 'ogl';
import { Mat4 } from '../../src/math/Mat4.js';
import { Quat } from '../../src/math/Quat.js';
import { Vec3 } from '../../src/math/Vec3.js';
import {
  closeTo,
  quatEqual,
  num,
  vec3,
  nonZeroVec3,
  unitQuat,
  mat4 as arbMat4,
  posScale,
  lessonQuatMatrix,
  rowsOf,
  angle,
} from './helpers/matchers.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

const RUNS = { numRuns: 2000 };
// Invertible and well conditioned: diagonally dominant (Gershgorin: eigenvalues in [1, 7])
// times a rotation-translation-scale.
const well = fc
  .tuple(fc.array(num(1), { minLength: 16, maxLength: 16 }), unitQuat(), vec3(), vec3(1))
  .map(([e, q, p, s]) => {
    for (let i = 0; i < 16; i += 5) e[i] += 4;
    const trs = glm.fromRotationTranslationScale(
      [],
      q,
      p,
      s.map((v) => (v < 0 ? v - 0.5 : v + 0.5)),
    );
    return glm.multiply([], trs, e);
  });

describe('Mat4 layout', () => {
  it('is an identity by default, column-major, with x/y/z/w as the last column', () => {
    const m = new Mat4();
    expect([...m]).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(m).toBeInstanceOf(Array);
    expect(m.length).toBe(16);
    const t = new Mat4().translate([1, 2, 3]);
    expect([t[12], t[13], t[14]]).toEqual([1, 2, 3]);
    expect([t.x, t.y, t.z, t.w]).toEqual([1, 2, 3, 1]);
    t.x = 7;
    expect(t[12]).toBe(7);
    expect(Array.isArray(t.slice(0, 4)) && !(t.slice(0, 4) instanceof Mat4)).toBe(true);
  });

  it('set / copy / fromArray / toArray / clone / equals', () => {
    const vals = Array.from({ length: 16 }, (_, i) => i * 1.5 - 3);
    const m = new Mat4().set(...vals);
    expect([...m]).toEqual(vals);
    expect([...new Mat4().set(vals)]).toEqual(vals);
    expect([...new Mat4().copy(m)]).toEqual(vals);
    expect([...new Mat4().fromArray([9, ...vals], 1)]).toEqual(vals);
    expect(m.toArray([0, 0], 2).slice(2)).toEqual(vals);
    const c = m.clone();
    expect(c).not.toBe(m);
    expect(c.equals(m)).toBe(true);
    c[5] += 1e-12;
    expect(c.equals(m)).toBe(false);
  });
});

describe('Mat4 products (gl-matrix oracle)', () => {
  it('multiply(a, b) for every aliasing, returns this, inputs untouched', () => {
    property(
      fc.property(arbMat4(), arbMat4(), (a, b) => {
        const want = glm.multiply([], a, b);
        const out = new Mat4();
        const A = new Mat4().copy(a);
        const B = new Mat4().copy(b);
        expect(out.multiply(A, B)).toBe(out);
        expect(closeTo(out, want)).toBe(true);
        expect([...A]).toEqual(a);
        expect([...B]).toEqual(b);
        // out === a
        expect(closeTo(new Mat4().copy(a).multiply(b), want)).toBe(true);
        const A2 = new Mat4().copy(a);
        expect(closeTo(A2.multiply(A2, b), want)).toBe(true);
        // out === b
        const B2 = new Mat4().copy(b);
        expect(closeTo(B2.multiply(a, B2), want)).toBe(true);
        // out === a === b
        const S = new Mat4().copy(a);
        expect(closeTo(S.multiply(S, S), glm.multiply([], a, a))).toBe(true);
        // premultiply: this = m · this
        expect(closeTo(new Mat4().copy(b).premultiply(a), want)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });

  it('multiply(number) scales all elements; add / sub', () => {
    property(
      fc.property(arbMat4(), arbMat4(), num(), (a, b, s) => {
        expect(closeTo(new Mat4().copy(a).multiply(s), glm.multiplyScalar([], a, s))).toBe(true);
        expect(closeTo(new Mat4().copy(a).add(b), glm.add([], a, b))).toBe(true);
        expect(closeTo(new Mat4().add(a, b), glm.add([], a, b))).toBe(true);
        expect(closeTo(new Mat4().copy(a).sub(b), glm.subtract([], a, b))).toBe(true);
        expect(closeTo(new Mat4().sub(a, b), glm.subtract([], a, b))).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('inverse / invert, aliased and not, match gl-matrix and give m·m⁻¹ = I', () => {
    property(
      fc.property(well, (a) => {
        const want = glm.invert([], a);
        const A = new Mat4().copy(a);
        const out = new Mat4();
        expect(out.inverse(A)).toBe(out);
        expect([...A]).toEqual(a);
        expect(closeTo(out, want, 1e-8)).toBe(true);
        expect(closeTo(new Mat4().copy(a).inverse(), want, 1e-8)).toBe(true);
        expect(closeTo(new Mat4().copy(a).invert(), want, 1e-8)).toBe(true);
        expect(closeTo(new Mat4().multiply(A, out), new Mat4(), 1e-8)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });

  it('inverse of a singular or non-finite matrix is the zero matrix, never the stale one', () => {
    const garbage = () => new Mat4().fill(42);
    const singular = [
      [1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 0, 0, 0, 1, 1], // col1 = 2·col0
      [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], // zero column
      new Array(16).fill(0),
      [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, NaN],
      [Infinity, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    ];
    for (const s of singular) {
      expect([...garbage().inverse(s)]).toEqual(new Array(16).fill(0));
      expect([...new Mat4().copy(s).inverse()]).toEqual(new Array(16).fill(0));
      // gl-matrix agrees these are singular (it returns null); OGL would keep the old matrix.
      if (s.every(Number.isFinite)) expect(glm.invert([], s)).toBeNull();
    }
  });

  it('determinant and transpose (aliased and not)', () => {
    property(
      fc.property(arbMat4(), (a) => {
        const A = new Mat4().copy(a);
        expect(Math.abs(A.determinant() - glm.determinant(a))).toBeLessThan(
          1e-9 * Math.max(1, Math.abs(glm.determinant(a))),
        );
        expect([...new Mat4().transpose(A)]).toEqual(glm.transpose([], a));
        expect([...A]).toEqual(a);
        expect([...new Mat4().copy(a).transpose()]).toEqual(glm.transpose([], a));
      }),
      { numRuns: 1000 },
    );
  });
});

describe('Mat4 transforms (gl-matrix oracle)', () => {
  it('translate / rotate / scale with m = this and with a separate m', () => {
    property(
      fc.property(arbMat4(), vec3(), nonZeroVec3(), angle(), vec3(), (a, t, axis, rad, s) => {
        const A = new Mat4().copy(a);
        expect(closeTo(new Mat4().translate(t, A), glm.translate([], a, t))).toBe(true);
        expect(closeTo(new Mat4().copy(a).translate(t), glm.translate([], a, t))).toBe(true);
        expect(closeTo(new Mat4().rotate(rad, axis, A), glm.rotate([], a, rad, axis), 1e-10)).toBe(true);
        expect(closeTo(new Mat4().copy(a).rotate(rad, axis), glm.rotate([], a, rad, axis), 1e-10)).toBe(true);
        expect(closeTo(new Mat4().scale(s, A), glm.scale([], a, s))).toBe(true);
        expect(closeTo(new Mat4().copy(a).scale(s), glm.scale([], a, s))).toBe(true);
        expect(closeTo(new Mat4().copy(a).scale(s[0]), glm.scale([], a, [s[0], s[0], s[0]]))).toBe(true);
        expect([...A]).toEqual(a);
      }),
      { numRuns: 1000 },
    );
  });

  it('rotate about a zero or non-finite axis throws a RangeError naming the axis', () => {
    expect(() => new Mat4().rotate(1, [0, 0, 0])).toThrow(RangeError);
    expect(() => new Mat4().rotate(1, [0, 0, 0])).toThrow(/axis/);
    expect(() => new Mat4().rotate(1, [NaN, 0, 1])).toThrow(RangeError);
  });
});

describe('Mat4 ↔ quaternion, compose / decompose', () => {
  it('fromQuaternion is docs/lesson.md#quaternion-matrix R(q) and matches gl-matrix fromQuat', () => {
    property(
      fc.property(unitQuat(), (q) => {
        const m = new Mat4().fill(5).fromQuaternion(q);
        expect(closeTo(rowsOf(m).flat(), lessonQuatMatrix(q).flat())).toBe(true);
        expect([m[3], m[7], m[11], m[12], m[13], m[14], m[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
        expect(closeTo(m, glm.fromQuat([], q))).toBe(true);
      }),
      RUNS,
    );
  });

  it('compose = T·R·S (three.js compose, gl-matrix fromRotationTranslationScale)', () => {
    property(
      fc.property(unitQuat(), vec3(), vec3(5), (q, p, s) => {
        const m = new Mat4().compose(q, p, s);
        const three = new THREE.Matrix4().compose(
          new THREE.Vector3(...p),
          new THREE.Quaternion(...q),
          new THREE.Vector3(...s),
        );
        expect(closeTo(m, three.elements)).toBe(true);
        expect(closeTo(m, glm.fromRotationTranslationScale([], q, p, s))).toBe(true);
      }),
      RUNS,
    );
  });

  it('getRotation is correct under non-uniform scale (2, 3, 4): reference built in the test', () => {
    // Reference: rotation R(q) from docs/lesson.md#quaternion-matrix, columns scaled by 2, 3, 4, translation.
    const q = [0.1, -0.5, 0.7, 0.3];
    const l = Math.hypot(...q);
    const u = q.map((v) => v / l);
    const R = lessonQuatMatrix(u);
    const s = [2, 3, 4];
    const m = new Mat4();
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] = R[r][c] * s[c];
    m.setPosition([5, -6, 7]);
    const got = new Quat();
    expect(m.getRotation(got)).toBe(m);
    expect(quatEqual(got, u, 1e-14)).toBe(true);
    expect(Math.abs(got.len() - 1)).toBeLessThan(1e-15);
    // OGL's (and gl-matrix's) version mixes rows and columns: not a unit quaternion here.
    const ogl = new OGL.Quat();
    new OGL.Mat4().copy(m).getRotation(ogl);
    expect(Math.abs(Math.hypot(...ogl.slice(0, 4)) - 1)).toBeGreaterThan(0.01);
  });

  it('getRotation / getScaling / getTranslation / decompose recover compose inputs (three.js decompose oracle)', () => {
    property(
      fc.property(
        unitQuat(),
        vec3(),
        posScale(),
        posScale(),
        posScale(),
        fc.boolean(),
        (q, p, sx, sy, sz, mirror) => {
          const s = [mirror ? -sx : sx, sy, sz];
          const m = new Mat4().compose(q, p, s);
          const three = new THREE.Matrix4().fromArray(m);
          const tp = new THREE.Vector3();
          const tq = new THREE.Quaternion();
          const ts = new THREE.Vector3();
          three.decompose(tp, tq, ts);
          const dq = new Quat();
          const dp = new Vec3();
          const ds = new Vec3();
          expect(m.decompose(dq, dp, ds)).toBe(m);
          expect(closeTo(dp, p)).toBe(true);
          expect(closeTo(ds, [ts.x, ts.y, ts.z], 1e-10)).toBe(true);
          expect(quatEqual(dq, [tq.x, tq.y, tq.z, tq.w], 1e-9)).toBe(true);
          if (!mirror) {
            expect(quatEqual(dq, q, 1e-9)).toBe(true);
            expect(closeTo(ds, s, 1e-10)).toBe(true);
          }
          expect(closeTo(new Mat4().compose(dq, dp, ds), m, 1e-9)).toBe(true);
          const gq = new Quat();
          m.getRotation(gq);
          expect(quatEqual(gq, dq, 1e-12)).toBe(true);
          expect(Math.abs(gq.len() - 1)).toBeLessThan(1e-14);
          const gs = new Vec3();
          expect(m.getScaling(gs)).toBe(m);
          expect(closeTo(gs, [sx, sy, sz], 1e-10)).toBe(true);
          const gt = [0, 0, 0];
          m.getTranslation(gt);
          expect(gt).toEqual([m[12], m[13], m[14]]);
          expect(m.getMaxScaleOnAxis()).toBeCloseTo(Math.max(sx, sy, sz), 10);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('getRotation / decompose notify a Quat exactly once, and accept plain arrays', () => {
    const m = new Mat4().compose([0, 0, Math.SQRT1_2, Math.SQRT1_2], [1, 2, 3], [2, 3, 4]);
    const q = new Quat();
    let n = 0;
    q.onChange = () => n++;
    m.getRotation(q);
    expect(n).toBe(1);
    m.decompose(q, [0, 0, 0], [0, 0, 0]);
    expect(n).toBe(2);
    const plain = [0, 0, 0, 0];
    m.getRotation(plain);
    expect(quatEqual(plain, [0, 0, Math.SQRT1_2, Math.SQRT1_2], 1e-15)).toBe(true);
  });
});

describe('Mat4 projections and lookAt', () => {
  it('fromPerspective (fov in radians) matches gl-matrix and OGL; far = Infinity', () => {
    property(
      fc.property(
        fc.double({ min: 0.1, max: 3, noNaN: true }),
        fc.double({ min: 0.2, max: 5, noNaN: true }),
        fc.double({ min: 0.01, max: 1, noNaN: true }),
        fc.double({ min: 2, max: 1000, noNaN: true }),
        (fov, aspect, near, far) => {
          const m = new Mat4().fromPerspective({ fov, aspect, near, far });
          expect(closeTo(m, glm.perspective([], fov, aspect, near, far))).toBe(true);
          expect(closeTo(m, new OGL.Mat4().fromPerspective({ fov, aspect, near, far }))).toBe(true);
          const inf = new Mat4().fromPerspective({ fov, aspect, near, far: Infinity });
          expect(closeTo(inf, glm.perspective([], fov, aspect, near, Infinity))).toBe(true);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('fromOrthogonal matches gl-matrix ortho', () => {
    property(
      fc.property(num(), num(), num(), fc.double({ min: 0.1, max: 5, noNaN: true }), (l, b, n, size) => {
        const o = { left: l, right: l + size, bottom: b, top: b + 2 * size, near: n, far: n + 3 * size };
        const want = glm.ortho([], o.left, o.right, o.bottom, o.top, o.near, o.far);
        expect(closeTo(new Mat4().fromOrthogonal(o), want, 1e-10)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('lookAt is gl-matrix targetTo (and OGL lookAt); degenerate cases stay orthonormal', () => {
    property(
      fc.property(vec3(), nonZeroVec3(), nonZeroVec3(), (eye, d, up) => {
        const target = [eye[0] + d[0], eye[1] + d[1], eye[2] + d[2]];
        const c = Math.hypot(
          d[1] * up[2] - d[2] * up[1],
          d[2] * up[0] - d[0] * up[2],
          d[0] * up[1] - d[1] * up[0],
        );
        fc.pre(c > 1e-3 * Math.hypot(...d) * Math.hypot(...up));
        const m = new Mat4().lookAt(eye, target, up);
        expect(closeTo(m, glm.targetTo([], eye, target, up), 1e-9)).toBe(true);
        expect(closeTo(m, new OGL.Mat4().lookAt(eye, target, up), 1e-9)).toBe(true);
      }),
      RUNS,
    );
    const orthonormal = (m) => {
      const R = rowsOf(m);
      const RtR = [0, 1, 2].map((i) =>
        [0, 1, 2].map((j) => R[0][i] * R[0][j] + R[1][i] * R[1][j] + R[2][i] * R[2][j]),
      );
      return (
        closeTo(RtR.flat(), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-12) &&
        Math.abs(new Mat4().copy(m).determinant() - 1) < 1e-12
      );
    };
    for (const up of [
      [0, 1, 0],
      [0, -3, 0],
    ]) {
      const m = new Mat4().lookAt([0, 5, 0], [0, 0, 0], up); // up parallel to the view direction
      expect(m.every(Number.isFinite)).toBe(true);
      expect(orthonormal(m)).toBe(true);
      expect([m[8], m[9], m[10]]).toEqual([0, 1, 0]);
    }
    const same = new Mat4().lookAt([1, 2, 3], [1, 2, 3], [0, 1, 0]); // eye = target
    expect(orthonormal(same)).toBe(true);
    expect([same[12], same[13], same[14]]).toEqual([1, 2, 3]);
  });
});

describe('Mat4 runs OGL code unchanged', () => {
  it('the same chain of calls on OGL and gyrogl gives the same numbers', () => {
    property(
      fc.property(
        unitQuat(),
        vec3(),
        nonZeroVec3(),
        angle(),
        fc.tuple(posScale(), posScale(), posScale()),
        (q, p, axis, rad, s) => {
          const run = (M, Q) => {
            const m = new M().compose(new Q(...q), p, s);
            const n = new M().translate(p).rotate(rad, axis).scale(s).multiply(m);
            n.setPosition([1, 2, 3]);
            const inv = new M().inverse(n);
            const r = new M().fromQuaternion(new Q(...q)).multiply(inv, r0(M));
            return [...n, ...inv, ...r, n.determinant(), n.getMaxScaleOnAxis()];
          };
          const r0 = (M) => new M().translate([0.5, 0.25, -1]);
          const a = run(Mat4, Quat);
          const b = run(OGL.Mat4, OGL.Quat);
          expect(closeTo(a, b, 1e-8)).toBe(true);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('gl-matrix getRotation agrees with ours when there is no scale', () => {
    property(
      fc.property(unitQuat(), vec3(), (q, p) => {
        const m = new Mat4().compose(q, p, [1, 1, 1]);
        const ours = [0, 0, 0, 0];
        m.getRotation(ours);
        expect(quatEqual(ours, glm.getRotation([], m), 1e-12)).toBe(true);
        expect(quatEqual(ours, q, 1e-12)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});
