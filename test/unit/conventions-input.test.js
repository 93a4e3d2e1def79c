// conventions.js at its boundary: the sequence list and parser, errors for bad input,
// aliasing of out with an input, finite output for extreme finite input, isGimbalLocked.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import {
  EULER_SEQUENCES,
  parseSequence,
  quatFromEuler,
  eulerFromQuat,
  mat4FromEuler,
  eulerFromMat4,
  isGimbalLocked,
} from '../../src/math/conventions.js';

const INTRINSIC = ['XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX', 'YXZ', 'ZXZ', 'XYX', 'YZY', 'ZYZ', 'XZX', 'YXY'];
const ALL = [...INTRINSIC, ...INTRINSIC.map((s) => s.toLowerCase())];
const isProper = (seq) => seq[0].toLowerCase() === seq[2].toLowerCase();
const AXIS_INDEX = { x: 0, y: 1, z: 2 };

describe('EULER_SEQUENCES and parseSequence', () => {
  it('lists the 12 intrinsic and the 12 extrinsic sequences, frozen', () => {
    expect([...EULER_SEQUENCES]).toEqual(ALL);
    expect(Object.isFrozen(EULER_SEQUENCES)).toBe(true);
  });

  it('parses every sequence into axes, intrinsic and proper', () => {
    for (const seq of ALL) {
      const p = parseSequence(seq);
      expect(p.seq).toBe(seq);
      expect([...p.axes]).toEqual([...seq.toLowerCase()].map((c) => AXIS_INDEX[c]));
      expect(p.intrinsic).toBe(seq === seq.toUpperCase());
      expect(p.proper).toBe(isProper(seq));
    }
  });

  it('caches: the same frozen object comes back', () => {
    const a = parseSequence('zxy');
    expect(parseSequence('zxy')).toBe(a);
    expect(Object.isFrozen(a)).toBe(true);
    expect(Object.isFrozen(a.axes)).toBe(true);
  });

  it('rejects every other 3-letter string over x/y/z/X/Y/Z, and names it', () => {
    const letters = ['x', 'y', 'z', 'X', 'Y', 'Z'];
    let rejected = 0;
    for (const a of letters)
      for (const b of letters)
        for (const c of letters) {
          const s = a + b + c;
          if (ALL.includes(s)) continue;
          expect(() => parseSequence(s)).toThrow(RangeError);
          expect(() => parseSequence(s)).toThrow(`'${s}'`);
          rejected++;
        }
    expect(rejected).toBe(6 ** 3 - 24);
  });

  const BAD = ['xyzz', 'xxy', 'XyZ', '', 'abc', null, undefined, 3, 'xy', 'yxx', 'XZZ', ' xyz'];
  it.each(BAD.map((b) => [b]))(
    'parseSequence(%j) throws a RangeError (TypeError for a non-string) naming the value and the valid forms',
    (bad) => {
      let err;
      try {
        parseSequence(bad);
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(typeof bad === 'string' ? RangeError : TypeError);
      expect(err.message).toMatch(
        /^parseSequence: seq is .*, not a valid Euler sequence .*; expected 3 axis letters/,
      );
      expect(err.message).toContain(typeof bad === 'string' ? `'${bad}'` : String(bad));
      expect(err.message).toContain('XYZ');
      expect(err.message).toContain('zxz');
      expect(err.message).toMatch(/intrinsic/);
      expect(err.message).toMatch(/extrinsic/);
    },
  );

  it('names the mixed case problem', () => {
    expect(() => parseSequence('XyZ')).toThrow(/mixed case/);
    expect(() => parseSequence('xxy')).toThrow(/neighbouring/);
  });
});

describe('bad input to the conversions', () => {
  const q = [0, 0, 0, 1];
  const e = [0, 0, 0];
  const m = new Array(16).fill(0);

  it.each([
    ['quatFromEuler', (s) => quatFromEuler(q, [0, 0, 0], s)],
    ['mat4FromEuler', (s) => mat4FromEuler(m, [0, 0, 0], s)],
    ['eulerFromQuat', (s) => eulerFromQuat(e, [0, 0, 0, 1], s)],
    ['eulerFromMat4', (s) => eulerFromMat4(e, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], s)],
    ['isGimbalLocked', (s) => isGimbalLocked([0, 0, 0], s)],
  ])('%s names itself for a bad sequence', (name, call) => {
    for (const bad of ['xyzz', 'xxy', 'XyZ', '', 'abc', null]) {
      expect(() => call(bad)).toThrow(bad === null ? TypeError : RangeError);
      expect(() => call(bad)).toThrow(new RegExp(`^${name}: seq is .*; expected 3 axis letters`));
    }
  });

  const nonFinite = [
    [NaN, 'NaN'],
    [Infinity, 'Infinity'],
    [-Infinity, '-Infinity'],
  ];
  for (const [name, call] of [
    ['quatFromEuler', (a) => quatFromEuler(q, a, 'YXZ')],
    ['mat4FromEuler', (a) => mat4FromEuler(m, a, 'zxz')],
    ['isGimbalLocked', (a) => isGimbalLocked(a, 'XYZ')],
  ]) {
    it(`${name}: a non-finite angle names the function, the argument and the index`, () => {
      for (const [v, text] of nonFinite) {
        for (let i = 0; i < 3; i++) {
          const a = [0.1, 0.2, 0.3];
          a[i] = v;
          expect(() => call(a)).toThrow(RangeError);
          expect(() => call(a)).toThrow(
            `${name}: angles[${i}] is ${text}; expected a finite number of radians`,
          );
        }
      }
      expect(() => call([0, '1', 0])).toThrow(TypeError);
      expect(() => call([0, '1', 0])).toThrow(
        `${name}: angles[1] is '1'; expected a finite number of radians`,
      );
    });

    it(`${name}: fewer than 3 angles or no array is a clear error`, () => {
      expect(() => call([0, 0])).toThrow(RangeError);
      expect(() => call([0, 0])).toThrow(
        `${name}: angles is an array of length 2; expected an array of at least 3 numbers`,
      );
      expect(() => call(undefined)).toThrow(TypeError);
      expect(() => call(null)).toThrow(`${name}: angles is null; expected an array of at least 3 numbers`);
      expect(() => call(5)).toThrow(`${name}: angles is 5; expected an array of at least 3 numbers`);
    });
  }

  it('eulerFromQuat: non-finite component, short q, the zero quaternion', () => {
    for (const [v, text] of nonFinite) {
      for (let i = 0; i < 4; i++) {
        const bad = [0.5, 0.5, 0.5, 0.5];
        bad[i] = v;
        expect(() => eulerFromQuat(e, bad, 'XYZ')).toThrow(
          `eulerFromQuat: q[${i}] is ${text}; expected a finite number`,
        );
      }
    }
    expect(() => eulerFromQuat(e, [0, 0, 1], 'XYZ')).toThrow(
      'eulerFromQuat: q is an array of length 3; expected an array of at least 4 numbers',
    );
    expect(() => eulerFromQuat(e, [0, 0, 0, 0], 'XYZ')).toThrow(RangeError);
    expect(() => eulerFromQuat(e, [0, -0, 0, 0], 'zyz')).toThrow('eulerFromQuat: q is the zero quaternion');
  });

  it('eulerFromMat4: non-finite entry of the upper 3x3, short m, zero column', () => {
    const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    for (const idx of [0, 1, 2, 4, 5, 6, 8, 9, 10]) {
      const bad = I.slice();
      bad[idx] = NaN;
      expect(() => eulerFromMat4(e, bad, 'XYZ')).toThrow(
        `eulerFromMat4: m[${idx}] is NaN; expected a finite number`,
      );
    }
    // translation and last row are not read
    const junk = I.slice();
    junk[12] = NaN;
    junk[15] = Infinity;
    expect(eulerFromMat4(e, junk, 'XYZ')).toEqual([0, 0, 0]);
    expect(() => eulerFromMat4(e, [1, 0, 0, 0, 1, 0, 0, 0, 1], 'XYZ')).toThrow(
      'eulerFromMat4: m is an array of length 9; expected an array of 16 numbers (a column-major 4x4)',
    );
    for (const col of [0, 1, 2]) {
      const z = I.slice();
      z[5 * col] = 0;
      expect(() => eulerFromMat4(e, z, 'XYZ')).toThrow(
        `eulerFromMat4: column ${col} of m (m[${4 * col}..${4 * col + 2}]) is (0, 0, 0); expected a rotation`,
      );
    }
  });

  it('isGimbalLocked: a bad tolerance is an error', () => {
    for (const t of [-1, NaN, Infinity, '1'])
      expect(() => isGimbalLocked([0, 0, 0], 'XYZ', t)).toThrow(
        new RegExp(
          `^isGimbalLocked: toleranceRad is ${typeof t === 'string' ? `'${t}'` : t}; expected a finite number of radians ≥ 0$`,
        ),
      );
    expect(() => isGimbalLocked([0, 0, 0], 'XYZ', '1')).toThrow(TypeError);
    expect(() => isGimbalLocked([0, 0, 0], 'XYZ', -1)).toThrow(RangeError);
  });
});

