import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import * as THREE from 'three';
import * as OGL from 'ogl';
import { Euler } from '../../src/math/Euler.js';
import { Quat } from '../../src/math/Quat.js';
import { Mat4 } from '../../src/math/Mat4.js';
import { closeTo, quatEqual, quatAngle, angle, unitQuat } from './helpers/matchers.js';
import { quatMatrix, eulerMatrix, yxzMatrix } from '../oracles.js';

const RUNS = { numRuns: 2000 };
const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
const orderArb = fc.constantFrom(...ORDERS);
// conventions.js promises round trips within 1e-6 degrees (as a rotation angle), also right
// next to gimbal lock, where it snaps to the locked form.
const ROUND_TRIP = (1e-6 * Math.PI) / 180;

/** Angles equal modulo 2π (π and -π are the same angle). */
function sameAngles(a, b, tol) {
  for (let i = 0; i < 3; i++) {
    const d = a[i] - b[i];
    if (!(Math.abs(Math.atan2(Math.sin(d), Math.cos(d))) <= tol)) return false;
  }
  return true;
}

/** three.js quaternion of Euler angles, as [x, y, z, w]. */
function threeQuat(x, y, z, order) {
  const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(x, y, z, order));
  return [t.x, t.y, t.z, t.w];
}

/**
 * The rotation matrix (rows) of Euler(x, y, z, order): gyrogl's (and three.js's) Euler is the
 * intrinsic sequence `order` with each angle stored under its axis.
 */
function productMatrix(x, y, z, order) {
  const by = { X: x, Y: y, Z: z };
  return eulerMatrix(
    [...order].map((a) => by[a]),
    order,
  );
}

