// WebGL context loss and restore (WEBGL_lose_context): rendering stops cleanly on loss, and on
// restore the renderer re-creates every buffer, vertex array, texture, program and render
// target from the kept CPU copies, so that the picture after equals the one before. Live GL
// objects are counted by the page's own wrappers of the context methods (lifetime-counter.js).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import pixelmatch from 'pixelmatch';
import { openLesson, poseAndRead as poseAndReadLesson } from './setup/lesson.js';
import { openPage, frames as animationFrames } from './setup/page.js';
import { openDemo } from './setup/demo.js';
import { shot, diffRatio } from './setup/pixels.js';
import { loseAndRestore } from './setup/gl-loss.js';

const CONTEXT_LOST_WEBGL = 0x9242;
const CLEAR = [51, 77, 102]; // (0.2, 0.3, 0.4) in bytes

function decode(p) {
  return { width: p.width, height: p.height, data: Buffer.from(p.pixels, 'base64') };
}

/** Fraction of pixels that differ at all (pixelmatch threshold 0). */
function differing(a, b) {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  return pixelmatch(a.data, b.data, null, a.width, a.height, { threshold: 0 }) / (a.width * a.height);
}

/** Pixels farther than a few levels from the clear colour. */
function covered(img) {
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const d =
      Math.abs(img.data[i] - CLEAR[0]) +
      Math.abs(img.data[i + 1] - CLEAR[1]) +
      Math.abs(img.data[i + 2] - CLEAR[2]);
    if (d > 6) n++;
  }
  return n;
}

async function cycle(page, { webgl, rounds = 1 }) {
  const call = (name, arg) => page.evaluate((name, arg) => window.contextLoss[name](arg), name, arg);
  const setup = await call('setup', { webgl });
  const before = await call('pictures');
  const results = [];
  for (let round = 0; round < rounds; round++) {
    const lost = await call('lose');
    const during = await call('whileLost');
    const restored = await call('restore');
    const after = await call('pictures');
    results.push({ lost, during, restored, after });
  }
  return { setup, before, results };
}

function checkCycle({ setup, before, results }, problems) {
  expect(setup.parts).toEqual(['airplane', 'canvasQuad', 'dataQuad', 'targetQuad', 'polyline', 'axes']);
  // The pictures before the loss are not empty: each part alone covers part of the canvas.
  for (const [name, p] of Object.entries(before)) {
    expect(p.errors, name).toEqual([]);
    expect(covered(decode(p)), name).toBeGreaterThan(150);
  }
  // The clear colour shows where nothing is drawn.
  const corner = decode(before.all).data.subarray(0, 3);
  expect(Array.from(corner)).toEqual(CLEAR);

  results.forEach(({ lost, during, restored, after }, round) => {
    // Loss: the event's default is prevented (so the context can come back), rendering stops.
    expect(lost.glLostAtOnce).toBe(true);
    expect(lost.threwBeforeEvent).toBe(null);
    expect(lost.defaultPrevented).toBe(true);
    expect(lost.isContextLost).toBe(true);
    expect(lost.lostCalls).toBe(round + 1);
    expect(during.threw).toEqual([]);
    expect(during.isContextLost).toBe(true);
    expect(during.glLost).toBe(true);
    // Removed one mesh (geometry, program, texture: 3 entries) and made an equal one.
    expect(during.registry).toBe(lost.before.registry);
    for (const e of during.errorsAfter) expect(e).toBe(CONTEXT_LOST_WEBGL);

    // Restore: the renderer rebuilt everything before the page's listener ran.
    expect(restored.isContextLost).toBe(false);
    expect(restored.glLost).toBe(false);
    expect(restored.restoredCalls).toBe(round + 1);
    expect(restored.generation).toBe(round + 1);
    expect(restored.registry).toBe(lost.before.registry);
    expect(restored.errors).toEqual([]);
    // The state cache starts from a fresh context's defaults (the render target re-attached
    // its textures, which binds one), and is the same object Geometry and Texture hold.
    expect(restored.cache).toEqual({
      currentProgram: null,
      currentGeometry: null,
      framebuffer: null,
      viewportWidth: null,
      depthTest: null,
      sameObject: true,
    });
    // Every GL object that lived before the loss was made again (vertex arrays lazily, at the
    // first draw), and nothing more.
    expect(restored.liveAfterFrame).toEqual(lost.before.live);
    expect(restored.liveAfterRestore.buffer).toBe(lost.before.live.buffer);
    expect(restored.liveAfterRestore.program).toBe(lost.before.live.program);
    expect(restored.liveAfterRestore.shader).toBe(lost.before.live.shader);
    expect(restored.liveAfterRestore.framebuffer).toBe(lost.before.live.framebuffer);

    // The pictures after equal the ones before: each part alone, and all together.
    for (const name of Object.keys(before)) {
      expect(after[name].errors, `${name} round ${round}`).toEqual([]);
      const ratio = differing(decode(before[name]), decode(after[name]));
      expect(ratio, `${name} round ${round}`).toBeLessThanOrEqual(0.001);
    }
  });
  // Only console.info on a loss: no errors, no warnings.
  expect(problems).toEqual([]);
}

