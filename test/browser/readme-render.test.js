// The README's rendering example ("A first scene"), taken from README.md as written (its import
// line bound to src/index.js) and run on a page: it draws the lit box on white, without GL
// errors, and its animation loop turns the box.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { usePage } from './setup/page.js';

const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
const section = readme.slice(readme.indexOf('### A first scene'), readme.indexOf('### Without a bundler'));
const blocks = [...section.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]);

const handle = usePage('/test/browser/pages/page.html?script=readme', {
  width: 600,
  height: 400,
  waitFor: () => window.lib,
});

describe("README's rendering example", () => {
  it('is one block that imports from gyrogl the classes the issue names', () => {
    expect(blocks).toHaveLength(1);
    const imports = blocks[0].match(/^import \{([^}]*)\} from 'gyrogl';$/m);
    expect(imports).not.toBe(null);
    const names = imports[1].split(',').map((s) => s.trim());
    expect(names).toEqual(expect.arrayContaining(['Renderer', 'Camera', 'Transform', 'Program', 'Mesh']));
    expect(names.some((n) => ['Box', 'Plane', 'Sphere', 'Cylinder', 'Torus', 'Geometry'].includes(n))).toBe(
      true,
    );
  });

  it('draws the lit box on white without GL errors, and turns it frame by frame', async () => {
    const body = blocks[0].replace(
      /^import \{([^}]*)\} from 'gyrogl';$/m,
      (_, list) => `const {${list}} = lib;`,
    );
    const result = await handle.page.evaluate(async (code) => {
      // eslint-disable-next-line no-new-func -- the test runs the README's text, as a reader would paste it
      const scene = new Function('lib', `${code}\nreturn { renderer, gl, box, scene, camera };`)(window.lib);
      const frame = () => new Promise((done) => requestAnimationFrame(done));
      await frame();
      await frame();
      const angle1 = scene.box.rotation.y;
      for (let i = 0; i < 5; i++) await frame();
      const angle2 = scene.box.rotation.y;
      // Read in the same task as a render, while the drawing buffer still holds the picture.
      scene.renderer.render({ scene: scene.scene, camera: scene.camera });
      const { gl } = scene;
      const w = gl.drawingBufferWidth;
      const h = gl.drawingBufferHeight;
      const px = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const at = (x, y) => Array.from(px.subarray((y * w + x) * 4, (y * w + x) * 4 + 4));
      return {
        w,
        h,
        centre: at(w / 2, h / 2),
        corners: [at(1, 1), at(w - 2, 1), at(1, h - 2), at(w - 2, h - 2)],
        angle1,
        angle2,
        error: gl.getError(),
      };
    }, body);
    expect(result.error).toBe(0);
    expect([result.w, result.h]).toEqual([480, 320]);
    // The box's colour (0.9, 0.3, 0.2) lit by 0.5 to 1: red 115..230, green and blue a third of it or less.
    const [r, g, b, a] = result.centre;
    expect(r).toBeGreaterThanOrEqual(114);
    expect(g).toBeLessThanOrEqual(Math.ceil(r / 3) + 1);
    expect(b).toBeLessThanOrEqual(g);
    expect(a).toBe(255);
    for (const c of result.corners) expect(c).toEqual([255, 255, 255, 255]);
    // rotation.y = t / 1000: frame timestamps grow, so the angle does.
    expect(result.angle2).toBeGreaterThan(result.angle1);
    expect(handle.problems).toEqual([]);
  });
});
