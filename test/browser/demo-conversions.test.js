// The conversions playground: every way of editing (demo.set, the real lil-gui boxes, the
// matrix inputs, the 24-convention table) keeps the four representations and the drawn
// airplane consistent with products of elementary rotations written here; gimbal lock is
// flagged; and every copied snippet, run here against three.js and gl-matrix, gives the
// quaternion the page displays.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import * as THREE from 'three';
import * as glMatrix from 'gl-matrix';
import * as gyrogl from '../../src/index.js';
import { everyDemoPage } from './setup/every-page.js';
import { openPage, baseURL, selectAll, browserName } from './setup/page.js';
import { seededRandom, expectCleanClose } from './setup/demo.js';
import { shot, coverage } from './setup/pixels.js';
import { eulerMatrix, quatMatrix, rodrigues, rowsOf } from '../oracles.js';

const DEG = Math.PI / 180;
const URL_PATH = '/examples/conversions/index.html';
const ready = () => window.demo && window.demo.ready;

// The oracles (test/oracles.js), angles in degrees here.
const eulerR = (deg, seq) => eulerMatrix(deg.map((d) => d * DEG), seq);
const quatR = quatMatrix;
const rodriguesDeg = (u, deg) => rodrigues(u, deg * DEG);
const worldRows = (m) => rowsOf(m);
function expectRows(A, B, tol, msg = '') {
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(Math.abs(A[r][c] - B[r][c]), `${msg} [${r}][${c}]`).toBeLessThan(tol);
}
/** All four representations in `s` describe the rotation R, and so does the drawn airplane. */
function expectAll(s, world, R, tol = 1e-9, msg = '') {
  const q = [s.qx, s.qy, s.qz, s.qw];
  const n = Math.hypot(...q);
  expectRows(quatR(q.map((v) => v / n)), R, tol, `${msg} quaternion`);
  expectRows(eulerR([s.alpha, s.beta, s.gamma], s.order), R, tol, `${msg} euler`);
  expectRows([[s.m00, s.m01, s.m02], [s.m10, s.m11, s.m12], [s.m20, s.m21, s.m22]], R, tol, `${msg} matrix`);
  expectRows(rodriguesDeg([s.ux, s.uy, s.uz], s.angle), R, tol, `${msg} axis-angle`);
  expectRows(worldRows(world), R, 1e-6, `${msg} mesh`);
}

const rnd = seededRandom(99);

