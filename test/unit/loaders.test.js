// parseModel and loadModel in Node: every documented error, the good case, abort and the
// size limit (with a streamed body that must not be read to the end). Geometry and Texture
// are replaced by stubs so no WebGL is needed; fetch is injected and returns real Responses.
import { describe, it, expect, vi, beforeEach, afterEach } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

vi.mock('../../src/core/Geometry.js', () => ({
  Geometry: class StubGeometry {
    static built = 0;
    constructor(gl, attributes) {
      StubGeometry.built++;
      this.gl = gl;
      this.attributes = attributes;
    }
  },
}));
vi.mock('../../src/core/Texture.js', () => ({
  Texture: class StubTexture {
    constructor(gl, options) {
      this.gl = gl;
      this.options = options;
    }
  },
}));

const { parseModel, loadModel, loadTexture, ModelError, TextureError, DEFAULT_MAX_MODEL_BYTES } =
  await import('../../src/extras/loaders.js');

const fixture = (name) => readFileSync(fileURLToPath(new URL(`../fixtures/models/${name}`, import.meta.url)));
const gl = { isStubGL: true };
const URL_ = 'https://example.test/models/x.json';

/** Catches the error thrown by fn (sync) and fails if nothing is thrown. */
function thrown(fn) {
  try {
    fn();
  } catch (err) {
    return err;
  }
  throw new Error('expected a throw');
}

/** Asserts parseModel(data) throws a ModelError with the given field/index and message parts. */
function expectModelError(data, { field = null, index = null, parts = [] }) {
  const err = thrown(() => parseModel(data, { url: URL_ }));
  expect(err).toBeInstanceOf(ModelError);
  expect(err).toBeInstanceOf(Error);
  expect(err.name).toBe('ModelError');
  expect(err.url).toBe(URL_);
  expect(err.field).toBe(field);
  expect(err.index).toBe(index);
  expect(typeof err.expected).toBe('string');
  expect(err.message.startsWith(`${URL_}: `)).toBe(true);
  if (field) expect(err.message).toContain(index === null ? `${field}:` : `${field}[${index}]`);
  for (const p of parts) expect(err.message).toContain(p);
  return err;
}

const tri = { position: [0, 0, 0, 1, 0, 0, 0, 1, 0] };

