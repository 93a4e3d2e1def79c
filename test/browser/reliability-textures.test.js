// Bad textures, end to end in the browser. Four faults — a 404, a corrupt PNG, a file that is
// not an image, and an image wider than this GPU's MAX_TEXTURE_SIZE (generated here) — are
// served through puppeteer's request interception:
// 1. loadTexture rejects with a TextureError whose reason and message name the fault and URL;
// 2. the euler demo, with the airplane's texture replaced by each fault, still starts, draws
//    the airplane with the magenta/white checker, and says why in a non-blocking note (the
//    sliders keep working and nothing is logged as an error).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { openPage, baseURL } from './setup/page.js';
import { shot } from './setup/pixels.js';

const fixture = (name) => readFileSync(fileURLToPath(new URL(`../fixtures/models/${name}`, import.meta.url)));
const EULER = '/examples/euler/index.html';

/** Opens `path` with `route(url)` answering some requests (null lets a request through). */
const open = (path, route = null, { width = 1100, height = 700 } = {}) => openPage(path, { width, height, intercept: route });

/** A w×h opaque PNG (a gradient, so that it is a real image). */
function png(w, h) {
  const img = new PNG({ width: w, height: h });
  for (let i = 0; i < w * h; i++) img.data.set([i % 256, 128, 200, 255], i * 4);
  return PNG.sync.write(img);
}

let limit = 0;
let faults = [];

