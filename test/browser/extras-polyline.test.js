// Polyline: gyrogl's and OGL 1.0.11's draw the same pixels for the same points (OGL is the
// oracle), including after updateGeometry() and resize(), and at dpr 2.
import { describe, it, expect } from 'vitest';
import pixelmatch from 'pixelmatch';
import { useExtrasPage } from './setup/page.js';

const h = useExtrasPage('polyline', { width: 1000, height: 700 });

const decode = (img) => new Uint8Array(Buffer.from(img.base64, 'base64'));

/** Fraction of pixels pixelmatch calls different, and the count of "ink" (non-white) pixels in each. */
function compare({ ours, ogl }) {
  expect([ours.width, ours.height]).toEqual([ogl.width, ogl.height]);
  const a = decode(ours);
  const b = decode(ogl);
  const differing = pixelmatch(a, b, null, ours.width, ours.height);
  const ink = (px) => {
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] < 250 || px[i + 1] < 250 || px[i + 2] < 250) n++;
    return n;
  };
  return {
    ratio: differing / (ours.width * ours.height),
    inkOurs: ink(a),
    inkOgl: ink(b),
    a,
    width: ours.width,
  };
}

async function draw(opts) {
  const out = await h.page.evaluate((o) => window.extras.draw(o), opts);
  expect(out.ours.errors, 'gyrogl gl.getError()').toEqual([]);
  expect(out.ogl.errors, 'OGL gl.getError()').toEqual([]);
  return compare(out);
}

// The lesson's axis (docs/lesson.md#axis-angle): from the origin to 10·u, u = normalize(x, y, z).
function axisPoints(x, y, z) {
  const n = Math.hypot(x, y, z);
  return [
    [0, 0, 0],
    [(10 * x) / n, (10 * y) / n, (10 * z) / n],
  ];
}

describe('Polyline vs OGL Polyline', () => {
  const axes = [
    [1, 0, 0],
    [0, 1, 0],
    [1, 1, 0],
    [-3, 7, 2],
    [-10, -10, -10],
    [4, -3, 1],
    [2, -1, -4],
  ];
  it.each(axes)('the lesson axis toward (%d, %d, %d), thickness 3, red', async (x, y, z) => {
    const r = await draw({ points: axisPoints(x, y, z), thickness: 3, color: '#f00' });
    expect(r.inkOgl, 'OGL drew a line').toBeGreaterThan(200);
    expect(r.ratio).toBeLessThanOrEqual(0.005);
    // Thin lines cover few pixels, so also compare the amount of ink directly.
    expect(Math.abs(r.inkOurs - r.inkOgl)).toBeLessThanOrEqual(0.02 * r.inkOgl);
    // Our ink is pure red.
    let red = 0;
    for (let i = 0; i < r.a.length; i += 4) if (r.a[i] === 255 && r.a[i + 1] === 0 && r.a[i + 2] === 0) red++;
    expect(red).toBeGreaterThan(200);
  });

  it('an axis pointing at the camera: the same picture as OGL (which draws nothing when the extrapolated end is behind the eye)', async () => {
    for (const [x, y, z] of [
      [5, -5, 5],
      [0.5, 0.2, 9],
      [0, 0, 1],
    ]) {
      const r = await draw({ points: axisPoints(x, y, z), thickness: 3 });
      expect(r.ratio).toBeLessThanOrEqual(0.005);
      expect(Math.abs(r.inkOurs - r.inkOgl)).toBeLessThanOrEqual(0.005 * 400 * 300);
    }
  });

  it('a thick many-point spiral with mitred joints, and with uMiter 0', async () => {
    const points = [];
    for (let i = 0; i <= 40; i++) {
      const t = i / 40;
      points.push([3 * t * Math.cos(8 * t), 3 * t * Math.sin(8 * t), 2 - 4 * t]);
    }
    for (const miter of [undefined, 0]) {
      const r = await draw({ points, thickness: 12, color: '#1a7f37', miter });
      expect(r.inkOgl).toBeGreaterThan(5000);
      expect(r.ratio, `miter ${miter}`).toBeLessThanOrEqual(0.005);
    }
  });

  it('line width is the thickness in CSS pixels', async () => {
    // A horizontal line through the middle of the view: count ink rows in the centre column.
    for (const [thickness, dpr] of [
      [3, 1],
      [10, 1],
      [6, 2],
    ]) {
      const out = await h.page.evaluate((o) => window.extras.draw(o), {
        points: [
          [-20, 0, 0],
          [20, 0, 0],
        ],
        thickness,
        dpr,
        width: 200,
        height: 150,
      });
      const r = compare(out);
      expect(r.ratio).toBeLessThanOrEqual(0.005);
      const col = Math.floor(out.ours.width / 2);
      let rows = 0;
      for (let y = 0; y < out.ours.height; y++) if (r.a[(y * out.ours.width + col) * 4 + 1] < 128) rows++;
      // Closed form: uThickness · dpr device pixels.
      expect(Math.abs(rows - thickness * dpr)).toBeLessThanOrEqual(1);
    }
  });

  it('updateGeometry() after moving the points, and resize() after setSize', async () => {
    await draw({ points: axisPoints(1, 0, 0), width: 400, height: 300 });
    const moved = await draw({ points: axisPoints(0, 1, 1), width: 400, height: 300, reuse: true });
    expect(moved.ratio).toBeLessThanOrEqual(0.005);
    // Compare with a freshly built line through the same points: same picture.
    const fresh = await draw({ points: axisPoints(0, 1, 1), width: 400, height: 300 });
    expect(fresh.inkOurs).toBe(moved.inkOurs);
    const resized = await draw({ points: axisPoints(3, 2, 1), width: 300, height: 300, reuse: true });
    expect(resized.width).toBe(300);
    expect(resized.ratio).toBeLessThanOrEqual(0.005);
    const api = await h.page.evaluate(() => window.extras.api());
    expect(api.resolution).toEqual([300, 300]);
    expect(api).toMatchObject({
      count: 2,
      position: 12,
      prev: 12,
      next: 12,
      hasMesh: true,
      program: true,
      geometry: true,
      attributes: ['index', 'next', 'position', 'prev', 'side', 'uv'],
      dpr: 1,
      thicknessOwn: true,
      colorOwn: true,
    });
  });

  it('bad points give clear errors', async () => {
    const messages = await h.page.evaluate(() => window.extras.badPoints());
    expect(messages[0]).toBe('TypeError: Polyline: options.points is undefined; expected an array of at least 2 points');
    expect(messages[1]).toBe(
      'RangeError: Polyline: options.points is an array of 0 point(s); expected an array of at least 2 points',
    );
    expect(messages[2]).toBe(
      'RangeError: Polyline: options.points is an array of 1 point(s); expected an array of at least 2 points',
    );
    expect(messages[3]).toMatch(/points.length is 3 but the line was built with 2 points/);
    expect(h.problems).toEqual([]);
  });
});