describe('parseModel: good input', () => {
  it('returns typed arrays of the right sizes for the lesson format', () => {
    const text = fixture('good-quad.json').toString('utf8');
    const src = JSON.parse(text);
    const a = parseModel(text, { url: URL_ });
    expect(Object.keys(a).sort()).toEqual(['index', 'normal', 'position', 'uv']);
    expect(a.position.size).toBe(3);
    expect(a.normal.size).toBe(3);
    expect(a.uv.size).toBe(2);
    expect(a.index.size).toBe(1);
    expect(a.position.data).toBeInstanceOf(Float32Array);
    expect(a.normal.data).toBeInstanceOf(Float32Array);
    expect(a.uv.data).toBeInstanceOf(Float32Array);
    expect(a.index.data).toBeInstanceOf(Uint16Array);
    expect(Array.from(a.position.data)).toEqual(src.position);
    expect(Array.from(a.normal.data)).toEqual(src.normal);
    expect(Array.from(a.uv.data)).toEqual(src.uv);
    expect(Array.from(a.index.data)).toEqual(src.index);
  });

  it('accepts an already parsed object and leaves it untouched', () => {
    const src = { position: [0.1, 0.2, 0.3, 4, 5, 6], uv: [0, 1, 1, 0], extra: 'ignored' };
    const copy = structuredClone(src);
    const a = parseModel(src, { url: URL_ });
    expect(src).toEqual(copy);
    expect(Object.keys(a).sort()).toEqual(['position', 'uv']);
    expect(Array.from(a.position.data)).toEqual(src.position.map(Math.fround));
  });

  it('optional attributes are optional', () => {
    const a = parseModel(JSON.stringify(tri));
    expect(Object.keys(a)).toEqual(['position']);
    expect(a.position.data.length).toBe(9);
  });

  it('accepts and ignores a byte-order mark', () => {
    const text = new TextDecoder('utf-8', { ignoreBOM: true }).decode(fixture('good-bom.json'));
    expect(text.charCodeAt(0)).toBe(0xfeff);
    const a = parseModel(text, { url: URL_ });
    expect(Array.from(a.position.data)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  });

  it('uses Uint16Array while every index fits, Uint32Array beyond 65535', () => {
    for (const [vertices, expected] of [
      [65536, Uint16Array],
      [65537, Uint32Array],
      [70000, Uint32Array],
    ]) {
      const position = new Array(vertices * 3).fill(0);
      const index = [0, vertices - 1, 1];
      const a = parseModel({ position, index }, { url: URL_ });
      expect(a.index.data).toBeInstanceOf(expected);
      expect(Array.from(a.index.data)).toEqual(index);
    }
    // Many vertices but small indices still fit 16 bits.
    const a = parseModel({ position: new Array(70000 * 3).fill(1), index: [0, 1, 2] });
    expect(a.index.data).toBeInstanceOf(Uint16Array);
  });

  it('values at the float32 limits are accepted', () => {
    const a = parseModel({ position: [3.4028234663852886e38, -3.4028234663852886e38, 1e-45, -0, 5e-324, 0] });
    expect(a.position.data[0]).toBe(3.4028234663852886e38);
    expect(a.position.data[1]).toBe(-3.4028234663852886e38);
    expect(Object.is(a.position.data[3], -0)).toBe(true);
  });
});

describe('parseModel: every error names url, field and index', () => {
  it('HTML instead of JSON', () => {
    expectModelError(fixture('bad-html.json').toString(), {
      parts: ['expected JSON but got HTML', '<!DOCTYPE html>'],
    });
    expectModelError('  \n<html><body>oops</body></html>', { parts: ['HTML'] });
  });

  it('JSON syntax errors, with line and column', () => {
    const trunc = fixture('bad-truncated.json').toString();
    const e1 = expectModelError(trunc, { parts: ['invalid JSON', 'end of the text', 'truncated'] });
    expect(e1.cause).toBeInstanceOf(SyntaxError);
    // Trailing comma on line 3: the parser reports a position, which we turn into line/column.
    const text = '{\n  "position": [0, 0, 0],\n  }';
    const e2 = expectModelError(text, { parts: ['invalid JSON at line 3, column 3'] });
    expect(e2.message).toContain(`(offset ${text.lastIndexOf('}')})`);
    // JSON has no NaN or Infinity literals.
    expectModelError('{"position": [NaN, 0, 0]}', { parts: ['invalid JSON at line 1, column 15'] });
    expectModelError('{"position": [Infinity, 0, 0]}', { parts: ['invalid JSON'] });
    expectModelError('{"position": [-Infinity, 0, 0]}', { parts: ['invalid JSON'] });
    expectModelError("{'position': [0, 0, 0]}", { parts: ['invalid JSON at line 1, column 2'] });
  });

  it('any truncated prefix of a valid model is reported at the end of the text', () => {
    const text = JSON.stringify({ position: [0, -1.5e-3, 2, true, null, 'a\\u00e9\\n'], uv: { a: [false] } });
    for (let k = 1; k < text.length; k++) {
      const err = expectModelError(text.slice(0, k), {});
      expect(err.message, text.slice(0, k)).toContain('at the end of the text');
    }
  });

  it('locates syntax errors that engines report without a position', () => {
    const cases = [
      ['{"position": [1, 2, 3] "uv": []}', 23],
      ['{"position": [1, 2,, 3]}', 19],
      ['{"position": [01, 2, 3]}', 15],
      ['{"position": [1., 2, 3]}', 16],
      ['{"position": [1e, 2, 3]}', 16],
      ['{"position": [+1, 2, 3]}', 14],
      ['{"position": [.5, 2, 3]}', 14],
      ['{"position": [1, 2, 3]}}', 23],
      ['{"position": "a\\x"}', 16],
      ['{"position": "\\u12G4"}', 18],
      ['{"position": [1, 2, 3], }', 24],
      ['{"position" [1, 2, 3]}', 12],
      ['{"position": [tru, 2, 3]}', 14],
      ['{"position": [1, 2, 3]} x', 24],
    ];
    for (const [text, offset] of cases) {
      expect(() => JSON.parse(text)).toThrow(SyntaxError);
      // Where V8 gives a position, it must agree with the expected one (an independent oracle).
      const v8 = /at position (\d+)/.exec(thrown(() => JSON.parse(text)).message);
      if (v8) expect(Number(v8[1]), text).toBe(offset);
      const err = expectModelError(text, { parts: ['invalid JSON at line 1'] });
      expect(err.message, text).toContain(`column ${offset + 1} (offset ${offset})`);
    }
    // Line counting over several lines.
    const multi = '{\n  "position": [\n    1, 2, 3,\n    4, x, 6\n  ]\n}';
    expectModelError(multi, { parts: ['invalid JSON at line 4, column 8'] });
  });

  it('an empty file', () => {
    expectModelError('', { parts: ['empty'] });
    expectModelError('  \n ', { parts: ['empty'] });
  });

  it('a top level that is not an object', () => {
    expectModelError(fixture('bad-top-array.json').toString(), { parts: ['top level', 'got an array'] });
    expectModelError('null', { parts: ['top level', 'got null'] });
    expectModelError('42', { parts: ['top level', 'got 42'] });
    expectModelError('"position"', { parts: ['top level', 'the string "position"'] });
    expectModelError(null, { parts: ['top level'] });
  });

  it('deep nesting gives a clear error, not a crash', () => {
    const deep = '['.repeat(100000) + ']'.repeat(100000);
    expectModelError(deep, { parts: ['top level', 'got an array'] });
    const deepField = `{"position": ${'['.repeat(50000)}0${']'.repeat(50000)}}`;
    expectModelError(deepField, {
      field: 'position',
      index: 0,
      parts: ['expected a finite number, got an array'],
    });
  });

  it('a missing position', () => {
    expectModelError('{}', { field: 'position', parts: ['missing'] });
    expectModelError({ normal: [0, 0, 1], uv: [0, 0] }, { field: 'position', parts: ['missing'] });
  });

  it('a field that is not an array', () => {
    expectModelError({ position: null }, { field: 'position', parts: ['got null'] });
    expectModelError({ position: '0,0,0' }, { field: 'position', parts: ['got the string "0,0,0"'] });
    expectModelError({ position: { 0: 1, length: 3 } }, { field: 'position', parts: ['got an object'] });
    expectModelError({ position: 7 }, { field: 'position', parts: ['got 7'] });
    expectModelError({ ...tri, normal: true }, { field: 'normal', parts: ['got a boolean'] });
    expectModelError({ ...tri, uv: null }, { field: 'uv', parts: ['got null'] });
    expectModelError({ ...tri, index: 'abc' }, { field: 'index', parts: ['got the string "abc"'] });
  });

  it('an element that is not a finite number, with the first bad index', () => {
    expectModelError(fixture('bad-nan-string.json').toString(), {
      field: 'position',
      index: 7,
      parts: ['expected a finite number, got the string "NaN"'],
    });
    const cases = [
      ['"Infinity"', 'the string "Infinity"'],
      ['"-Infinity"', 'the string "-Infinity"'],
      ['"nan"', 'the string "nan"'],
      ['"1.5"', 'the string "1.5"'],
      ['null', 'got null'],
      ['true', 'a boolean'],
      ['{}', 'an object'],
      ['[1]', 'an array'],
      ['1e999', 'Infinity (a number too large for float64'],
      ['-1e999', '-Infinity'],
      ['1e39', 'beyond the float32 range'],
    ];
    for (const [spelled, part] of cases) {
      // The bad value sits at index 4; a second bad one later must not be the one reported.
      const text = `{"position": [0, 1, 2, 3, ${spelled}, 5, "later", 7, 8]}`;
      expectModelError(text, { field: 'position', index: 4, parts: [part] });
    }
    expectModelError(
      { ...tri, normal: [0, 0, 1, 0, 0, 1, 0, 0, NaN] },
      { field: 'normal', index: 8, parts: ['NaN'] },
    );
    expectModelError(
      { ...tri, uv: [0, 0, 1, 0, Infinity, 1] },
      { field: 'uv', index: 4, parts: ['got Infinity'] },
    );
  });

  it('a length that is not a multiple of the item size', () => {
    expectModelError(
      { position: [0, 0, 0, 1] },
      { field: 'position', index: 3, parts: ['length 4', 'multiple of 3'] },
    );
    expectModelError(
      { ...tri, normal: [0, 0, 1, 0, 0, 1, 0, 1] },
      { field: 'normal', index: 6, parts: ['length 8'] },
    );
    expectModelError(
      { ...tri, uv: [0, 0, 1, 0, 1] },
      { field: 'uv', index: 4, parts: ['length 5', 'multiple of 2'] },
    );
  });

  it('vertex counts that disagree', () => {
    expectModelError(fixture('bad-uv-count.json').toString(), {
      field: 'uv',
      index: 6,
      parts: ['4 vertices', 'position has 3'],
    });
    expectModelError(
      { ...tri, normal: [0, 0, 1, 0, 0, 1] },
      { field: 'normal', index: 6, parts: ['2 vertices'] },
    );
  });

  it('empty arrays', () => {
    expectModelError({ position: [] }, { field: 'position', parts: ['empty'] });
    expectModelError({ ...tri, uv: [] }, { field: 'uv', parts: ['empty'] });
    expectModelError({ ...tri, index: [] }, { field: 'index', parts: ['empty'] });
  });

  it('an index that is not a non-negative integer, or is out of range', () => {
    expectModelError(
      { ...tri, index: [0, 1, -1] },
      { field: 'index', index: 2, parts: ['non-negative integer, got -1'] },
    );
    expectModelError({ ...tri, index: [0, 1.5, 2] }, { field: 'index', index: 1, parts: ['got 1.5'] });
    expectModelError({ ...tri, index: ['0', 1, 2] }, { field: 'index', index: 0, parts: ['the string "0"'] });
    expectModelError({ ...tri, index: [0, null, 2] }, { field: 'index', index: 1, parts: ['got null'] });
    expectModelError({ ...tri, index: [0, 1, NaN] }, { field: 'index', index: 2, parts: ['NaN'] });
    expectModelError(fixture('bad-index-range.json').toString(), {
      field: 'index',
      index: 5,
      parts: ['3 is out of range', 'less than 3'],
    });
    expectModelError(
      { ...tri, index: [0, 1, 2, 1e9] },
      { field: 'index', index: 3, parts: ['out of range'] },
    );
  });

  it('the default url is used when none is given', () => {
    const err = thrown(() => parseModel('{}'));
    expect(err.message.startsWith('model: position')).toBe(true);
  });
});

// ---------------------------------------------------------------------------------------------
// loadModel with an injected fetch.

/** A fetch stub that serves `body` (string/bytes/stream) with the given status and headers. */
function serve(body, { status = 200, statusText = 'OK', headers = {} } = {}) {
  const calls = [];
  const fn = vi.fn(async (url, init) => {
    calls.push({ url, init });
    return new Response(body, { status, statusText, headers });
  });
  fn.calls = calls;
  return fn;
}

/** A body stream producing `chunkSize`-byte chunks forever; counts pulls and cancels. */
function endlessStream(chunkSize = 1 << 20) {
  const stats = { pulls: 0, cancelled: false, bytes: 0 };
  const chunk = new Uint8Array(chunkSize).fill(0x20);
  const stream = new ReadableStream(
    {
      pull(controller) {
        stats.pulls++;
        stats.bytes += chunkSize;
        controller.enqueue(chunk.slice());
      },
      cancel() {
        stats.cancelled = true;
      },
    },
    { highWaterMark: 0 },
  );
  return { stream, stats };
}

/** Awaits a promise that must reject; returns the reason. */
async function rejection(promise) {
  try {
    await promise;
  } catch (err) {
    return err;
  }
  throw new Error('expected a rejection');
}

describe('loadModel', () => {
  beforeEach(() => vi.clearAllMocks());

  it('fetches, validates and builds a Geometry', async () => {
    const fetch = serve(fixture('good-quad.json'), { headers: { 'content-type': 'application/json' } });
    const geometry = await loadModel(gl, URL_, { fetch });
    expect(fetch).toHaveBeenCalledTimes(1);
    expect(fetch.calls[0].url).toBe(URL_);
    expect(geometry.gl).toBe(gl);
    const src = JSON.parse(fixture('good-quad.json').toString());
    expect(Array.from(geometry.attributes.position.data)).toEqual(src.position);
    expect(Array.from(geometry.attributes.index.data)).toEqual(src.index);
    expect(geometry.attributes.index.data).toBeInstanceOf(Uint16Array);
  });

  it('accepts a URL object and a UTF-8 BOM in the bytes', async () => {
    const geometry = await loadModel(gl, new URL(URL_), { fetch: serve(fixture('good-bom.json')) });
    expect(geometry.attributes.position.data.length).toBe(9);
  });

  it('HTTP errors name the URL and the status', async () => {
    const e404 = await rejection(
      loadModel(gl, URL_, { fetch: serve('nope', { status: 404, statusText: 'Not Found' }) }),
    );
    expect(e404).toBeInstanceOf(ModelError);
    expect(e404.message).toBe(`${URL_}: HTTP 404 Not Found`);
    expect(e404.url).toBe(URL_);
    const e500 = await rejection(
      loadModel(gl, URL_, { fetch: serve('', { status: 500, statusText: 'Internal Server Error' }) }),
    );
    expect(e500.message).toBe(`${URL_}: HTTP 500 Internal Server Error`);
    const eBare = await rejection(
      loadModel(gl, URL_, { fetch: serve(null, { status: 403, statusText: '' }) }),
    );
    expect(eBare.message).toBe(`${URL_}: HTTP 403`);
  });

  it('a network failure names the URL and keeps the cause', async () => {
    const cause = new TypeError('fetch failed');
    const err = await rejection(loadModel(gl, URL_, { fetch: async () => Promise.reject(cause) }));
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toBe(`${URL_}: network error: fetch failed`);
    expect(err.cause).toBe(cause);
  });

  it('an HTML page served with status 200', async () => {
    const err = await rejection(
      loadModel(gl, URL_, {
        fetch: serve(fixture('bad-html.json'), { headers: { 'content-type': 'text/html' } }),
      }),
    );
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toMatch(/^https:\/\/example\.test\/models\/x\.json: expected JSON but got HTML/);
  });

  it('data errors from the body carry url, field and index', async () => {
    const err = await rejection(loadModel(gl, URL_, { fetch: serve(fixture('bad-nan-string.json')) }));
    expect(err).toBeInstanceOf(ModelError);
    expect([err.url, err.field, err.index]).toEqual([URL_, 'position', 7]);
    expect(err.message).toBe(`${URL_}: position[7]: expected a finite number, got the string "NaN"`);
  });

  it('an empty body and invalid UTF-8', async () => {
    expect((await rejection(loadModel(gl, URL_, { fetch: serve('') }))).message).toContain('empty');
    expect((await rejection(loadModel(gl, URL_, { fetch: serve(null) }))).message).toContain('empty');
    const bytes = new Uint8Array([0x7b, 0x22, 0xff, 0xfe, 0x22, 0x3a, 0x31, 0x7d]);
    const err = await rejection(loadModel(gl, URL_, { fetch: serve(bytes) }));
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toBe(`${URL_}: the file is not valid UTF-8 text (expected JSON)`);
  });

  it('has a 64 MiB default size limit', () => {
    expect(DEFAULT_MAX_MODEL_BYTES).toBe(64 * 1024 * 1024);
  });

  it('rejects from Content-Length without reading the body', async () => {
    const { stream, stats } = endlessStream();
    const fetch = serve(stream, { headers: { 'content-length': String(100 * 1024 * 1024) } });
    const err = await rejection(loadModel(gl, URL_, { fetch }));
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toBe(
      `${URL_}: the file is declared (Content-Length) as 104857600 bytes, over the limit of 67108864 bytes (option maxBytes)`,
    );
    expect(stats.pulls).toBeLessThanOrEqual(1);
    expect(stats.cancelled).toBe(true);
  });

  it('aborts a streamed body early once it exceeds maxBytes', async () => {
    const { stream, stats } = endlessStream(1 << 20);
    const err = await rejection(loadModel(gl, URL_, { fetch: serve(stream), maxBytes: 4 << 20 }));
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toBe(
      `${URL_}: the file is at least 5242880 bytes, over the limit of 4194304 bytes (option maxBytes)`,
    );
    // 5 chunks read, perhaps one more buffered; never the (endless) rest.
    expect(stats.pulls).toBeLessThanOrEqual(6);
    expect(stats.cancelled).toBe(true);
  });

  it('a body exactly at the limit is accepted, one byte more is not', async () => {
    const text = JSON.stringify(tri);
    const n = new TextEncoder().encode(text).length;
    await expect(loadModel(gl, URL_, { fetch: serve(text), maxBytes: n })).resolves.toBeTruthy();
    const err = await rejection(loadModel(gl, URL_, { fetch: serve(text), maxBytes: n - 1 }));
    expect(err.message).toContain(`over the limit of ${n - 1} bytes`);
  });

  it('an already aborted signal rejects with the AbortError and never fetches', async () => {
    const controller = new AbortController();
    controller.abort();
    const fetch = serve(JSON.stringify(tri));
    const err = await rejection(loadModel(gl, URL_, { fetch, signal: controller.signal }));
    expect(err.name).toBe('AbortError');
    expect(err).toBe(controller.signal.reason);
    expect(fetch).not.toHaveBeenCalled();
  });

  it('passes the signal to fetch', async () => {
    const controller = new AbortController();
    const fetch = serve(JSON.stringify(tri));
    await loadModel(gl, URL_, { fetch, signal: controller.signal });
    expect(fetch.calls[0].init.signal).toBe(controller.signal);
  });

  it('aborting while fetch is pending rejects with the AbortError', async () => {
    const controller = new AbortController();
    // A fetch that honours the signal like the real one.
    const fetch = (url, { signal }) =>
      new Promise((_, reject) => signal.addEventListener('abort', () => reject(signal.reason)));
    const p = loadModel(gl, URL_, { fetch, signal: controller.signal });
    controller.abort();
    const err = await rejection(p);
    expect(err.name).toBe('AbortError');
  });

  it('aborting while the body streams stops reading and rejects with the reason', async () => {
    const controller = new AbortController();
    let pulls = 0;
    let cancelled = false;
    const stream = new ReadableStream(
      {
        pull(c) {
          pulls++;
          if (pulls === 1) {
            c.enqueue(new TextEncoder().encode('{"position": [0, 0, 0,'));
            setTimeout(() => controller.abort(new DOMException('user left', 'AbortError')), 5);
          }
          // Later pulls never deliver: only the abort can end the read.
          return new Promise(() => {});
        },
        cancel() {
          cancelled = true;
        },
      },
      { highWaterMark: 0 },
    );
    const err = await rejection(loadModel(gl, URL_, { fetch: serve(stream), signal: controller.signal }));
    expect(err.name).toBe('AbortError');
    expect(err.message).toBe('user left');
    expect(cancelled).toBe(true);
  });

  it('a Geometry is not built when the model is bad', async () => {
    const { Geometry } = await import('../../src/core/Geometry.js');
    const before = Geometry.built;
    await rejection(loadModel(gl, URL_, { fetch: serve(fixture('bad-index-range.json')) }));
    expect(Geometry.built).toBe(before);
    await loadModel(gl, URL_, { fetch: serve(fixture('good-triangle.json')) });
    expect(Geometry.built).toBe(before + 1);
  });
});

describe('loadTexture (Node parts)', () => {
  it('HTTP errors are TextureErrors naming the URL', async () => {
    const url = 'https://example.test/t.png';
    const err = await rejection(
      loadTexture(gl, url, { fetch: serve('x', { status: 404, statusText: 'Not Found' }) }),
    );
    expect(err).toBeInstanceOf(TextureError);
    expect(err.message).toBe(`${url}: HTTP 404 Not Found`);
    expect(err.url).toBe(url);
    expect(err.reason).toBe('http');
  });

  it('an aborted signal rejects with the AbortError', async () => {
    const c = new AbortController();
    c.abort();
    const err = await rejection(loadTexture(gl, 'a.png', { fetch: serve('x'), signal: c.signal }));
    expect(err.name).toBe('AbortError');
  });
});

// Without a DOM (Node, workers) loadTexture decodes with createImageBitmap, stubbed here.
describe('loadTexture without a DOM (createImageBitmap)', () => {
  const url = 'https://example.test/t.png';
  const texGL = { MAX_TEXTURE_SIZE: 0x0d33, getParameter: (p) => (p === 0x0d33 ? 4096 : 0) };
  const png = fixture('good-red-over-blue.png');
  afterEach(() => vi.unstubAllGlobals());

  it('passes the Texture options through and decodes flipped to match flipY', async () => {
    const bitmap = { width: 8, height: 8 };
    const decode = vi.fn(async () => bitmap);
    vi.stubGlobal('createImageBitmap', decode);
    const t = await loadTexture(texGL, url, { fetch: serve(png), wrapS: 33071, generateMipmaps: false });
    expect(t.options).toEqual({ wrapS: 33071, generateMipmaps: false, image: bitmap });
    expect(decode.mock.calls[0][1]).toEqual({ imageOrientation: 'flipY', premultiplyAlpha: 'none' });
    await loadTexture(texGL, url, { fetch: serve(png), flipY: false, premultiplyAlpha: true });
    expect(decode.mock.calls[1][1]).toEqual({
      imageOrientation: 'from-image',
      premultiplyAlpha: 'premultiply',
    });
  });

  it('a decode failure names the URL, the bytes and the content type', async () => {
    vi.stubGlobal('createImageBitmap', async () =>
      Promise.reject(new DOMException('bad', 'InvalidStateError')),
    );
    const err = await rejection(
      loadTexture(texGL, url, {
        fetch: serve('hello, world!', { headers: { 'content-type': 'text/plain' } }),
      }),
    );
    expect(err).toBeInstanceOf(TextureError);
    expect(err.reason).toBe('decode');
    expect(err.message).toBe(
      `${url}: could not decode the image (expected PNG/JPEG/WebP/GIF; got 13 bytes of text/plain, starting with "hello, world")`,
    );
  });

  it('an image over MAX_TEXTURE_SIZE names the size and the limit', async () => {
    vi.stubGlobal('createImageBitmap', async () => ({ width: 5000, height: 20 }));
    const err = await rejection(loadTexture(texGL, url, { fetch: serve(png) }));
    expect(err).toBeInstanceOf(TextureError);
    expect(err.reason).toBe('size');
    expect(err.message).toBe(
      `${url}: the image is 5000×20 pixels, larger than this GPU's MAX_TEXTURE_SIZE of 4096`,
    );
  });

  it('aborting during decoding rejects with the AbortError at once', async () => {
    vi.stubGlobal('createImageBitmap', () => new Promise(() => {}));
    const c = new AbortController();
    const p = loadTexture(texGL, url, { fetch: serve(png), signal: c.signal });
    setTimeout(() => c.abort(), 5);
    const err = await rejection(p);
    expect(err.name).toBe('AbortError');
  });
});
