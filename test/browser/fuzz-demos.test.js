// Demos under fuzz. On every page of the gallery (examples/common/pages.js):
// - 500 random demo.set states drawn from the page's own schema (any option, booleans,
//   numbers anywhere in range and at its ends, out-of-range numbers that must be clamped,
//   huge finite values for parameters without a maximum), in a seeded order;
// - 200 random drags of the lil-gui sliders with the real mouse (page.mouse);
// after which: no page error and no console error or warning, every world matrix of the
// scene finite, every value inside its range, gl.getError() clean, and a canvas that is not
// blank (sampled every 100 states and every 50 drags, not after each one).
// Then the spinning top runs for ten simulated minutes through its own tick
// (window.demo.runFrames): its axis stays unit length to 1e-9 and its pose at every
// simulated minute equals the closed form M(t) = Ry(ωp·t)·Rx(θ)·Ry(ωs·t) — no drift.
import { describe, it, expect } from 'vitest';
import { PAGES } from '../../examples/common/pages.js';
import { openPage } from './setup/page.js';
import { rng } from '../rng.js';

const STATES = 500;
const DRAGS = 200;
// A fixed seed per page: a failure can be replayed; change SEED to explore other sequences.
const SEED = 0x6a09e667;
// Small enough for SwiftShader to draw quickly, wide enough for the two-column layout.
const VIEW = { width: 860, height: 560 };
const url = (name) => `/examples/${name}/index.html`;
const ready = () => window.demo && window.demo.ready;

/**
 * Runs in the page: `n` random demo.set calls; returns what went wrong, if anything.
 * Self-contained (it is serialised into the page).
 */