// Each cycle on a fresh page, so that none starts from what another left behind.
const CYCLES = [
  {
    suite: 'context loss and restore in a scene with every kind of resource',
    test: 'WebGL 2: stops on loss, rebuilds every object on restore, draws the same picture',
    options: { webgl: 2 },
  },
  {
    suite: 'context loss and restore, WebGL 1 (extension objects fetched again)',
    test: 'WebGL 1: the same picture after a restore',
    options: { webgl: 1 },
  },
  {
    suite: 'context loss and restore, twice in a row',
    test: 'a second loss and restore works like the first',
    options: { webgl: 2, rounds: 2 },
  },
];
for (const { suite, test, options } of CYCLES) {
  describe(suite, () => {
    let h;
    beforeAll(async () => {
      h = await openPage('/test/browser/pages/page.html?script=context-loss', { waitFor: () => window.contextLossReady });
    });
    afterAll(() => h?.close());

    it(test, async () => {
      checkCycle(await cycle(h.page, options), h.problems);
    });
  });
}

describe('a demo page survives a context loss', () => {
  let h;
  beforeAll(async () => {
    h = await openDemo('euler', { width: 1100 });
  });
  afterAll(() => h?.close());

  const frames = (n = 3) => animationFrames(h.page, n);
  const set = async (state) => {
    await h.page.evaluate((s) => window.demo.set(s), state);
    await frames();
  };

  it('euler page: after a restore demo.set(...) draws the same pictures as before the loss', async () => {
    const S1 = { alpha: 30, beta: 20, gamma: -40 };
    const S2 = { alpha: -70, beta: 60, gamma: 15 };
    await set(S1);
    const a1 = await shot(h.page);
    await set(S2);
    const a2 = await shot(h.page);
    // The two states look different, so equal pictures below mean something.
    expect(diffRatio(a1, a2)).toBeGreaterThan(0.005);

    const lost = await h.page.evaluate(async () => {
      const gl = window.demo.renderer.gl;
      window.__loseExt = gl.getExtension('WEBGL_lose_context');
      const event = new Promise((r) => gl.canvas.addEventListener('webglcontextlost', r, { once: true }));
      window.__loseExt.loseContext();
      await event;
      return { lost: window.demo.renderer.isContextLost };
    });
    expect(lost.lost).toBe(true);
    // The page keeps running while the context is lost: sliders move, frames pass.
    await set({ alpha: 10, beta: -10, gamma: 5 });
    await set(S1);
    const restored = await h.page.evaluate(async () => {
      const gl = window.demo.renderer.gl;
      const event = new Promise((r) => gl.canvas.addEventListener('webglcontextrestored', r, { once: true }));
      window.__loseExt.restoreContext();
      await event;
      return { lost: window.demo.renderer.isContextLost };
    });
    expect(restored.lost).toBe(false);
    await frames();
    // The page draws again by itself (S1 was set during the loss) ...
    const b0 = await shot(h.page);
    expect(diffRatio(a1, b0)).toBeLessThanOrEqual(0.001);
    // ... and demo.set draws each state as before the loss.
    await set(S2);
    const b2 = await shot(h.page);
    expect(diffRatio(a2, b2)).toBeLessThanOrEqual(0.001);
    await set(S1);
    const b1 = await shot(h.page);
    expect(diffRatio(a1, b1)).toBeLessThanOrEqual(0.001);
    const glErrors = await h.page.evaluate(() => window.demo.renderer.gl.getError());
    expect(glErrors).toBe(0);
    expect(h.problems).toEqual([]);
  });
});

// Loses the page's context and brings it back through WEBGL_lose_context, waiting for both
// events. `getGL` runs in the page and returns the context.
// The lesson's programs set the clear colour once, on the context (gl.clearColor(1, 1, 1, 1)),
// and have no context-loss handler: the renderer sets it (and the other direct settings)
// again on restore, so the picture after equals the one before, white background included.
describe.each(['euler', 'axis'])('the lesson program %s survives a context loss without a handler', (name) => {
  let h;
  beforeAll(async () => {
    h = await openLesson(name, 'gyrogl');
  });
  afterAll(() => h?.close());

  // Moves the lesson's sliders (each change renders), then reads the frame in the same task.
  const poseAndRead = (values) => poseAndReadLesson(h.page, values);

  it('draws the same pixels after a loss and restore, on white', async () => {
    const pose = name === 'euler' ? { alpha: 30, beta: 20, gamma: -40 } : { x: 1, y: 2, z: 0.5, alpha: 60 };
    const before = await poseAndRead(pose);
    expect(before.handler).toBe(null);
    // The corner is the clear colour the program set: white.
    expect(Array.from(before.data.subarray(0, 4))).toEqual([255, 255, 255, 255]);
    const r = await loseAndRestore(h.page, () => document.querySelector('canvas').getContext('webgl2'));
    expect(r).toEqual({ lostNow: true, lostAfter: false });
    // The same pose again (a slider change is what makes the lesson's program render).
    const other = name === 'euler' ? { alpha: 0 } : { alpha: 10 };
    await poseAndRead(other);
    const after = await poseAndRead(pose);
    expect(after.error).toBe(0);
    expect(Array.from(after.data.subarray(0, 4))).toEqual([255, 255, 255, 255]);
    expect(differing(before, after)).toBe(0);
    expect(h.problems).toEqual([]);
  });
});