beforeAll(async () => {
  const { page, close } = await open(EULER);
  await page.waitForFunction(() => window.demo && window.demo.ready);
  expect(await page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
  limit = await page.evaluate(() => {
    const gl = window.demo.renderer.gl;
    return gl.getParameter(gl.MAX_TEXTURE_SIZE);
  });
  await close();
  expect(limit).toBeGreaterThanOrEqual(2048);
  faults = [
    {
      name: '404',
      reason: 'http',
      answer: { status: 404, contentType: 'text/plain', body: 'not here' },
      message: (url) => `${url}: HTTP 404`,
      words: /the server did not send it/,
    },
    {
      name: 'corrupt PNG',
      reason: 'decode',
      answer: { status: 200, contentType: 'image/png', body: fixture('corrupt.png') },
      message: (url) => `${url}: could not decode the image (expected PNG/JPEG/WebP/GIF; got`,
      words: /not an image this browser can decode/,
    },
    {
      name: 'not an image',
      reason: 'decode',
      answer: { status: 200, contentType: 'image/png', body: fixture('not-an-image.txt') },
      message: (url) => `${url}: could not decode the image`,
      words: /not an image this browser can decode/,
    },
    {
      name: 'an HTML error page with status 200',
      reason: 'decode',
      answer: { status: 200, contentType: 'text/html', body: '<!doctype html><h1>Service Unavailable</h1>' },
      message: (url) =>
        `${url}: could not decode the image (expected PNG/JPEG/WebP/GIF; got 43 bytes of text/html`,
      words: /not an image this browser can decode/,
    },
    {
      name: 'over MAX_TEXTURE_SIZE',
      reason: 'size',
      answer: { status: 200, contentType: 'image/png', body: png(limit + 1, 1) },
      message: (url) =>
        `${url}: the image is ${limit + 1}×1 pixels, larger than this GPU's MAX_TEXTURE_SIZE of ${limit}`,
      words: /larger than this GPU can hold/,
    },
  ];
});

describe('loadTexture gives a clear TextureError', () => {
  let page;
  let close;
  let problems;
  beforeAll(async () => {
    ({ page, close, problems } = await open(EULER, (url) => {
      const m = /\/__bad__\/(\d+)\.png$/.exec(url);
      return m ? faults[Number(m[1])].answer : null;
    }));
    await page.waitForFunction(() => window.demo && window.demo.ready);
    // The library as the page has it (same module instances), for calls from the test.
    await page.addScriptTag({ type: 'module', content: "import * as g from '/src/index.js'; window.gyrogl = g;" });
    await page.waitForFunction(() => window.gyrogl);
  });
  afterAll(() => close());

  it('for each fault: reason, message with the URL, no GL error, and the next load still works', async () => {
    for (let i = 0; i < faults.length; i++) {
      const url = `${baseURL()}/__bad__/${i}.png`;
      const r = await page.evaluate(async (u) => {
        const { loadTexture, TextureError } = window.gyrogl;
        const gl = window.demo.renderer.gl;
        try {
          await loadTexture(gl, u);
          return { loaded: true };
        } catch (err) {
          return {
            isTextureError: err instanceof TextureError,
            name: err.name,
            reason: err.reason,
            url: err.url,
            message: err.message,
            glError: gl.getError(),
          };
        }
      }, url);
      const f = faults[i];
      expect(r, f.name).toMatchObject({
        isTextureError: true,
        name: 'TextureError',
        reason: f.reason,
        url,
        glError: 0,
      });
      expect(r.message.startsWith(f.message(url)), `${f.name}: ${r.message}`).toBe(true);
    }
    // The loader is not left in a bad state: the real texture loads afterwards.
    const ok = await page.evaluate(async () => {
      const { loadTexture } = window.gyrogl;
      const t = await loadTexture(window.demo.renderer.gl, '/assets/airplane.png');
      return [t.image.naturalWidth, t.image.naturalHeight];
    });
    expect(ok).toEqual([1024, 1024]);
    expect(problems).toEqual([]);
  });
});

/** Share of canvas pixels that are the checker's magenta (shaded): r and b well above g. */
function magentaShare(img) {
  let n = 0;
  const d = img.data;
  for (let i = 0; i < d.length; i += 4) if (d[i] > d[i + 1] + 60 && d[i + 2] > d[i + 1] + 40) n++;
  return n / (img.width * img.height);
}

describe('the euler demo with a broken airplane texture', () => {
  it('normally has no magenta at all (the control)', async () => {
    const { page, problems, close } = await open(EULER);
    await page.waitForFunction(() => window.demo && window.demo.ready);
    expect(await page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
    expect(magentaShare(await shot(page))).toBe(0);
    expect(await page.evaluate(() => window.demo.notices.length)).toBe(0);
    expect(await page.$$('.notices .notice')).toHaveLength(0);
    expect(problems).toEqual([]);
    await close();
  });

  it('shows the checker and says why, for every fault', async () => {
    for (const f of faults) {
      const { page, problems, close } = await open(EULER, (url) =>
        url.endsWith('/assets/airplane.png') ? f.answer : null,
      );
      await page.waitForFunction(() => window.demo && window.demo.ready);
      expect(await page.evaluate(() => window.demo.ready), f.name).toEqual({ ok: true });
      // The note: in the test hook and on the page, in words, naming the file.
      const notes = await page.evaluate(() =>
        window.demo.notices.map((n) => ({ ...n.text, shown: n.shown })),
      );
      expect(notes, f.name).toHaveLength(1);
      expect(notes[0].shown).toBe(true);
      expect(notes[0].en).toMatch(/^The airplane’s texture is replaced by a checker pattern: /);
      expect(notes[0].en).toMatch(f.words);
      expect(notes[0].en).toContain('/assets/airplane.png');
      expect(notes[0].zh).toMatch(/棋盘格/);
      const onPage = await page.$eval('.notices .notice', (n) => ({
        text: n.textContent,
        visible: n.getBoundingClientRect().height > 0,
        role: n.parentElement.getAttribute('role'),
      }));
      expect(onPage.text).toContain(notes[0].en);
      expect(onPage.visible).toBe(true);
      expect(onPage.role).toBe('status');
      // Non-blocking: no error overlay, and the airplane is drawn with the checker.
      expect(await page.$eval('.message', (n) => n.hidden)).toBe(true);
      const before = magentaShare(await shot(page));
      expect(before, f.name).toBeGreaterThan(0.01);
      expect(await page.evaluate(() => window.demo.mesh.textureError?.reason)).toBe(f.reason);
      // The sliders still work: α moves the airplane.
      await page.evaluate(() => window.demo.set({ alpha: 60, beta: 20 }));
      const after = await shot(page);
      expect(magentaShare(after)).toBeGreaterThan(0.01);
      expect(await page.evaluate(() => window.demo.mesh.rotation.y)).toBeCloseTo((60 * Math.PI) / 180, 12);
      expect(await page.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
      expect(problems, f.name).toEqual([]);
      await close();
    }
  });

  it('the note can be dismissed and follows the language toggle', async () => {
    const { page, problems, close } = await open(EULER, (url) =>
      url.endsWith('/assets/airplane.png') ? faults[0].answer : null,
    );
    await page.waitForFunction(() => window.demo && window.demo.ready);
    await page.evaluate(() => window.demo.ready);
    await page.click('button.lang');
    const zh = await page.$eval('.notices .notice', (n) => n.textContent);
    expect(zh).toMatch(/飞机的贴图已用棋盘格代替：服务器没有返回该文件/);
    await page.click('button.lang');
    expect(await page.$eval('.notices .notice', (n) => n.textContent)).toMatch(/^The airplane’s texture/);
    await page.click('.notices .notice button');
    expect(await page.$$('.notices .notice')).toHaveLength(0);
    expect(await page.evaluate(() => window.demo.notices[0].shown)).toBe(false);
    expect(problems).toEqual([]);
    await close();
  });
});
