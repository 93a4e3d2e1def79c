// Renderer outside a browser: Node has no document to make a canvas in, so the constructor
// says what it needs instead of failing on a missing global.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { Renderer } from '../../src/index.js';
import { DIRECT_SETTERS } from '../../src/core/GLState.js';

describe('Renderer outside a browser', () => {
  it('has no document here (the premise of these tests)', () => {
    expect(typeof globalThis.document).toBe('undefined');
  });

  it('without a canvas throws an Error that says it needs a canvas or a WebGL context', () => {
    let error;
    try {
      new Renderer();
    } catch (err) {
      error = err;
    }
    expect(error).toBeInstanceOf(Error);
    expect(error).not.toBeInstanceOf(ReferenceError);
    expect(error.message).toMatch(/^gyrogl Renderer: needs a canvas or a WebGL context/);
    expect(error.message).toMatch(/pass options\.canvas/);
    // The same with an options object that leaves the canvas out.
    expect(() => new Renderer({ width: 10, height: 10 })).toThrow(/needs a canvas or a WebGL context/);
  });

  it('with something that is not a canvas throws a TypeError naming options.canvas', () => {
    expect(() => new Renderer({ canvas: /** @type {any} */ ({}) })).toThrow(TypeError);
    expect(() => new Renderer({ canvas: /** @type {any} */ ({}) })).toThrow(
      /gyrogl Renderer: options\.canvas is an object; expected a canvas element or an OffscreenCanvas/,
    );
    expect(() => new Renderer({ canvas: /** @type {any} */ (null) })).toThrow(/options\.canvas is null/);
  });

  it('with a canvas that has no WebGL says so', () => {
    const canvas = /** @type {any} */ ({ getContext: () => null });
    expect(() => new Renderer({ canvas })).toThrow(/WebGL is not available .*tried webgl2, webgl/);
  });
});

describe("Renderer's docs", () => {
  it('name every context method that gyrogl wraps to set again after a context loss', () => {
    const source = readFileSync(new URL('../../src/core/Renderer.js', import.meta.url), 'utf8');
    const lists = [...source.matchAll(/\(gl\.clearColor, ([\w,\s*]+?)\)/g)].map((m) =>
      [
        'clearColor',
        ...m[1]
          .replace(/\s*\*\s*/g, ' ')
          .split(/,\s*|\s+and\s+/)
          .map((w) => w.trim()),
      ].sort(),
    );
    expect(lists.length).toBeGreaterThanOrEqual(3);
    for (const list of lists) expect(list).toEqual([...DIRECT_SETTERS].sort());
  });
});
