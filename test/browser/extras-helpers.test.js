// AxesHelper and GridHelper: pixels against OGL's helpers, and colours where the axes and
// grid lines project (projection computed in Node with gl-matrix, an independent oracle).
import { describe, it, expect } from 'vitest';
import pixelmatch from 'pixelmatch';
import { mat4, vec4 } from 'gl-matrix';
import { useExtrasPage } from './setup/page.js';

const W = 400;
const H = 300;
const h = useExtrasPage('helpers', { width: 900, height: 400 });

async function draw(opts) {
  const out = await h.page.evaluate((o) => window.extras.draw(o), { width: W, height: H, ...opts });
  expect(out.ours.errors, 'gyrogl gl.getError()').toEqual([]);
  const ours = new Uint8Array(Buffer.from(out.ours.base64, 'base64'));
  if (!out.ogl) return { ours, counts: out.ours.counts, isMesh: out.ours.isMesh };
  expect(out.ogl.errors, 'OGL gl.getError()').toEqual([]);
  const ogl = new Uint8Array(Buffer.from(out.ogl.base64, 'base64'));
  return { ours, ogl, counts: out.ours.counts, oglCounts: out.ogl.counts, isMesh: out.ours.isMesh };
}

/** World point → drawing-buffer pixel (x right, y up from the bottom row, as readPixels). */
function projector(eye, fovDeg) {
  const proj = mat4.perspective(mat4.create(), (fovDeg * Math.PI) / 180, W / H, 0.1, 100);
  const view = mat4.lookAt(mat4.create(), eye, [0, 0, 0], [0, 1, 0]);
  const pv = mat4.multiply(mat4.create(), proj, view);
  return (p) => {
    const c = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], pv);
    return [((c[0] / c[3] + 1) / 2) * W, ((c[1] / c[3] + 1) / 2) * H];
  };
}

const inside = (x, y) => x >= 3 && y >= 3 && x < W - 3 && y < H - 3;

/** True when some pixel within `r` of (x, y) has colour `rgb` (0..1) to within 2/255. */
function near(px, x, y, rgb, r = 2) {
  if (!inside(x, y)) throw new Error(`near: (${x}, ${y}) is outside the ${W}x${H} view`);
  const want = rgb.map((c) => Math.round(c * 255));
  for (let dy = -r; dy <= r; dy++) {
    for (let dx = -r; dx <= r; dx++) {
      const X = Math.round(x) + dx;
      const Y = Math.round(y) + dy;
      if (X < 0 || Y < 0 || X >= W || Y >= H) continue;
      const i = (Y * W + X) * 4;
      if (want.every((c, k) => Math.abs(px[i + k] - c) <= 2)) return true;
    }
  }
  return false;
}

const isWhite = (px, x, y) => {
  const i = (Math.round(y) * W + Math.round(x)) * 4;
  return px[i] === 255 && px[i + 1] === 255 && px[i + 2] === 255;
};

const X = [0.96, 0.21, 0.32];
const Y = [0.44, 0.64, 0.11];
const Z = [0.18, 0.52, 0.89];

