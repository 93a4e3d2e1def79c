// The malformed-model corpus (test/fixtures/bad-models/) through loadModel with an injected
// fetch that serves each file's bytes as a real Response: every file gives a ModelError that
// names the URL, the field and the index listed in expected.json, and nothing hangs however
// big, deep or endless the body is: the bytes each load pulls are counted and bounded, and a
// load that never settles is caught by the test's own timeout (HANG_MS), never by a stopwatch.
// The huge bodies are generated here as streams, never committed.
import { describe, it, expect, vi } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

// loadModel ends in `new Geometry(gl, attributes)`, which needs WebGL: a stub records it.
vi.mock('../../src/core/Geometry.js', () => ({
  Geometry: class StubGeometry {
    constructor(gl, attributes) {
      this.attributes = attributes;
    }
  },
}));

const { loadModel, ModelError, DEFAULT_MAX_MODEL_BYTES } = await import('../../src/extras/loaders.js');

const DIR = new URL('../fixtures/bad-models/', import.meta.url);
const manifest = JSON.parse(readFileSync(new URL('expected.json', DIR), 'utf8'));
const cases = Object.entries(manifest).filter(([name]) => !name.startsWith('$'));
const files = readdirSync(fileURLToPath(DIR)).filter((f) => f !== 'expected.json');
const bytesOf = (file) => readFileSync(new URL(file, DIR));
const BASE = 'https://models.example.test/bad/';

// A hang never settles; a working load settles in well under a second. The bound is the
// test timeout, far above anything a loaded 2-core machine needs, and no test reads a clock.
const HANG_MS = 120_000;

const STATUS_TEXT = { 200: 'OK', 404: 'Not Found', 500: 'Internal Server Error' };

/** A fetch that serves `body` (bytes or a ReadableStream) as a JSON response, recording the calls. */
function serving(body, { status = 200, headers = {} } = {}) {
  const calls = [];
  const fetch = async (url, init) => {
    calls.push({ url, init });
    return new Response(body, {
      status,
      statusText: STATUS_TEXT[status],
      headers: { 'content-type': 'application/json', ...headers },
    });
  };
  return { fetch, calls };
}

/** Runs loadModel, returning the rejection; fails if it resolves. */
async function loadFailure(url, options) {
  let error = null;
  let geometry = null;
  try {
    geometry = await loadModel({ stub: true }, url, options);
  } catch (err) {
    error = err;
  }
  expect(geometry, `${url} loaded without an error`).toBeNull();
  return { error };
}

/** The checks every corpus case shares. */
function expectDocumentedError(error, url, spec) {
  expect(error).toBeInstanceOf(ModelError);
  expect(error).toBeInstanceOf(Error);
  expect(error.name).toBe('ModelError');
  expect(error.url).toBe(url);
  expect(error.field).toBe(spec.field);
  expect(error.index).toBe(spec.index);
  expect(typeof error.expected).toBe('string');
  // The message names the file first, then the field and index when there are ones.
  expect(error.message.startsWith(`${url}: `), error.message).toBe(true);
  const rest = error.message.slice(url.length + 2);
  expect(rest).toMatch(new RegExp(spec.message));
  if (spec.field !== null) {
    expect(
      rest.startsWith(spec.index === null ? `${spec.field}:` : `${spec.field}[${spec.index}]`) ||
        rest.includes(`${spec.field}[${spec.index}]`),
      rest,
    ).toBe(true);
  }
}

/** A stream of `total` bytes: `{"position": [0, 0, 0, 0, ...` in 64 KiB chunks, counting what was pulled. */
function numberStream(total) {
  const chunk = new TextEncoder().encode('0, '.repeat(65536 / 3 + 1).slice(0, 65536));
  const head = new TextEncoder().encode('{"position": [');
  const stats = { pulled: 0, cancelled: false };
  const stream = new ReadableStream({
    pull(controller) {
      if (stats.pulled >= total) {
        controller.close();
        return;
      }
      let bytes = stats.pulled === 0 ? new Uint8Array([...head, ...chunk.subarray(head.length)]) : chunk;
      if (stats.pulled + bytes.length > total) bytes = bytes.subarray(0, total - stats.pulled);
      stats.pulled += bytes.length;
      controller.enqueue(bytes);
    },
    cancel() {
      stats.cancelled = true;
    },
  });
  return { stream, stats };
}

