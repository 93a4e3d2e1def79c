// The one-file builds (scripts/build-lib.js, `npm run build:lib`), made into a folder of this
// test's own: each is one self-contained minified ES module with a source map back to src/,
// exporting exactly what its package entry exports, and computing the same numbers.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { buildLib, BUNDLES } from '../../scripts/build-lib.js';
import * as src from '../../src/index.js';
import * as srcMath from '../../src/math/index.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const ENTRIES = { 'src/index.js': src, 'src/math/index.js': srcMath };

let dir;
const bundles = {};
beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'gyrogl-build-'));
  await buildLib(dir);
  for (const { file } of BUNDLES) bundles[file] = await import(pathToFileURL(join(dir, file)).href);
}, 120_000);
afterAll(() => dir && rmSync(dir, { recursive: true, force: true }));

describe.each(BUNDLES)('$file', ({ file, entry }) => {
  it('is one minified ES module that imports nothing, with a source map', () => {
    const code = readFileSync(join(dir, file), 'utf8');
    // No import declaration or import() of another file (error messages may say "from" in words).
    const imports = code.match(/(^|[;}])\s*import\s*[{*"']|\bimport\s*\(|\}\s*from\s*["'][./]|\brequire\(/g);
    expect(imports).toBe(null);
    expect(code).toMatch(/\bexport\s*\{[^}]+\}/);
    // Minified: the only line breaks left are those inside strings (the GLSL shaders).
    expect(code.length / code.split('\n').length).toBeGreaterThan(1000);
    expect(code.trimEnd().endsWith(`//# sourceMappingURL=${file}.map`)).toBe(true);
  });

  it('has a source map whose sources are the files of src/, with their text', () => {
    const map = JSON.parse(readFileSync(join(dir, `${file}.map`), 'utf8'));
    expect(map.version).toBe(3);
    expect(map.sources.length).toBeGreaterThan(10);
    for (const [i, source] of map.sources.entries()) {
      const path = resolve(dir, map.sourceRoot ?? '', source);
      expect(path.startsWith(join(root, 'src') + '/'), path).toBe(true);
      expect(map.sourcesContent[i]).toBe(readFileSync(path, 'utf8'));
    }
    const top = entry.replace(/index\.js$/, '');
    expect(map.sources.map((s) => resolve(dir, s))).toContain(
      join(root, top, top === 'src/' ? 'core/Renderer.js' : 'Quat.js'),
    );
  });

  it(`exports exactly what ${entry} exports`, () => {
    expect(Object.keys(bundles[file]).sort()).toEqual(Object.keys(ENTRIES[entry]).sort());
  });

  it('computes the same numbers as the source', () => {
    const b = bundles[file];
    for (const seq of ['YXZ', 'zxz', 'xyz']) {
      const angles = [0.3, -1.2, 2.5];
      expect(b.quatFromEuler([], angles, seq)).toEqual(srcMath.quatFromEuler([], angles, seq));
    }
    const q = new b.Quat().fromAxisAngle([1, 2, 3], 0.7);
    expect(Array.from(q)).toEqual(Array.from(new srcMath.Quat().fromAxisAngle([1, 2, 3], 0.7)));
    expect(() => b.quatFromEuler([], [0, 0, 0], 'abc')).toThrow(/abc/);
  });
});

it('the full build says what Renderer needs outside a browser, as the source does', () => {
  expect(() => new bundles['gyrogl.module.js'].Renderer()).toThrow(
    /^gyrogl Renderer: needs a canvas or a WebGL context/,
  );
});
