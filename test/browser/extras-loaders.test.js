// loadModel and loadTexture in headless Chrome against the Vite server: good and bad
// fixtures give geometry or the documented errors (URL, field, index), textures decode
// like OGL's `texture.image = img` path, and gl.getError() stays NO_ERROR.
import { describe, it, expect } from 'vitest';
import { PNG } from 'pngjs';
import { readFileSync } from 'node:fs';
import pixelmatch from 'pixelmatch';
import { useExtrasPage, baseURL } from './setup/page.js';

const M = '/test/fixtures/models/';
const W = 64;
const H = 64;
const h = useExtrasPage('loaders', { width: 300, height: 200 });

const call = (name, ...args) => h.page.evaluate((n, a) => window.extras[n](...a), name, args);

// Requests these tests make on purpose to missing files: the browser logs them as console errors.
const expectedProblem = (p) => /404 \(Not Found\)/.test(p);

describe('loadModel in a browser', () => {
  it('a good model becomes a Geometry with typed arrays of the right sizes', async () => {
    const r = await call('model', M + 'good-quad.json');
    expect(r.error).toBeUndefined();
    const src = JSON.parse(
      readFileSync(new URL('../fixtures/models/good-quad.json', import.meta.url), 'utf8'),
    );
    expect(r.counts).toMatchObject({
      position: ['Float32Array', src.position.length, 3],
      normal: ['Float32Array', src.normal.length, 3],
      uv: ['Float32Array', src.uv.length, 2],
      index: ['Uint16Array', src.index.length, 1],
    });
    expect(r.errors).toEqual([]);
    const bom = await call('model', M + 'good-bom.json');
    expect(bom.counts.position).toEqual(['Float32Array', 9, 3]);
  });

  it.each([
    ['bad-nan-string.json', 'position', 7, 'position[7]: expected a finite number, got the string "NaN"'],
    [
      'bad-index-range.json',
      'index',
      5,
      'index[5]: 3 is out of range (expected less than 3, the vertex count)',
    ],
    ['bad-uv-count.json', 'uv', 6, 'uv: 4 vertices (8 numbers) but position has 3'],
    ['bad-truncated.json', null, null, 'invalid JSON at the end of the text'],
    ['bad-top-array.json', null, null, 'top level: expected a JSON object'],
    ['bad-html.json', null, null, 'expected JSON but got HTML'],
  ])('%s → ModelError naming the URL, field %s and index %s', async (file, field, index, text) => {
    const r = await call('model', M + file);
    expect(r.error.isModelError).toBe(true);
    expect(r.error.name).toBe('ModelError');
    expect(r.error.url).toBe(M + file);
    expect(r.error.field).toBe(field);
    expect(r.error.index).toBe(index);
    expect(r.error.message.startsWith(`${M}${file}: `)).toBe(true);
    expect(r.error.message).toContain(text);
    expect(r.errors).toEqual([]);
  });

  it('a missing file → HTTP 404 Not Found', async () => {
    const url = `${baseURL()}${M}no-such-model.json`;
    const r = await call('model', url);
    expect(r.error.isModelError).toBe(true);
    expect(r.error.message).toBe(`${url}: HTTP 404 Not Found`);
  });

  it('the size limit and an abort', async () => {
    const r = await call('model', M + 'good-quad.json', { maxBytes: 100 });
    expect(r.error.message).toMatch(/over the limit of 100 bytes \(option maxBytes\)$/);
    const a = await call('abortModel', M + 'good-quad.json');
    expect(a.name).toBe('AbortError');
  });
});

describe('loadTexture in a browser', () => {
  it('a good PNG draws like OGL: red top half, blue bottom half (flipY)', async () => {
    const url = M + 'good-red-over-blue.png';
    const r = await call('texture', url);
    expect(r.error).toBeUndefined();
    expect([r.width, r.height]).toEqual([8, 8]);
    expect(r.errors).toEqual([]);
    const o = await call('oglTexture', url);
    expect(o.errors).toEqual([]);
    const px = (x, y) => r.pixels.slice((y * W + x) * 4, (y * W + x) * 4 + 4);
    // readPixels rows start at the bottom: the image's top (red) is at the top of the quad.
    expect(px(32, H - 5)).toEqual([255, 0, 0, 255]);
    expect(px(32, 4)).toEqual([0, 0, 255, 255]);
    // The independent oracle: the PNG file as decoded by pngjs.
    const png = PNG.sync.read(
      readFileSync(new URL('../fixtures/models/good-red-over-blue.png', import.meta.url)),
    );
    expect(Array.from(png.data.slice(0, 4))).toEqual([255, 0, 0, 255]);
    expect(pixelmatch(new Uint8Array(r.pixels), new Uint8Array(o.pixels), null, W, H)).toBe(0);
  });

  it('a 404 → TextureError with the status', async () => {
    const url = M + 'no-such-texture.png';
    const r = await call('texture', url);
    expect(r.error.isTextureError).toBe(true);
    expect(r.error.message).toBe(`${url}: HTTP 404 Not Found`);
    expect(r.error.url).toBe(url);
    expect(r.errors).toEqual([]);
  });

  it.each([
    ['corrupt.png', 'image/png'],
    ['not-an-image.txt', 'text/plain'],
    ['good-quad.json', 'application/json'],
  ])('%s → "could not decode the image"', async (file, type) => {
    const url = M + file;
    const r = await call('texture', url);
    expect(r.error.isTextureError).toBe(true);
    expect(r.error.reason).toBe('decode');
    expect(r.error.message.startsWith(`${url}: could not decode the image (expected PNG/JPEG/WebP/GIF`)).toBe(
      true,
    );
    expect(r.error.message).toContain(type);
    expect(r.errors).toEqual([]);
  });

  it('an image larger than MAX_TEXTURE_SIZE → an error naming the size and the limit', async () => {
    const { url, limit } = await call('oversizedURL');
    const r = await call('texture', url);
    expect(r.error.isTextureError).toBe(true);
    expect(r.error.reason).toBe('size');
    expect(r.error.message).toBe(
      `${url}: the image is ${limit + 1}×1 pixels, larger than this GPU's MAX_TEXTURE_SIZE of ${limit}`,
    );
    expect(r.errors).toEqual([]);
  });

  it('while the context is lost → an error that says so (not "MAX_TEXTURE_SIZE of null")', async () => {
    const url = M + 'good-red-over-blue.png';
    // A string, so that the test runner does not rewrite the page's dynamic imports.
    const r = await h.page.evaluate(`(async () => {
      const { Renderer } = await import('/src/core/Renderer.js');
      const { loadTexture } = await import('/src/extras/loaders.js');
      const renderer = new Renderer({ width: 4, height: 4 });
      const ext = renderer.gl.getExtension('WEBGL_lose_context');
      ext.loseContext();
      try {
        await loadTexture(renderer.gl, ${JSON.stringify(url)});
        return { resolved: true };
      } catch (err) {
        return { name: err.name, message: err.message, reason: err.reason, url: err.url };
      } finally {
        ext.restoreContext();
      }
    })()`);
    expect(r).toEqual({
      name: 'TextureError',
      message: `${url}: the WebGL context is lost, so no texture can be made (load it again after 'webglcontextrestored')`,
      reason: 'context',
      url,
    });
  });

  it('no unexpected page errors', () => {
    expect(h.problems.filter((p) => !expectedProblem(p))).toEqual([]);
  });
});
