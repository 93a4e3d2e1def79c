// "Use my own model" on two demo pages (examples/common/own-model.js), driven through the
// real file input (puppeteer's uploadFile) and a real drop event: the model replaces the
// airplane on every mesh that drew it, centred, scaled to the airplane's size and turned by
// the chosen nose direction — checked against the model's vertices as glTF-Transform reads
// them and places them with its own world matrices, and the closed-form turn of each nose
// choice written here. Bad files show the loader's message and the airplane stays;
// axe-core finds nothing on the control in English and Chinese, and the site's Content-Security-
// Policy is not violated. Each page is opened once.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync, writeFileSync, mkdtempSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { NodeIO } from '@gltf-transform/core';
import { useDemo } from './setup/demo.js';
import { shot } from './setup/pixels.js';

const FIXTURES = fileURLToPath(new URL('../fixtures/', import.meta.url));
const fixture = (name) => join(FIXTURES, name);
const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** Bad files written for this run (a truncated GLB, a .gltf without its buffer file). */
const TMP = mkdtempSync(join(tmpdir(), 'gyrogl-own-model-'));
const glb = readFileSync(fixture('gltf/rocket.glb'));
writeFileSync(join(TMP, 'truncated.glb'), glb.subarray(0, 200));
writeFileSync(join(TMP, 'scene.gltf'), readFileSync(fixture('gltf/scene.gltf')));

/** The closed-form turn of each nose choice: the chosen direction goes to +z. */
const TURN = {
  '+z': ([x, y, z]) => [x, y, z],
  '+x': ([x, y, z]) => [-z, y, x],
  '-y': ([x, y, z]) => [x, z, -y],
};

/** The rocket's vertices in its scene, by glTF-Transform's reading and world matrices. */
async function rocketVertices() {
  const doc = await new NodeIO().readBinary(new Uint8Array(glb));
  const out = [];
  for (const node of doc.getRoot().listNodes()) {
    const mesh = node.getMesh();
    if (!mesh) continue;
    const m = node.getWorldMatrix();
    for (const p of mesh.listPrimitives()) {
      const a = p.getAttribute('POSITION').getArray();
      for (let i = 0; i < a.length; i += 3) {
        const [x, y, z] = [a[i], a[i + 1], a[i + 2]];
        out.push([0, 1, 2].map((c) => m[c] * x + m[4 + c] * y + m[8 + c] * z + m[12 + c]));
      }
    }
  }
  return out;
}

/** Where the page should put them: centred on the box centre, scaled to `radius`, turned. */
function expectedPlacement(vertices, radius, nose) {
  const min = [0, 1, 2].map((c) => Math.min(...vertices.map((v) => v[c])));
  const max = [0, 1, 2].map((c) => Math.max(...vertices.map((v) => v[c])));
  const centre = min.map((v, c) => (v + max[c]) / 2);
  const own = Math.max(...vertices.map((v) => Math.hypot(v[0] - centre[0], v[1] - centre[1], v[2] - centre[2])));
  return vertices.map((v) => TURN[nose](v.map((x, c) => ((x - centre[c]) * radius) / own)));
}

/** Every point of `want` has one of `got` within `tol`, and the other way round. */
function expectSameSet(got, want, tol = 1e-4) {
  const near = (a, list) => list.some((b) => Math.abs(a[0] - b[0]) < tol && Math.abs(a[1] - b[1]) < tol && Math.abs(a[2] - b[2]) < tol);
  const uniq = (list) => [...new Map(list.map((p) => [p.map((x) => x.toFixed(3)).join(','), p])).values()];
  const g = uniq(got);
  const w = uniq(want);
  for (const p of w) expect(near(p, g), `expected vertex ${p} is missing`).toBe(true);
  for (const p of g) expect(near(p, w), `vertex ${p} is not the model's`).toBe(true);
}

