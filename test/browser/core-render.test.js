// The rendering core in a real WebGL context: pictures read back and compared with OGL 1.0.11
// (the same scene code run on both libraries), and with what the scene must look like.
import { describe, it, expect } from 'vitest';
import { writeFileSync, mkdirSync } from 'node:fs';
import { PNG } from 'pngjs';
import pixelmatch from 'pixelmatch';
import { usePage } from './setup/page.js';

const handle = usePage('/test/browser/pages/core-scene.html', {
  width: 800,
  height: 600,
  waitFor: () => window.coreReady,
});

async function draw(lib, scene, opts = {}) {
  const r = await handle.page.evaluate(
    (lib, scene, opts) => window.core.draw(lib, scene, opts),
    lib,
    scene,
    opts,
  );
  return { ...r, data: Buffer.from(r.pixels, 'base64') };
}

function px(img, x, y) {
  const i = (y * img.width + x) * 4;
  return [img.data[i], img.data[i + 1], img.data[i + 2], img.data[i + 3]];
}

function diffRatio(a, b) {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  return pixelmatch(a.data, b.data, null, a.width, a.height) / (a.width * a.height);
}

function noGlErrors(r) {
  expect(r.errors.length).toBeGreaterThan(0);
  for (const e of r.errors) expect(e).toEqual([]);
}

function savePng(img, path) {
  const png = new PNG({ width: img.width, height: img.height });
  img.data.copy(png.data);
  mkdirSync(new URL('../.results/', import.meta.url), { recursive: true });
  writeFileSync(new URL(`../.results/${path}`, import.meta.url), PNG.sync.write(png));
}

// A pixel of the triangle (-0.8,-0.8), (0.8,-0.8), (0,0.8) in a SIZE×SIZE buffer, as
// barycentric weights of its centre: the independent oracle for colour interpolation.
function barycentric(x, y, size) {
  const cx = ((x + 0.5) / size) * 2 - 1;
  const cy = 1 - ((y + 0.5) / size) * 2;
  const [ax, ay, bx, by, qx, qy] = [-0.8, -0.8, 0.8, -0.8, 0, 0.8];
  const det = (by - qy) * (ax - qx) + (qx - bx) * (ay - qy);
  const l1 = ((by - qy) * (cx - qx) + (qx - bx) * (cy - qy)) / det;
  const l2 = ((qy - ay) * (cx - qx) + (ax - qx) * (cy - qy)) / det;
  return [l1, l2, 1 - l1 - l2];
}