function fuzzStates({ n, seed, sampleEvery }) {
  let s = seed >>> 0;
  const rand = () => {
    // mulberry32
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const pick = (list) => list[Math.floor(rand() * list.length)];
  const demo = window.demo;
  const schema = demo.schema;
  const keys = Object.keys(schema).filter((k) => !schema[k].readonly);
  const gl = demo.renderer.gl;

  function numberFor(spec) {
    const lo = spec.min ?? -1e3;
    const hi = spec.max ?? lo + 1e4;
    const r = rand();
    if (r < 0.5) return lo + rand() * (hi - lo);
    if (r < 0.6) return lo;
    if (r < 0.7) return hi;
    if (r < 0.8) return lo + Math.round((rand() * (hi - lo)) / (spec.step ?? 1)) * (spec.step ?? 1);
    if (r < 0.85) return pick([-90, 90, 180, -180, 0, -0, 45, 1e-9]);
    if (r < 0.9) return spec.max === undefined ? pick([1e6, 1e9, 1e12]) : hi + 1e6; // clamped
    if (r < 0.95) return lo - 1e6; // clamped
    return pick([0.5, 1.5, -0.5]) * (spec.step ?? 1) + lo;
  }

  function valueFor(spec) {
    if (spec.type === 'number') return numberFor(spec);
    if (spec.type === 'boolean') return rand() < 0.5;
    if (spec.type === 'select') return pick(spec.options);
    // Text parameters (e.g. a shared list of targets) get hostile and harmless strings alike.
    if (spec.type === 'text') return pick(['', 'x', '[]', 'null', '[{"q":[0,0,0,1]}]', '{"__proto__":{"polluted":1}}', '[{"q":[0,0,0,0]}]', '['.repeat(5000)]);
    return undefined;
  }

  const nonFinite = [];
  function checkMatrices(where) {
    const stack = [demo.scene];
    while (stack.length) {
      const node = stack.pop();
      const m = node.worldMatrix;
      if (m) {
        for (let i = 0; i < 16; i++) {
          if (!Number.isFinite(m[i])) {
            if (nonFinite.length < 5)
              nonFinite.push(`${where}: ${node.constructor.name} worldMatrix[${i}] = ${m[i]}`);
            break;
          }
        }
      }
      for (const c of node.children ?? []) stack.push(c);
    }
    for (const m of [demo.mesh.worldMatrix, demo.camera.worldMatrix, demo.camera.projectionMatrix]) {
      if (!Array.from(m).every(Number.isFinite) && nonFinite.length < 5)
        nonFinite.push(`${where}: mesh or camera matrix`);
    }
  }

  function coverage() {
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    // Background = the clear colour (0.97, 0.97, 0.98).
    let n = 0;
    for (let i = 0; i < px.length; i += 4) {
      if (Math.abs(px[i] - 247) > 8 || Math.abs(px[i + 1] - 247) > 8 || Math.abs(px[i + 2] - 250) > 8) n++;
    }
    return n / (w * h);
  }

  const errors = [];
  const outOfRange = [];
  const samples = [];
  for (let i = 0; i < n; i++) {
    const partial = {};
    for (const k of keys) if (rand() < 0.4) partial[k] = valueFor(schema[k]);
    if (Object.keys(partial).length === 0) {
      const k = pick(keys);
      partial[k] = valueFor(schema[k]);
    }
    try {
      demo.set(partial);
    } catch (err) {
      if (errors.length < 5) errors.push(`set(${JSON.stringify(partial)}): ${err.message}`);
    }
    for (const k of keys) {
      const spec = schema[k];
      const v = demo.state[k];
      if (
        spec.type === 'number' &&
        !(Number.isFinite(v) && v >= (spec.min ?? -Infinity) && v <= (spec.max ?? Infinity))
      ) {
        if (outOfRange.length < 5) outOfRange.push(`${k} = ${v} after set(${JSON.stringify(partial)})`);
      }
    }
    checkMatrices(`state ${i} ${JSON.stringify(partial)}`);
    // Read right after set(), which renders synchronously (no preserveDrawingBuffer needed).
    if (i % sampleEvery === sampleEvery - 1) samples.push({ i, coverage: coverage(), partial });
  }
  return { errors, outOfRange, nonFinite, samples, glError: gl.getError() };
}

/** Runs in the page after a drag: the state, finite matrices, a canvas sample on request. */
function afterDrag({ sample }) {
  const demo = window.demo;
  let finite = true;
  const stack = [demo.scene];
  while (stack.length) {
    const node = stack.pop();
    if (node.worldMatrix && !Array.from(node.worldMatrix).every(Number.isFinite)) finite = false;
    for (const c of node.children ?? []) stack.push(c);
  }
  let coverage = null;
  if (sample) {
    // The drag ended in an input event; render now and read in the same task.
    demo.set({});
    const gl = demo.renderer.gl;
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let n = 0;
    for (let i = 0; i < px.length; i += 4) {
      if (Math.abs(px[i] - 247) > 8 || Math.abs(px[i + 1] - 247) > 8 || Math.abs(px[i + 2] - 250) > 8) n++;
    }
    coverage = n / (w * h);
  }
  return { state: JSON.stringify(demo.state), finite, coverage, glError: demo.renderer.gl.getError() };
}

describe.each(PAGES.map((p, i) => [p.name, i]))('demo page %s under fuzz', (name, pageIndex) => {
  it(`${STATES} random demo.set states and ${DRAGS} random slider drags`, { timeout: 180_000 }, async () => {
    const { page, problems, close } = await openPage(url(name), { ...VIEW, waitFor: ready });
    expect(await page.evaluate(() => window.demo.ready)).toEqual({ ok: true });

    const r = await page.evaluate(fuzzStates, { n: STATES, seed: SEED + pageIndex, sampleEvery: 100 });
    expect(r.errors).toEqual([]);
    expect(r.outOfRange).toEqual([]);
    expect(r.nonFinite).toEqual([]);
    expect(r.glError).toBe(0);
    expect(r.samples).toHaveLength(STATES / 100);
    for (const s of r.samples) expect(s.coverage, JSON.stringify(s.partial)).toBeGreaterThan(0.002);

    // Real mouse drags on the sliders (lil-gui's .lil-slider; disabled ones are skipped, and
    // hidden ones: a parameter the page's current state does not use).
    const all = await page.$$('.lil-controller:not(.lil-disabled) .lil-slider');
    const sliders = [];
    for (const s of all) if (await s.evaluate((el) => el.getClientRects().length > 0)) sliders.push(s);
    expect(sliders.length).toBeGreaterThan(0);
    // Slider boxes, refreshed when a slider out of view is picked (the panel scrolls then).
    const boxes = new Map();
    const boxOf = async (k) => {
      if (!boxes.has(k)) {
        boxes.clear();
        await sliders[k].evaluate((el) => el.scrollIntoView({ block: 'center' }));
        for (let j = 0; j < sliders.length; j++) {
          const b = await sliders[j].boundingBox();
          if (b && b.y >= 0 && b.y + b.height <= VIEW.height) boxes.set(j, b);
        }
      }
      return boxes.get(k);
    };
    // The test side's seeded generator (the drags).
    const rand = rng(SEED ^ ((pageIndex + 1) * 0x9e3779b9));
    let changed = 0;
    let last = await page.evaluate(() => JSON.stringify(window.demo.state));
    for (let i = 0; i < DRAGS; i++) {
      const box = await boxOf(Math.floor(rand() * sliders.length));
      const y = box.y + box.height / 2;
      const x0 = box.x + 1 + rand() * (box.width - 2);
      // Some drags overshoot the bar on either side: the value must clamp.
      const x1 = box.x - box.width * 0.25 + rand() * box.width * 1.5;
      await page.mouse.move(x0, y);
      await page.mouse.down();
      await page.mouse.move(x1, y + (rand() - 0.5) * 20);
      await page.mouse.up();
      const after = await page.evaluate(afterDrag, { sample: i % 50 === 49 });
      expect(after.finite, `drag ${i}`).toBe(true);
      expect(after.glError).toBe(0);
      if (after.coverage !== null) expect(after.coverage, `drag ${i}`).toBeGreaterThan(0.002);
      if (after.state !== last) changed++;
      last = after.state;
    }
    // The drags really move the sliders (most of them change the state).
    expect(changed).toBeGreaterThan(DRAGS / 2);
    const ranges = await page.evaluate(() => {
      const { schema, state } = window.demo;
      return Object.entries(schema)
        .filter(([, s]) => s.type === 'number')
        .filter(([k, s]) => !(state[k] >= (s.min ?? -Infinity) && state[k] <= (s.max ?? Infinity)))
        .map(([k]) => `${k} = ${state[k]}`);
    });
    expect(ranges).toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });
});

describe('the spinning top for ten simulated minutes', () => {
  const DEG = Math.PI / 180;
  /** Column-major Ry(a)·Rx(b)·Ry(c) (degrees), the closed form of docs/lesson.md#spinning-top. */
  function closedForm(phi, theta, psi) {
    const ry = (a) => [Math.cos(a), 0, -Math.sin(a), 0, 1, 0, Math.sin(a), 0, Math.cos(a)];
    const rx = (a) => [1, 0, 0, 0, Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a)];
    const mul = (a, b) => {
      const o = new Array(9).fill(0);
      for (let c = 0; c < 3; c++)
        for (let r = 0; r < 3; r++) for (let k = 0; k < 3; k++) o[3 * c + r] += a[3 * k + r] * b[3 * c + k];
      return o;
    };
    return mul(mul(ry(phi * DEG), rx(theta * DEG)), ry(psi * DEG));
  }

  it(
    'keeps its axis unit length and matches the closed form at every minute',
    { timeout: 150_000 },
    async () => {
      const { page, problems, close } = await openPage(url('spinning-top'), {
        width: 480,
        height: 400,
        waitFor: ready,
      });
      expect(await page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
      const spin = 1440;
      const precession = -355;
      const tilt = 37;
      await page.evaluate((p) => window.demo.set(p), { spin, precession, tilt, time: 0, playing: false });
      // 60 frames per simulated second would be 36,000 renders (each frame goes through set()
      // and draws); the page's tick is frame-rate independent, so the ten minutes run at 5
      // frames per second: 3,000 frames of dt = 0.2 s, a step that is not exact in binary, so
      // the time is a sum of 3,000 rounded terms.
      const dt = 0.2;
      const perMinute = 300;
      let worstLength = 0;
      let worstPose = 0;
      for (let minute = 1; minute <= 10; minute++) {
        const r = await page.evaluate(
          (n, step) => {
            const s = window.demo.runFrames(n, step);
            const M = window.demo.mesh.matrix;
            return { time: s.time, playing: s.playing, axis: window.demo.axis, m: Array.from(M) };
          },
          perMinute,
          dt,
        );
        expect(r.playing).toBe(false);
        // The simulated time is the sum of the frames' dt: no time is lost or gained.
        expect(Math.abs(r.time - minute * 60)).toBeLessThan(1e-9);
        const length = Math.hypot(...r.axis);
        worstLength = Math.max(worstLength, Math.abs(length - 1));
        const want = closedForm(precession * r.time, tilt, spin * r.time);
        const got = [r.m[0], r.m[1], r.m[2], r.m[4], r.m[5], r.m[6], r.m[8], r.m[9], r.m[10]];
        const err = Math.max(...got.map((v, i) => Math.abs(v - want[i])));
        worstPose = Math.max(worstPose, err);
        // a = M·(0, 1, 0) = (sin θ sin φ, cos θ, sin θ cos φ).
        const phi = precession * r.time * DEG;
        const a = [
          Math.sin(tilt * DEG) * Math.sin(phi),
          Math.cos(tilt * DEG),
          Math.sin(tilt * DEG) * Math.cos(phi),
        ];
        expect(Math.max(...r.axis.map((v, i) => Math.abs(v - a[i]))), `minute ${minute}`).toBeLessThan(1e-9);
        expect([r.m[12], r.m[13], r.m[14], r.m[15]]).toEqual([0, 0, 0, 1]);
      }
      expect(worstLength).toBeLessThan(1e-9);
      expect(worstPose).toBeLessThan(1e-9);
      // The same moment reached directly gives the same pose as ten minutes of frames.
      const direct = await page.evaluate(() => {
        const t = window.demo.state.time;
        window.demo.set({ time: 0 });
        window.demo.set({ time: t });
        return Array.from(window.demo.mesh.matrix);
      });
      const after = await page.evaluate(() => Array.from(window.demo.mesh.matrix));
      expect(after).toEqual(direct);
      expect(await page.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
      expect(problems).toEqual([]);
      await close();
    },
  );
});