describe('the corpus', () => {
  it('has at least 15 malformed files, and the manifest and the folder agree', () => {
    expect(files.length).toBeGreaterThanOrEqual(15);
    const listed = new Set(cases.filter(([, s]) => !s.generated && !s.file).map(([name]) => name));
    expect([...listed].sort()).toEqual([...files].sort());
    for (const [, spec] of cases) if (spec.file) expect(files).toContain(spec.file);
    // Every kind of fault the loader must name is present.
    for (const kind of [
      /^truncated/,
      /-object|-string\.json|-number/,
      /string-in-array|null-in-array/,
      /nan-|infinity-|inf-/,
      /length-not-multiple/,
      /vertex-count/,
      /index-out-of-range/,
      /^empty-/,
      /top-level-array/,
      /bom/,
      /html-error-page/,
      /^huge-/,
      /deep-nesting/,
    ]) {
      expect(
        cases.some(([name]) => kind.test(name)),
        String(kind),
      ).toBe(true);
    }
    // NaN and Infinity in many spellings: bare, lowercase, as strings, as overflowing numbers.
    expect(cases.filter(([name]) => /nan|inf|overflow/.test(name)).length).toBeGreaterThanOrEqual(10);
  });

  it('the committed files are small (the huge cases are generated)', () => {
    for (const f of files) expect(bytesOf(f).length, f).toBeLessThan(64 * 1024);
  });
});

describe('every corpus file through loadModel gives the documented error', { timeout: HANG_MS }, () => {
  for (const [name, spec] of cases.filter(([, s]) => !s.generated)) {
    it(`${name}${spec.status ? ` (HTTP ${spec.status})` : ''}`, async () => {
      const url = BASE + name;
      const { fetch, calls } = serving(bytesOf(spec.file ?? name), { status: spec.status ?? 200 });
      const { error } = await loadFailure(url, { fetch });
      expectDocumentedError(error, url, spec);
      expect(calls.length).toBe(1);
      expect(calls[0].url).toBe(url);
    });
  }

  it('the same errors from a body that arrives one byte per chunk', async () => {
    // Multi-byte characters (the BOM, UTF-16) split across chunks must decode the same way.
    for (const name of [
      'bom-then-bad-length.json',
      'utf16le-bom.json',
      'null-in-array.json',
      'truncated.json',
    ]) {
      const bytes = bytesOf(name);
      let i = 0;
      const stream = new ReadableStream({
        pull(controller) {
          if (i >= bytes.length) controller.close();
          else controller.enqueue(bytes.subarray(i, ++i));
        },
      });
      const url = BASE + name;
      const { error } = await loadFailure(url, serving(stream));
      expectDocumentedError(error, url, manifest[name]);
    }
  });
});

