// The double-cover page (docs/rotations.md#double-cover): window.demo.quaternion is exactly
// (u sin(α/2), cos(α/2)) with no sign normalisation, so α + 360° gives −q and the same airplane
// and α + 720° gives q again; the belt's cross-sections follow the quaternion path from 1 to q
// (as turned, or relaxed to the shortest arc, which for 720° is no twist at all); the inset's
// point is the stereographic projection u·tan(α/4). Oracles are the closed forms, written here.
import { describe, it, expect } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openDemo, expectDrawnWithNotes, seededRandom, useDemo, readAfterSet, expectCleanClose } from './setup/demo.js';
import { shot, diffRatio, coverage } from './setup/pixels.js';
import { axisAngleQuat, normalized as unit, rodrigues } from '../oracles.js';

const DEG = Math.PI / 180;
/** (u sin(a/2), cos(a/2)) for a in degrees, unit u: the lesson's axis-angle quaternion. */
const axisAngle = (u, a) => axisAngleQuat(u, a * DEG);

const h = useDemo('double-cover');

const setAndRead = (p) =>
  readAfterSet(h, p, (d) => {
    const pos = d.beltMesh.geometry.attributes.position.data;
    return {
      q: d.quaternion,
      meshQ: Array.from(d.mesh.quaternion),
      world: Array.from(d.mesh.worldMatrix),
      scale: d.mesh.scale[0],
      belt: d.belt,
      lastPair: Array.from(pos.slice(pos.length - 6)),
      projection: d.projection,
      beltText: document.querySelector('[data-readout="belt"] .value').textContent,
    };
  });