describe('Euler construction and order', () => {
  it('defaults like OGL: (0, 0, 0), y = z = x when omitted, order YXZ', () => {
    const e = new Euler();
    expect([...e]).toEqual([0, 0, 0]);
    expect(e.order).toBe('YXZ');
    expect([...new Euler(0.5)]).toEqual([0.5, 0.5, 0.5]);
    const f = new Euler(1, 2, 3, 'ZXY');
    expect([f.x, f.y, f.z, f.order]).toEqual([1, 2, 3, 'ZXY']);
    expect(f).toBeInstanceOf(Array);
    expect(f.length).toBe(3);
    expect(Euler.ORDERS).toEqual(ORDERS);
  });

  it('an unknown order throws a RangeError (a TypeError for a non-string) that lists the valid ones', () => {
    for (const bad of ['xyz', 'XYX', 'ABC', '', 'YXZ ', 42, null]) {
      expect(() => new Euler(0, 0, 0, bad)).toThrow(typeof bad === 'string' ? RangeError : TypeError);
      try {
        new Euler(0, 0, 0, bad);
      } catch (err) {
        expect(err.message).toMatch(/^Euler\.constructor: order is .*; expected one of /);
        for (const o of ORDERS) expect(err.message).toContain(`'${o}'`);
      }
    }
    const e = new Euler(1, 2, 3);
    expect(() => (e.order = 'XXX')).toThrow(
      /^Euler\.order: order is 'XXX'; expected one of 'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'/,
    );
    expect(e.order).toBe('YXZ');
    expect(() => e.reorder('zyx')).toThrow(/^Euler\.reorder: order is 'zyx'; expected one of/);
    expect(() => e.fromQuaternion([0, 0, 0, 1], 'Q')).toThrow(
      /^Euler\.fromQuaternion: order is 'Q'; expected/,
    );
    expect(() => e.fromRotationMatrix(new Mat4(), 'Q')).toThrow(
      /^Euler\.fromRotationMatrix: order is 'Q'; expected/,
    );
    expect(() => e.set(0, 0, 0, 'nope')).toThrow(/^Euler\.set: order is 'nope'; expected/);
    expect(() => e.set(0, 0, 0, 'nope')).toThrow(RangeError);
  });

  it('assigning order relabels (angles unchanged); reorder keeps the orientation', () => {
    property(
      fc.property(angle(), angle(), angle(), orderArb, orderArb, (x, y, z, from, to) => {
        const e = new Euler(x, y, z, from);
        e.order = to;
        expect([...e, e.order]).toEqual([x, y, z, to]);
        const r = new Euler(x, y, z, from);
        expect(r.reorder(to)).toBe(r);
        expect(r.order).toBe(to);
        expect(quatAngle(threeQuat(r.x, r.y, r.z, to), threeQuat(x, y, z, from))).toBeLessThan(ROUND_TRIP);
        // three.js's Euler.reorder also keeps the orientation
        const t = new THREE.Euler(x, y, z, from).reorder(to);
        // (three.js goes through a matrix and is less accurate near the lock: ~0.045°)
        expect(quatAngle(threeQuat(t.x, t.y, t.z, to), threeQuat(r.x, r.y, r.z, to))).toBeLessThan(1e-3);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('Euler → quaternion: the six Tait-Bryan orders', () => {
  it("'YXZ' is the lesson's matrix R = Ry(a)·Rx(b)·Rz(g) written out entry by entry (docs/lesson.md#yxz-matrix)", () => {
    property(
      fc.property(angle(), angle(), angle(), (b, a, g) => {
        const q = new Quat().fromEuler(new Euler(b, a, g)); // x = beta, y = alpha, z = gamma
        expect(closeTo(quatMatrix(q).flat(), yxzMatrix(a, b, g).flat(), 1e-14)).toBe(true);
      }),
      RUNS,
    );
  });

  it('every order equals the product of elementary rotations in that order, three.js and OGL', () => {
    property(
      fc.property(angle(), angle(), angle(), orderArb, (x, y, z, order) => {
        const q = new Quat().fromEuler(new Euler(x, y, z, order));
        expect(closeTo(quatMatrix(q).flat(), productMatrix(x, y, z, order).flat(), 1e-14)).toBe(true);
        expect(quatEqual(q, threeQuat(x, y, z, order), 1e-14)).toBe(true);
        const o = new OGL.Quat().fromEuler(new OGL.Euler(x, y, z, order));
        expect(quatEqual(q, o.slice(0, 4), 1e-14)).toBe(true);
      }),
      RUNS,
    );
  });

  it('gimbal lock (docs/lesson.md#gimbal-lock): R(a + d, 90°, g + d) = R(a, 90°, g) and R(a + d, -90°, g - d) = R(a, -90°, g)', () => {
    const h = Math.PI / 2;
    property(
      fc.property(angle(), angle(), angle(), (a, g, d) => {
        // Euler(x = beta, y = alpha, z = gamma, 'YXZ')
        const up = new Quat().fromEuler(new Euler(h, a, g));
        expect(quatEqual(new Quat().fromEuler(new Euler(h, a + d, g + d)), up, 1e-12)).toBe(true);
        const down = new Quat().fromEuler(new Euler(-h, a, g));
        expect(quatEqual(new Quat().fromEuler(new Euler(-h, a + d, g - d)), down, 1e-12)).toBe(true);
        // Reading back at the lock: third angle (z) is 0, the first (y) carries the turn.
        const e = new Euler().fromQuaternion(up);
        expect(e.x).toBeCloseTo(h, 6);
        expect(e.z).toBe(0);
        expect(quatAngle(new Quat().fromEuler(e), up)).toBeLessThan(ROUND_TRIP);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('quaternion / matrix → Euler', () => {
  it('fromQuaternion gives canonical angles that rebuild the rotation; matches three.js away from the lock', () => {
    property(
      fc.property(unitQuat(), orderArb, (q, order) => {
        const e = new Euler(0, 0, 0, 'XYZ');
        expect(e.fromQuaternion(q, order)).toBe(e);
        expect(e.order).toBe(order);
        expect(quatAngle(threeQuat(e.x, e.y, e.z, order), q)).toBeLessThan(ROUND_TRIP);
        const mid = { X: e.x, Y: e.y, Z: e.z }[order[1]];
        expect(Math.abs(mid)).toBeLessThanOrEqual(Math.PI / 2);
        for (const v of e) expect(Math.abs(v)).toBeLessThanOrEqual(Math.PI);
        if (Math.abs(mid) < 1.4) {
          const t = new THREE.Euler().setFromQuaternion(new THREE.Quaternion(...q), order);
          expect(sameAngles(e, [t.x, t.y, t.z], 1e-9)).toBe(true);
          const o = new OGL.Euler().fromQuaternion(new OGL.Quat(...q), order);
          expect(sameAngles(e, o.slice(0, 3), 1e-9)).toBe(true);
        }
      }),
      RUNS,
    );
  });

  it('fromRotationMatrix (also with scale) matches three.js setFromRotationMatrix', () => {
    property(
      fc.property(
        unitQuat(),
        orderArb,
        fc.tuple(fc.double({ min: 0.2, max: 5, noNaN: true }), fc.double({ min: 0.2, max: 5, noNaN: true })),
        (q, order, [s1, s2]) => {
          const m = new Mat4().compose(q, [1, 2, 3], [1, 1, 1]);
          const e = new Euler().fromRotationMatrix(m, order);
          expect(e.order).toBe(order);
          expect(quatAngle(threeQuat(e.x, e.y, e.z, order), q)).toBeLessThan(ROUND_TRIP);
          const mid = { X: e.x, Y: e.y, Z: e.z }[order[1]];
          if (Math.abs(mid) < 1.4) {
            const t = new THREE.Euler().setFromRotationMatrix(new THREE.Matrix4().fromArray(m), order);
            expect(sameAngles(e, [t.x, t.y, t.z], 1e-9)).toBe(true);
          }
          const scaled = new Mat4().compose(q, [0, 0, 0], [s1, s2, s1 * s2]);
          const es = new Euler().fromRotationMatrix(scaled, order);
          expect(quatAngle(threeQuat(es.x, es.y, es.z, order), q)).toBeLessThan(ROUND_TRIP);
          // default order is this.order
          const d = new Euler(0, 0, 0, order).fromRotationMatrix(m);
          expect(closeTo(d, e, 0)).toBe(true);
        },
      ),
      RUNS,
    );
  });

  it('non-finite or zero input to the conversions throws a RangeError naming the argument', () => {
    const e = new Euler(1, 2, 3);
    expect(() => e.fromQuaternion([0, 0, NaN, 1])).toThrow(RangeError);
    expect(() => e.fromQuaternion([0, 0, NaN, 1])).toThrow(/q\[2\]/);
    expect(() => e.fromQuaternion([0, 0, 0, 0])).toThrow(RangeError);
    const m = new Mat4();
    m[9] = Infinity;
    expect(() => e.fromRotationMatrix(m)).toThrow(/m\[9\]/);
    expect(() => new Euler(NaN, 0, 0).reorder('XYZ')).toThrow(RangeError);
    expect([...e, e.order]).toEqual([1, 2, 3, 'YXZ']); // untouched
  });
});

describe('Euler change notification and sync', () => {
  const mutators = [
    ['x setter', (e) => (e.x = 1)],
    ['y setter', (e) => (e.y = 1)],
    ['z setter', (e) => (e.z = 1)],
    ['order setter', (e) => (e.order = 'ZYX')],
    ['set', (e) => e.set(1, 2, 3)],
    ['set with order', (e) => e.set(1, 2, 3, 'XZY')],
    ['set(array)', (e) => e.set([1, 2, 3])],
    ['copy', (e) => e.copy(new Euler(1, 2, 3, 'XYZ'))],
    ['reorder', (e) => e.reorder('ZXY')],
    ['reorder to the same order', (e) => e.reorder('YXZ')],
    ['fromRotationMatrix', (e) => e.fromRotationMatrix(new Mat4().rotate(1, [1, 2, 3]))],
    ['fromQuaternion', (e) => e.fromQuaternion([0, 0.6, 0, 0.8])],
    ['fromArray', (e) => e.fromArray([1, 2, 3])],
  ];
  for (const [name, f] of mutators) {
    it(`${name} notifies exactly once, after the change`, () => {
      const e = new Euler(0.1, 0.2, 0.3);
      const seen = [];
      e.onChange = () => seen.push([...e, e.order]);
      f(e);
      expect(seen).toEqual([[...e, e.order]]);
    });
  }

  it('fromQuaternion(q, order, true) does not notify; reads do not notify', () => {
    const e = new Euler();
    let n = 0;
    e.onChange = () => n++;
    e.fromQuaternion([0, 0.6, 0, 0.8], undefined, true);
    e.toArray();
    e.clone();
    e.equals(e);
    void e.order;
    expect(n).toBe(0);
    expect(e.y).toBeCloseTo(2 * Math.atan2(0.6, 0.8), 14);
  });

  it("OGL Transform's two-way sync works without loops, and a set quaternion reads back bit-for-bit", () => {
    property(
      fc.property(unitQuat(), angle(), angle(), (q, a, b) => {
        const quaternion = new Quat();
        const rotation = new Euler();
        let qCalls = 0;
        let rCalls = 0;
        rotation.onChange = () => {
          rCalls++;
          quaternion.fromEuler(rotation, true);
        };
        quaternion.onChange = () => {
          qCalls++;
          rotation.fromQuaternion(quaternion, undefined, true);
        };
        quaternion.set(q[0], q[1], q[2], q[3]);
        expect([...quaternion]).toEqual(q);
        expect(quatAngle(threeQuat(rotation.x, rotation.y, rotation.z, 'YXZ'), q)).toBeLessThan(ROUND_TRIP);
        rotation.y = a; // the lesson's alpha slider
        rotation.x = b; // beta
        expect(quatEqual(quaternion, threeQuat(b, a, rotation.z, 'YXZ'), 1e-12)).toBe(true);
        expect([qCalls, rCalls]).toEqual([1, 2]);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('Euler copy, arrays, clone', () => {
  it('copy takes the order of an Euler; fromArray/toArray/clone/equals', () => {
    const src = new Euler(1, 2, 3, 'ZYX');
    const e = new Euler().copy(src);
    expect([...e, e.order]).toEqual([1, 2, 3, 'ZYX']);
    const p = new Euler(0, 0, 0, 'XZY').copy([4, 5, 6]);
    expect([...p, p.order]).toEqual([4, 5, 6, 'XZY']);
    expect([...new Euler().fromArray([9, 1, 2, 3], 1)]).toEqual([1, 2, 3]);
    expect(src.toArray([0], 1)).toEqual([0, 1, 2, 3]);
    const c = src.clone();
    expect(c).not.toBe(src);
    expect(c.equals(src)).toBe(true);
    c.order = 'XYZ';
    expect(c.equals(src)).toBe(false);
    const s = new Euler().set(1, 2, 3, 'YZX');
    expect([...s, s.order]).toEqual([1, 2, 3, 'YZX']);
  });
});