describe(
  'huge, endless, deep and stalled bodies end, reading a bounded number of bytes',
  { timeout: HANG_MS },
  () => {
    it('a declared size over the default limit is refused before reading', async () => {
      const spec = manifest['huge-declared.json'];
      const url = BASE + 'huge-declared.json';
      const total = DEFAULT_MAX_MODEL_BYTES + 1;
      const { stream, stats } = numberStream(total);
      const { error } = await loadFailure(
        url,
        serving(stream, { headers: { 'content-length': String(total) } }),
      );
      expectDocumentedError(error, url, spec);
      expect(DEFAULT_MAX_MODEL_BYTES).toBe(64 * 1024 * 1024);
      // Nothing (or at most the first chunk the runtime pre-reads) was pulled.
      expect(stats.pulled).toBeLessThanOrEqual(65536);
    });

    it('an undeclared body over the default limit is abandoned as soon as it passes it', async () => {
      const spec = manifest['huge-streamed.json'];
      const url = BASE + 'huge-streamed.json';
      const total = DEFAULT_MAX_MODEL_BYTES + 1;
      // Twice the limit on offer: the reader must stop right after the limit.
      const { stream, stats } = numberStream(2 * total);
      const { error } = await loadFailure(url, serving(stream));
      expectDocumentedError(error, url, spec);
      expect(stats.pulled).toBeGreaterThan(DEFAULT_MAX_MODEL_BYTES);
      expect(stats.pulled).toBeLessThan(DEFAULT_MAX_MODEL_BYTES + 4 * 65536);
    });

    it('an endless body stops at maxBytes', async () => {
      const spec = manifest['endless.json'];
      const url = BASE + 'endless.json';
      const { stream, stats } = numberStream(Infinity);
      const { error } = await loadFailure(url, { ...serving(stream), maxBytes: 1024 * 1024 });
      expectDocumentedError(error, url, spec);
      expect(stats.cancelled).toBe(true);
      expect(stats.pulled).toBeLessThan(1024 * 1024 + 4 * 65536);
    });

    it('a file exactly at maxBytes is read (the limit is inclusive)', async () => {
      const text = '{"position": [0, 0, 0, 1, 0, 0, 0, 1, 0]}';
      const bytes = new TextEncoder().encode(text);
      const geometry = await loadModel({}, BASE + 'at-limit.json', {
        ...serving(bytes),
        maxBytes: bytes.length,
      });
      expect(Array.from(geometry.attributes.position.data)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
      const { error } = await loadFailure(BASE + 'over.json', {
        ...serving(bytes),
        maxBytes: bytes.length - 1,
      });
      expect(error).toBeInstanceOf(ModelError);
      expect(error.message).toContain(`over the limit of ${bytes.length - 1} bytes`);
    });

    it('a million nested arrays neither overflow the stack nor hang', async () => {
      const spec = manifest['deep-nesting-1e6.json'];
      const url = BASE + 'deep-nesting-1e6.json';
      const d = 1_000_000;
      const text = `{"position": ${'['.repeat(d)}0${']'.repeat(d)}}`;
      const { error } = await loadFailure(url, serving(new TextEncoder().encode(text)));
      expectDocumentedError(error, url, spec);
      // The same depth cut short: the syntax locator is iterative too.
      const cut = text.slice(0, d + 20);
      const r = await loadFailure(url, serving(new TextEncoder().encode(cut)));
      expect(r.error).toBeInstanceOf(ModelError);
      expect(r.error.message).toContain('at the end of the text');
    });

    it('a body that stalls is ended by the signal, with the signal’s reason', async () => {
      let cancelled = false;
      const stalled = new ReadableStream({
        start(controller) {
          controller.enqueue(new TextEncoder().encode('{"position": [0, 0, '));
          // ...and never another byte.
        },
        cancel() {
          cancelled = true;
        },
      });
      const signal = AbortSignal.timeout(150);
      const err = await loadModel({}, BASE + 'stalled.json', { ...serving(stalled), signal }).catch((e) => e);
      // It ended because the signal fired (not earlier, not for another reason): its own reason.
      expect(signal.aborted).toBe(true);
      expect(err).toBe(signal.reason);
      expect(err).toBeInstanceOf(DOMException);
      expect(err.name).toBe('TimeoutError');
      expect(cancelled).toBe(true);
    });

    it('a fetch that never answers is ended by the signal', async () => {
      const fetch = (url, init) =>
        new Promise((_resolve, reject) => {
          init.signal.addEventListener('abort', () => reject(init.signal.reason));
        });
      const signal = AbortSignal.timeout(100);
      const err = await loadModel({}, BASE + 'silent.json', { fetch, signal }).catch((e) => e);
      expect(err).toBe(signal.reason);
      expect(err.name).toBe('TimeoutError');
    });

    it('a network failure names the URL', async () => {
      const fetch = async () => {
        throw new TypeError('Failed to fetch');
      };
      const url = BASE + 'offline.json';
      const { error } = await loadFailure(url, { fetch });
      expect(error).toBeInstanceOf(ModelError);
      expect(error.message).toBe(`${url}: network error: Failed to fetch`);
      expect(error.cause).toBeInstanceOf(TypeError);
    });
  },
);
