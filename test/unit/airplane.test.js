// The generated airplane: deterministic bytes, the committed assets are what the script
// makes, and the model has the shape, axes and texture placement the lesson relies on.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { makeAirplane } from '../../scripts/make-airplane.js';

const asset = (name) => readFileSync(fileURLToPath(new URL(`../../assets/${name}`, import.meta.url)));

let first;
let model;
let atlas;
beforeAll(() => {
  first = makeAirplane();
  model = JSON.parse(first.json.toString('utf8'));
  atlas = PNG.sync.read(first.png);
}, 300_000); // builds the whole model and its texture: far from instant on a loaded machine

/** Indices of the vertices of the named parts. */
function vertices(...names) {
  const out = [];
  for (const { name, start, count } of first.parts)
    if (names.includes(name)) for (let i = start; i < start + count; i++) out.push(i);
  return out;
}

const coord = (i, k) => model.position[i * 3 + k];

/** The atlas colour at a uv (flipY: v = 1 is the top row of the PNG). */
function sample(u, v) {
  const x = Math.min(atlas.width - 1, Math.floor(u * atlas.width));
  const y = Math.min(atlas.height - 1, Math.floor((1 - v) * atlas.height));
  const i = (y * atlas.width + x) * 4;
  return [atlas.data[i], atlas.data[i + 1], atlas.data[i + 2]];
}

/**
 * Colours seen across the triangles of some parts (a 6 x 6 barycentric grid per triangle),
 * keeping only triangles whose face normal passes `keep`.
 */
function coloursOf(names, keep = () => true) {
  const out = [];
  const verts = vertices(...names);
  for (let t = 0; t < verts.length; t += 3) {
    const [a, b, c] = [verts[t], verts[t + 1], verts[t + 2]];
    const e1 = [0, 1, 2].map((k) => coord(b, k) - coord(a, k));
    const e2 = [0, 1, 2].map((k) => coord(c, k) - coord(a, k));
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    const len = Math.hypot(...n);
    if (len === 0 || !keep(n.map((x) => x / len))) continue;
    for (let i = 0; i <= 6; i++) {
      for (let j = 0; i + j <= 6; j++) {
        const [wa, wb, wc] = [(6 - i - j) / 6, i / 6, j / 6];
        const u = wa * model.uv[a * 2] + wb * model.uv[b * 2] + wc * model.uv[c * 2];
        const v = wa * model.uv[a * 2 + 1] + wb * model.uv[b * 2 + 1] + wc * model.uv[c * 2 + 1];
        out.push(sample(u, v));
      }
    }
  }
  return out;
}

const mean = (cs) => [0, 1, 2].map((k) => cs.reduce((s, c) => s + c[k], 0) / cs.length);
const isBlue = ([r, g, b]) => b > r + 60 && b > g + 40;
const isYellow = ([r, g, b]) => r > 180 && g > 130 && b < 110;

describe('determinism and committed assets', () => {
  it('gives the same bytes when run twice', () => {
    const second = makeAirplane();
    expect(second.json.equals(first.json)).toBe(true);
    expect(second.png.equals(first.png)).toBe(true);
  });
  it('matches the committed assets/airplane.json byte for byte', () => {
    expect(asset('airplane.json').equals(first.json)).toBe(true);
  });
  it('matches the committed assets/airplane.png pixel for pixel', () => {
    // Pixels rather than bytes: the PNG's deflate stream may differ between zlib versions.
    const committed = PNG.sync.read(asset('airplane.png'));
    expect([committed.width, committed.height]).toEqual([atlas.width, atlas.height]);
    expect(Buffer.from(committed.data).equals(Buffer.from(atlas.data))).toBe(true);
  });
});

