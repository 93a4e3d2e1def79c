// Framing of the wide demo scenes (examples/common/viewport.js, `view.minAspect`): on a stage
// narrower than the scene was framed for, the field of view widens so that nothing is cut off
// at the sides. Checked by projecting every vertex of every visible mesh through the page's
// camera, with the matrix products written out here.
import { describe, it, expect } from 'vitest';
import { openDemo } from './setup/demo.js';

/** Runs in the page: the smallest and largest x in normalised device coordinates of every vertex drawn. */
function horizontalExtent() {
  const { scene, camera } = window.demo;
  // column-major 4×4 times a point (x, y, z, 1)
  const apply = (m, [x, y, z]) => [0, 1, 2, 3].map((r) => m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r]);
  const mul = (a, b) =>
    Array.from({ length: 16 }, (_, i) => {
      const c = i >> 2, r = i & 3; // prettier-ignore
      return a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
    });
  const pv = mul(camera.projectionMatrix, camera.viewMatrix);
  let min = Infinity;
  let max = -Infinity;
  let vertices = 0;
  const visit = (node) => {
    if (!node.visible) return;
    const data = node.geometry?.attributes?.position?.data;
    if (typeof node.draw === 'function' && data) {
      const m = mul(pv, node.worldMatrix);
      for (let i = 0; i < data.length; i += 3) {
        const [x, , , w] = apply(m, [data[i], data[i + 1], data[i + 2]]);
        if (w <= 0) continue;
        min = Math.min(min, x / w);
        max = Math.max(max, x / w);
        vertices++;
      }
    }
    node.children.forEach(visit);
  };
  visit(scene);
  const canvas = document.querySelector('canvas');
  return { min, max, vertices, aspect: canvas.clientWidth / canvas.clientHeight };
}

// 1280×860 gives a stage of about 840×812 (aspect 1.03); 1100×620 is the golden pictures' size (1.15).
describe.each(['swing-twist', 'exp-map'])('the %s page frames its whole scene', (name) => {
  it.each([
    [1280, 860],
    [1100, 620],
    [1600, 1000],
  ])('at a %i×%i window', async (width, height) => {
    const h = await openDemo(name, { width, height });
    try {
      const r = await h.page.evaluate(horizontalExtent);
      expect(r.vertices).toBeGreaterThan(1000);
      expect(r.min, `aspect ${r.aspect.toFixed(3)}`).toBeGreaterThanOrEqual(-1);
      expect(r.max, `aspect ${r.aspect.toFixed(3)}`).toBeLessThanOrEqual(1);
      expect(h.problems).toEqual([]);
    } finally {
      await h.close();
    }
  });
});
