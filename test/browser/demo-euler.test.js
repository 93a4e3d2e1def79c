// The Euler-angle page (docs/lesson.md#euler-angles to #gimbal-lock): matrices against the lesson's closed form, the
// symbolic matrix against the lesson's, and gimbal lock seen in pixels.
import { describe, it, expect } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { useDemo, seededRandom } from './setup/demo.js';
import { shot, diffRatio } from './setup/pixels.js';
import { YXZ_TEXT, eulerMatrix, yxzMatrix } from '../oracles.js';

const DEG = Math.PI / 180;

// The lesson's R = Ry(a)·Rx(b)·Rz(g) written out, and as printed (test/oracles.js).
const lessonR = yxzMatrix;
const LESSON_TEXT = YXZ_TEXT;
// Canonical form of a sum of signed monomials: factors sorted inside a term, terms sorted.
const canon = (text) =>
  text
    .replace(/\s+/g, '')
    .replace(/-/g, '+-')
    .split('+')
    .filter(Boolean)
    .map((t) => (t[0] === '-' ? '-' : '') + (t.replace('-', '').match(/[cs]\d/g) || []).sort().join(''))
    .sort()
    .join('+');

const h = useDemo('euler', { width: 1100 });

describe('euler page', () => {
  it('mesh.worldMatrix equals the lesson closed form for random slider values', async () => {
    const random = seededRandom(7);
    const rnd = () => random() * 360 - 180;
    for (let k = 0; k < 25; k++) {
      const [alpha, beta, gamma] = [Math.round(rnd()), Math.round(rnd()), Math.round(rnd())];
      const m = await h.page.evaluate((p) => {
        window.demo.set(p);
        return Array.from(window.demo.mesh.worldMatrix);
      }, { alpha, beta, gamma, order: 'YXZ' });
      const R = lessonR(alpha * DEG, beta * DEG, gamma * DEG);
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(Math.abs(m[c * 4 + r] - R[r][c])).toBeLessThan(1e-12);
      expect(m[15]).toBe(1);
    }
    expect(h.problems).toEqual([]);
  });

  it('shows the lesson matrix as the symbolic YXZ product', async () => {
    const sym = await h.page.evaluate(() => {
      window.demo.set({ order: 'YXZ' });
      return window.demo.symbolic;
    });
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(canon(sym[r][c])).toBe(canon(LESSON_TEXT[r][c]));
    const latex = await h.page.$eval('.formula', (n) => n.textContent);
    expect(latex).toMatch(/R/);
  });

  it('at beta = 90° (alpha + d, gamma + d) draws the same picture; at 45° it does not', async () => {
    const draw = async (p) => {
      await h.page.evaluate((p) => window.demo.set(p), p);
      return shot(h.page);
    };
    const base = await draw({ order: 'YXZ', alpha: 20, beta: 90, gamma: 10 });
    const moved = await draw({ alpha: 60, beta: 90, gamma: 50 });
    expect(diffRatio(base, moved)).toBeLessThanOrEqual(0.001);
    const base45 = await draw({ alpha: 20, beta: 45, gamma: 10 });
    const moved45 = await draw({ alpha: 60, beta: 45, gamma: 50 });
    expect(diffRatio(base45, moved45)).toBeGreaterThan(0.01);
    const lock = await h.page.$eval('[data-readout="lock"] .value', (n) => n.className);
    expect(lock).toMatch(/ok/);
    await draw({ beta: 90 });
    expect(await h.page.$eval('[data-readout="lock"] .value', (n) => n.className)).toMatch(/warn/);
  });

  it('turns with any of the 24 conventions as the product of elementary rotations', async () => {
    const orders = await h.page.evaluate(() => window.demo.schema.order.options);
    expect(orders.length).toBe(24);
    const [a, b, g] = [35, -50, 120];
    for (const order of orders) {
      const m = await h.page.evaluate((p) => (window.demo.set(p), Array.from(window.demo.mesh.worldMatrix)), { order, alpha: a, beta: b, gamma: g });
      const M = eulerMatrix([a * DEG, b * DEG, g * DEG], order);
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(Math.abs(m[c * 4 + r] - M[r][c]), `${order}`).toBeLessThan(1e-12);
    }
    expect(h.problems).toEqual([]);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('euler', () => h);