describe('the model', () => {
  it('has flat position/normal/uv arrays of 3/3/2 per vertex, 2,000 to 6,000 vertices, all finite', () => {
    const n = model.position.length / 3;
    expect(Number.isInteger(n)).toBe(true);
    expect(model.normal.length).toBe(n * 3);
    expect(model.uv.length).toBe(n * 2);
    expect(n % 3).toBe(0); // non-indexed triangles
    expect(n).toBeGreaterThanOrEqual(2000);
    expect(n).toBeLessThanOrEqual(6000);
    expect(first.vertexCount).toBe(n);
    for (const key of ['position', 'normal', 'uv']) {
      const bad = model[key].findIndex((x) => typeof x !== 'number' || !Number.isFinite(x));
      expect(bad, `${key}[${bad}]`).toBe(-1);
    }
    expect(Object.keys(model).sort()).toEqual(['normal', 'position', 'uv']);
  });

  it('has unit normals and uvs inside [0, 1]', () => {
    for (let i = 0; i < model.normal.length / 3; i++) {
      const len = Math.hypot(model.normal[i * 3], model.normal[i * 3 + 1], model.normal[i * 3 + 2]);
      if (Math.abs(len - 1) > 1e-4) throw new Error(`normal ${i} has length ${len}`);
    }
    for (let i = 0; i < model.uv.length; i++)
      if (!(model.uv[i] >= 0 && model.uv[i] <= 1)) throw new Error(`uv[${i}] = ${model.uv[i]}`);
  });

  it('winds every triangle counter-clockwise as seen from where its normals point', () => {
    let checked = 0;
    for (let t = 0; t < model.position.length / 9; t++) {
      const [a, b, c] = [t * 3, t * 3 + 1, t * 3 + 2];
      const e1 = [0, 1, 2].map((k) => coord(b, k) - coord(a, k));
      const e2 = [0, 1, 2].map((k) => coord(c, k) - coord(a, k));
      const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      if (Math.hypot(...n) < 1e-9) continue; // slivers of the thin wires, after rounding
      const s = [0, 1, 2].map(
        (k) => model.normal[a * 3 + k] + model.normal[b * 3 + k] + model.normal[c * 3 + k],
      );
      if (!(n[0] * s[0] + n[1] * s[1] + n[2] * s[2] > 0))
        throw new Error(`triangle ${t} is wound against its normals`);
      checked++;
    }
    expect(checked).toBeGreaterThan(model.position.length / 9 - 20);
  });

  it('is 2.5 long along z, centred on the origin, wider (x) than tall (y)', () => {
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < model.position.length; i++) {
      min[i % 3] = Math.min(min[i % 3], model.position[i]);
      max[i % 3] = Math.max(max[i % 3], model.position[i]);
    }
    expect(max[2] - min[2]).toBeCloseTo(2.5, 4);
    for (let k = 0; k < 3; k++) expect(Math.abs(min[k] + max[k])).toBeLessThan(1e-4);
    const span = max[0] - min[0];
    const height = max[1] - min[1];
    expect(span).toBeGreaterThan(height * 1.5);
    expect(span).toBeGreaterThan(2);
    // the model is symmetric in x (left and right wings): every vertex has a mirror image
    const key = (x, y, z) => `${Math.round(x * 1e3)},${Math.round(y * 1e3)},${Math.round(z * 1e3)}`;
    const all = new Set();
    for (let i = 0; i < model.position.length / 3; i++) all.add(key(coord(i, 0), coord(i, 1), coord(i, 2)));
    const wings = vertices('upperWing', 'lowerWing', 'wheels', 'struts');
    for (const i of wings) expect(all.has(key(-coord(i, 0), coord(i, 1), coord(i, 2)))).toBe(true);
  });

  it('points its nose to +z and its top to +y, with the wings along x', () => {
    const zs = (names) => vertices(...names).map((i) => coord(i, 2));
    const ys = (names) => vertices(...names).map((i) => coord(i, 1));
    const xs = (names) => vertices(...names).map((i) => coord(i, 0));
    const maxZ = Math.max(...model.position.filter((_, i) => i % 3 === 2));
    const minY = Math.min(...model.position.filter((_, i) => i % 3 === 1));
    const avg = (a) => a.reduce((s, x) => s + x, 0) / a.length;
    // propeller and spinner at the very front, the fin at the back
    expect(Math.max(...zs(['spinner', 'propeller']))).toBe(maxZ);
    expect(Math.min(...zs(['propeller']))).toBeGreaterThan(1.0);
    expect(avg(zs(['fin']))).toBeLessThan(-0.9);
    expect(avg(zs(['tailplane']))).toBeLessThan(-0.8);
    // wheels lowest, the upper wing above the lower one, the fin and the pilot up
    expect(Math.min(...ys(['wheels']))).toBe(minY);
    expect(avg(ys(['upperWing']))).toBeGreaterThan(avg(ys(['lowerWing'])) + 0.4);
    expect(avg(ys(['fin']))).toBeGreaterThan(avg(ys(['fuselage'])) + 0.1);
    expect(avg(ys(['cockpit']))).toBeGreaterThan(0);
    // wings along x: far wider than deep
    const upperX = xs(['upperWing']);
    const upperZ = zs(['upperWing']);
    expect(Math.max(...upperX) - Math.min(...upperX)).toBeGreaterThan(
      4 * (Math.max(...upperZ) - Math.min(...upperZ)),
    );
  });
});

describe('the texture sits on the right faces', () => {
  const up = (n) => n[1] > 0.9;
  const down = (n) => n[1] < -0.9;

  it('has roundels on the top of the upper wing and the underside of the lower wing only', () => {
    const blueShare = (cs) => cs.filter(isBlue).length / cs.length;
    expect(blueShare(coloursOf(['upperWing'], up))).toBeGreaterThan(0.03);
    expect(blueShare(coloursOf(['lowerWing'], down))).toBeGreaterThan(0.03);
    expect(blueShare(coloursOf(['upperWing'], down))).toBe(0);
    expect(blueShare(coloursOf(['lowerWing'], up))).toBe(0);
    for (const [part, keep] of [
      ['upperWing', down],
      ['lowerWing', up],
      ['tailplane', up],
    ]) {
      const cs = coloursOf([part], keep);
      expect(cs.filter(isYellow).length / cs.length, part).toBeGreaterThan(0.8);
    }
  });

  it('paints the rudder in stripes and the body cream', () => {
    const fin = coloursOf(['fin'], (n) => Math.abs(n[0]) > 0.9);
    expect(fin.filter(isBlue).length / fin.length).toBeGreaterThan(0.1);
    expect(fin.filter(([r, g, b]) => r > 150 && g < 80 && b < 80).length / fin.length).toBeGreaterThan(0.1);
    const [r, g, b] = mean(coloursOf(['fuselage']));
    expect(Math.min(r, g, b)).toBeGreaterThan(140);
    expect(r).toBeGreaterThan(b);
  });

  it('makes the propeller wooden, the tyres dark and the cockpit dark', () => {
    const prop = mean(coloursOf(['propeller']));
    expect(prop[0]).toBeGreaterThan(prop[1]);
    expect(prop[1]).toBeGreaterThan(prop[2]);
    const tyreLum = mean(coloursOf(['wheels'], (n) => Math.abs(n[0]) < 0.9)); // the tyre, not the hub faces
    expect(Math.max(...tyreLum)).toBeLessThan(90);
    const hub = mean(coloursOf(['wheels'], (n) => Math.abs(n[0]) > 0.99));
    expect(Math.min(...hub)).toBeGreaterThan(100);
    const cockpit = mean(coloursOf(['cockpit'], up));
    expect(Math.max(...cockpit)).toBeLessThan(110);
  });
});
