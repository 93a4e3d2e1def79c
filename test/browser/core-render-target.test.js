// RenderTarget, imported from the package entry: a scene rendered into it, its framebuffer
// read back, then its texture drawn over the whole canvas and the canvas read back. The
// expected picture is written here from the scene's geometry: the left half red, a green
// triangle under the diagonal of the right half (apex at the top right), blue clear colour.
import { describe, it, expect, beforeAll } from 'vitest';
import { usePage } from './setup/page.js';

const handle = usePage('/test/browser/pages/render-target.html', {
  width: 200,
  height: 200,
  waitFor: () => window.ready,
});
let result;
beforeAll(async () => {
  result = await handle.page.evaluate(() => window.failure ?? window.result);
});

const RED = [255, 0, 0, 255];
const GREEN = [0, 255, 0, 255];
const BLUE = [0, 0, 255, 255];

/** The colour of pixel (x, y), bottom row first, of the scene drawn into n×n pixels; null on the diagonal's edge. */
function expected(x, y, n) {
  const cx = ((x + 0.5) / n) * 2 - 1;
  const cy = ((y + 0.5) / n) * 2 - 1;
  if (cx < 0) return RED;
  // The triangle (0, -1), (1, -1), (1, 1): x ≥ 0 and below its hypotenuse y = 2x - 1.
  const d = 2 * cx - 1 - cy;
  if (Math.abs(d) < 6 / n) return null; // rasterisation decides pixels this close to the edge
  return d > 0 ? GREEN : BLUE;
}

function compare(base64, n) {
  const px = Buffer.from(base64, 'base64');
  expect(px.length).toBe(n * n * 4);
  let checked = 0;
  const wrong = [];
  for (let y = 0; y < n; y++)
    for (let x = 0; x < n; x++) {
      const want = expected(x, y, n);
      if (!want) continue;
      const i = (y * n + x) * 4;
      const got = [px[i], px[i + 1], px[i + 2], px[i + 3]];
      checked++;
      if (got.join() !== want.join()) wrong.push(`(${x}, ${y}): ${got} instead of ${want}`);
    }
  return { checked, wrong };
}

describe('RenderTarget (exported from gyrogl)', () => {
  it('renders into its framebuffer without GL errors', () => {
    expect(typeof result, String(result)).toBe('object');
    expect(result.errors).toEqual([]);
    expect(result.textureIsTargets).toBe(true);
    const { checked, wrong } = compare(result.target, result.size);
    expect(checked).toBeGreaterThan(result.size * result.size * 0.7);
    expect(wrong.slice(0, 5)).toEqual([]);
  });

  it('its texture, drawn over the canvas, shows the same picture', () => {
    expect(typeof result, String(result)).toBe('object');
    const { checked, wrong } = compare(result.screen, result.canvas);
    expect(checked).toBeGreaterThan(result.canvas * result.canvas * 0.7);
    expect(wrong.slice(0, 5)).toEqual([]);
    expect(handle.problems).toEqual([]);
  });
});