describe('AxesHelper', () => {
  const views = [
    [[4, 3, 5], 35],
    [[-3, 2, 6], 45],
    [[5, -2, -4], 50],
  ];
  it.each(views)('draws red, green and blue where the axes project (eye %j, fov %d)', async (eye, fov) => {
    const size = 2;
    const r = await draw({ axes: { size }, cameraPosition: eye, fov });
    expect(r.isMesh).toBe(true);
    expect(r.counts).toEqual({ axes: 6, axesMode: 1 }); // gl.LINES
    const project = projector(eye, fov);
    for (const [axis, colour] of [
      [0, X],
      [1, Y],
      [2, Z],
    ]) {
      for (const t of [0.3, 0.6, 0.9]) {
        const p = [0, 0, 0];
        p[axis] = t * size;
        const [x, y] = project(p);
        expect(
          near(r.ours, x, y, colour),
          `axis ${'xyz'[axis]} at t=${t} (${x.toFixed(1)}, ${y.toFixed(1)})`,
        ).toBe(true);
      }
      // Nothing on the negative half (not symmetric).
      const q = [0, 0, 0];
      q[axis] = -0.6 * size;
      const [x, y] = project(q);
      expect(isWhite(r.ours, x, y), `negative ${'xyz'[axis]}`).toBe(true);
    }
    const diff = pixelmatch(r.ours, r.ogl, null, W, H);
    expect(diff / (W * H)).toBeLessThanOrEqual(0.005);
  });

  it('symmetric and custom colours', async () => {
    const eye = [4, 3, 5];
    const r = await draw({
      axes: { size: 1.5, symmetric: true, xColor: [1, 0, 0], yColor: [0, 1, 0], zColor: [0, 0, 1] },
      cameraPosition: eye,
    });
    const project = projector(eye, 35);
    for (const [axis, colour] of [
      [0, [1, 0, 0]],
      [1, [0, 1, 0]],
      [2, [0, 0, 1]],
    ]) {
      for (const t of [-0.8, -0.4, 0.4, 0.8]) {
        const p = [0, 0, 0];
        p[axis] = t * 1.5;
        const [x, y] = project(p);
        expect(near(r.ours, x, y, colour), `axis ${'xyz'[axis]} at t=${t}`).toBe(true);
      }
    }
    expect(pixelmatch(r.ours, r.ogl, null, W, H) / (W * H)).toBeLessThanOrEqual(0.005);
  });
});

describe('GridHelper', () => {
  it('draws the same grid as OGL, grey lines where they project in the xz plane', async () => {
    const eye = [6, 8, 10];
    const r = await draw({ grid: { size: 10, divisions: 10 }, cameraPosition: eye });
    expect(r.counts).toEqual({ grid: 44, gridMode: 1 });
    expect(r.oglCounts.grid).toBe(44);
    const project = projector(eye, 35);
    const grey = [0.75, 0.75, 0.75];
    let checked = 0;
    for (const o of [-5, -2, 0, 3, 5]) {
      for (const t of [-4.5, -1.5, 2.5]) {
        const [x1, y1] = project([o, 0, t]);
        if (inside(x1, y1)) {
          expect(near(r.ours, x1, y1, grey), `line x=${o} at z=${t}`).toBe(true);
          checked++;
        }
        const [x2, y2] = project([t, 0, o]);
        if (inside(x2, y2)) {
          expect(near(r.ours, x2, y2, grey), `line z=${o} at x=${t}`).toBe(true);
          checked++;
        }
      }
    }
    expect(checked).toBeGreaterThanOrEqual(20);
    // Centre of a cell: empty.
    const [cx, cy] = project([0.5, 0, 0.5]);
    expect(isWhite(r.ours, cx, cy)).toBe(true);
    expect(pixelmatch(r.ours, r.ogl, null, W, H) / (W * H)).toBeLessThanOrEqual(0.005);
  });

  it('the vertex count follows divisions, and bad options are errors', async () => {
    const eye = [0, 6, 0.001];
    const r = await draw({
      grid: { size: 2, divisions: 4, color: [1, 0, 0] },
      cameraPosition: eye,
      oursOnly: true,
    });
    expect(r.counts.grid).toBe(20);
    const project = projector(eye, 35);
    for (const o of [-1, -0.5, 0, 0.5, 1]) {
      const [x, y] = project([o, 0, 0.25]);
      expect(near(r.ours, x, y, [1, 0, 0]), `line x=${o}`).toBe(true);
    }
    const messages = await h.page.evaluate(() => window.extras.badGrid());
    expect(messages).toEqual([
      'RangeError: GridHelper: options.divisions is 0; expected a positive integer',
      'RangeError: GridHelper: options.divisions is 2.5; expected a positive integer',
      'RangeError: GridHelper: options.size is -1; expected a positive finite number',
      'RangeError: GridHelper: options.size is NaN; expected a positive finite number',
    ]);
    expect(h.problems).toEqual([]);
  });
});
