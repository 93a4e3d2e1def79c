// The axis-angle page (docs/lesson.md#quaternion-matrix to #axis-angle): the quaternion assigned to the airplane against
// the lesson's formula computed here, ±180° drawing the same picture, the red axis found in
// the pixels where the camera matrices put it, and the all-zero axis.
import { describe, it, expect } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { selectAll } from './setup/page.js';
import { openDemo, expectDrawnWithNotes, seededRandom, useDemo, readAfterSet, expectCleanClose } from './setup/demo.js';
import { shot, diffRatio } from './setup/pixels.js';
import { axisAngleQuat, mat4Point, normalized, rodrigues } from '../oracles.js';

const DEG = Math.PI / 180;

/** q = (u sin(α/2), cos(α/2)) with u = v / |v| (test/oracles.js), α in degrees. */
const lessonQuat = (v, alphaDeg) => axisAngleQuat(normalized(v), alphaDeg * DEG);
/** 4x4 column-major times [x, y, z, 1]. */
const mul4 = mat4Point;
const mat4mul = (a, b) => {
  const out = new Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) out[c * 4 + r] = a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
  return out;
};

const h = useDemo('axis-angle');

const setAndRead = (p) =>
  readAfterSet(h, p, (d) => {
    return {
      state: { ...d.state },
      q: Array.from(d.mesh.quaternion),
      world: Array.from(d.mesh.worldMatrix),
      scale: d.mesh.scale[0],
      axis: d.axis(),
      warn: document.querySelector('[data-readout="axis-warning"] .value')?.className ?? null,
      notice: document.querySelector('.axis-notice').hidden ? null : document.querySelector('.axis-notice').textContent,
      matrixText: [...document.querySelectorAll('[data-readout="matrix"] td')].map((td) => td.textContent),
      minusQ: document.querySelector('[data-readout="minus-q"] .vector').textContent,
    };
  });

