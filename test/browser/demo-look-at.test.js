// The look-at page (docs/rotations.md#shortest-arc, #look-rotation): both quaternions take the
// nose +z to the target direction; the shortest arc turns by exactly the angle between +z and
// d about +z × d, lookRotation keeps the wing axis horizontal; straight behind and straight
// above stay finite; the target is dragged with the mouse without moving the orbit camera.
// Oracles: the quaternion's rotation matrix written here and plain vector algebra.
import { describe, it, expect } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openDemo, expectDrawnWithNotes, seededRandom, useDemo, readAfterSet, expectCleanClose } from './setup/demo.js';
import { quatMatrix as matrix, normalized as unit } from '../oracles.js';

const DEG = Math.PI / 180;
const column = (R, c) => [R[0][c], R[1][c], R[2][c]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

const h = useDemo('look-at');

const setAndRead = (p) =>
  readAfterSet(h, p, (d) => {
    return {
      state: { ...d.state },
      shortest: d.shortestArc,
      look: d.lookRotation,
      mesh: Array.from(d.mesh.quaternion),
      ghost: Array.from(d.ghost.quaternion),
      arc: d.arc.map((p) => Array.from(p)),
      bank: document.querySelector('[data-readout="bank"] .value').textContent,
      roll: document.querySelector('[data-readout="roll"] .value').textContent,
      notes: [...document.querySelectorAll('[data-readout$="-note"]')].map((n) => n.dataset.readout),
    };
  });

describe('look-at page', () => {
  it('loads, draws, typesets and links the notes', async () => {
    await expectDrawnWithNotes(h, { formulas: 2, notes: ['shortest-arc', 'look-rotation', 'demo-look-at'] });
  });

  it('both quaternions point the nose at the target; the shortest arc is the smallest turn, lookRotation keeps the wings level', async () => {
    const rnd = seededRandom(777);
    for (let k = 0; k < 20; k++) {
      const t = [0, 1, 2].map(() => Math.round((rnd() * 16 - 8) * 10) / 10);
      if (Math.hypot(t[0], t[2]) < 0.2) continue;
      const r = await setAndRead({ tx: t[0], ty: t[1], tz: t[2], method: k % 2 ? 'lookRotation' : 'fromUnitVectors' });
      const d = unit(t);
      const A = matrix(r.shortest);
      const B = matrix(r.look);
      column(A, 2).forEach((c, i) => expect(c, `shortest nose for ${t}`).toBeCloseTo(d[i], 12));
      column(B, 2).forEach((c, i) => expect(c, `look nose for ${t}`).toBeCloseTo(d[i], 12));
      // shortest: the turn angle is the angle between +z and d, about +z × d
      const angle = 2 * Math.atan2(Math.hypot(r.shortest[0], r.shortest[1], r.shortest[2]), Math.abs(r.shortest[3]));
      expect(angle).toBeCloseTo(Math.acos(d[2]), 9);
      const n = unit(cross([0, 0, 1], d));
      const axis = unit(r.shortest.slice(0, 3).map((c) => c * Math.sign(r.shortest[3])));
      axis.forEach((c, i) => expect(c).toBeCloseTo(n[i], 9));
      // lookRotation: x horizontal, y leaning up, right-handed
      const x = column(B, 0);
      const y = column(B, 1);
      expect(x[1]).toBeCloseTo(0, 12);
      expect(y[1]).toBeGreaterThan(0);
      expect(dot(cross(x, y), d)).toBeCloseTo(1, 12);
      // the mesh has the chosen one, the ghost the other
      expect(r.mesh).toEqual(k % 2 ? r.look : r.shortest);
      expect(r.ghost).toEqual(k % 2 ? r.shortest : r.look);
      // the bank readout is the wing axis against the horizon, asin(x_y)
      const bank = Math.asin(column(A, 0)[1]) / DEG;
      expect(r.bank).toContain(`${bank.toFixed(2) === '-0.00' ? '0.00' : bank.toFixed(2)}°`);
      // the two differ only by a roll about the nose: the angle between them, about d
      const roll = Math.acos(Math.max(-1, Math.min(1, dot(column(A, 1), column(B, 1))))) / DEG;
      expect(Number(r.roll.replace('°', ''))).toBeCloseTo(roll, 1);
      // the arc runs on the sphere of radius 2.5 from +z to d, in the plane of both
      expect(r.arc[0].map((c) => c / 2.5)).toEqual([0, 0, 1].map((c) => expect.closeTo(c, 9)));
      r.arc[r.arc.length - 1].forEach((c, i) => expect(c / 2.5).toBeCloseTo(d[i], 9));
      for (const p of r.arc) {
        expect(Math.hypot(...p)).toBeCloseTo(2.5, 9);
        expect(dot(p, n)).toBeCloseTo(0, 9);
      }
    }
    expect(h.problems).toEqual([]);
  });

  it('straight behind: a half turn, finite; a hair to the side or above flips the airplane', async () => {
    const behind = await setAndRead({ tx: 0, ty: 0, tz: -5, method: 'fromUnitVectors' });
    expect(behind.shortest.every(Number.isFinite)).toBe(true);
    column(matrix(behind.shortest), 2).forEach((c, i) => expect(c).toBeCloseTo([0, 0, -1][i], 12));
    expect(behind.notes).toContain('behind-note');
    const side = await setAndRead({ tx: 0.1, ty: 0, tz: -5 });
    const above = await setAndRead({ tx: 0, ty: 0.1, tz: -5 });
    // upright (turned about y) against upside down (turned about x): far apart
    expect(matrix(side.shortest)[1][1]).toBeGreaterThan(0.99);
    expect(matrix(above.shortest)[1][1]).toBeLessThan(-0.99);
    // lookRotation does not flip
    expect(matrix(side.look)[1][1]).toBeGreaterThan(0.99);
    expect(matrix(above.look)[1][1]).toBeGreaterThan(0.99);
  });

  it('straight above or below: finite, lookRotation falls back to the shortest arc', async () => {
    for (const ty of [5, -5]) {
      const r = await setAndRead({ tx: 0, ty, tz: 0, method: 'lookRotation' });
      expect([...r.shortest, ...r.look].every(Number.isFinite)).toBe(true);
      column(matrix(r.look), 2).forEach((c, i) => expect(c).toBeCloseTo([0, Math.sign(ty), 0][i], 12));
      r.look.forEach((c, i) => expect(c).toBeCloseTo(r.shortest[i], 12));
      expect(r.notes).toContain('up-note');
    }
    // the target at the airplane itself keeps the last direction and says so
    const zero = await setAndRead({ tx: 0, ty: 0, tz: 0 });
    expect(zero.shortest.every(Number.isFinite)).toBe(true);
    expect(await h.page.$('[data-readout="target-warning"]')).not.toBeNull();
    expect(h.problems).toEqual([]);
  });

  it('drags the target marker with the mouse, without turning the camera', async () => {
    await setAndRead({ tx: -4, ty: 3, tz: -2, method: 'fromUnitVectors' });
    const at = await h.page.evaluate(() => {
      const d = window.demo;
      const v = d.marker.position.clone();
      d.camera.project(v);
      const r = document.querySelector('canvas.view').getBoundingClientRect();
      return { x: r.left + ((v[0] + 1) / 2) * r.width, y: r.top + ((1 - v[1]) / 2) * r.height, cam: Array.from(d.camera.worldMatrix) };
    });
    await h.page.mouse.move(at.x, at.y);
    await h.page.mouse.down();
    await h.page.mouse.move(at.x + 40, at.y + 30, { steps: 4 });
    await h.page.mouse.move(at.x + 80, at.y + 60, { steps: 4 });
    await h.page.mouse.up();
    const after = await h.page.evaluate(() => ({ s: { ...window.demo.state }, cam: Array.from(window.demo.camera.worldMatrix), hash: location.hash }));
    expect([after.s.tx, after.s.ty, after.s.tz]).not.toEqual([-4, 3, -2]);
    expect(after.cam).toEqual(at.cam);
    expect(after.hash).toMatch(new RegExp(`tx=${after.s.tx}`));
    // the marker ends up under the pointer
    const end = await h.page.evaluate(() => {
      const d = window.demo;
      const v = d.marker.position.clone();
      d.camera.project(v);
      const r = document.querySelector('canvas.view').getBoundingClientRect();
      return [r.left + ((v[0] + 1) / 2) * r.width, r.top + ((1 - v[1]) / 2) * r.height];
    });
    expect(Math.hypot(end[0] - at.x - 80, end[1] - at.y - 60)).toBeLessThan(8);
    // a press away from the marker is left to the orbit camera (it reaches the canvas)
    const reached = await h.page.evaluate(() => {
      const canvas = document.querySelector('canvas.view');
      let got = false;
      canvas.addEventListener('pointerdown', () => (got = true), { once: true });
      const r = canvas.getBoundingClientRect();
      canvas.dispatchEvent(new PointerEvent('pointerdown', { bubbles: true, clientX: r.left + 5, clientY: r.bottom - 5, pointerId: 9 }));
      window.dispatchEvent(new PointerEvent('pointerup', { bubbles: true, pointerId: 9 }));
      return got;
    });
    expect(reached).toBe(true);
    expect(h.problems).toEqual([]);
  });

  it('restores from the URL hash and speaks Chinese', async () => {
    const p = await openDemo('look-at', { hash: 'tx=1&ty=2&tz=-3&method=lookRotation', width: 800, height: 600 });
    const r = await p.page.evaluate(() => ({ s: { ...window.demo.state }, q: Array.from(window.demo.mesh.quaternion), look: window.demo.lookRotation }));
    expect(r.s).toMatchObject({ tx: 1, ty: 2, tz: -3, method: 'lookRotation' });
    expect(r.q).toEqual(r.look);
    column(matrix(r.q), 2).forEach((c, i) => expect(c).toBeCloseTo(unit([1, 2, -3])[i], 12));
    await p.page.click('button.lang');
    const zh = await p.page.evaluate(() => ({ explain: document.querySelector('.explain').textContent, bank: document.querySelector('[data-readout="bank"] .value').textContent }));
    expect(zh.explain).toMatch(/机翼/);
    expect(zh.bank).toMatch(/最短弧/);
    await expectCleanClose(p);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('look-at', () => h);
