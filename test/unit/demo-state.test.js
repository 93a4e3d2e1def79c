import { describe, it, expect } from 'vitest';
import { defaults, coerce, parseHash, formatHash } from '../../examples/common/state.js';
import { fmt, matrixRows } from '../../examples/common/format.js';
import { fieldOfView } from '../../examples/common/viewport.js';

const schema = {
  alpha: { type: 'number', min: -180, max: 180, default: 0 },
  beta: { type: 'number', min: -180, max: 180, default: 0 },
  order: { type: 'select', options: ['YXZ', 'XYZ'], default: 'YXZ' },
  playing: { type: 'boolean', default: true },
  dof: { type: 'number', readonly: true, default: 3 },
};

describe('URL hash state', () => {
  it('reads a shared pose link, rejecting unknown fields', () => {
    const { values, rejected } = parseHash(schema, '#alpha=30&beta=90&gamma=0');
    expect(values).toEqual({ alpha: 30, beta: 90 });
    expect(rejected).toEqual(['gamma']);
  });

  it('round-trips a state', () => {
    const state = { ...defaults(schema), alpha: -12.5, beta: 90, order: 'XYZ', playing: false };
    const back = parseHash(schema, formatHash(schema, state)).values;
    expect(back).toEqual({ alpha: -12.5, beta: 90, order: 'XYZ', playing: false });
  });

  it('clamps, drops bad values and never reads read-only fields', () => {
    const { values, rejected } = parseHash(schema, '#alpha=999&beta=abc&order=QQQ&dof=1&playing=maybe');
    expect(values).toEqual({ alpha: 180 });
    expect(rejected.sort()).toEqual(['beta', 'dof', 'order', 'playing']);
  });

  it('coerces', () => {
    expect(coerce(schema.alpha, '')).toBeUndefined();
    expect(coerce(schema.alpha, 'Infinity')).toBeUndefined();
    expect(coerce(schema.playing, '0')).toBe(false);
  });

  it('writes short numbers without -0 or float noise', () => {
    expect(formatHash(schema, { alpha: 0.1 + 0.2, beta: -0, order: 'YXZ', playing: true, dof: 2 })).toBe(
      '#alpha=0.3&beta=0&order=YXZ&playing=true',
    );
  });
});

describe('readout formatting', () => {
  it('never shows -0.000', () => {
    expect(fmt(-1e-9)).toBe('0.000');
    expect(fmt(-0.5)).toBe('-0.500');
  });
  it('lays a column-major matrix out in rows', () => {
    expect(matrixRows([1, 2, 3, 4, 5, 6, 7, 8, 9], 3, 0)).toEqual([
      ['1', '4', '7'],
      ['2', '5', '8'],
      ['3', '6', '9'],
    ]);
  });
});

describe('the demo camera field of view (viewport.js)', () => {
  const rad = (deg) => (deg * Math.PI) / 180;
  it('keeps the field of view on a stage at least as wide as the scene was framed for', () => {
    expect(fieldOfView(40, 1.15, 1.15)).toBe(40);
    expect(fieldOfView(40, 1.15, 2)).toBe(40);
    expect(fieldOfView(35, 0, 0.5)).toBe(35);
  });
  it('widens it on a narrower stage so that the horizontal half-width stays', () => {
    for (const [fov, minAspect, aspect] of [[40, 1.15, 1.03], [40, 1.15, 0.6], [35, 1.5, 1]]) {
      const wider = fieldOfView(fov, minAspect, aspect);
      expect(wider).toBeGreaterThan(fov);
      // tan(half vertical angle) · aspect is the half-width seen at unit distance.
      expect(Math.tan(rad(wider) / 2) * aspect).toBeCloseTo(Math.tan(rad(fov) / 2) * minAspect, 12);
    }
  });
  it('stops at 100° on a very narrow stage', () => {
    expect(fieldOfView(40, 1.15, 0.05)).toBe(100);
  });
});
