// The challenges page (docs/lesson.md#challenges): a ghost shows a target orientation and the
// student matches it with one slider, the y-x-z angles, axis-angle, or a typed quaternion or
// matrix. Checked here: window.demo's fields, each level solved from the keyboard or by typing
// and through the hash, the solved flag and the feedback's directions against an oracle (the
// target and the airplane as products of elementary rotations, written in test/oracles.js, and
// the angle between them as 2·atan2(|v|, |w|) of p⁻¹·q), progress across a reload and with broken storage,
// hostile teacher's links (the default set, a notice, no console error), and the hash round trip.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openPage, selectAll, frames, until } from './setup/page.js';
import { shot, coverage, diffRatio } from './setup/pixels.js';
import { hamilton, axisAngleQuat, normalized, quatMatrix } from '../oracles.js';

const DEG = Math.PI / 180;
const TOLERANCE_DEG = 3;
const url = (hash = '') => `/examples/challenges/index.html${hash}`;
const ready = () => window.demo && window.demo.ready;

/** Ry(α)·Rx(β)·Rz(γ) as the product of elementary quaternions (degrees). */
const yxz = (a, b, g) => hamilton(axisAngleQuat('y', a * DEG), axisAngleQuat('x', b * DEG), axisAngleQuat('z', g * DEG));
const aa = (axis, deg) => axisAngleQuat(normalized(axis), deg * DEG);
const COUNT = 14; // the default set's size (DEFAULT below)
/**
 * The angle (degrees) of the rotation between two unit quaternions: d = p⁻¹·q = (v, w), angle
 * 2·atan2(|v|, |w|) (= 2·acos|q·p|, but accurate near 0 too).
 */
const between = (q, p) => {
  const d = hamilton([-p[0], -p[1], -p[2], p[3]], q);
  return (2 * Math.atan2(Math.hypot(d[0], d[1], d[2]), Math.abs(d[3]))) / DEG;
};

// The page's default targets as its levels define them (the page's spec, not its output).
const DEFAULT = {
  1: [yxz(90, 0, 0), yxz(0, -45, 0), yxz(0, 0, 120)],
  2: [yxz(45, 30, 0), yxz(-60, 20, 45), yxz(30, 90, 0), yxz(0, -90, 60), yxz(150, -35, -100)],
  3: [aa([1, 1, 0], 90), aa([1, 1, 1], 120), aa([1, 0, 1], 180)],
  4: [yxz(90, 0, 0), yxz(0, 90, 45), yxz(-30, 45, 60)],
};

/** The airplane's rotation from the page's state, by the level's own formula (the oracle). */
function oracleRotation(s, slider) {
  if (s.level === '1') return yxz(slider === 'alpha' ? s.alpha : 0, slider === 'beta' ? s.beta : 0, slider === 'gamma' ? s.gamma : 0);
  if (s.level === '2') return yxz(s.alpha, s.beta, s.gamma);
  if (s.level === '3') return aa([s.axisX, s.axisY, s.axisZ], s.angle);
  return normalized([s.qx, s.qy, s.qz, s.qw]);
}

const read = (page) =>
  page.evaluate(() => {
    const d = window.demo;
    return {
      state: { ...d.state },
      target: d.target,
      solved: d.solved,
      angle: d.angle,
      rotation: d.rotation,
      advice: d.advice,
      active: d.activeControls,
      targetSet: d.targetSet,
      targets: d.targets,
      off: document.querySelector('[data-readout="off"] .value')?.textContent,
      hint: document.querySelector('[data-readout="hint"] .value')?.textContent,
    };
  });

/** Presses `key` (with Shift `shifted` times, then plainly `plain` times) on a parameter's slider. */
async function press(page, param, key, shifted, plain = 0) {
  await page.focus(`.lil-controller[data-param="${param}"] .lil-slider`);
  if (shifted) {
    await page.keyboard.down('Shift');
    for (let i = 0; i < shifted; i++) await page.keyboard.press(key);
    await page.keyboard.up('Shift');
  }
  for (let i = 0; i < plain; i++) await page.keyboard.press(key);
}

