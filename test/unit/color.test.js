import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import * as OGL from 'ogl';
import { Color } from '../../src/math/Color.js';

// CSS Color Module Level 4 values, typed here as the oracle for the CSS names.
const CSS = {
  aqua: '#00ffff', magenta: '#ff00ff', lime: '#00ff00', gray: '#808080', grey: '#808080',
  silver: '#c0c0c0', maroon: '#800000', olive: '#808000', navy: '#000080', purple: '#800080',
  teal: '#008080', pink: '#ffc0cb', brown: '#a52a2a', gold: '#ffd700', indigo: '#4b0082',
  violet: '#ee82ee', skyblue: '#87ceeb', steelblue: '#4682b4', tomato: '#ff6347',
  crimson: '#dc143c', coral: '#ff7f50', salmon: '#fa8072', darkgray: '#a9a9a9',
  lightgray: '#d3d3d3',
}; // prettier-ignore
const OGL_NAMES = ['black', 'white', 'red', 'green', 'blue', 'fuchsia', 'cyan', 'yellow', 'orange'];

/** '#rrggbb' → [r, g, b] in 0..1, written independently of the code under test. */
const hex = (s) => [1, 3, 5].map((i) => Number.parseInt(s.slice(i, i + 2), 16) / 255);

describe('Color', () => {
  it("parses the same forms as OGL to the same numbers (OGL's nine names included)", () => {
    const forms = [
      [],
      ['#f00'],
      ['#ff0000'],
      ['#ABCDEF'],
      ['#1a2'],
      [0xff0000],
      [0x4f27e8],
      [0.7, 0, 0.1],
      [[0.2, 0.4, 1]],
      ...OGL_NAMES.map((n) => [n]),
    ];
    for (const args of forms) {
      const c = new Color(...args);
      const o = new OGL.Color(...args);
      expect([...c], JSON.stringify(args)).toEqual([o[0], o[1], o[2]]);
      expect([...new Color().set(...args)]).toEqual([o[0], o[1], o[2]]);
    }
    expect([...new Color('#f00')]).toEqual([1, 0, 0]);
    expect([...new Color(new Color(0.1, 0.2, 0.3))]).toEqual([0.1, 0.2, 0.3]);
  });

  it('CSS names follow CSS; green and orange keep OGL values', () => {
    for (const [name, value] of Object.entries(CSS)) expect([...new Color(name)], name).toEqual(hex(value));
    expect([...new Color('Green')]).toEqual(hex('#00ff00'));
    expect([...new Color('orange')]).toEqual(hex('#ff8000'));
  });

  it('hex numbers and strings agree for every 24-bit value', () => {
    property(
      fc.property(fc.integer({ min: 0, max: 0xffffff }), (n) => {
        const s = '#' + n.toString(16).padStart(6, '0');
        const c = new Color(n);
        expect([...c]).toEqual(hex(s));
        expect([...new Color(s)]).toEqual(hex(s));
        expect([...new Color(s.toUpperCase())]).toEqual(hex(s));
        expect(c.getHex()).toBe(n);
        const o = new OGL.Color(n);
        expect([...c]).toEqual([o[0], o[1], o[2]]);
      }),
      { numRuns: 3000 },
    );
  });

  it('an unparseable value throws an Error naming it and listing the accepted forms', () => {
    for (const bad of ['#12', '#ggg', 'reddish', 'rgb(1,2,3)', '', '#1234567']) {
      expect(() => new Color(bad)).toThrow(Error);
      expect(() => new Color(bad)).toThrow(`'${bad}'`);
      expect(() => new Color(bad)).toThrow(/#rrggbb/);
      expect(() => new Color().set(bad)).toThrow(/Color\.set/);
    }
    expect([...new Color('123456')]).toEqual([...new OGL.Color('123456')].slice(0, 3)); // a number, as in OGL
    expect([...new Color('0xff8000')]).toEqual(hex('#ff8000'));
    expect(() => new Color(0x1000000)).toThrow(RangeError);
    expect(() => new Color(-1)).toThrow(RangeError);
    expect(() => new Color(0.5)).toThrow(RangeError);
    expect(() => new Color({})).toThrow(/cannot parse/);
  });

  it('r/g/b accessors, copy, clone', () => {
    const c = new Color(0.1, 0.2, 0.3);
    expect([c.r, c.g, c.b]).toEqual([0.1, 0.2, 0.3]);
    c.g = 0.9;
    expect(c[1]).toBe(0.9);
    expect([...new Color().copy(c)]).toEqual([0.1, 0.9, 0.3]);
    const k = c.clone();
    expect(k).not.toBe(c);
    expect([...k]).toEqual([...c]);
    expect(c).toBeInstanceOf(Array);
    expect(c.slice()).not.toBeInstanceOf(Color);
  });
});
