// The phone page (examples/phone/): the W3C DeviceOrientation angles turned into the device's
// quaternion, checked against the W3C specification's rotation matrix written out here (an
// independent oracle), R = Rz(α)·Rx(β)·Ry(γ) from the device frame to the Earth frame.
// One page, driven in order: first with no sensor (no usable event: 'none', the sliders, a
// null-angle event ignored, a refused permission said plainly), then with real
// deviceorientation events: in Chrome from DevTools' DeviceOrientation.setDeviceOrientationOverride,
// in Firefox (no DevTools protocol) from DeviceOrientationEvent objects dispatched in the page.
import { describe, it, expect } from 'vitest';
import { useDemo, seededRandom } from './setup/demo.js';
import { until, browserName } from './setup/page.js';
import { shot, coverage } from './setup/pixels.js';
import { quatMatrix, maxDiff } from '../oracles.js';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

const DEG = Math.PI / 180;

/** The W3C DeviceOrientation specification's rotation matrix (device frame → Earth frame). */
function w3cMatrix(alpha, beta, gamma) {
  const [ca, sa] = [Math.cos(alpha * DEG), Math.sin(alpha * DEG)];
  const [cb, sb] = [Math.cos(beta * DEG), Math.sin(beta * DEG)];
  const [cg, sg] = [Math.cos(gamma * DEG), Math.sin(gamma * DEG)];
  return [
    [ca * cg - sa * sb * sg, -cb * sa, cg * sa * sb + ca * sg],
    [cg * sa + ca * sb * sg, ca * cb, sa * sg - ca * cg * sb],
    [-cb * sg, sb, cb * cg],
  ];
}

/** Rz(t) for the screen's turn, rows. */
const rz = (t) => [
  [Math.cos(t), -Math.sin(t), 0],
  [Math.sin(t), Math.cos(t), 0],
  [0, 0, 1],
];
const mul3 = (A, B) => A.map((row) => B[0].map((_, c) => row.reduce((s, v, k) => s + v * B[k][c], 0)));

const chrome = browserName() !== 'firefox';

// Poses: β at ±90° (where Chrome re-derives α and γ), the ends of each range, and a seeded few
// (to 0.1°: Chrome delivers an overridden angle rounded to a tenth of a degree).
const random = seededRandom(2807);
const tenth = (v) => Math.round(v * 10) / 10;
const POSES = [
  [120, 90, 30],
  [200, -90, 40],
  [0, -90, -90],
  [0, -180, 0],
  [359.9, 179.9, 89.9],
  [0, 0, 0],
  [90, 0, -89.9],
  [10, 20, 30],
  ...Array.from({ length: 5 }, () => [tenth(random() * 359.9), tenth(random() * 359.9 - 180), tenth(random() * 179.9 - 90)]),
];

const h = useDemo('phone', { width: 900, height: 600 });

/** The page's state, hook and readouts now. */
const read = () =>
  h.page.evaluate(() => ({
    state: { alpha: window.demo.state.alpha, beta: window.demo.state.beta, gamma: window.demo.state.gamma },
    q: window.demo.deviceQuaternion,
    qs: window.demo.screenQuaternion,
    sensor: window.demo.sensor,
    lock: document.querySelector('[data-readout="lock"] .value').textContent,
    status: document.querySelector('[data-readout="sensor"] .value').textContent,
  }));

