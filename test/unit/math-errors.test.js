// The documented RangeErrors for non-finite input, naming the function, field and index.
// Generators and closed forms: test/unit/helpers/extremes.js; what "defined" means per kind of
// function: the header of test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import {
  Quat,
  Euler,
  Color,
  quatFromEuler,
  eulerFromQuat,
  mat4FromEuler,
  eulerFromMat4,
  isGimbalLocked,
  parseSequence,
} from '../../src/math/index.js';
import { QUICK, seq, order, allFinite } from './helpers/extremes.js';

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
        expect(() => r.fromAxisAngle(e.a, 1)).toThrow(
          new RegExp(`^Quat\\.fromAxisAngle: axis\\[${e.i}\\] is .*; expected a finite number`),
        );
        expect(() => r.fromAxisAngle([1, 0, 0], e.v)).toThrow(/Quat\.fromAxisAngle: angle is/);
        expect(() => r.fromMatrix3(m.a)).toThrow(new RegExp(`^Quat\\.fromMatrix3: m\\[${m.i}\\] is`));
        expect(() => new Quat(...q.a).toAxisAngle([0, 0, 0])).toThrow(
          /^Quat\.toAxisAngle: this\[\d\] is .*; expected a finite number/,
        );
        expect(Array.from(r)).toEqual([1, 2, 3, 4]);
        expect(notified).toBe(0);
      }),
      QUICK,
    );
    expect(() => new Quat().fromAxisAngle([0, 0, 0], 1)).toThrow(
      /Quat\.fromAxisAngle: axis is \(0, 0, 0\), which has no direction; expected a non-zero vector/,
    );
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
    expect(() => new Euler(0, 0, 0, /** @type {any} */ ('XXY'))).toThrow(
      /^Euler\.constructor: order is 'XXY'; expected one of 'XYZ'/,
    );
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
      expect(() => parseSequence(/** @type {any} */ (s))).toThrow(
        typeof s === 'string' ? RangeError : TypeError,
      );
      expect(() => parseSequence(/** @type {any} */ (s))).toThrow(
        /^parseSequence: seq is .*, not a valid Euler sequence/,
      );
    }
  });
});
