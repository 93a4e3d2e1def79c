import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, quat as glq, mat3 as glm3 } from 'gl-matrix';
import * as THREE from 'three';
import * as OGL from 'ogl';
import { Quat } from '../../src/math/Quat.js';
import { Euler } from '../../src/math/Euler.js';
import { closeTo, expectAliasedOperands, quatEqual, quatAngle, num, angle, nonZeroVec3, unitQuat } from './helpers/matchers.js';
import { hamilton, axisAngleQuat, quatMatrix } from '../oracles.js';

glMatrix.setMatrixArrayType(Array);

const RUNS = { numRuns: 2000 };
const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
const anyDouble = fc.double({ noNaN: false }); // includes NaN, ±Infinity, -0, subnormals

/** Count onChange calls. */
function counted(q) {
  const c = { n: 0 };
  q.onChange = () => c.n++;
  return c;
}

describe('Quat storage', () => {
  it('defaults to the identity, is an Array [x, y, z, w] with accessors', () => {
    const q = new Quat();
    expect([...q]).toEqual([0, 0, 0, 1]);
    expect(q).toBeInstanceOf(Array);
    const r = new Quat(1, 2, 3, 4);
    expect([r.x, r.y, r.z, r.w]).toEqual([1, 2, 3, 4]);
    r.z = 9;
    expect(r[2]).toBe(9);
    expect(r.slice(0, 2)).not.toBeInstanceOf(Quat);
  });

  it('a quaternion that was set reads back bit-for-bit (set, copy, fromArray, setters, constructor)', () => {
    property(
      fc.property(anyDouble, anyDouble, anyDouble, anyDouble, (x, y, z, w) => {
        const same = (q) =>
          Object.is(q[0], x) && Object.is(q[1], y) && Object.is(q[2], z) && Object.is(q[3], w);
        expect(same(new Quat(x, y, z, w))).toBe(true);
        expect(same(new Quat().set(x, y, z, w))).toBe(true);
        expect(same(new Quat().set([x, y, z, w]))).toBe(true);
        expect(same(new Quat().copy([x, y, z, w]))).toBe(true);
        expect(same(new Quat().fromArray([7, x, y, z, w], 1))).toBe(true);
        const q = new Quat();
        q.x = x;
        q.y = y;
        q.z = z;
        q.w = w;
        expect(same(q)).toBe(true);
        expect(same(q.toArray())).toBe(true);
        expect(same(q.clone())).toBe(true);
      }),
      RUNS,
    );
  });
});

describe('Quat change notification', () => {
  const e = () => new Euler(0.1, 0.2, 0.3, 'XYZ');
  const mutators = [
    ['x setter', (q) => (q.x = 1)],
    ['y setter', (q) => (q.y = 1)],
    ['z setter', (q) => (q.z = 1)],
    ['w setter', (q) => (q.w = 0.5)],
    ['identity', (q) => q.identity()],
    ['set', (q) => q.set(0, 0, 1, 0)],
    ['set(array)', (q) => q.set([0, 0, 1, 0])],
    ['copy', (q) => q.copy([0, 1, 0, 0])],
    ['multiply(a)', (q) => q.multiply([0, 1, 0, 0])],
    ['multiply(a, b)', (q) => q.multiply([0, 1, 0, 0], [1, 0, 0, 0])],
    ['premultiply', (q) => q.premultiply([0, 1, 0, 0])],
    ['rotateX', (q) => q.rotateX(1)],
    ['rotateY', (q) => q.rotateY(1)],
    ['rotateZ', (q) => q.rotateZ(1)],
    ['inverse', (q) => q.inverse()],
    ['invert', (q) => q.invert([1, 2, 3, 4])],
    ['conjugate', (q) => q.conjugate()],
    ['normalize', (q) => q.normalize([1, 2, 3, 4])],
    ['fromMatrix3', (q) => q.fromMatrix3([1, 0, 0, 0, 0, 1, 0, -1, 0])],
    ['fromEuler', (q) => q.fromEuler(e())],
    ['fromAxisAngle', (q) => q.fromAxisAngle([1, 1, 0], 1)],
    ['slerp', (q) => q.slerp([0, 1, 0, 0], 0.3)],
    ['nlerp', (q) => q.nlerp([0, 1, 0, 0], 0.3)],
    ['fromArray', (q) => q.fromArray([0, 0, 0, 1])],
  ];
  for (const [name, f] of mutators) {
    it(`${name} notifies exactly once, after the new value is in place`, () => {
      const q = new Quat(0.5, 0.5, 0.5, 0.5);
      const seen = [];
      q.onChange = () => seen.push([...q]);
      f(q);
      expect(seen).toHaveLength(1);
      expect(seen[0]).toEqual([...q]);
    });
  }

  it('fromEuler(e, true) does not notify; reads do not notify', () => {
    const q = new Quat();
    const c = counted(q);
    q.fromEuler(e(), true);
    q.dot(q);
    q.len();
    q.toArray();
    q.clone();
    q.equals(q);
    q.toAxisAngle([0, 0, 0]);
    expect(c.n).toBe(0);
    expect(quatEqual(q, new Quat().fromEuler(e()))).toBe(true);
  });
});

