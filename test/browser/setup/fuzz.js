// The demo pages under fuzz in the browser (test/browser/demos.test.js drives each loaded page
// with them): seeded demo.set states drawn from the page's own schema, and real mouse drags of
// its lil-gui sliders. After them: no page error, console error or warning, every world matrix
// of the scene finite, every value inside its range, gl.getError() clean, and a canvas that is
// not blank (sampled, not after each step). The state logic alone is fuzzed in Node with many
// more cases (test/unit/demo-fuzz.test.js).
import { expect } from 'vitest';
import { rng } from '../../rng.js';

/**
 * Runs in the page: the fraction of the drawing buffer that is not the demos' clear colour
 * (0.97, 0.97, 0.98), read right after a render (no preserveDrawingBuffer needed).
 * @param {WebGLRenderingContext} gl
 */
export function drawnFraction(gl) {
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let n = 0;
  for (let i = 0; i < px.length; i += 4) {
    if (Math.abs(px[i] - 247) > 8 || Math.abs(px[i + 1] - 247) > 8 || Math.abs(px[i + 2] - 250) > 8) n++;
  }
  return n / (w * h);
}

/**
 * A function of this file made in the page, as a handle that the page functions below take as
 * an argument (each is serialised into the page alone, so it cannot call a sibling itself).
 * @param {import('puppeteer').Page} page
 * @param {Function} fn
 */
const inPage = (page, fn) => page.evaluateHandle(`(${fn})`);

/**
 * The chosen demo.set states, then random ones up to `n`, run in the page (see fuzzStates).
 * @param {import('puppeteer').Page} page
 * @param {{ n: number, seed: number, sampleEvery: number }} options
 */
export async function runFuzzStates(page, options) {
  return page.evaluate(fuzzStates, options, await inPage(page, drawnFraction));
}

/**
 * Runs in the page: the chosen demo.set states, then random ones up to `n`; returns what went
 * wrong, if anything. Self-contained but for `drawn` (drawnFraction, passed in from the page).
 */
function fuzzStates({ n, seed, sampleEvery }, drawn) {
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

  // First the chosen states: each parameter alone at its ends, beyond them (clamped) and at a
  // huge value where it has no maximum; every option and both booleans; all numbers at their
  // minimum, then at their maximum, together. Then random states up to n.
  const chosen = [];
  const numbers = keys.filter((k) => schema[k].type === 'number');
  for (const k of keys) {
    const spec = schema[k];
    if (spec.type === 'number') {
      const lo = spec.min ?? -1e3;
      for (const v of [lo, spec.max ?? 1e12, lo - 1e6, spec.max === undefined ? 1e9 : spec.max + 1e6, 0]) chosen.push({ [k]: v });
    } else if (spec.type === 'select') for (const v of spec.options) chosen.push({ [k]: v });
    else if (spec.type === 'boolean') chosen.push({ [k]: true }, { [k]: false });
  }
  chosen.push(Object.fromEntries(numbers.map((k) => [k, schema[k].min ?? -1e3])));
  chosen.push(Object.fromEntries(numbers.map((k) => [k, schema[k].max ?? 1e12])));

  const errors = [];
  const outOfRange = [];
  const samples = [];
  const total = Math.max(n, chosen.length);
  for (let i = 0; i < total; i++) {
    let partial = chosen[i];
    if (!partial) {
      partial = {};
      for (const k of keys) if (rand() < 0.4) partial[k] = valueFor(schema[k]);
      if (Object.keys(partial).length === 0) {
        const k = pick(keys);
        partial[k] = valueFor(schema[k]);
      }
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
    if (i % sampleEvery === sampleEvery - 1) samples.push({ i, coverage: drawn(gl), partial });
  }
  return { states: total, chosen: chosen.length, errors, outOfRange, nonFinite, samples, glError: gl.getError() };
}

/**
 * Runs in the page after a drag: the state, finite matrices, a canvas sample on request (by
 * `drawn`, drawnFraction passed in from the page).
 */
function afterDrag({ sample }, drawn) {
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
    coverage = drawn(demo.renderer.gl);
  }
  return { state: JSON.stringify(demo.state), finite, coverage, glError: demo.renderer.gl.getError() };
}

/**
 * `drags` real mouse drags of the page's enabled lil-gui sliders, from a seeded generator;
 * some overshoot the bar on either side, so the value must clamp. Checks each drag's matrices
 * and GL errors, samples the canvas every `sampleEvery`, and that most drags changed the state.
 * @param {import('puppeteer').Page} page
 * @param {{ drags: number, seed: number, sampleEvery: number, viewHeight: number }} o
 */
export async function fuzzDrags(page, { drags, seed, sampleEvery, viewHeight }) {
  // Disabled sliders are skipped, and hidden ones: a parameter the page's current state does not use.
  const all = await page.$$('.lil-controller:not(.lil-disabled) .lil-slider');
  const sliders = [];
  for (const el of all) if (await el.evaluate((n) => n.getClientRects().length > 0)) sliders.push(el);
  expect(sliders.length).toBeGreaterThan(0);
  // Slider boxes, refreshed when a slider out of view is picked (the panel scrolls then).
  const boxes = new Map();
  const boxOf = async (k) => {
    if (!boxes.has(k)) {
      boxes.clear();
      await sliders[k].evaluate((el) => el.scrollIntoView({ block: 'center' }));
      for (let j = 0; j < sliders.length; j++) {
        const b = await sliders[j].boundingBox();
        if (b && b.y >= 0 && b.y + b.height <= viewHeight) boxes.set(j, b);
      }
    }
    return boxes.get(k);
  };
  const rand = rng(seed);
  let changed = 0;
  const drawn = await inPage(page, drawnFraction);
  let last = await page.evaluate(() => JSON.stringify(window.demo.state));
  for (let i = 0; i < drags; i++) {
    const box = await boxOf(Math.floor(rand() * sliders.length));
    const y = box.y + box.height / 2;
    const x0 = box.x + 1 + rand() * (box.width - 2);
    const x1 = box.x - box.width * 0.25 + rand() * box.width * 1.5;
    await page.mouse.move(x0, y);
    await page.mouse.down();
    await page.mouse.move(x1, y + (rand() - 0.5) * 20);
    await page.mouse.up();
    const after = await page.evaluate(afterDrag, { sample: i % sampleEvery === sampleEvery - 1 }, drawn);
    expect(after.finite, `drag ${i} (seed ${seed})`).toBe(true);
    expect(after.glError, `drag ${i} (seed ${seed})`).toBe(0);
    if (after.coverage !== null) expect(after.coverage, `drag ${i} (seed ${seed})`).toBeGreaterThan(0.002);
    if (after.state !== last) changed++;
    last = after.state;
  }
  // The drags really move the sliders (most of them change the state).
  expect(changed).toBeGreaterThan(drags / 2);
}