describe('aliasing: out may be an input', () => {
  const angleArb = fc.double({ min: -7, max: 7, noNaN: true });
  const seqArb = fc.constantFrom(...ALL);

  it('quatFromEuler(a, a, seq) with a of length 4 equals the separate-output result; inputs untouched otherwise', () => {
    property(
      fc.property(seqArb, angleArb, angleArb, angleArb, (seq, x, y, z) => {
        const angles = [x, y, z];
        const out = [9, 9, 9, 9];
        expect(quatFromEuler(out, angles, seq)).toBe(out);
        expect(angles).toEqual([x, y, z]);
        const a = [x, y, z, 0];
        expect(quatFromEuler(a, a, seq)).toBe(a);
        expect(a).toEqual(out);
      }),
      { numRuns: 2000 },
    );
  });

  it('mat4FromEuler(m, m, seq) with the angles in m[0..2] equals the separate-output result', () => {
    property(
      fc.property(seqArb, angleArb, angleArb, angleArb, (seq, x, y, z) => {
        const out = new Array(16).fill(7);
        expect(mat4FromEuler(out, [x, y, z], seq)).toBe(out);
        const m = [x, y, z, ...new Array(13).fill(7)];
        expect(mat4FromEuler(m, m, seq)).toBe(m);
        expect(m).toEqual(out);
      }),
      { numRuns: 2000 },
    );
  });

  it('eulerFromQuat(q, q, seq) and eulerFromMat4(m, m, seq) read everything before writing', () => {
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    property(
      fc.property(seqArb, unit, unit, unit, unit, (seq, a, b, c, d) => {
        fc.pre(Math.hypot(a, b, c, d) > 1e-3);
        const q = [a, b, c, d];
        const out = [9, 9, 9];
        expect(eulerFromQuat(out, q, seq)).toBe(out);
        expect(q).toEqual([a, b, c, d]);
        const qq = q.slice();
        expect(eulerFromQuat(qq, qq, seq)).toBe(qq);
        expect(qq.slice(0, 3)).toEqual(out);
        expect(qq[3]).toBe(d); // only three entries written

        const m = mat4FromEuler(new Array(16), out, seq);
        const copy = m.slice();
        const out2 = [9, 9, 9];
        expect(eulerFromMat4(out2, m, seq)).toBe(out2);
        expect(m).toEqual(copy);
        expect(eulerFromMat4(m, m, seq)).toBe(m);
        expect(m.slice(0, 3)).toEqual(out2);
      }),
      { numRuns: 2000 },
    );
  });

  it('writes into typed arrays and plain array-likes', () => {
    const f32 = new Float32Array(4);
    quatFromEuler(f32, [0.1, 0.2, 0.3], 'XYZ');
    const f64 = quatFromEuler(new Float64Array(4), [0.1, 0.2, 0.3], 'XYZ');
    for (let i = 0; i < 4; i++) expect(f32[i]).toBeCloseTo(f64[i], 6);
    const obj = { 0: 0, 1: 0, 2: 0, length: 3 };
    eulerFromQuat(obj, f64, 'XYZ');
    expect(obj[0]).toBeCloseTo(0.1, 12);
    expect(obj[1]).toBeCloseTo(0.2, 12);
    expect(obj[2]).toBeCloseTo(0.3, 12);
  });
});