/** What the page's meshes draw now: the demo mesh's geometry id and positions, and how many meshes share it. */
const drawn = (page) =>
  page.evaluate(() => {
    const { mesh, scene } = window.demo;
    let sharing = 0;
    scene.traverse((n) => {
      if (n.geometry && n.geometry === mesh.geometry) sharing++;
    });
    return { id: mesh.geometry.id, sharing, position: Array.from(mesh.geometry.attributes.position.data), hook: { ...window.demo.ownModel, error: String(window.demo.ownModel.error) } };
  });

/** Chooses `files` in the control's file input and waits until the page has used or refused them. */
async function upload(page, ...files) {
  await page.evaluate(() => (window.demo.ownModel.state = 'waiting'));
  const input = await page.$('.own-model input[type=file]');
  await input.uploadFile(...files);
  await page.waitForFunction(() => ['model', 'error'].includes(window.demo.ownModel.state));
  return drawn(page);
}

const points = (flat) => Array.from({ length: flat.length / 3 }, (_, i) => [flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]]);

/** axe-core's WCAG A/AA violations inside the control. */
async function axeOnControl(page) {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(`${AXE};true`);
  const result = await page.evaluate(() =>
    window.axe.run('.own-model', { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] }, resultTypes: ['violations'] }),
  );
  return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