/** Types a value into a parameter's lil-gui number box and presses Enter. */
async function type(page, param, value) {
  const sel = `.lil-controller[data-param="${param}"] input`;
  await selectAll(page, sel);
  await page.keyboard.type(String(value));
  await page.keyboard.press('Enter');
}

/** The page's solved flag agrees with the oracle's angle, and so does its "off by" angle. */
function expectAgreesWithOracle(r, slider) {
  const want = between(oracleRotation(r.state, slider), r.target);
  expect(r.angle).toBeCloseTo(want, 6);
  expect(r.solved).toBe(want <= TOLERANCE_DEG);
  return want;
}

let h;
beforeAll(async () => {
  h = await openPage(url(), { width: 1100, height: 800, lang: 'en', waitFor: ready });
  expect(await h.page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
});
afterAll(() => h?.close());

describe('challenges page', () => {
  it('loads, draws, typesets, links the notes and exposes the challenge in window.demo', async () => {
    expect(coverage(await shot(h.page))).toBeGreaterThan(0.02);
    expect(await h.page.$$eval('.formula .katex', (n) => n.length)).toBeGreaterThan(1);
    const links = await h.page.$$eval('.notes-links a, .readout-label a', (as) => as.map((a) => a.getAttribute('href')));
    expect(links).toContain('../notes/#challenges');
    expect(links).toContain('../notes/#angle-between');
    const r = await read(h.page);
    expect(r.state.level).toBe('1');
    expect(r.targetSet).toBe('default');
    expect(await h.page.evaluate(() => window.demo.tolerance)).toBeGreaterThanOrEqual(2);
    expect(await h.page.evaluate(() => window.demo.tolerance)).toBeLessThanOrEqual(5);
    // At least 12 targets, among them the gimbal-lock poses β = ±90°, in the levels' order.
    expect(r.targets.length).toBeGreaterThanOrEqual(12);
    expect(r.targets.length).toBe(COUNT);
    const flat = Object.entries(DEFAULT).flatMap(([level, qs]) => qs.map((q) => ({ level, q })));
    expect(r.targets.map((t) => t.level)).toEqual(flat.map((t) => t.level));
    r.targets.forEach((t, i) => expect(between(t.q, flat[i].q), `target ${i + 1}`).toBeLessThan(1e-6));
    for (const lock of [yxz(30, 90, 0), yxz(0, -90, 60)]) expect(r.targets.some((t) => between(t.q, lock) < 1e-6)).toBe(true);
    // The target is [x, y, z, w] of unit length, and the ghost shows it.
    expect(Math.hypot(...r.target)).toBeCloseTo(1, 12);
    const ghost = await h.page.evaluate(() => Array.from(window.demo.ghost.quaternion));
    expect(between(ghost, r.target)).toBeLessThan(1e-9);
    expect(h.problems).toEqual([]);
  });

  it('the solved flag follows the oracle at the tolerance: 2° off is solved, 4° off is not', async () => {
    await h.page.evaluate(() => window.demo.set({ level: '1', target: 1 }));
    for (const [alpha, solved] of [
      [86, false],
      [88, true],
      [92, true],
      [94, false],
      [-90, false],
    ]) {
      await h.page.evaluate((a) => window.demo.set({ alpha: a }), alpha);
      const r = await read(h.page);
      expect(expectAgreesWithOracle(r, 'alpha') <= TOLERANCE_DEG, `alpha ${alpha}`).toBe(solved);
    }
    expect(h.problems).toEqual([]);
  });

  it('level 1 from the keyboard: the hint names the slider and the direction, and the arrows solve it', async () => {
    await h.page.evaluate(() => window.demo.set({ level: '1', target: 2 }));
    let r = await read(h.page);
    expect(r.active).toEqual(['beta']); // target 2 is a pitch of −45°: the only slider is β
    expect(await h.page.$$eval('.controls .lil-controller[data-param]:not(.ch-off)', (rows) => rows.map((n) => n.dataset.param))).toEqual(['level', 'beta', 'axes']);
    expect(r.hint).toMatch(/β \(pitch\) down/);
    await press(h.page, 'beta', 'ArrowLeft', 4, 5);
    r = await read(h.page);
    expect(r.state.beta).toBe(-45);
    expectAgreesWithOracle(r, 'beta');
    expect(r.solved).toBe(true);
    expect(r.off).toMatch(/matched/);
    expect(h.problems).toEqual([]);
  });

  it('level 2 from the keyboard, at the gimbal lock: α and γ both help, and α − γ is what matters', async () => {
    await h.page.evaluate(() => window.demo.set({ level: '2', target: 3 }));
    let r = await read(h.page);
    expect(between(r.target, yxz(30, 90, 0))).toBeLessThan(1e-9);
    await press(h.page, 'beta', 'ArrowRight', 9);
    r = await read(h.page);
    // At β = 90° the airplane depends on α − γ only: both controls must be named, opposite ways.
    const dir = Object.fromEntries(r.advice.map((a) => [a.key, a.direction]));
    expect(dir.alpha).toBe(1);
    expect(dir.gamma).toBe(-1);
    await press(h.page, 'alpha', 'ArrowRight', 5);
    await press(h.page, 'gamma', 'ArrowRight', 2); // α − γ = 50 − 20 = 30
    r = await read(h.page);
    expect([r.state.alpha, r.state.beta, r.state.gamma]).toEqual([50, 90, 20]);
    expectAgreesWithOracle(r);
    expect(r.solved).toBe(true);
    expect(await h.page.$eval('[data-readout="lock"] .value', (n) => n.textContent)).toMatch(/α − γ/);
    expect(h.problems).toEqual([]);
  });

  it('level 3 from the keyboard: axis (1, 1, 0), 90°', async () => {
    await h.page.evaluate(() => window.demo.set({ level: '3', target: 1 }));
    await press(h.page, 'axisX', 'ArrowRight', 10);
    await press(h.page, 'angle', 'ArrowRight', 9);
    const r = await read(h.page);
    [1, 1, 0, 90].forEach((v, i) => expect([r.state.axisX, r.state.axisY, r.state.axisZ, r.state.angle][i]).toBeCloseTo(v, 9));
    expectAgreesWithOracle(r);
    expect(r.solved).toBe(true);
    expect(h.problems).toEqual([]);
  });

  it('level 4 by typing: the quaternion into the number boxes, then a matrix into the matrix box', async () => {
    await h.page.evaluate(() => window.demo.set({ level: '4', target: 1 }));
    let r = await read(h.page);
    expect(r.solved).toBe(false);
    await type(h.page, 'qy', 0.7071);
    await type(h.page, 'qw', 0.7071);
    r = await read(h.page);
    expect(r.state.qy).toBeCloseTo(0.7071, 3); // lil-gui keeps the slider's step, 0.001
    expectAgreesWithOracle(r);
    expect(r.solved).toBe(true);
    // Target 2 as a matrix, row by row, from the quaternion's matrix (docs/lesson.md#quaternion-matrix).
    await h.page.evaluate(() => window.demo.set({ target: 2 }));
    const R = quatMatrix(yxz(0, 90, 45));
    await h.page.$eval('#ch-matrix-input', (n, text) => (n.value = text), R.map((row) => row.map((v) => v.toFixed(4)).join(' ')).join('\n'));
    await h.page.click('.ch-matrix button[type="submit"]');
    r = await read(h.page);
    expectAgreesWithOracle(r);
    expect(r.solved).toBe(true);
    // A mirror or a non-unit row is refused in words, and the airplane stays.
    await h.page.$eval('#ch-matrix-input', (n) => (n.value = '-1 0 0  0 1 0  0 0 1'));
    await h.page.click('.ch-matrix button[type="submit"]');
    expect(await h.page.$eval('.ch-matrix-status', (n) => n.textContent)).toMatch(/mirror/);
    await h.page.$eval('#ch-matrix-input', (n) => (n.value = '2 0 0 0 1 0 0 0 1'));
    await h.page.click('.ch-matrix button[type="submit"]');
    expect(await h.page.$eval('.ch-matrix-status', (n) => n.textContent)).toMatch(/row 1 has length 2/);
    expect((await read(h.page)).solved).toBe(true);
    // The zero quaternion has no direction: said, not NaN.
    await h.page.evaluate(() => window.demo.set({ qx: 0, qy: 0, qz: 0, qw: 0 }));
    r = await read(h.page);
    expect(r.rotation.every(Number.isFinite)).toBe(true);
    expect(await h.page.$eval('[data-readout="problem"] .value', (n) => n.textContent)).toMatch(/no direction/);
    expect(h.problems).toEqual([]);
  });

  it('the feedback is right: every direction it names brings the oracle angle down, and "neither" is true', async () => {
    let seed = 7;
    const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
    const steps = { alpha: 1, beta: 1, gamma: 1, axisX: 0.01, axisY: 0.01, axisZ: 0.01, angle: 1, qx: 0.001, qy: 0.001, qz: 0.001, qw: 0.001 };
    let named = 0;
    for (let k = 0; k < 40; k++) {
      const level = ['2', '3', '4'][k % 3];
      const count = DEFAULT[level].length;
      const target = 1 + Math.floor(rnd() * count);
      const p = { level, target };
      await h.page.evaluate((p) => window.demo.set(p), p);
      const deg = () => Math.round(rnd() * 300 - 150);
      const unit = () => Math.round(rnd() * 180 - 90) / 100;
      const values = level === '2' ? { alpha: deg(), beta: deg(), gamma: deg() } : level === '3' ? { axisX: unit(), axisY: unit(), axisZ: unit(), angle: deg() } : { qx: unit(), qy: unit(), qz: unit(), qw: unit() };
      await h.page.evaluate((v) => window.demo.set(v), values);
      const r = await read(h.page);
      const now = between(oracleRotation(r.state), r.target);
      for (const a of r.advice) {
        const at = (d) => between(oracleRotation({ ...r.state, [a.key]: r.state[a.key] + d * steps[a.key] }), r.target);
        if (a.direction !== 0) {
          expect(at(a.direction), `${a.key} ${a.direction > 0 ? 'up' : 'down'} at ${JSON.stringify(r.state)}`).toBeLessThan(now);
          named++;
        } else {
          expect(Math.min(at(1), at(-1)), `${a.key} neither at ${JSON.stringify(r.state)}`).toBeGreaterThanOrEqual(now - 1e-9);
        }
      }
    }
    expect(named).toBeGreaterThan(40);
    expect(h.problems).toEqual([]);
  });

  it('says both poses in words (aria-live) and nothing moves by itself', async () => {
    await h.page.evaluate(() => window.demo.set({ level: '1', target: 1, alpha: 90 }));
    // The announcer writes once the changes have settled; an earlier state's text may be there until then.
    const want = 'Your airplane: nose 90° left and level, wings level. The target: nose 90° left and level, wings level. Matched, 0.0° off.';
    await until(h.page, (w) => document.querySelector('[data-pose]').textContent === w, want);
    expect(await h.page.$eval('[data-pose]', (n) => n.getAttribute('aria-live'))).toBe('polite');
    const before = await shot(h.page);
    await frames(h.page, 20);
    expect(diffRatio(before, await shot(h.page))).toBe(0);
    expect(h.problems).toEqual([]);
  });

  it('speaks Chinese: the hint names the control in Chinese', async () => {
    await h.page.evaluate(() => window.demo.set({ level: '2', target: 1, alpha: 0, beta: 0, gamma: 0 }));
    await h.page.click('button.lang');
    const r = await read(h.page);
    expect(r.hint).toMatch(/偏航|俯仰|横滚/);
    expect(r.off).toMatch(/还差/);
    expect(await h.page.$eval('.ch-heading', (n) => n.textContent)).toMatch(/本级的目标/);
    await h.page.click('button.lang');
    expect(h.problems).toEqual([]);
  });
});

describe('challenges through the URL hash', () => {
  // One test per level: each opens two pages (the link, then the link the page wrote back).
  it.each([
    ['1', '#level=1&target=3&gamma=120', 'gamma'],
    ['2', '#level=2&target=4&alpha=25&beta=-90&gamma=35', null], // gimbal lock: α + γ = 60
    ['3', '#level=3&target=2&axisX=1&axisY=1&axisZ=1&angle=120', null],
    ['4', '#level=4&target=3&' + ['qx', 'qy', 'qz', 'qw'].map((k, i) => `${k}=${yxz(-30, 45, 60)[i].toFixed(3)}`).join('&'), null],
  ])('level %s is solved by its link, and the link round-trips', async (_, hash, slider) => {
    const p = await openPage(url(hash), { width: 900, height: 640, lang: 'en', waitFor: ready });
    await p.page.evaluate(() => window.demo.ready);
    const r = await read(p.page);
    expectAgreesWithOracle(r, slider);
    expect(r.solved, hash).toBe(true);
    const written = await p.page.evaluate(() => location.hash);
    const again = await openPage(url(written), { width: 900, height: 640, lang: 'en', waitFor: ready });
    await again.page.evaluate(() => window.demo.ready);
    const r2 = await read(again.page);
    expect(r2.state).toEqual(r.state);
    expect(await again.page.evaluate(() => location.hash)).toBe(written);
    expect([...p.problems, ...again.problems]).toEqual([]);
    await again.close();
    await p.close();
  });

  it("a teacher's set: its own targets, levels without targets are skipped, and it survives the round trip", async () => {
    const set = JSON.stringify([
      { q: yxz(0, 0, -60), level: 1 },
      { q: aa([0, 1, 1], 150), level: 3 },
      { q: yxz(10, 20, 30) },
    ]);
    const p = await openPage(url(`#level=2&set=${encodeURIComponent(set)}`), { width: 900, height: 640, lang: 'en', waitFor: ready });
    await p.page.evaluate(() => window.demo.ready);
    let r = await read(p.page);
    expect(r.targetSet).toBe('link');
    expect(r.targets.map((t) => t.level)).toEqual(['1', '3', '2']);
    expect(between(r.target, yxz(10, 20, 30))).toBeLessThan(1e-9); // level 2 (the default level of an entry)
    await p.page.evaluate(() => window.demo.set({ level: '4' })); // no level-4 target: the first level that has one
    r = await read(p.page);
    expect(r.state.level).toBe('1');
    expect(r.active).toEqual(['gamma']);
    await p.page.evaluate(() => window.demo.set({ gamma: -61 }));
    r = await read(p.page);
    expectAgreesWithOracle(r, 'gamma');
    expect(r.solved).toBe(true);
    const written = await p.page.evaluate(() => location.hash);
    await p.close();
    const again = await openPage(url(written), { width: 900, height: 640, lang: 'en', waitFor: ready });
    await again.page.evaluate(() => window.demo.ready);
    const r2 = await read(again.page);
    expect(r2.targetSet).toBe('link');
    expect(r2.state).toEqual(r.state);
    expect(r2.solved).toBe(true);
    expect(await again.page.evaluate(() => window.demo.notices.length)).toBe(0);
    expect([...p.problems, ...again.problems]).toEqual([]);
    await again.close();
  });

  it("a teacher's link made on the page: each pose added is a target at its level; the page keeps its own set", async () => {
    const p = await openPage(url('#level=2'), { width: 900, height: 900, lang: 'en', waitFor: ready });
    await p.page.evaluate(() => window.demo.ready);
    expect(await p.page.evaluate(() => window.demo.classLink)).toBe(null);
    expect(await p.page.$eval('.ch-class', (b) => b.hidden)).toBe(true);
    await p.page.evaluate(() => window.demo.set({ alpha: 40, beta: -25, gamma: 70 }));
    await p.page.click('[data-action="add-target"]');
    await p.page.evaluate(() => window.demo.set({ level: '3' }));
    await p.page.evaluate(() => window.demo.set({ axisX: 1, axisY: 0, axisZ: 1, angle: 150 }));
    await p.page.click('[data-action="add-target"]');
    const link = await p.page.evaluate(() => window.demo.classLink);
    expect(await p.page.$eval('#ch-class-link', (i) => i.value)).toBe(link);
    expect(await p.page.$eval('.ch-class label', (l) => l.textContent)).toContain('2 of at most');
    expect((await read(p.page)).targetSet).toBe('default');
    // a student opens the link: the two poses (to 4 decimals) are the targets, with their levels
    const hash = new URL(link).hash;
    const student = await openPage(url(hash), { width: 900, height: 640, lang: 'en', waitFor: ready });
    await student.page.evaluate(() => window.demo.ready);
    const r = await read(student.page);
    expect(r.targetSet).toBe('link');
    expect(r.targets.map((t) => t.level)).toEqual(['2', '3']);
    expect(between(r.targets[0].q, yxz(40, -25, 70))).toBeLessThan(0.02);
    expect(between(r.targets[1].q, aa([1, 0, 1], 150))).toBeLessThan(0.02);
    expect(await student.page.evaluate(() => window.demo.notices.length)).toBe(0);
    await student.close();
    // start over: no link
    await p.page.click('.ch-class-clear');
    expect(await p.page.evaluate(() => window.demo.classLink)).toBe(null);
    expect(await p.page.$eval('.ch-class', (b) => b.hidden)).toBe(true);
    expect([...p.problems, ...student.problems]).toEqual([]);
    await p.close();
  });

  const valid = (q, extra = {}) => ({ q, ...extra });
  const HOSTILE = [
    ['a number', '5'],
    ['a string', '"x"'],
    ['an object', '{"q":[0,0,0,1]}'],
    ['null', 'null'],
    ['not JSON', '[{q:1}'],
    ['NaN', '[{"q":[NaN,0,0,1]}]'],
    ['a string component', '[{"q":["0",0,0,1]}]'],
    ['three components', '[{"q":[0,0,1]}]'],
    ['a zero quaternion', '[{"q":[0,0,0,0]}]'],
    ['a non-unit quaternion', '[{"q":[0,0,0,2]}]'],
    ['a huge component', '[{"q":[1e308,0,0,1]}]'],
    ['an empty list', '[]'],
    ['a huge array', JSON.stringify(Array.from({ length: 25 }, () => valid([0, 0, 0, 1])))],
    ['a very long string', '[' + ' '.repeat(100_000) + ']'],
    ['__proto__', '[{"q":[0,0,0,1],"__proto__":{"polluted":true}}]'],
    ['constructor.prototype', '[{"q":[0,0,0,1],"constructor":{"prototype":{"polluted":true}}}]'],
    ['a bad level', '[{"q":[0,0,0,1],"level":7}]'],
    ['a level of the wrong type', '[{"q":[0,0,0,1],"level":[1]}]'],
    ['level 1 about two axes', JSON.stringify([valid(yxz(30, 20, 0), { level: 1 })])],
    ['a null entry', '[null]'],
  ];

  it('a hostile or broken set: the default set, a visible notice, no error (fresh pages and hash edits)', async () => {
    // Fresh pages for a few, the rest as hash edits on one page (the reader pastes a link).
    for (const [name, text] of HOSTILE.slice(0, 3)) {
      const p = await openPage(url(`#level=2&set=${encodeURIComponent(text)}`), { width: 900, height: 640, lang: 'en', waitFor: ready });
      expect(await p.page.evaluate(() => window.demo.ready), name).toEqual({ ok: true });
      const r = await read(p.page);
      expect(r.targetSet, name).toBe('default');
      expect(r.targets.length).toBe(COUNT);
      expect(await p.page.$eval('.notices .notice', (n) => n.textContent), name).toMatch(/not used/);
      expect(p.problems, name).toEqual([]);
      await p.close();
    }
    const p = await openPage(url('#level=2'), { width: 900, height: 640, lang: 'en', waitFor: ready });
    await p.page.evaluate(() => window.demo.ready);
    for (const [name, text] of HOSTILE) {
      await p.page.evaluate((hash) => {
        for (const b of document.querySelectorAll('.notice-close')) b.click();
        location.hash = hash;
      }, `#level=2&target=2&set=${encodeURIComponent(text)}`);
      await p.page.waitForFunction(() => document.querySelector('.notices .notice'), { timeout: 30_000 });
      const r = await read(p.page);
      expect(r.targetSet, name).toBe('default');
      expect(r.targets.length, name).toBe(COUNT);
      expect(r.state.set, name).toBe('');
      expect(await p.page.$eval('.notices .notice', (n) => n.textContent), name).toMatch(/not used \(.+\)/);
      const polluted = await p.page.evaluate(() => ({}).polluted ?? Object.prototype.polluted ?? null);
      expect(polluted, name).toBe(null);
    }
    // demo.set with a bad set is the same, and the page keeps working afterwards.
    await p.page.evaluate(() => {
      for (const b of document.querySelectorAll('.notice-close')) b.click();
      window.demo.set({ set: '[{"q":[0,0,0,1],"level":"1","extra":1}]' });
    });
    expect(await p.page.$$eval('.notices .notice', (n) => n.length)).toBe(1);
    await p.page.evaluate(() => window.demo.set({ level: '2', target: 1, alpha: 45, beta: 30, gamma: 0 }));
    expect((await read(p.page)).solved).toBe(true);
    expect(p.problems).toEqual([]);
    await p.close();
  });
});

describe('challenges progress in localStorage', () => {
  it('solved targets stay ticked after a reload', async () => {
    const p = await openPage(url('#level=1&target=1'), { width: 900, height: 640, lang: 'en', waitFor: ready });
    await p.page.evaluate(() => window.demo.ready);
    await press(p.page, 'alpha', 'ArrowRight', 9);
    expect((await read(p.page)).solved).toBe(true);
    await p.page.evaluate(() => window.demo.set({ level: '3', target: 3, axisX: 1, axisY: 0, axisZ: 1, angle: -180 }));
    expect((await read(p.page)).solved).toBe(true);
    await p.page.goto(p.page.url().replace(/#.*/, '#level=1&target=2'), { waitUntil: 'load' });
    await p.page.reload({ waitUntil: 'load' });
    await p.page.waitForFunction(ready);
    await p.page.evaluate(() => window.demo.ready);
    const r = await read(p.page);
    expect(r.solved).toBe(false);
    expect(r.targets.map((t) => t.solved)).toEqual(r.targets.map((_, i) => i === 0 || i === 10));
    expect(await p.page.$eval('.ch-target[data-target="1"]', (n) => n.textContent)).toMatch(/✓/);
    expect(await p.page.$eval('[data-readout="progress"] .value', (n) => n.textContent)).toMatch(new RegExp(`^2 of ${COUNT}`));
    // A damaged or foreign value under the key is ignored, not an error.
    await p.page.evaluate(() => localStorage.setItem('gyrogl.challenges.solved', '{"__proto__":1}'));
    await p.page.reload({ waitUntil: 'load' });
    await p.page.waitForFunction(ready);
    await p.page.evaluate(() => window.demo.ready);
    expect((await read(p.page)).targets.every((t) => !t.solved)).toBe(true);
    expect(p.problems).toEqual([]);
    await p.close();
  });

  for (const [name, breakIt] of [
    [
      'disabled storage (access throws)',
      () =>
        Object.defineProperty(window, 'localStorage', {
          get() {
            throw new DOMException('storage is disabled', 'SecurityError');
          },
        }),
    ],
    [
      'full storage (setItem throws)',
      () => {
        Storage.prototype.setItem = function () {
          throw new DOMException('quota', 'QuotaExceededError');
        };
      },
    ],
  ]) {
    it(`${name}: the page works, says so once, and remembers for this visit`, async () => {
      const p = await openPage(url('#level=1&target=1'), { width: 900, height: 640, waitFor: ready, beforeLoad: (page) => page.evaluateOnNewDocument(breakIt) });
      expect(await p.page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
      await p.page.evaluate(() => window.demo.set({ alpha: 90 }));
      await p.page.evaluate(() => window.demo.set({ target: 2, beta: -45 }));
      const r = await read(p.page);
      expect(r.solved).toBe(true);
      expect(r.targets.slice(0, 2).map((t) => t.solved)).toEqual([true, true]);
      const notices = await p.page.$$eval('.notices .notice', (ns) => ns.map((n) => n.textContent));
      expect(notices.filter((t) => /progress cannot be saved/.test(t))).toHaveLength(1);
      expect(p.problems).toEqual([]);
      await p.close();
    });
  }
});

// What every demo page does, on this file's page.
everyDemoPage('challenges', () => h);