describe('finite input never gives NaN', () => {
  const seqArb = fc.constantFrom(...ALL);
  const wild = fc.oneof(
    fc.double({ min: -1e6, max: 1e6, noNaN: true }),
    fc.double({ min: -1e-300, max: 1e-300, noNaN: true }),
    fc.constantFrom(0, -0, 1e6, -1e6, 1e-300, -1e-300, Number.MIN_VALUE, Math.PI / 2, -Math.PI / 2, Math.PI),
    fc.double({ noNaN: true, noDefaultInfinity: true }),
  );

  it('angles (huge, tiny, -0, up to ±MAX_VALUE) → finite unit quaternion, finite matrix, finite angles', () => {
    const q = [0, 0, 0, 0];
    const m = new Array(16);
    const e = [0, 0, 0];
    property(
      fc.property(seqArb, wild, wild, wild, (seq, a, b, c) => {
        quatFromEuler(q, [a, b, c], seq);
        expect(q.every(Number.isFinite)).toBe(true);
        expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-12);
        mat4FromEuler(m, [a, b, c], seq);
        expect(m.every(Number.isFinite)).toBe(true);
        expect(eulerFromQuat(e, q, seq).every(Number.isFinite)).toBe(true);
        expect(eulerFromMat4(e, m, seq).every(Number.isFinite)).toBe(true);
        expect(typeof isGimbalLocked([a, b, c], seq)).toBe('boolean');
      }),
      { numRuns: 6000 },
    );
  });

  it('quaternions with huge, tiny, subnormal and -0 components → finite angles; scaled matrices too', () => {
    const e = [0, 0, 0];
    const comp = fc.oneof(
      fc.double({ noNaN: true, noDefaultInfinity: true }),
      fc.constantFrom(0, -0, Number.MIN_VALUE, -Number.MIN_VALUE, 1e-300, 1e300, Number.MAX_VALUE),
    );
    property(
      fc.property(seqArb, comp, comp, comp, comp, (seq, x, y, z, w) => {
        fc.pre(x !== 0 || y !== 0 || z !== 0 || w !== 0);
        expect(eulerFromQuat(e, [x, y, z, w], seq).every(Number.isFinite)).toBe(true);
        expect(Math.abs(e[0]) <= Math.PI && Math.abs(e[2]) <= Math.PI).toBe(true);
      }),
      { numRuns: 6000 },
    );
    const tinyScale = [1e-300, 0, 0, 0, 0, 1e-300, 0, 0, 0, 0, 1e-300, 0, 0, 0, 0, 1];
    expect(eulerFromMat4(e, tinyScale, 'XYZ')).toEqual([0, 0, 0]);
    const hugeScale = [1e300, 0, 0, 0, 0, -1e300, 0, 0, 0, 0, -1e300, 0, 0, 0, 0, 1]; // Rx(π) scaled
    eulerFromMat4(e, hugeScale, 'xyz');
    expect(e.every(Number.isFinite)).toBe(true);
    expect(Math.abs(Math.abs(e[0]) - Math.PI)).toBeLessThan(1e-15);
  });

  it('-0 angles give the identity', () => {
    expect(quatFromEuler([9, 9, 9, 9], [-0, -0, -0], 'YXZ').map(Math.abs)).toEqual([0, 0, 0, 1]);
    const e = eulerFromQuat([9, 9, 9], [0, 0, 0, 1], 'YXZ');
    expect(e.map(Math.abs)).toEqual([0, 0, 0]);
  });
});

