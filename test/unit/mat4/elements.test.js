// Mat4 as an array: the identity, column-major storage, the x/y/z/w translation column, and the
// copies in and out (set, copy, fromArray, toArray, clone, equals). Bit-for-bit copies of
// extreme values for every class: test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import { Mat4 } from '../../../src/math/Mat4.js';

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