describe('euler: Use my own model', () => {
  const h = useDemo('euler', { width: 900, height: 600, lang: 'en' });
  let airplane;
  let vertices;
  beforeAll(async () => {
    airplane = await drawn(h.page);
    vertices = await rocketVertices();
  });

  it('is offered in English and Chinese, with nothing for axe-core to find', async () => {
    const texts = () => h.page.$eval('.own-model', (n) => ({ title: n.querySelector('h2').textContent, pick: n.querySelector('.own-model-pick').textContent, nose: n.querySelector('select').value }));
    expect(await texts()).toEqual({ title: 'Use my own model', pick: 'Choose files…', nose: '+z' });
    expect(await axeOnControl(h.page)).toEqual([]);
    await h.page.click('button.lang');
    expect(await texts()).toEqual({ title: '使用我自己的模型', pick: '选择文件…', nose: '+z' });
    expect(await axeOnControl(h.page)).toEqual([]);
    await h.page.click('button.lang');
    expect(airplane.hook.state).toBe('airplane');
  });

  it('a truncated GLB shows the loader’s message, and the airplane stays', async () => {
    const r = await upload(h.page, join(TMP, 'truncated.glb'));
    expect(r.hook.state).toBe('error');
    expect(r.id).toBe(airplane.id);
    const status = await h.page.$eval('.own-model-status', (n) => ({ text: n.textContent, visible: n.offsetHeight > 0 }));
    expect(status.visible).toBe(true);
    expect(status.text).toMatch(/^The model could not be used; the airplane stays: truncated\.glb: length: the header gives \d+ bytes, but the file has 200 \(truncated\?\)$/);
  });

  it('a .gltf without its .bin names buffers[0] and the missing file', async () => {
    const r = await upload(h.page, join(TMP, 'scene.gltf'));
    expect(r.hook.state).toBe('error');
    expect(r.id).toBe(airplane.id);
    expect(r.hook.message).toMatch(/scene\.gltf: buffers\[0\]\.uri: "scene\.bin" could not be loaded: scene\.bin: HTTP 404 not among the chosen files \(scene\.gltf\)/);
  });

  it('the rocket (.glb) replaces the airplane: centred, the airplane’s size, nose along +z', async () => {
    const r = await upload(h.page, fixture('gltf/rocket.glb'));
    expect(r.hook).toMatchObject({ state: 'model', name: 'rocket.glb', nose: '+z' });
    expect(r.id).not.toBe(airplane.id);
    expectSameSet(points(r.position), expectedPlacement(vertices, r.hook.radius, '+z'));
    expect(await h.page.$eval('.own-model-status', (n) => n.textContent)).toBe(`Showing rocket.glb: ${r.position.length / 9} triangles.`);
    // Drawn: the rocket's blue body and red nose are on the screen.
    const png = await shot(h.page);
    let blue = 0;
    let red = 0;
    for (let i = 0; i < png.data.length; i += 4) {
      const [R, G, B] = [png.data[i], png.data[i + 1], png.data[i + 2]];
      if (B > 120 && B > 2 * R && B > 1.4 * G) blue++;
      if (R > 120 && R > 3 * G && R > 3 * B) red++;
    }
    expect(blue).toBeGreaterThan(2000);
    expect(red).toBeGreaterThan(500);
    // The sliders still turn it.
    await h.page.evaluate(() => window.demo.set({ alpha: 90 }));
    const turned = await h.page.evaluate(() => Array.from(window.demo.mesh.worldMatrix));
    expect(turned[8]).toBeCloseTo(1, 6); // the nose (+z) now points along +x
  });

  it('the nose choice turns it: +x and −y, by the closed forms', async () => {
    for (const nose of ['+x', '-y']) {
      await h.page.select('.own-model select', nose);
      const r = await drawn(h.page);
      expect(r.hook.nose).toBe(nose);
      expectSameSet(points(r.position), expectedPlacement(vertices, r.hook.radius, nose));
    }
    await h.page.select('.own-model select', '+z');
  });

  it('a bad file while a model is shown keeps that model, and says so', async () => {
    const shown = await drawn(h.page);
    const r = await upload(h.page, join(TMP, 'truncated.glb'));
    expect(r.hook.state).toBe('error');
    expect(r.id).toBe(shown.id);
    expect(r.hook.message).toMatch(/^The model could not be used; the model shown stays: truncated\.glb: length: /);
  });

  it('a .gltf with its .bin and image, then the lesson’s JSON, then back to the airplane', async () => {
    const scene = await upload(h.page, fixture('gltf/scene.gltf'), fixture('gltf/scene.bin'), fixture('gltf/checker.png'));
    expect(scene.hook).toMatchObject({ state: 'model', name: 'scene.gltf', triangles: 12 + 12 + 12 });
    const lesson = await upload(h.page, fixture('models/good-quad.json'));
    expect(lesson.hook).toMatchObject({ state: 'model', name: 'good-quad.json', triangles: 2 });
    await h.page.click('.own-model-reset');
    const back = await drawn(h.page);
    expect(back.id).toBe(airplane.id);
    expect(back.hook.state).toBe('airplane');
    expect(back.position).toEqual(airplane.position);
  });

  it('files dropped on the picture are used too', async () => {
    const r = await h.page.evaluate(async () => {
      const bytes = await (await fetch('/test/fixtures/gltf/rocket.glb')).arrayBuffer();
      const transfer = new DataTransfer();
      transfer.items.add(new File([bytes], 'dropped.glb'));
      window.demo.ownModel.state = 'waiting';
      document.querySelector('.stage').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
      return null;
    });
    expect(r).toBe(null);
    await h.page.waitForFunction(() => ['model', 'error'].includes(window.demo.ownModel.state));
    expect((await drawn(h.page)).hook).toMatchObject({ state: 'model', name: 'dropped.glb' });
    expect(h.problems).toEqual([]);
  });
});

// The built site's policy (test/browser/csp.test.js): the model's files and its embedded image
// must be read without fetching anything that the policy forbids.
const CSP = "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'";

describe('interpolation: every copy of the airplane becomes the model', () => {
  const h = useDemo('interpolation', { width: 900, height: 600, lang: 'zh', csp: CSP });

  it('the three airplanes share the new geometry; the status is in Chinese', async () => {
    const before = await drawn(h.page);
    expect(before.sharing).toBeGreaterThanOrEqual(3);
    const r = await upload(h.page, fixture('gltf/scene.glb'));
    expect(r.hook.state).toBe('model');
    expect(r.id).not.toBe(before.id);
    expect(r.sharing).toBe(before.sharing);
    expect(r.hook.message).toBe('正在显示 scene.glb：36 个三角形。');
    // Nothing still draws the airplane.
    const left = await h.page.evaluate((id) => {
      let n = 0;
      window.demo.scene.traverse((node) => {
        if (node.geometry?.id === id) n++;
      });
      return n;
    }, before.id);
    expect(left).toBe(0);
    expect(await axeOnControl(h.page)).toEqual([]);
    expect(await h.violations()).toEqual([]);
    expect(h.problems).toEqual([]);
  });
});