let h;
beforeAll(async () => {
  h = await openPage(URL_PATH, { width: 1280, height: 800, waitFor: ready });
  expect(await h.page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
});
afterAll(() => h?.close());

const set = (p) =>
  h.page.evaluate((p) => {
    window.demo.set(p);
    return { s: { ...window.demo.state }, world: Array.from(window.demo.mesh.worldMatrix), note: window.demo.note };
  }, p);
const now = () => h.page.evaluate(() => ({ s: { ...window.demo.state }, world: Array.from(window.demo.mesh.worldMatrix), note: window.demo.note }));

describe('conversions page', () => {
  it('loads and draws, with a formula and the 24-row table', async () => {
    expect(coverage(await shot(h.page))).toBeGreaterThan(0.02);
    expect(await h.page.$$eval('.formula .katex', (n) => n.length)).toBeGreaterThan(1);
    expect(await h.page.$$eval('.conv-table tbody tr', (n) => n.length)).toBe(24);
    const { s, world } = await now();
    expectAll(s, world, eulerR([40, 25, 15], 'YXZ'));
    expect(h.problems).toEqual([]);
  });

  it('editing the Euler angles re-derives everything, for random angles in several conventions', async () => {
    for (const order of ['YXZ', 'xyz', 'ZXZ', 'yxy', 'zyx']) {
      for (let k = 0; k < 4; k++) {
        const e = [rnd() * 360 - 180, rnd() * 360 - 180, rnd() * 360 - 180].map((v) => Math.round(v * 10) / 10);
        const { s, world } = await set({ order, alpha: e[0], beta: e[1], gamma: e[2] });
        expect(s.source).toBe('euler');
        expect([s.alpha, s.beta, s.gamma]).toEqual(e);
        expectAll(s, world, eulerR(e, order), 1e-9, order);
      }
    }
  });

  it('editing the quaternion (through the real lil-gui box) normalises it and says so', async () => {
    await set({ order: 'YXZ', qx: 0.5, qy: 0.5, qz: 0.5, qw: 0.5, source: 'quaternion' });
    await h.page.evaluate(() => {
      const c = [...document.querySelectorAll('.controls .lil-controller, .controls .controller')].find((n) => n.textContent.startsWith('quaternion w'));
      c.querySelector('input').id = 'qw-box';
    });
    await selectAll(h.page, '#qw-box');
    await h.page.keyboard.type('0.9');
    await h.page.keyboard.press('Enter');
    const { s, world, note } = await now();
    expect(s.source).toBe('quaternion');
    expect([s.qx, s.qy, s.qz, s.qw]).toEqual([0.5, 0.5, 0.5, 0.9]);
    expect(note.kind).toBe('normalised');
    const n = Math.hypot(0.5, 0.5, 0.5, 0.9);
    expect(await h.page.$eval('[data-readout="note"]', (e) => e.textContent)).toContain(`|q| = ${n.toFixed(4)}`);
    expectAll(s, world, quatR([0.5 / n, 0.5 / n, 0.5 / n, 0.9 / n]));
    const shown = await h.page.$eval('[data-readout="quaternion"] .vector', (e) => e.textContent);
    expect(shown).toContain(`w ${(0.9 / n).toFixed(4)}`);
  });

  it('editing the axis-angle re-derives everything (Rodrigues), and refuses the zero axis', async () => {
    for (let k = 0; k < 6; k++) {
      const u = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
      const angle = rnd() * 360 - 180;
      const { s, world } = await set({ order: 'zxz', ux: u[0], uy: u[1], uz: u[2], angle });
      expect(s.source).toBe('axis');
      expectAll(s, world, rodriguesDeg(u, angle), 1e-9, 'axis');
    }
    const before = await now();
    const { s, note } = await set({ ux: 0, uy: 0, uz: 0 });
    expect(note.kind).toBe('rejected');
    expect(s).toEqual(before.s);
    expect(await h.page.$eval('[data-readout="note"] .value', (n) => n.className)).toMatch(/warn/);
  });

  it('typing a matrix into the grid: a rotation is taken, a mirror is refused with a message', async () => {
    await set({ order: 'XYZ', alpha: 0, beta: 0, gamma: 0 });
    const tq = new THREE.Quaternion().setFromEuler(new THREE.Euler(0.3, -0.7, 1.1, 'XYZ'));
    const e = new THREE.Matrix4().makeRotationFromQuaternion(tq).elements;
    const rows = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
    const typeGrid = async (values) => {
      for (let i = 0; i < 9; i++) {
        const sel = `.conv-cell[data-index="${i}"]`;
        await selectAll(h.page, sel);
        await h.page.keyboard.type(values[i].toFixed(6));
      }
      await h.page.keyboard.press('Enter');
    };
    await typeGrid(rows);
    let r = await now();
    expect(r.s.source).toBe('matrix');
    // Six typed decimals: a hair off orthonormal, so the page takes the nearest rotation.
    expect(r.note && r.note.kind).toBe('fixed');
    const R = [0, 1, 2].map((i) => rows.slice(3 * i, 3 * i + 3));
    expectAll(r.s, r.world, R, 1e-5, 'typed rotation');
    const labels = await h.page.$$eval('.conv-cell', (n) => n.map((e) => e.getAttribute('aria-label')));
    expect(labels[5]).toBe('R row 2, column 3');
    // A mirror image: the first row negated.
    const before = r.s;
    await typeGrid(rows.map((v, i) => (i < 3 ? -v : v)));
    r = await now();
    expect(r.note.kind).toBe('rejected');
    expect(r.s).toEqual(before);
    expect(await h.page.$eval('[data-readout="note"]', (n) => n.textContent)).toMatch(/reflection/);
    // Not a number: said next to the grid, nothing changes.
    await selectAll(h.page, '.conv-cell[data-index="4"]');
    await h.page.keyboard.type('abc');
    await h.page.keyboard.press('Enter');
    expect(await h.page.$eval('.conv-matrix .conv-status', (n) => n.textContent)).toMatch(/Row 2, column 2: “abc” is not a number/);
    expect(await h.page.$eval('.conv-cell[data-index="4"]', (n) => n.getAttribute('aria-invalid'))).toBe('true');
    expect((await now()).s).toEqual(before);
  });

  it('warns of gimbal lock, and the table agrees; choosing a row keeps the orientation', async () => {
    let r = await set({ order: 'YXZ', alpha: 30, beta: 90, gamma: 20 });
    expect(await h.page.$eval('[data-readout="lock"] .value', (n) => n.className)).toMatch(/warn/);
    expect(await h.page.$eval('[data-readout="eulerback"] .value', (n) => n.textContent)).toMatch(/different numbers/);
    expect(await h.page.$eval('.conv-table tr[data-seq="YXZ"] .conv-lock', (n) => n.textContent)).toBe('⚠');
    expectAll(r.s, r.world, eulerR([30, 90, 20], 'YXZ'));
    const R = eulerR([30, 90, 20], 'YXZ');
    await h.page.click('.conv-table tr[data-seq="ZXZ"] button');
    r = await now();
    expect(r.s.order).toBe('ZXZ');
    expectAll(r.s, r.world, R, 1e-9, 'ZXZ');
    const row = await h.page.$$eval('.conv-table tr[data-seq="ZXZ"] td.num', (n) => n.map((e) => Number(e.textContent)));
    expect(row).toEqual([r.s.alpha, r.s.beta, r.s.gamma].map((v) => Number(v.toFixed(2))));
    r = await set({ order: 'YXZ', alpha: 30, beta: 45, gamma: 20 });
    expect(await h.page.$eval('[data-readout="lock"] .value', (n) => n.className)).toMatch(/ok/);
    expect(await h.page.$eval('[data-readout="roundtrip"]', (n) => n.textContent)).toMatch(/e-1\d°/);
  });

  it('every copied snippet, run against the real library, gives the displayed quaternion', async () => {
    const MODULES = { three: THREE, 'gl-matrix': glMatrix, gyrogl };
    const run = (code) => {
      const lines = code.split('\n');
      const names = [];
      const values = [];
      for (const line of lines.filter((l) => l.startsWith('import '))) {
        const star = line.match(/^import \* as (\w+) from '([^']+)';$/);
        const named = line.match(/^import \{([^}]+)\} from '([^']+)';$/);
        if (star) names.push(star[1]), values.push(MODULES[star[2]]);
        else for (const n of named[1].split(',').map((x) => x.trim())) names.push(n), values.push(MODULES[named[2]][n]);
      }
      // eslint-disable-next-line no-new-func -- the test (never the page) runs the copied text
      const q = new Function(...names, lines.filter((l) => !l.startsWith('import ')).join('\n') + '\nreturn q;')(...values);
      return q instanceof THREE.Quaternion ? [q.x, q.y, q.z, q.w] : Array.from(q);
    };
    // Chromium asks for clipboard permissions; Firefox lets a click write the clipboard and has no
    // such permission names.
    if (browserName() !== 'firefox') {
      await h.page.browserContext().overridePermissions(baseURL(), ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
    }
    for (const [order, e] of [['YXZ', [40, 25, 15]], ['zxz', [-120, 60, 33.3]], ['XZY', [170, -80.5, 10]], ['yxy', [5, 150, -45]]]) {
      await set({ order, alpha: e[0], beta: e[1], gamma: e[2] });
      for (const lib of ['gyrogl', 'three', 'gl-matrix']) {
        await h.page.click(`button.conv-copy[data-library="${lib}"]`);
        await h.page.waitForFunction(() => document.querySelector('.conv-code .conv-status').textContent !== '');
        const { text, q, shown, copied } = await h.page.evaluate(() => ({
          text: document.querySelector('.conv-snippet').textContent,
          q: window.demo.q,
          shown: document.querySelector('[data-readout="quaternion"] .vector').textContent,
          copied: window.demo.copied,
        }));
        if (copied !== null) expect(copied).toBe(text);
        const got = run(text);
        const n = Math.hypot(...got);
        const s = got[3] < 0 ? -1 : 1;
        for (let i = 0; i < 4; i++) expect(Math.abs((s * got[i]) / n - q[i]), `${lib} ${order}`).toBeLessThan(1e-6);
        // and the 4-decimal readout the student reads
        const nums = shown.match(/-?\d+\.\d+/g).map(Number);
        for (let i = 0; i < 4; i++) expect(Math.abs((s * got[i]) / n - nums[i])).toBeLessThanOrEqual(5.1e-5);
        expectRows(quatR(q), eulerR(e, order), 1e-9);
      }
    }
    expect(h.problems).toEqual([]);
  });

  it('without clipboard access, selects the code for Ctrl+C instead', async () => {
    await h.page.evaluate(() => {
      navigator.clipboard.writeText = () => Promise.reject(new Error('denied'));
      document.querySelector('.conv-code .conv-status').textContent = '';
    });
    await h.page.click('button.conv-copy[data-library="three"]');
    await h.page.waitForFunction(() => document.querySelector('.conv-code .conv-status').textContent !== '');
    const { selected, text, status } = await h.page.evaluate(() => ({
      selected: String(window.getSelection()),
      text: document.querySelector('.conv-snippet').textContent,
      status: document.querySelector('.conv-code .conv-status').textContent,
    }));
    expect(selected).toBe(text);
    expect(text).toMatch(/THREE/);
    expect(status).toMatch(/Ctrl\+C/);
    expect(h.problems).toEqual([]);
  });

  it('restores a quaternion edit (as typed, not normalised) from the URL hash', async () => {
    await set({ order: 'xyz', qx: 0.1, qy: -0.2, qz: 0.3, qw: 0.6 });
    const hash = await h.page.evaluate(() => location.hash);
    expect(hash).toMatch(/source=quaternion/);
    const other = await openPage(URL_PATH + hash, { width: 900, height: 600, waitFor: ready });
    await other.page.evaluate(() => window.demo.ready);
    const s = await other.page.evaluate(() => ({ ...window.demo.state }));
    expect(s).toMatchObject({ order: 'xyz', qx: 0.1, qy: -0.2, qz: 0.3, qw: 0.6, source: 'quaternion' });
    expect(await other.page.evaluate(() => location.hash)).toBe(hash);
    await other.page.click('button.lang');
    expect(await other.page.$eval('.conv-table h2', (n) => n.textContent)).toMatch(/[\u4e00-\u9fff]/);
    expect(await other.page.$eval('.conv-copy', (n) => n.textContent)).toMatch(/复制/);
    await expectCleanClose(other);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('conversions', () => h);
