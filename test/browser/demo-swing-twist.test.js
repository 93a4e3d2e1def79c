// The swing-twist page (docs/rotations.md#swing-twist): for random y-x-z angles and each twist
// axis, window.demo.swing · window.demo.twist = q (the Hamilton product written here), the twist
// turns about the chosen body axis, the swing's axis is perpendicular to it, and
// mesh.quaternion = swing · twist; the ±45° joint limit clamps the twist and keeps the swing.
// Oracles: the product of elementary quaternions and the Hamilton product, written here.
import { describe, it, expect } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openDemo, expectDrawnWithNotes, seededRandom, expectSameRotation, useDemo, readAfterSet, expectCleanClose } from './setup/demo.js';
import { shot, diffRatio } from './setup/pixels.js';
import { hamilton as mul } from '../oracles.js';

const DEG = Math.PI / 180;
const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const about = (axis, deg) => [...AXES[axis].map((c) => c * Math.sin((deg * DEG) / 2)), Math.cos((deg * DEG) / 2)];
/** y-x-z: Ry(α)·Rx(β)·Rz(γ) as the product of elementary quaternions. */
const yxz = (a, b, g) => mul(mul(about('y', a), about('x', b)), about('z', g));

const h = useDemo('swing-twist');

const setAndRead = (p) =>
  readAfterSet(h, p, (d) => {
    return {
      swing: d.swing,
      twist: d.twist,
      raw: d.twistUnlimited,
      mesh: Array.from(d.mesh.quaternion),
      ghosts: { swing: Array.from(d.ghosts.swing.quaternion), twist: Array.from(d.ghosts.twist.quaternion) },
      limit: document.querySelector('[data-readout="limit"] .value').textContent,
    };
  });

describe('swing-twist page', () => {
  it('loads, draws, typesets and links the notes', async () => {
    await expectDrawnWithNotes(h, { formulas: 2, notes: ['swing-twist', 'demo-swing-twist'] });
  });

  it('swing · twist = q, the twist about the body axis, the swing perpendicular to it, for every axis', async () => {
    const rnd = seededRandom(99);
    for (let k = 0; k < 24; k++) {
      const [a, b, g] = [0, 1, 2].map(() => Math.round(rnd() * 360 - 180));
      const axis = ['x', 'y', 'z'][k % 3];
      const r = await setAndRead({ alpha: a, beta: b, gamma: g, twistAxis: axis, limit: false });
      const q = yxz(a, b, g);
      const e = AXES[axis];
      expectSameRotation(mul(r.swing, r.twist), q);
      // twist: vector part along the axis; swing: vector part perpendicular to it
      const tv = r.twist.slice(0, 3);
      const along = tv[0] * e[0] + tv[1] * e[1] + tv[2] * e[2];
      tv.forEach((c, i) => expect(c).toBeCloseTo(along * e[i], 12));
      expect(r.swing[0] * e[0] + r.swing[1] * e[1] + r.swing[2] * e[2]).toBeCloseTo(0, 12);
      // the airplane and the ghosts
      r.mesh.forEach((c, i) => expect(c).toBeCloseTo(mul(r.swing, r.twist)[i], 14));
      expect(r.ghosts.swing).toEqual(r.swing);
      expect(r.ghosts.twist).toEqual(r.twist);
    }
  });

  it('a pure roll is all twist about z; a pure yaw is all swing, and a yaw then a pitch still has a twist', async () => {
    const roll = await setAndRead({ alpha: 0, beta: 0, gamma: 70, twistAxis: 'z' });
    expectSameRotation(roll.twist, about('z', 70));
    expectSameRotation(roll.swing, [0, 0, 0, 1]);
    const yaw = await setAndRead({ alpha: 80, beta: 0, gamma: 0 });
    expectSameRotation(yaw.swing, about('y', 80));
    expectSameRotation(yaw.twist, [0, 0, 0, 1]);
    // yaw then pitch, no roll: the twist about the nose is not zero (the Euler roll is)
    const both = await setAndRead({ alpha: 60, beta: 40, gamma: 0 });
    expect(Math.abs(2 * Math.atan2(both.twist[2], both.twist[3]))).toBeGreaterThan(5 * DEG);
  });

  it('the ±45° joint limit clamps the twist and keeps the swing', async () => {
    const free = await setAndRead({ alpha: 30, beta: -20, gamma: 100, twistAxis: 'z', limit: false });
    const limited = await setAndRead({ limit: true });
    expect(limited.swing).toEqual(free.swing);
    expect(limited.raw).toEqual(free.twist);
    const angle = 2 * Math.atan2(limited.twist[2], limited.twist[3]);
    expect(angle / DEG).toBeCloseTo(45 * Math.sign(2 * Math.atan2(free.twist[2], free.twist[3])), 9);
    limited.mesh.forEach((c, i) => expect(c).toBeCloseTo(mul(limited.swing, limited.twist)[i], 14));
    expect(limited.limit).toMatch(/clamped/);
    // within the limit nothing changes
    const small = await setAndRead({ alpha: 0, beta: 0, gamma: 30 });
    expectSameRotation(small.twist, about('z', 30));
    expect(small.limit).toMatch(/within/);
    // and the limit changes the picture when it acts
    await setAndRead({ gamma: 120, limit: false });
    const pic = await shot(h.page);
    await setAndRead({ limit: true });
    expect(diffRatio(pic, await shot(h.page))).toBeGreaterThan(0.001);
    expect(h.problems).toEqual([]);
  });

  it('restores from the URL hash and speaks Chinese', async () => {
    const p = await openDemo('swing-twist', { hash: 'alpha=10&beta=20&gamma=30&twistAxis=y&limit=true', width: 800, height: 600 });
    const r = await p.page.evaluate(() => ({ s: { ...window.demo.state }, swing: window.demo.swing, twist: window.demo.twist }));
    expect(r.s).toMatchObject({ alpha: 10, beta: 20, gamma: 30, twistAxis: 'y', limit: true });
    expectSameRotation(mul(r.swing, r.twist), yxz(10, 20, 30));
    await p.page.click('button.lang');
    const zh = await p.page.evaluate(() => ({ explain: document.querySelector('.explain').textContent, limit: document.querySelector('[data-readout="limit"] .value').textContent }));
    expect(zh.explain).toMatch(/扭转/);
    expect(zh.limit).toMatch(/扭转/);
    await expectCleanClose(p);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('swing-twist', () => h);