describe('the phone page without a sensor', () => {
  it('says so within about a second and offers the sliders; set() drives the same view', async () => {
    await until(h.page, () => window.demo.notices.some((n) => n.shown));
    const r = await read();
    expect(r.sensor).toBe('none');
    expect(r.status).toMatch(/no sensor/);
    const notice = await h.page.evaluate(() => window.demo.notices.find((n) => n.shown).text.en);
    expect(notice).toMatch(/sliders/);
    // The permission button only where the browser asks first (DeviceOrientationEvent.requestPermission).
    const button = await h.page.$eval('[data-action="permission"]', (b) => ({ hidden: b.hidden, asks: typeof DeviceOrientationEvent.requestPermission === 'function' }));
    expect(button.hidden).toBe(!button.asks);
    expect(await h.page.$$eval('.lil-controller.lil-number:not(.lil-disabled) .lil-slider', (s) => s.length)).toBe(3);

    for (const [alpha, beta, gamma] of [[30, 55, -25], [0, 90, 0], [250, -90, 60], [360, 180, 90], [0, -180, -90]]) {
      const got = await h.page.evaluate((p) => (window.demo.set(p), { q: window.demo.deviceQuaternion, s: { ...window.demo.state } }), { alpha, beta, gamma });
      // The same rotation as the angles given, whatever the page did with the slider's ends ...
      expect(maxDiff(quatMatrix(got.q), w3cMatrix(alpha, beta, gamma)), `${alpha}, ${beta}, ${gamma}`).toBeLessThan(1e-12);
      // ... and the state in the event's ranges.
      expect(got.s.alpha >= 0 && got.s.alpha < 360 && got.s.beta >= -180 && got.s.beta < 180 && got.s.gamma >= -90 && got.s.gamma < 90, JSON.stringify(got.s)).toBe(true);
    }
    expect(await h.page.evaluate(() => location.hash)).toBe('#alpha=0&beta=-180&gamma=-90&axes=true');
    expect(coverage(await shot(h.page))).toBeGreaterThan(0.02);
    expect(h.problems).toEqual([]);
  });

  it('ignores events whose angles are null', async () => {
    const before = await h.page.evaluate(() => (window.demo.set({ alpha: 40, beta: 10, gamma: 5 }), JSON.stringify(window.demo.state)));
    await h.page.evaluate(() => {
      window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: null, beta: null, gamma: null }));
      window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: 10, beta: null, gamma: 3 }));
    });
    expect(await h.page.evaluate(() => JSON.stringify(window.demo.state))).toBe(before);
    expect((await read()).sensor).toBe('none');
  });

  it('says a refused permission plainly and keeps the sliders', async () => {
    await h.page.evaluate(() => {
      // What iOS answers when the reader taps "Don't Allow".
      DeviceOrientationEvent.requestPermission = () => Promise.resolve('denied');
      window.demo.set({});
    });
    await h.page.click('[data-action="permission"]');
    await until(h.page, () => window.demo.sensor === 'denied');
    const r = await read();
    expect(r.status).toMatch(/refused/);
    const shown = await h.page.evaluate(() => window.demo.notices.filter((n) => n.shown).map((n) => n.text.en));
    expect(shown).toHaveLength(1);
    expect(shown[0]).toMatch(/refused.*sliders still work/);
    const moved = await h.page.evaluate(() => (window.demo.set({ alpha: 77 }), window.demo.state.alpha));
    expect(moved).toBe(77);
    expect(h.problems).toEqual([]);
  });
});

