// The lesson's two OGL programs (docs/lesson.md#euler-demo and #axis-angle), each written
// once (test/browser/pages/lesson/<program>.js) and given the library where the course has
// its import line, must run on gyrogl and draw the same picture as on OGL.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import pixelmatch from 'pixelmatch';
import { openLesson as open, poseAndRead } from './setup/lesson.js';

function diffRatio(a, b) {
  const n = pixelmatch(a.data, b.data, null, a.width, a.height);
  return n / (a.width * a.height);
}

function nonWhite(png) {
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] < 240 || png.data[i + 1] < 240 || png.data[i + 2] < 240) n++;
  return n / (png.width * png.height);
}

describe.each([
  ['euler', [{ alpha: 0, beta: 0, gamma: 0 }, { alpha: 30 }, { alpha: -120, beta: 40 }, { beta: 90 }, { alpha: 45, beta: 90, gamma: 45 }, { gamma: 170 }, { alpha: 179, beta: -60, gamma: -30 }, { alpha: -45, beta: 15, gamma: 100 }, { beta: -89 }, { alpha: 90, beta: 0, gamma: -90 }, { alpha: 10, beta: 20, gamma: 30 }]],
  ['axis', [{ x: 1, y: 0, z: 0 }, { alpha: 90 }, { y: 1 }, { alpha: -180 }, { x: -3, y: 7, z: 2, alpha: 60 }, { z: -10, alpha: 135 }, { x: 0, y: 10, z: 0, alpha: 45 }, { alpha: 180 }, { x: 5, y: -5, z: 5, alpha: -100 }, { x: 0.5, y: 0.2, z: 9, alpha: 30 }, { x: -10, y: -10, z: -10, alpha: 170 }]],
])('lesson program %s', (name, poses) => {
  let ogl, ours;
  beforeAll(async () => {
    ogl = await open(name, 'ogl');
    ours = await open(name, 'gyrogl');
  });
  afterAll(async () => {
    await ogl?.close();
    await ours?.close();
  });

  it('runs on the library it was given: OGL in one page, gyrogl in the other', async () => {
    const a = await ogl.page.evaluate(() => window.lessonLibrary);
    const b = await ours.page.evaluate(() => window.lessonLibrary);
    expect(a.url).toBe('/node_modules/ogl/src/index.js');
    expect(b.url).toBe('/src/index.js');
    // gyrogl's loaders and their errors are its own; OGL has no such export.
    expect(a.exports).not.toContain('TextureError');
    expect(b.exports).toContain('TextureError');
  });

  it(`draws the same picture as OGL at ${poses.length} poses`, async () => {
    for (const pose of poses) {
      const a = await poseAndRead(ogl.page, pose);
      const b = await poseAndRead(ours.page, pose);
      expect(nonWhite(a), `OGL drew something at ${JSON.stringify(pose)}`).toBeGreaterThan(0.01);
      expect(diffRatio(a, b), `pose ${JSON.stringify(pose)}`).toBeLessThanOrEqual(0.005);
      // poseAndRead reads gl.getError() after each frame (which also clears it).
      expect(b.error, `gyrogl gl.getError() at ${JSON.stringify(pose)}`).toBe(0);
    }
    expect(ogl.problems).toEqual([]);
    expect(ours.problems).toEqual([]);
  });

  it('leaves the same world matrix as OGL', async () => {
    const m = async (h) => h.page.evaluate(async () => Array.from((await window.lesson).mesh.worldMatrix));
    const a = await m(ogl);
    const b = await m(ours);
    for (let i = 0; i < 16; i++) expect(Math.abs(a[i] - b[i])).toBeLessThan(1e-6);
    const errs = await ours.page.evaluate(async () => (await window.lesson).gl.getError());
    expect(errs).toBe(0);
  });
});