describe('core: pixels', () => {
  it('draws a solid triangle in the colour of a vec3 uniform, clear colour around it', async () => {
    const r = await draw('gyrogl', 'solid', { color: [0.2, 0.6, 1.0] });
    noGlErrors(r);
    const c = r.width / 2;
    expect(px(r, c, c)).toEqual([51, 153, 255, 255]);
    expect(px(r, 2, 2)).toEqual([255, 255, 255, 255]);
    expect(px(r, r.width - 3, 2)).toEqual([255, 255, 255, 255]);
    // just below the apex is inside, just above it is outside
    expect(px(r, c, Math.round(r.height * 0.15))).toEqual([51, 153, 255, 255]);
    expect(px(r, c, Math.round(r.height * 0.05))).toEqual([255, 255, 255, 255]);
  });

  it('interpolates vertex colours as barycentric weights say, and matches OGL', async () => {
    const ours = await draw('gyrogl', 'triangle');
    const theirs = await draw('ogl', 'triangle');
    noGlErrors(ours);
    for (const [x, y] of [
      [80, 80],
      [60, 120],
      [100, 120],
      [80, 40],
      [40, 130],
    ]) {
      const w = barycentric(x, y, ours.width);
      expect(Math.min(...w)).toBeGreaterThan(0);
      const got = px(ours, x, y);
      for (let k = 0; k < 3; k++) expect(Math.abs(got[k] - w[k] * 255)).toBeLessThanOrEqual(2);
    }
    expect(diffRatio(ours, theirs)).toBe(0);
  });

  it('textured quad: the canvas texture appears upright (flipY) and the picture equals OGL', async () => {
    const ours = await draw('gyrogl', 'quad', { frames: 2 });
    const theirs = await draw('ogl', 'quad', { frames: 2 });
    noGlErrors(ours);
    noGlErrors(theirs);
    savePng(ours, 'core-quad-gyrogl.png');
    // The painted canvas: red top left, green top right, blue bottom left, yellow bottom right,
    // a white stripe from bottom left to top right. (u, down) are canvas fractions; the quad
    // covers the fraction f of the screen that the perspective formula gives.
    const f = 1 / (3.2 * Math.tan((17.5 * Math.PI) / 180));
    const at = (u, down) =>
      px(
        ours,
        Math.floor(ours.width * (0.5 + (u - 0.5) * f)),
        Math.floor(ours.height * (0.5 + (down - 0.5) * f)),
      );
    const near = (a, b) => a.slice(0, 3).every((v, i) => Math.abs(v - b[i]) <= 3);
    expect(near(at(0.15, 0.2), [0xe0, 0x20, 0x20])).toBe(true);
    expect(near(at(0.35, 0.35), [0xe0, 0x20, 0x20])).toBe(true);
    expect(near(at(0.65, 0.1), [0x20, 0xc0, 0x40])).toBe(true);
    expect(near(at(0.15, 0.6), [0x20, 0x40, 0xe0])).toBe(true);
    expect(near(at(0.8, 0.8), [0xf0, 0xd0, 0x20])).toBe(true);
    expect(near(at(0.5, 0.5), [0xff, 0xff, 0xff])).toBe(true);
    expect(diffRatio(ours, theirs)).toBeLessThanOrEqual(0.005);
  });

  it('textured quad: the quad fills the part of the screen the perspective formula predicts', async () => {
    // fov 35° at distance d: the quad's half-height 1 covers tan-ratio 1 / (d tan 17.5°) of half the screen.
    const d = 5;
    const r = await draw('gyrogl', 'quad', { distance: d });
    noGlErrors(r);
    const frac = 1 / (d * Math.tan((17.5 * Math.PI) / 180));
    const half = r.width / 2;
    const edge = half * (1 - frac); // row of the top edge
    expect(edge).toBeGreaterThan(5);
    expect(px(r, half - 20, Math.floor(edge) - 2)).toEqual([255, 255, 255, 255]);
    expect(px(r, half - 20, Math.ceil(edge) + 2)).not.toEqual([255, 255, 255, 255]);
  });

  const poses = [
    [0, 0, 0],
    [0.3, 0.5, 0.1],
    [-0.7, 2.1, 0.4],
    [Math.PI / 2, 0.3, -0.3],
    [1.2, -0.8, 2.5],
    [-2.0, 1.0, -1.0],
    [0.1, 3.0, 0.2],
    [2.8, -2.4, 1.7],
    [-1.5, -1.5, 1.5],
    [0.9, 0.2, -2.9],
  ];
  it.each(poses)(
    'lit textured cube at Euler (%f, %f, %f) matches OGL (depth, culling, mipmaps)',
    async (x, y, z) => {
      const ours = await draw('gyrogl', 'cube', { euler: [x, y, z] });
      const theirs = await draw('ogl', 'cube', { euler: [x, y, z] });
      noGlErrors(ours);
      noGlErrors(theirs);
      if (x === 1.2) savePng(ours, 'core-cube-gyrogl.png');
      const ratio = diffRatio(ours, theirs);
      expect(ratio).toBeLessThanOrEqual(0.005);
      // something was drawn
      let drawn = 0;
      for (let i = 0; i < ours.data.length; i += 4)
        if (ours.data[i] !== 255 || ours.data[i + 1] !== 255 || ours.data[i + 2] !== 255) drawn++;
      expect(drawn / (ours.width * ours.height)).toBeGreaterThan(0.1);
    },
  );

  it.each([
    [[0, 0, 0, 1]],
    [[0.2, 0.3, 0.1, Math.sqrt(1 - 0.14)]],
    [[-0.5, 0.5, 0.5, 0.5]],
    [[0.7071067811865476, 0, 0, 0.7071067811865476]],
  ])('cube with an assigned quaternion %j matches OGL', async (quat) => {
    const ours = await draw('gyrogl', 'cube', { quat });
    const theirs = await draw('ogl', 'cube', { quat });
    noGlErrors(ours);
    expect(diffRatio(ours, theirs)).toBeLessThanOrEqual(0.005);
  });

  it('a mirrored cube (negative scale) still shows its outside faces, as with OGL', async () => {
    const ours = await draw('gyrogl', 'cube', { euler: [0.4, 0.6, 0], scale: [-1, 1, 1] });
    const theirs = await draw('ogl', 'cube', { euler: [0.4, 0.6, 0], scale: [-1, 1, 1] });
    noGlErrors(ours);
    expect(diffRatio(ours, theirs)).toBeLessThanOrEqual(0.005);
    const plain = await draw('gyrogl', 'cube', { euler: [0.4, 0.6, 0] });
    // the mirror image differs from the plain cube (so the test can see a wrong flip)
    expect(diffRatio(ours, plain)).toBeGreaterThan(0.01);
  });

  it.each([false, true])(
    'nine cubes sharing a program, most also a geometry (mirrored, squashed; callbacks %s), draw as OGL does',
    async (callbacks) => {
      const ours = await draw('gyrogl', 'cubes', { callbacks });
      const theirs = await draw('ogl', 'cubes', { callbacks });
      savePng(ours, `cubes-${callbacks ? 'callbacks' : 'plain'}.png`);
      noGlErrors(ours);
      expect(diffRatio(ours, theirs)).toBeLessThanOrEqual(0.005);
      // the callbacks change the shading of some cubes (so the test sees a uniform left stale)
      const other = await draw('gyrogl', 'cubes', { callbacks: !callbacks });
      expect(diffRatio(ours, other)).toBeGreaterThan(0.005);
    },
  );

  it('a run of two cubes drawn for a second frame draws as OGL does (the first cube is sent again)', async () => {
    // The second frame starts on what the first left: the second cube's matrices in GL. A
    // uniform cache that still said "the first cube's" would skip sending them again.
    const ours = await draw('gyrogl', 'cubes', { count: 2, frames: 2 });
    const theirs = await draw('ogl', 'cubes', { count: 2, frames: 2 });
    noGlErrors(ours);
    expect(diffRatio(ours, theirs)).toBeLessThanOrEqual(0.005);
    // both cubes are in the picture, apart (so a cube drawn in the other's place shows)
    const one = await draw('ogl', 'cubes', { count: 1, frames: 2 });
    expect(diffRatio(ours, one)).toBeGreaterThan(0.01);
  });

  it('a run that starts with a mirrored cube and goes on with plain ones draws as OGL does', async () => {
    // The first cube is drawn with the front face swapped; the next two, sharing its program,
    // must swap it back (two frames: the second starts on what the first left).
    const opts = {
      count: 3,
      frames: 2,
      scales: [
        [-1, 1, 1],
        [1, 1, 1],
        [1, 1, 1],
      ],
    };
    const ours = await draw('gyrogl', 'cubes', opts);
    const theirs = await draw('ogl', 'cubes', opts);
    noGlErrors(ours);
    expect(diffRatio(ours, theirs)).toBeLessThanOrEqual(0.005);
    // the mirrored cube differs from a plain one (so a wrong winding would show)
    const plain = await draw('ogl', 'cubes', {
      ...opts,
      scales: [
        [1, 1, 1],
        [1, 1, 1],
        [1, 1, 1],
      ],
    });
    expect(diffRatio(ours, plain)).toBeGreaterThan(0.002);
  });

  it('a non-power-of-two texture draws like OGL (WebGL 2 mipmaps NPOT)', async () => {
    const ours = await draw('gyrogl', 'cube', { euler: [0.5, 0.5, 0], texW: 100, texH: 60 });
    const theirs = await draw('ogl', 'cube', { euler: [0.5, 0.5, 0], texW: 100, texH: 60 });
    noGlErrors(ours);
    expect(diffRatio(ours, theirs)).toBeLessThanOrEqual(0.005);
  });

  it('WebGL 1 (webgl: 1) draws the same textured cube, also with a non-power-of-two texture', async () => {
    const two = await draw('gyrogl', 'cube', { euler: [0.5, 0.5, 0] });
    const one = await draw('gyrogl', 'cube', { euler: [0.5, 0.5, 0], webgl: 1 });
    expect(one.facts.isWebgl2).toBe(false);
    expect(two.facts.isWebgl2).toBe(true);
    noGlErrors(one);
    expect(diffRatio(one, two)).toBeLessThanOrEqual(0.005);
    const npot = await draw('gyrogl', 'cube', { euler: [0.5, 0.5, 0], webgl: 1, texW: 100, texH: 60 });
    noGlErrors(npot);
    const npot2 = await draw('gyrogl', 'cube', { euler: [0.5, 0.5, 0], texW: 100, texH: 60 });
    // no mipmaps on WebGL 1: close to, not equal to, the mipmapped WebGL 2 picture; never black
    expect(diffRatio(npot, npot2)).toBeLessThanOrEqual(0.05);
  });

  it('logged no page errors or warnings', () => {
    expect(handle.problems).toEqual([]);
  });
});