describe('isGimbalLocked', () => {
  const d = 1e-6;
  it('Tait-Bryan: the middle angle at ±π/2 (mod 2π) within the tolerance', () => {
    for (const seq of ALL.filter((s) => !isProper(s))) {
      for (const b of [
        Math.PI / 2,
        -Math.PI / 2,
        (3 * Math.PI) / 2,
        (-3 * Math.PI) / 2,
        Math.PI / 2 + 20 * Math.PI,
      ])
        expect(isGimbalLocked([1, b, 2], seq)).toBe(true);
      for (const b of [0, Math.PI, Math.PI / 2 + 2 * d, -Math.PI / 2 - 2 * d, 1.5])
        expect(isGimbalLocked([1, b, 2], seq)).toBe(false);
      expect(isGimbalLocked([1, Math.PI / 2 + 0.5 * d, 2], seq)).toBe(true);
      expect(isGimbalLocked([1, Math.PI / 2 + 0.01, 2], seq, 0.02)).toBe(true);
      expect(isGimbalLocked([1, Math.PI / 2 + 0.01, 2], seq, 0.005)).toBe(false);
    }
  });

  it('proper: the middle angle at 0 or π (mod 2π) within the tolerance', () => {
    for (const seq of ALL.filter(isProper)) {
      for (const b of [0, -0, Math.PI, -Math.PI, 2 * Math.PI, 0.5 * d, Math.PI - 0.5 * d])
        expect(isGimbalLocked([1, b, 2], seq)).toBe(true);
      for (const b of [Math.PI / 2, -Math.PI / 2, 2 * d, Math.PI + 2 * d, 1])
        expect(isGimbalLocked([1, b, 2], seq)).toBe(false);
    }
  });

  it('agrees with the distance to the nearest singular value, computed with sin/cos', () => {
    const seqArb = fc.constantFrom(...ALL);
    property(
      fc.property(
        seqArb,
        fc.double({ min: -10, max: 10, noNaN: true }),
        fc.double({ min: 0, max: 0.5, noNaN: true }),
        (seq, b, tol) => {
          // proper: singular where sin b = 0; Tait-Bryan: where cos b = 0; distance = asin(|that|)
          const dist = Math.asin(Math.min(1, Math.abs(isProper(seq) ? Math.sin(b) : Math.cos(b))));
          fc.pre(Math.abs(dist - tol) > 1e-9);
          expect(isGimbalLocked([0, b, 0], seq, tol)).toBe(dist <= tol);
        },
      ),
      { numRuns: 5000 },
    );
  });
});