describe(`the phone page with a sensor (${chrome ? 'DevTools DeviceOrientation override' : 'DeviceOrientationEvent dispatched in the page'})`, () => {
  it('follows each event as delivered; the quaternion is the W3C rotation of the pose asked for', async () => {
    const cdp = chrome ? await h.page.createCDPSession() : null;
    // The events as the page receives them, counted, from a listener of the test's own.
    await h.page.evaluate(() => {
      window.__events = [];
      window.addEventListener('deviceorientation', (e) => e.alpha !== null && window.__events.push([e.alpha, e.beta, e.gamma]));
    });
    for (const [alpha, beta, gamma] of POSES) {
      const n = await h.page.evaluate(() => window.__events.length);
      if (cdp) await cdp.send('DeviceOrientation.setDeviceOrientationOverride', { alpha, beta, gamma });
      else await h.page.evaluate((p) => window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', p)), { alpha, beta, gamma });
      await until(h.page, (k) => window.__events.length > k, n);
      const delivered = await h.page.evaluate(() => window.__events.at(-1));
      const r = await read();
      const pose = `asked ${alpha}, ${beta}, ${gamma}; delivered ${delivered.join(', ')}`;
      expect(r.sensor).toBe('live');
      expect([r.state.alpha, r.state.beta, r.state.gamma], pose).toEqual(delivered);
      expect(maxDiff(quatMatrix(r.q), w3cMatrix(alpha, beta, gamma)), pose).toBeLessThan(1e-9);
      expect(maxDiff(quatMatrix(r.q), w3cMatrix(...delivered)), pose).toBeLessThan(1e-12);
      const locked = Math.abs(Math.abs(delivered[1]) - 90) <= 1;
      expect(r.lock, pose).toMatch(locked ? /only α [+−] γ/ : /free/);
    }
    if (chrome) {
      // Chrome meets the gimbal lock itself: 120°, 90°, 30° comes as 150°, 90°, 0°.
      expect(await h.page.evaluate(() => window.__events[0])).toEqual([150, 90, 0]);
    }
    expect((await read()).status).toMatch(/live/);
    // No "no sensor" or "refused" note once events come; the permission button is gone.
    expect(await h.page.evaluate(() => window.demo.notices.filter((n) => n.shown).length)).toBe(0);
    expect(await h.page.$eval('[data-action="permission"]', (b) => b.hidden)).toBe(true);
    // The URL follows the sensor, now and then.
    const lastAlpha = await h.page.evaluate(() => window.__events.at(-1)[0]);
    await until(h.page, (a) => new URLSearchParams(location.hash.slice(1)).get('alpha') === String(Math.round(a * 1e6) / 1e6), lastAlpha);
    expect(coverage(await shot(h.page))).toBeGreaterThan(0.02);
    expect(h.problems).toEqual([]);
    // No more events after this test: the page keeps the last pose.
    await cdp?.send('DeviceOrientation.clearDeviceOrientationOverride');
    await cdp?.detach();
  });

  it.skipIf(!chrome)('applies screen.orientation.angle: q_screen = q_device · Rz(−angle) (Chrome: emulated landscape)', async () => {
    const cdp = await h.page.createCDPSession();
    await cdp.send('Emulation.setDeviceMetricsOverride', { width: 900, height: 600, deviceScaleFactor: 1, mobile: false, screenOrientation: { type: 'landscapePrimary', angle: 90 } });
    await until(h.page, () => screen.orientation.angle === 90 && document.querySelector('[data-readout="screen"] .value').textContent.startsWith('90°'));
    const r = await read();
    const R = w3cMatrix(r.state.alpha, r.state.beta, r.state.gamma);
    expect(maxDiff(quatMatrix(r.qs), mul3(R, rz(-90 * DEG)))).toBeLessThan(1e-12);
    // The device's own orientation does not depend on the screen.
    expect(maxDiff(quatMatrix(r.q), R)).toBeLessThan(1e-12);
    await cdp.send('Emulation.clearDeviceMetricsOverride');
    await cdp.detach();
    expect(h.problems).toEqual([]);
  });
});

describe('the Embed button', () => {
  it('gives the <iframe> of the pose on screen, and copies it where the browser lets it', async () => {
    if (chrome) await h.page.browserContext().overridePermissions(new URL(h.page.url()).origin, ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
    await h.page.evaluate(() => window.demo.set({ alpha: 33, beta: 90, gamma: 0 }));
    await h.page.click('.embed-button');
    await until(h.page, () => document.querySelector('.embed-status').textContent !== '');
    const r = await h.page.evaluate(() => {
      const code = document.querySelector('.embed-code').value;
      const frame = new DOMParser().parseFromString(code, 'text/html').querySelector('iframe');
      return {
        code,
        src: frame.getAttribute('src'),
        width: frame.getAttribute('width'),
        height: frame.getAttribute('height'),
        title: frame.getAttribute('title'),
        allow: frame.getAttribute('allow'),
        page: location.origin + location.pathname,
        hash: location.hash,
        status: document.querySelector('.embed-status').textContent,
        open: !document.querySelector('.embed-box').hidden,
      };
    });
    expect(r.open).toBe(true);
    // The open box passes axe-core (WCAG 2.1 A and AA), as the rest of the page does.
    await h.page.evaluate(`${AXE};true`);
    const axe = await h.page.evaluate(() =>
      window.axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] }, resultTypes: ['violations'] }).then((r) => r.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)),
    );
    expect(axe).toEqual([]);
    const src = new URL(r.src);
    expect(src.origin + src.pathname).toBe(r.page);
    expect(src.search).toBe('?embed');
    expect(src.hash).toBe(r.hash);
    expect(new URLSearchParams(src.hash.slice(1)).get('alpha')).toBe('33');
    expect([Number(r.width), Number(r.height)]).toEqual([800, 600]);
    expect(r.title).toBe('Your phone’s orientation');
    expect(r.allow).toMatch(/accelerometer.*gyroscope/);
    if (chrome) {
      expect(r.status).toMatch(/Copied/);
      expect(await h.page.evaluate(() => navigator.clipboard.readText())).toBe(r.code);
    } else expect(r.status).toMatch(/Copied|Select the text/);
    await h.page.click('.embed-close');
    expect(await h.page.$eval('.embed-box', (b) => b.hidden)).toBe(true);
    expect(h.problems).toEqual([]);
  });
});