describe('Quat algebra (gl-matrix oracle)', () => {
  it('multiply / premultiply for every aliasing; one argument means this = this · a', () => {
    property(
      fc.property(unitQuat(), unitQuat(), (a, b) => {
        const want = glq.multiply([], a, b);
        expect(closeTo(want, hamilton(a, b))).toBe(true);
        const A = new Quat(...a);
        const B = new Quat(...b);
        const out = new Quat();
        expect(out.multiply(A, B)).toBe(out);
        expect(closeTo(out, want)).toBe(true);
        expect([...A]).toEqual(a);
        expect([...B]).toEqual(b);
        expectAliasedOperands((v) => new Quat(...v), 'multiply', a, b, want);
        const S = new Quat(...a);
        expect(closeTo(S.multiply(S, S), glq.multiply([], a, a))).toBe(true);
        expect(closeTo(new Quat(...b).premultiply(a), want)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });

  it('rotateX/Y/Z = this · axis-angle quaternion (gl-matrix rotateX/Y/Z)', () => {
    property(
      fc.property(unitQuat(), angle(), (a, t) => {
        expect(closeTo(new Quat(...a).rotateX(t), glq.rotateX([], a, t))).toBe(true);
        expect(closeTo(new Quat(...a).rotateY(t), glq.rotateY([], a, t))).toBe(true);
        expect(closeTo(new Quat(...a).rotateZ(t), glq.rotateZ([], a, t))).toBe(true);
        expect(closeTo(new Quat(...a).rotateY(t), hamilton(a, axisAngleQuat([0, 1, 0], t)))).toBe(true);
      }),
      RUNS,
    );
  });

  it('inverse / invert / conjugate / normalize / dot / len, with and without an argument', () => {
    property(
      fc.property(
        fc.tuple(num(), num(), num(), num()).filter((q) => Math.hypot(...q) > 1e-3),
        (a) => {
          const A = new Quat(...a);
          expect(closeTo(new Quat().inverse(A), glq.invert([], a))).toBe(true);
          expect(closeTo(new Quat(...a).inverse(), glq.invert([], a))).toBe(true);
          expect(closeTo(new Quat(...a).invert(), glq.invert([], a))).toBe(true);
          expect([...new Quat().conjugate(A)]).toEqual(glq.conjugate([], a));
          expect([...new Quat(...a).conjugate()]).toEqual(glq.conjugate([], a));
          expect(closeTo(new Quat().normalize(A), glq.normalize([], a))).toBe(true);
          expect(closeTo(new Quat(...a).normalize(), glq.normalize([], a))).toBe(true);
          expect([...A]).toEqual(a);
          expect(A.dot(A)).toBeCloseTo(glq.dot(a, a), 10);
          expect(A.len()).toBeCloseTo(glq.length(a), 12);
          // q · q⁻¹ = identity
          expect(closeTo(new Quat().multiply(A, new Quat().inverse(A)), [0, 0, 0, 1], 1e-12)).toBe(true);
        },
      ),
      { numRuns: 1000 },
    );
    expect([...new Quat(0, 0, 0, 0).inverse()]).toEqual([-0, -0, -0, 0]);
    expect([...new Quat(0, 0, 0, 0).normalize()]).toEqual([0, 0, 0, 1]);
  });

  it('equals is exact', () => {
    expect(new Quat(1, 2, 3, 4).equals([1, 2, 3, 4])).toBe(true);
    expect(new Quat(1, 2, 3, 4).equals([-1, -2, -3, -4])).toBe(false);
  });
});

describe('Quat conversions', () => {
  it('fromMatrix3 inverts docs/lesson.md#quaternion-matrix R(q) up to sign, incl. near 180°; matches gl-matrix fromMat3', () => {
    const near180 = fc
      .tuple(nonZeroVec3(), fc.double({ min: Math.PI - 1e-3, max: Math.PI, noNaN: true }))
      .map(([u, t]) => {
        const l = Math.hypot(...u);
        return axisAngleQuat(
          u.map((v) => v / l),
          t,
        );
      });
    property(
      fc.property(fc.oneof(unitQuat(), near180), (q) => {
        const R = quatMatrix(q);
        const m3 = [R[0][0], R[1][0], R[2][0], R[0][1], R[1][1], R[2][1], R[0][2], R[1][2], R[2][2]];
        const got = new Quat().fromMatrix3(m3);
        expect(quatEqual(got, q, 1e-12)).toBe(true);
        expect(quatEqual(got, glq.fromMat3([], m3), 1e-12)).toBe(true);
        expect(quatEqual(got, glq.fromMat3([], glm3.fromQuat([], q)), 1e-12)).toBe(true);
      }),
      RUNS,
    );
    expect(() => new Quat().fromMatrix3([1, 0, 0, 0, NaN, 0, 0, 0, 1])).toThrow(/m\[4\]/);
  });

  it('fromEuler matches three.js and OGL for all six orders, and the product of elementary quaternions', () => {
    const axes = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
    property(
      fc.property(angle(), angle(), angle(), fc.constantFrom(...ORDERS), (x, y, z, order) => {
        const q = new Quat().fromEuler(new Euler(x, y, z, order));
        const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(x, y, z, order));
        expect(quatEqual(q, [t.x, t.y, t.z, t.w], 1e-12)).toBe(true);
        const o = new OGL.Quat().fromEuler(new OGL.Euler(x, y, z, order));
        expect(quatEqual(q, [o[0], o[1], o[2], o[3]], 1e-12)).toBe(true);
        // Intrinsic 'ABC' = q_A(a) · q_B(b) · q_C(c), built in the test (docs/lesson.md#axis-angle + Hamilton).
        const byAxis = { X: x, Y: y, Z: z };
        const [A, B, C] = order;
        const want = hamilton(
          hamilton(axisAngleQuat(axes[A], byAxis[A]), axisAngleQuat(axes[B], byAxis[B])),
          axisAngleQuat(axes[C], byAxis[C]),
        );
        expect(quatEqual(q, want, 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });

  it('fromEuler reads a plain array as YXZ and rejects non-finite angles and bad orders', () => {
    expect(
      quatEqual(new Quat().fromEuler([0.1, 0.2, 0.3]), new Quat().fromEuler(new Euler(0.1, 0.2, 0.3, 'YXZ'))),
    ).toBe(true);
    expect(() => new Quat().fromEuler(new Euler(0, NaN, 0))).toThrow(RangeError);
    expect(() => new Quat().fromEuler(new Euler(0, NaN, 0))).toThrow(/euler\.y/);
    expect(() => new Quat().fromEuler([0, 0, Infinity])).toThrow(/euler\.z/);
    const bad = Object.assign([0, 0, 0], { order: 'XYX' });
    expect(() => new Quat().fromEuler(bad)).toThrow(/order/);
  });

  it('fromAxisAngle is docs/lesson.md#axis-angle with the axis normalised here (three.js with a unit axis)', () => {
    property(
      fc.property(nonZeroVec3(100), angle(), (axis, t) => {
        const l = Math.hypot(...axis);
        const u = axis.map((v) => v / l);
        const q = new Quat().fromAxisAngle(axis, t);
        expect(closeTo(q, axisAngleQuat(u, t), 1e-14)).toBe(true);
        expect(Math.abs(q.len() - 1)).toBeLessThan(1e-15);
        const th = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...u), t);
        expect(closeTo(q, [th.x, th.y, th.z, th.w], 1e-14)).toBe(true);
      }),
      RUNS,
    );
  });

  it('fromAxisAngle: zero axis, non-finite axis, non-finite angle throw RangeErrors that say so', () => {
    const q = new Quat(1, 2, 3, 4);
    expect(() => q.fromAxisAngle([0, 0, 0], 1)).toThrow(RangeError);
    expect(() => q.fromAxisAngle([0, 0, 0], 1)).toThrow(/axis is \(0, 0, 0\), which has no direction/);
    expect(() => q.fromAxisAngle([NaN, 1, 0], 1)).toThrow(/axis\[0\] is NaN; expected a finite number/);
    expect(() => q.fromAxisAngle([Infinity, 1, 0], 1)).toThrow(/axis\[0\] is Infinity; expected a finite number/);
    expect(() => q.fromAxisAngle([0, 1, 0], NaN)).toThrow(/angle/);
    expect([...q]).toEqual([1, 2, 3, 4]); // untouched
  });

  it('toAxisAngle returns angle in [0, π] and an axis that rebuild the rotation (gl-matrix getAxisAngle)', () => {
    property(
      fc.property(
        nonZeroVec3(),
        fc.double({ min: -4 * Math.PI, max: 4 * Math.PI, noNaN: true }),
        (axis, t) => {
          // Below ~1e-300 rad the vector part is subnormal and no longer encodes a unit axis.
          fc.pre(t === 0 || Math.abs(t) > 1e-300);
          const q = new Quat().fromAxisAngle(axis, t);
          const out = [0, 0, 0];
          const a = q.toAxisAngle(out);
          expect(a).toBeGreaterThanOrEqual(0);
          expect(a).toBeLessThanOrEqual(Math.PI);
          expect(Math.abs(Math.hypot(...out) - 1)).toBeLessThan(1e-12);
          expect(quatEqual(axisAngleQuat(out, a), q, 1e-12)).toBe(true);
          if (q[3] > 1e-3 && q[3] < 1 - 1e-6) {
            const ga = [0, 0, 0];
            expect(a).toBeCloseTo(glq.getAxisAngle(ga, q), 8);
            expect(closeTo(out, ga, 1e-6)).toBe(true);
          }
        },
      ),
      RUNS,
    );
  });

  it('toAxisAngle: identity gives (1, 0, 0) and 0; w a hair above 1 gives no NaN', () => {
    const out = [9, 9, 9];
    expect(new Quat().toAxisAngle(out)).toBe(0);
    expect(out).toEqual([1, 0, 0]);
    const hair = new Quat(1e-9, 0, 0, 1 + 2 ** -52);
    const ax = [0, 0, 0];
    const a = hair.toAxisAngle(ax);
    expect(Number.isNaN(a)).toBe(false);
    expect(a).toBeCloseTo(2e-9, 20);
    expect(ax).toEqual([1, 0, 0]);
    // The oracles' acos-based versions fail on exactly this input:
    expect(Number.isNaN(glq.getAxisAngle([0, 0, 0], hair))).toBe(true);
    expect(new Quat(0, 0, 0, 1 + 2 ** -52).toAxisAngle(ax)).toBe(0);
    // a negative w flips to keep the angle ≤ π
    const neg = new Quat(0, Math.sin(0.1), 0, -Math.cos(0.1));
    // -q = (0, -sin 0.1, 0, cos 0.1): 0.2 rad about -y
    expect(neg.toAxisAngle(ax)).toBeCloseTo(0.2, 14);
    expect(closeTo(ax, [0, -1, 0], 1e-15)).toBe(true);
  });
});

describe('Quat interpolation', () => {
  it('slerp matches gl-matrix (shortest path), is unit, endpoints exact, constant angular speed', () => {
    property(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const s = new Quat(...a).slerp(b, t);
        expect(closeTo(s, glq.normalize([], glq.slerp([], a, b, t)), 1e-9)).toBe(true);
        expect(Math.abs(s.len() - 1)).toBeLessThan(1e-14);
        const total = quatAngle(a, b);
        expect(Math.abs(quatAngle(a, s) - t * total)).toBeLessThan(1e-7);
        expect(quatEqual(new Quat(...a).slerp(b, 0), a, 1e-12)).toBe(true);
        expect(quatEqual(new Quat(...a).slerp(b, 1), b, 1e-12)).toBe(true);
        // aliasing: this as the target too
        const S = new Quat(...a);
        expect(quatEqual(S.slerp(S, t), a, 1e-15)).toBe(true);
      }),
      RUNS,
    );
  });

  it('slerp(q, t, false) takes the long way when the dot product is negative', () => {
    const a = [0, 0, 0, 1];
    const b = axisAngleQuat([0, 0, 1], 1).map((v) => -v); // same rotation as +1 rad, dot < 0
    const short = new Quat(...a).slerp(b, 0.5);
    const long = new Quat(...a).slerp(b, 0.5, false);
    expect(quatEqual(short, axisAngleQuat([0, 0, 1], 0.5), 1e-14)).toBe(true);
    // long path: the 4D arc from a to b is π - 0.5 rad, so halfway is a rotation of
    // 2·(π - 0.5)/2 = π - 0.5 about -z.
    expect(quatEqual(long, axisAngleQuat([0, 0, -1], Math.PI - 0.5), 1e-14)).toBe(true);
    // exactly opposite quaternions, long way: still unit and finite
    const opp = new Quat(0, 0, 0, 1).slerp([0, 0, 0, -1], 0.25, false);
    expect(opp.every(Number.isFinite)).toBe(true);
    expect(Math.abs(opp.len() - 1)).toBeLessThan(1e-15);
  });

  it('slerp of nearly parallel quaternions stays finite and unit', () => {
    property(
      fc.property(
        unitQuat(),
        fc.double({ min: 1e-12, max: 1e-6, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, eps, t) => {
          const b = new Quat(a[0] + eps, a[1], a[2], a[3]).normalize();
          const s = new Quat(...a).slerp(b, t);
          expect(s.every(Number.isFinite)).toBe(true);
          expect(Math.abs(s.len() - 1)).toBeLessThan(1e-14);
          expect(quatAngle(s, a)).toBeLessThanOrEqual(quatAngle(a, b) + 1e-12);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('nlerp lies on the slerp arc, is unit, and has exact endpoints', () => {
    property(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        fc.pre(quatAngle(a, b) > 1e-3);
        const n = new Quat(...a).nlerp(b, t);
        expect(Math.abs(n.len() - 1)).toBeLessThan(1e-14);
        const total = quatAngle(a, b);
        expect(Math.abs(quatAngle(a, n) + quatAngle(n, b) - total)).toBeLessThan(1e-7);
        expect(quatEqual(new Quat(...a).nlerp(b, 0), a, 1e-15)).toBe(true);
        expect(quatEqual(new Quat(...a).nlerp(b, 1), b, 1e-15)).toBe(true);
      }),
      RUNS,
    );
  });
});

describe('Quat runs OGL code unchanged', () => {
  it("a chain of OGL calls gives OGL's numbers", () => {
    property(
      fc.property(unitQuat(), unitQuat(), angle(), nonZeroVec3(), (a, b, t, axis) => {
        const l = Math.hypot(...axis);
        const u = axis.map((v) => v / l); // OGL expects a unit axis
        const run = (Q) => {
          const q = new Q(...a)
            .multiply(new Q(...b))
            .rotateX(t)
            .rotateY(-t)
            .rotateZ(t / 2);
          const r = new Q().fromAxisAngle(u, t).multiply(q);
          // OGL does not renormalise slerp's result (off by up to ~1e-7 near parallel); we do.
          const s = new Q(...a).slerp(r, 0.3).normalize();
          return [
            ...q.slice(0, 4),
            ...r.slice(0, 4),
            ...new Q().copy(s).inverse().slice(0, 4),
            ...new Q().conjugate(s).slice(0, 4),
            q.dot(r),
          ];
        };
        expect(closeTo(run(Quat), run(OGL.Quat), 1e-9)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});
