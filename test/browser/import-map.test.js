// The one-file builds on an unbundled page: build/gyrogl.module.js and
// build/gyrogl-math.module.js (made here, into a folder of this test's own, by
// scripts/build-lib.js) served as plain files, with no dev server or bundler in between, and
// loaded through the page's import map (test/browser/pages/import-map.html). The page draws a
// red box on white; the picture is checked where the box must be and where it cannot be.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createServer } from 'node:http';
import { mkdtempSync, readFileSync, rmSync, existsSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildLib } from '../../scripts/build-lib.js';
import { openPage } from './setup/page.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.map': 'application/json' };

let dir;
let server;
let handle;
let result;
beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'gyrogl-import-map-'));
  await buildLib(dir);
  // A static file server: /build/ from the fresh builds, /test/browser/pages/ from the repository.
  server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname));
    const file = path.startsWith(`${sep}build${sep}`)
      ? join(dir, path.slice('/build/'.length))
      : path.startsWith(`${sep}test${sep}browser${sep}pages${sep}`)
        ? join(root, path)
        : null;
    if (!file || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {
      'content-type': TYPES[file.slice(file.lastIndexOf('.'))] ?? 'application/octet-stream',
    });
    res.end(readFileSync(file));
  });
  await new Promise((done) => server.listen(0, '127.0.0.1', done));
  const url = `http://127.0.0.1:${server.address().port}/test/browser/pages/import-map.html`;
  handle = await openPage(url, { width: 200, height: 200, httpErrors: true, waitFor: () => window.result });
  result = await handle.page.evaluate(() => window.result);
}, 120_000);
afterAll(async () => {
  await handle?.close();
  await new Promise((done) => (server ? server.close(done) : done()));
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('the one-file builds through an import map', () => {
  it('load with nothing else of gyrogl: one request per build', () => {
    expect(result.failure).toBeUndefined();
    expect(handle.problems).toEqual([]);
    const scripts = result.scripts.filter((p) => p.endsWith('.js')).sort();
    expect(scripts).toEqual([
      '/build/gyrogl-math.module.js',
      '/build/gyrogl.module.js',
      '/test/browser/pages/gl-read.js',
      '/test/browser/pages/import-map.js',
    ]);
  });

  it('render: the box red in the middle, the white clear colour in the corners, no GL errors', () => {
    expect(result.errors).toEqual([]);
    const n = result.size;
    const px = Buffer.from(result.pixels, 'base64');
    const at = (x, y) => Array.from(px.subarray((y * n + x) * 4, (y * n + x) * 4 + 4));
    // The unit box 5 units away, 35° field of view (tan 17.5° = 0.315): whatever its rotation
    // it covers its inscribed sphere (radius 0.5: 0.5 / 5 / 0.315 · n/2 ≈ 10 px about the
    // centre) and stays inside its circumscribed one (radius 0.87: at most ≈ 21 px).
    for (const [x, y] of [
      [n / 2, n / 2],
      [n / 2 - 4, n / 2 + 4],
      [n / 2 + 4, n / 2 - 4],
    ])
      expect(at(x, y)).toEqual([255, 0, 0, 255]);
    for (const [x, y] of [
      [1, 1],
      [n - 2, 1],
      [1, n - 2],
      [n - 2, n - 2],
      [n / 2, 2],
    ])
      expect(at(x, y)).toEqual([255, 255, 255, 255]);
  });
});