describe('double-cover page', () => {
  it('loads, draws, typesets its formulas and links the notes', async () => {
    await expectDrawnWithNotes(h, { formulas: 2, notes: ['double-cover', 'demo-double-cover'] });
    expect(coverage(await shot(h.page, 'canvas.cover-inset'))).toBeGreaterThan(0.01);
    expect(h.problems).toEqual([]);
  });

  it('demo.quaternion is (u sin(α/2), cos(α/2)) exactly, not sign-normalised, over 0…720°', async () => {
    const rnd = seededRandom(4242);
    for (let k = 0; k < 16; k++) {
      const v = [0, 1, 2].map(() => Math.round((rnd() * 2 - 1) * 20) / 20);
      if (Math.hypot(...v) < 0.05) continue;
      const alpha = Math.round(rnd() * 720);
      const r = await setAndRead({ x: v[0], y: v[1], z: v[2], alpha, relaxed: false });
      const want = axisAngle(unit(v), alpha);
      r.q.forEach((c, i) => expect(Math.abs(c - want[i]), `q[${i}] for ${v} ${alpha}`).toBeLessThan(1e-12));
      expect(r.meshQ).toEqual(r.q);
      // and the airplane is turned by Rodrigues' rotation about u by α
      const R = rodrigues(unit(v), alpha * DEG);
      for (let row = 0; row < 3; row++) for (let col = 0; col < 3; col++) expect(Math.abs(r.world[col * 4 + row] / r.scale - R[row][col])).toBeLessThan(1e-12);
    }
  });

  it('α + 360° gives −q and the same airplane; α + 720° gives q again', async () => {
    const hideBelt = (v) => h.page.evaluate((v) => (window.demo.beltMesh.visible = v), v);
    await hideBelt(false);
    const a = await setAndRead({ x: 0.3, y: 1, z: -0.4, alpha: 50 });
    const picA = await shot(h.page);
    const b = await setAndRead({ alpha: 410 });
    const picB = await shot(h.page);
    const c = await setAndRead({ alpha: 720 });
    b.q.forEach((v, i) => expect(v).toBeCloseTo(-a.q[i], 12));
    for (let i = 0; i < 16; i++) expect(b.world[i]).toBeCloseTo(a.world[i], 12);
    expect(diffRatio(picA, picB)).toBeLessThanOrEqual(0.005);
    // 0° and 720°: the same quaternion, not only the same airplane
    const zero = await setAndRead({ alpha: 0 });
    zero.q.forEach((v, i) => expect(c.q[i]).toBeCloseTo(v, 12));
    expect(c.q[3]).toBeCloseTo(1, 12);
    // a different angle does change the picture
    await setAndRead({ alpha: 80 });
    expect(diffRatio(picA, await shot(h.page))).toBeGreaterThan(0.005);
    await hideBelt(true);
  });

  it('the belt runs from 1 at the wall to q at the airplane, by s·α as turned', async () => {
    const u = unit([1, 0.5, 0.9]);
    for (const alpha of [0, 90, 300, 360, 500, 720]) {
      const r = await setAndRead({ x: 1, y: 0.5, z: 0.9, alpha, relaxed: false });
      const n = r.belt.frames.length - 1;
      expect(r.belt.turn).toBe(alpha);
      [0, 0, 0, 1].forEach((c, i) => expect(r.belt.frames[0][i]).toBeCloseTo(c, 12));
      r.belt.frames[n].forEach((c, i) => expect(c, `end frame at ${alpha}`).toBeCloseTo(r.q[i], 12));
      for (const i of [Math.round(n / 4), Math.round(n / 2)]) {
        const want = axisAngle(u, (i / n) * alpha);
        r.belt.frames[i].forEach((c, k) => expect(c).toBeCloseTo(want[k], 12));
      }
      // The belt's last cross-section is the airplane's x axis (width 2·0.45) at the tail.
      const R = rodrigues(u, alpha * DEG);
      const mid = [0, 1, 2].map((k) => (r.lastPair[k] + r.lastPair[3 + k]) / 2);
      const half = [0, 1, 2].map((k) => (r.lastPair[3 + k] - r.lastPair[k]) / 2);
      mid.forEach((c, k) => expect(c).toBeCloseTo(r.belt.tail[k], 5));
      half.forEach((c, k) => expect(c).toBeCloseTo(0.45 * R[k][0], 5));
      expect(r.beltText).toMatch(new RegExp(`${alpha}\\.0°`));
    }
  });

  it('relaxed, one turn keeps a full twist and two turns keep none', async () => {
    const u = unit([0, 1, 1]);
    const one = await setAndRead({ x: 0, y: 1, z: 1, alpha: 360, relaxed: true });
    expect(Math.abs(one.belt.turn)).toBe(360);
    const n = one.belt.frames.length - 1;
    // halfway along, the cross-section is turned by 180°: w = 0
    expect(one.belt.frames[n / 2][3]).toBeCloseTo(0, 12);
    const two = await setAndRead({ alpha: 720 });
    expect(two.belt.turn).toBe(0);
    for (const f of two.belt.frames) [0, 0, 0, 1].forEach((c, i) => expect(f[i]).toBeCloseTo(c, 12));
    expect(two.beltText).toMatch(/none left/);
    // in between, the relaxed belt turns the short way: s·(α − 720°), and still ends at q
    const r = await setAndRead({ alpha: 600 });
    expect(r.belt.turn).toBe(-120);
    const want = axisAngle(u, -60);
    r.belt.frames[n / 2].forEach((c, k) => expect(c).toBeCloseTo(want[k], 12));
    r.belt.frames[n].forEach((c, k) => expect(c).toBeCloseTo(r.q[k], 12));
    // the belt's picture changes when it relaxes
    const relaxedPic = await shot(h.page);
    await setAndRead({ relaxed: false });
    expect(diffRatio(relaxedPic, await shot(h.page))).toBeGreaterThan(0.001);
  });

  it('the inset point is the stereographic projection u·tan(α/4), −q at −u·cot(α/4), −1 at infinity', async () => {
    const u = unit([0.2, -0.7, 0.4]);
    for (const alpha of [10, 120, 180, 300, 500, 700]) {
      const r = await setAndRead({ x: 0.2, y: -0.7, z: 0.4, alpha });
      const t = Math.tan((alpha * DEG) / 4);
      r.projection.q.forEach((c, k) => expect(c).toBeCloseTo(u[k] * t, 9));
      r.projection.minusQ.forEach((c, k) => expect(c).toBeCloseTo(-u[k] / t, 9));
    }
    const r = await setAndRead({ alpha: 180 });
    expect(Math.hypot(...r.projection.q)).toBeCloseTo(1, 12);
    const inf = await setAndRead({ alpha: 360 });
    expect(inf.projection.q).toBeNull();
    expect(Math.hypot(...inf.projection.minusQ)).toBeLessThan(1e-12);
    expect(await h.page.$eval('[data-readout="projection"] .value', (n) => n.textContent)).toMatch(/infinity/);
    expect(h.problems).toEqual([]);
  });

  it('an all-zero axis keeps the last valid axis and says so', async () => {
    await setAndRead({ x: 0, y: 0, z: 1, alpha: 90 });
    const r = await setAndRead({ z: 0 });
    expect(await h.page.evaluate(() => window.demo.axis)).toEqual([0, 0, 1]);
    axisAngle([0, 0, 1], 90).forEach((c, i) => expect(r.q[i]).toBeCloseTo(c, 12));
    expect(await h.page.$eval('[data-readout="axis-warning"] .value', (n) => n.textContent)).toMatch(/\(0, 0, 0\)/);
    expect(h.problems).toEqual([]);
  });

  it('plays α from 0 to 720° and back, and pauses when α is set', async () => {
    await h.page.evaluate(() => window.demo.set({ alpha: 700, playing: true }));
    await h.page.waitForFunction(() => window.demo.state.alpha >= 720 || window.demo.state.alpha < 700, { timeout: 20_000 });
    const s = await h.page.evaluate(() => ({ ...window.demo.state }));
    expect(s.alpha).toBeLessThanOrEqual(720);
    await h.page.evaluate(() => window.demo.set({ alpha: 100 }));
    expect(await h.page.evaluate(() => window.demo.state.playing)).toBe(false);
  });

  it('restores from the URL hash and speaks Chinese', async () => {
    const p = await openDemo('double-cover', { hash: 'x=0&y=1&z=0&alpha=540&relaxed=true', width: 800, height: 600 });
    const r = await p.page.evaluate(() => ({ s: { ...window.demo.state }, q: window.demo.quaternion, turn: window.demo.belt.turn }));
    expect(r.s).toMatchObject({ x: 0, y: 1, z: 0, alpha: 540, relaxed: true });
    axisAngle([0, 1, 0], 540).forEach((c, i) => expect(r.q[i]).toBeCloseTo(c, 12));
    expect(r.turn).toBe(-180);
    await p.page.click('button.lang');
    const zh = await p.page.evaluate(() => ({ explain: document.querySelector('.explain').textContent, belt: document.querySelector('[data-readout="belt"] .value').textContent, notes: document.querySelector('.notes-links').textContent }));
    expect(zh.explain).toMatch(/皮带/);
    expect(zh.belt).toMatch(/扭转/);
    expect(zh.notes).toMatch(/讲义/);
    await expectCleanClose(p);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('double-cover', () => h);