describe('axis-angle page', () => {
  it('loads and draws without problems', async () => {
    await expectDrawnWithNotes(h, { formulas: 2 });
  });

  it('mesh.quaternion is exactly (u sin(α/2), cos(α/2)) for random sliders, and the mesh turns by the axis-angle rotation', async () => {
    const rnd = seededRandom(12345);
    for (let k = 0; k < 20; k++) {
      const v = [0, 1, 2].map(() => Math.round((rnd() * 20 - 10) * 10) / 10);
      if (Math.hypot(...v) === 0) continue;
      const alpha = Math.round(rnd() * 360 - 180);
      const r = await setAndRead({ x: v[0], y: v[1], z: v[2], alpha });
      const want = lessonQuat(v, alpha);
      // not "up to sign": the page assigns exactly this quaternion
      r.q.forEach((c, i) => expect(Math.abs(c - want[i]), `q[${i}] for ${v} ${alpha}`).toBeLessThan(1e-12));
      const l = Math.hypot(...v);
      const R = rodrigues(v.map((c) => c / l), alpha * DEG);
      for (let row = 0; row < 3; row++) for (let col = 0; col < 3; col++) expect(Math.abs(r.world[col * 4 + row] / r.scale - R[row][col])).toBeLessThan(1e-12);
      // the §6 matrix shown equals the rotation the mesh really has (3 decimals, row by row)
      const shown = r.matrixText.map(Number);
      for (let i = 0; i < 9; i++) expect(Math.abs(shown[i] - R[Math.floor(i / 3)][i % 3])).toBeLessThanOrEqual(0.0005 + 1e-12);
      // and −q is shown as the negation
      const mq = r.minusQ.match(/-?\d+\.\d+/g).map(Number);
      mq.forEach((c, i) => expect(Math.abs(c + want[i])).toBeLessThanOrEqual(0.00005 + 1e-12));
    }
    expect(h.problems).toEqual([]);
  });

  it('alpha = 180 and alpha = -180 draw the same picture (q and -q)', async () => {
    const a = await setAndRead({ x: 1.3, y: -0.4, z: 2.2, alpha: 180 });
    const picA = await shot(h.page);
    const b = await setAndRead({ alpha: -180 });
    const picB = await shot(h.page);
    a.q.forEach((c, i) => expect(b.q[i]).toBeCloseTo(-c, 12));
    expect(diffRatio(picA, picB)).toBeLessThanOrEqual(0.005);
    // a different angle does change the picture
    await setAndRead({ alpha: 150 });
    expect(diffRatio(picA, await shot(h.page))).toBeGreaterThan(0.005);
  });

  it('draws the red axis where camera.projectionMatrix · viewMatrix puts t·u', async () => {
    const isRed = (png, x, y) => {
      for (let dy = -2; dy <= 2; dy++) {
        for (let dx = -2; dx <= 2; dx++) {
          const px = Math.round(x) + dx;
          const py = Math.round(y) + dy;
          if (px < 0 || py < 0 || px >= png.width || py >= png.height) continue;
          const i = (py * png.width + px) * 4;
          if (png.data[i] > 200 && png.data[i + 1] < 60 && png.data[i + 2] < 60) return true;
        }
      }
      return false;
    };
    // The airplane and the axes helper (its x axis is red too) are hidden for this test.
    await h.page.evaluate(() => {
      window.demo.mesh.visible = false;
      window.demo.set({ axes: false });
    });
    for (const v of [[1, 1, 0], [0.3, -2, 1.5], [-4, 1, 2], [0, 0, 5], [2.5, 0.5, -3]]) {
      await setAndRead({ x: v[0], y: v[1], z: v[2], alpha: 40 });
      const cam = await h.page.evaluate(() => {
        const c = window.demo.camera;
        const canvas = document.querySelector('canvas');
        return { P: Array.from(c.projectionMatrix), V: Array.from(c.viewMatrix), w: canvas.clientWidth, h: canvas.clientHeight };
      });
      const png = await shot(h.page);
      expect([png.width, png.height]).toEqual([cam.w, cam.h]);
      const PV = mat4mul(cam.P, cam.V);
      const l = Math.hypot(...v);
      const u = v.map((c) => c / l);
      const toPixel = (p) => {
        const c = mul4(PV, [...p, 1]);
        if (c[3] <= 0) return null;
        const x = ((c[0] / c[3] + 1) / 2) * cam.w;
        const y = ((1 - c[1] / c[3]) / 2) * cam.h;
        return x > 3 && y > 3 && x < cam.w - 3 && y < cam.h - 3 ? [x, y] : null;
      };
      // a direction 30° away from u, as a control that must not be red
      const perp = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
      const d = perp[0] * u[0] + perp[1] * u[1] + perp[2] * u[2];
      const p0 = perp.map((c, i) => c - d * u[i]);
      const pl = Math.hypot(...p0);
      const wrong = u.map((c, i) => Math.cos(30 * DEG) * c + Math.sin(30 * DEG) * (p0[i] / pl));
      let hits = 0;
      let checked = 0;
      for (let t = 1.5; t <= 10; t += 0.5) {
        const p = toPixel(u.map((c) => c * t));
        if (p) {
          checked++;
          if (isRed(png, p[0], p[1])) hits++;
        }
        const q = toPixel(wrong.map((c) => c * t));
        const onAxis = p && q && Math.hypot(p[0] - q[0], p[1] - q[1]) < 12;
        if (q && !onAxis) expect(isRed(png, q[0], q[1]), `control point t=${t} for axis ${v}`).toBe(false);
      }
      expect(checked, `axis ${v}`).toBeGreaterThanOrEqual(4);
      expect(hits, `axis ${v}`).toBe(checked);
    }
    await h.page.evaluate(() => {
      window.demo.mesh.visible = true;
      window.demo.set({ axes: true });
    });
    expect(h.problems).toEqual([]);
  });

  it('an all-zero axis (typed into the real number boxes) shows a message and keeps the last valid axis', async () => {
    const before = await setAndRead({ x: 0, y: 0, z: 1.5, alpha: 70 });
    expect(before.warn).toBeNull();
    expect(before.notice).toBeNull();
    const lastU = before.axis.u;
    expect(before.axis.u).toEqual([0, 0, 1]);
    for (const name of ['axis z']) {
      await h.page.evaluate((name) => {
        const row = [...document.querySelectorAll('.controls .lil-controller.lil-number')].find((r) => r.querySelector('.lil-name').textContent === name);
        row.querySelector('input').id = 'typing-here';
      }, name);
      await selectAll(h.page, '#typing-here');
      await h.page.keyboard.type('0');
      await h.page.keyboard.press('Enter');
      await h.page.evaluate(() => document.getElementById('typing-here').removeAttribute('id'));
    }
    const r = await setAndRead({ alpha: 100 });
    expect([r.state.x, r.state.y, r.state.z]).toEqual([0, 0, 0]);
    expect(r.axis.zero).toBe(true);
    expect(r.axis.u).toEqual(lastU);
    expect(r.warn).toMatch(/warn/);
    expect(r.notice).toMatch(/\(0, 0, 0\)/);
    // the airplane still turns by α about the kept axis
    const want = lessonQuat(lastU, 100);
    r.q.forEach((c, i) => expect(c).toBeCloseTo(want[i], 12));
    expect(await h.page.evaluate(() => location.hash)).toMatch(/x=0&y=0&z=0/);
    // the page stays usable: a non-zero axis again clears the message
    const back = await setAndRead({ y: 3 });
    expect(back.warn).toBeNull();
    expect(back.notice).toBeNull();
    expect(back.axis.u).toEqual([0, 1, 0]);
    expect(h.problems).toEqual([]);
  });

  it('alpha moves with the keyboard on its slider, and the URL follows', async () => {
    await setAndRead({ x: 0, y: 1, z: 0, alpha: 10 });
    await h.page.evaluate(() => {
      const row = [...document.querySelectorAll('.controls .lil-controller.lil-number')].find((r) => /α/.test(r.querySelector('.lil-name').textContent));
      row.querySelector('.lil-slider').id = 'alpha-slider';
    });
    await h.page.focus('#alpha-slider');
    await h.page.keyboard.press('ArrowRight');
    await h.page.keyboard.press('ArrowRight');
    const s = await h.page.evaluate(() => ({ alpha: window.demo.state.alpha, hash: location.hash, q: Array.from(window.demo.mesh.quaternion) }));
    expect(s.alpha).toBe(12);
    expect(s.hash).toMatch(/alpha=12/);
    lessonQuat([0, 1, 0], 12).forEach((c, i) => expect(s.q[i]).toBeCloseTo(c, 12));
  });

  it('restores axis and angle from the URL hash, and speaks Chinese', async () => {
    const p = await openDemo('axis-angle', { hash: 'x=0&y=0&z=2&alpha=90', width: 800, height: 600 });
    const r = await p.page.evaluate(() => ({ s: { ...window.demo.state }, q: Array.from(window.demo.mesh.quaternion), u: window.demo.axis().u }));
    expect(r.s).toMatchObject({ x: 0, y: 0, z: 2, alpha: 90 });
    expect(r.u).toEqual([0, 0, 1]);
    lessonQuat([0, 0, 2], 90).forEach((c, i) => expect(r.q[i]).toBeCloseTo(c, 12));
    await p.page.click('button.lang');
    await p.page.evaluate(() => window.demo.set({ z: 0 }));
    const zh = await p.page.evaluate(() => ({ notice: document.querySelector('.axis-notice').textContent, explain: document.querySelector('.explain').textContent }));
    expect(zh.notice).toMatch(/[\u4e00-\u9fff]/);
    expect(zh.explain).toMatch(/转轴/);
    await expectCleanClose(p);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('axis-angle', () => h);
