// The package as another project sees it: what a registry page and the tarball show (licence,
// changelog, repository links, README links), the exports map, Node ESM without a bundler,
// and the generated types in an editor (tsc on a TypeScript file of a sibling project).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { execFileSync } from 'node:child_process';
import {
  mkdtempSync,
  mkdirSync,
  writeFileSync,
  symlinkSync,
  rmSync,
  readFileSync,
  existsSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
const tsc = join(root, 'node_modules/typescript/bin/tsc');

describe('package.json', () => {
  it('is an ESM package without runtime dependencies, with . and ./math', () => {
    expect(pkg.name).toBe('gyrogl');
    expect(pkg.type).toBe('module');
    expect(pkg.sideEffects).toBe(false);
    expect(pkg.dependencies ?? {}).toEqual({});
    expect(pkg.exports['.'].default).toBe('./src/index.js');
    expect(pkg.exports['./math'].default).toBe('./src/math/index.js');
    expect(pkg.exports['./math'].types).toBe('./types/math/index.d.ts');
  });

  it('src/math imports nothing from core or extras, and core nothing from extras', () => {
    const grep = (dir, pattern) => {
      try {
        return execFileSync('grep', ['-rlE', pattern, join(root, dir)], { encoding: 'utf8' }).trim();
      } catch (err) {
        if (err.status === 1) return ''; // grep: no match
        throw err;
      }
    };
    expect(grep('src/math', "from '\\.\\./(core|extras)/")).toBe('');
    expect(grep('src/core', "from '\\.\\./extras/")).toBe('');
  });
});

// The repository has no public address yet: every link to it uses this placeholder, which the
// README names (see its "The repository's address is a placeholder" note).
const BASE = 'https://example.invalid/gyrogl';
const readme = readFileSync(join(root, 'README.md'), 'utf8');

describe('publishing', () => {
  it('has an MIT LICENSE naming the gyrogl authors, as package.json says', () => {
    expect(pkg.license).toBe('MIT');
    const license = readFileSync(join(root, 'LICENSE'), 'utf8');
    expect(license).toMatch(/^MIT License\n\nCopyright \(c\) \d{4} the gyrogl authors\n/);
    expect(license).toMatch(
      /The above copyright notice and this permission notice shall be included in all\ncopies or substantial portions of the Software\./,
    );
  });

  it('has a CHANGELOG entry for the package version', () => {
    const changelog = readFileSync(join(root, 'CHANGELOG.md'), 'utf8');
    expect(changelog).toMatch(new RegExp(`^## ${pkg.version.replace(/\./g, '\\.')} `, 'm'));
  });

  it('names repository, homepage and bugs under the placeholder the README calls out', () => {
    expect(pkg.repository).toEqual({ type: 'git', url: `git+${BASE}.git` });
    expect(pkg.homepage.startsWith(BASE)).toBe(true);
    expect(pkg.bugs.url.startsWith(`${BASE}/`)).toBe(true);
    expect(readme).toContain(`placeholder base URL\n> \`${BASE}\``);
    expect(pkg.keywords.length).toBeGreaterThan(3);
    expect(pkg.keywords).toEqual(expect.arrayContaining(['webgl', 'quaternion', 'euler-angles']));
  });

  it("README's links and images work on a registry page: absolute, and to files that exist", () => {
    const targets = [...readme.matchAll(/!?\[[^\]]*\]\(([^)\s]+)\)/g)].map((m) => m[1]);
    expect(targets.length).toBeGreaterThan(10);
    const relative = targets.filter((t) => !/^(https?:|#)/.test(t));
    expect(relative).toEqual([]);
    for (const [, kind, path] of readme.matchAll(
      /!?\[[^\]]*\]\(https:\/\/example\.invalid\/gyrogl\/(blob|raw)\/main\/([^)#\s]+)/g,
    )) {
      expect(existsSync(join(root, path)), `${kind}/main/${path} is a file of the repository`).toBe(true);
    }
    // Images come from raw/ (the file itself), never blob/ (an HTML page about it).
    expect(readme).not.toMatch(/!\[[^\]]*\]\(https:\/\/example\.invalid\/gyrogl\/blob\//);
  });

  it('runs no script when installed; the tarball is made by prepack', () => {
    for (const hook of ['preinstall', 'install', 'postinstall', 'prepare'])
      expect(pkg.scripts[hook], hook).toBeUndefined();
    expect(pkg.scripts.prepack).toBe('npm run types && npm run build:lib');
    expect(pkg.scripts['build:lib']).toBe('node scripts/build-lib.js');
  });

  it('packs the licence, changelog, README, sources and builds, and no tests', () => {
    expect(pkg.files).toEqual(
      expect.arrayContaining(['src', 'types', 'build', 'README.md', 'LICENSE', 'CHANGELOG.md']),
    );
    // --ignore-scripts: the listing only, without building types and bundles first.
    const [packed] = JSON.parse(
      execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], {
        cwd: root,
        encoding: 'utf8',
        stdio: ['ignore', 'pipe', 'ignore'],
      }),
    );
    const paths = packed.files.map((f) => f.path);
    expect(paths).toEqual(
      expect.arrayContaining([
        'LICENSE',
        'CHANGELOG.md',
        'README.md',
        'package.json',
        'src/index.js',
        'src/math/index.js',
      ]),
    );
    expect(
      paths.filter((p) => !/^(src|types|build)\/|^(LICENSE|CHANGELOG\.md|README\.md|package\.json)$/.test(p)),
    ).toEqual([]);
  });
});

describe('a sibling project', () => {
  let dir;
  beforeAll(() => {
    // Types are generated from the JSDoc, as `npm run types` (and `npm install`) do.
    execFileSync(process.execPath, [tsc, '-p', join(root, 'tsconfig.types.json')], {
      cwd: root,
      stdio: 'pipe',
    });
    dir = mkdtempSync(join(tmpdir(), 'gyrogl-sibling-'));
    mkdirSync(join(dir, 'node_modules'));
    // What `npm install <path to gyrogl>` makes: a link to the package folder.
    symlinkSync(root, join(dir, 'node_modules/gyrogl'), 'dir');
    writeFileSync(
      join(dir, 'package.json'),
      JSON.stringify({ name: 'sibling', type: 'module', private: true }),
    );
  }, 120_000);
  afterAll(() => dir && rmSync(dir, { recursive: true, force: true }));

  it('imports gyrogl/math in plain Node', () => {
    writeFileSync(
      join(dir, 'main.js'),
      [
        "import { Quat, Euler, quatFromEuler } from 'gyrogl/math';",
        'const q = new Quat().fromEuler(new Euler(0.2, 0.3, 0.1));',
        'const p = quatFromEuler([0, 0, 0, 0], [0.3, 0.2, 0.1], "YXZ");',
        'console.log(JSON.stringify([Array.from(q), p]));',
      ].join('\n'),
    );
    const [q, p] = JSON.parse(execFileSync(process.execPath, ['main.js'], { cwd: dir, encoding: 'utf8' }));
    // Euler(x = 0.2, y = 0.3, z = 0.1, 'YXZ') is the sequence YXZ with angles [0.3, 0.2, 0.1].
    for (let i = 0; i < 4; i++) expect(q[i]).toBeCloseTo(p[i], 14);
    expect(Math.hypot(...q)).toBeCloseTo(1, 14);
  });

  it('ships declaration maps that lead go-to-definition to the JavaScript source', () => {
    for (const file of ['index', 'math/index', 'core/Mesh', 'math/Quat']) {
      const map = JSON.parse(readFileSync(join(root, `types/${file}.d.ts.map`), 'utf8'));
      expect(map.sources).toHaveLength(1);
      const source = join(dirname(join(root, `types/${file}.d.ts`)), map.sourceRoot ?? '', map.sources[0]);
      expect(source).toBe(join(root, `src/${file}.js`));
      expect(pkg.files.some((f) => source.startsWith(join(root, f) + '/'))).toBe(true);
    }
  });

  it('gets types for gyrogl/math and gyrogl in TypeScript', { timeout: 120_000 }, () => {
    expect(existsSync(join(root, 'types/math/index.d.ts'))).toBe(true);
    writeFileSync(
      join(dir, 'check.ts'),
      [
        "import { Quat, Euler, quatFromEuler, Mat4 } from 'gyrogl/math';",
        "import { Renderer, Mesh } from 'gyrogl';",
        'const q: Quat = new Quat().fromEuler(new Euler(0, 1, 0));',
        'const out: number[] = quatFromEuler([0, 0, 0, 0], [1, 2, 3], "YXZ");',
        'const m: Mat4 = new Mat4();',
        'export const used = [q, out, m, Renderer, Mesh];',
        '// @ts-expect-error: a string is not a Quat',
        "export const bad: Quat = 'not a quaternion';",
      ].join('\n'),
    );
    writeFileSync(
      join(dir, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: {
          target: 'ES2022',
          module: 'NodeNext',
          moduleResolution: 'NodeNext',
          strict: true,
          noEmit: true,
          skipLibCheck: false,
          lib: ['ES2022', 'DOM'],
        },
        files: ['check.ts'],
      }),
    );
    let output = '';
    try {
      execFileSync(process.execPath, [tsc, '-p', 'tsconfig.json'], { cwd: dir, encoding: 'utf8' });
    } catch (err) {
      output = String(err.stdout) + String(err.stderr);
    }
    expect(output).toBe('');
  });
});
