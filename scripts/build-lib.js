// One-file builds for a CDN or an import map: build/gyrogl.module.js (everything, the
// package's '.' entry) and build/gyrogl-math.module.js (the math alone, './math'), each one
// minified ES module with its source map. Two separate library builds, so that neither file
// imports a shared chunk. Run by `npm run build:lib` and by `npm pack` (prepack); the tests
// call buildLib with a folder of their own.
import { build } from 'vite';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

/** The one-file builds: output file name and entry. */
export const BUNDLES = [
  { file: 'gyrogl.module.js', entry: 'src/index.js' },
  { file: 'gyrogl-math.module.js', entry: 'src/math/index.js' },
];

/**
 * Writes the one-file builds (and their .map files) into `outDir`, emptied first.
 * @param {string} [outDir] default: build/ of the repository
 */
export async function buildLib(outDir = resolve(root, 'build')) {
  for (const [i, { file, entry }] of BUNDLES.entries()) {
    await build({
      configFile: false,
      root,
      logLevel: 'warn',
      publicDir: false,
      build: {
        outDir,
        emptyOutDir: i === 0,
        target: 'es2022',
        // Vite keeps whitespace in an ES library (for the bundler that tree-shakes it later);
        // these files are the end of the line, so rolldown minifies them fully.
        minify: true,
        rolldownOptions: { output: { minify: true } },
        sourcemap: true,
        lib: { entry: resolve(root, entry), formats: ['es'], fileName: () => file },
      },
    });
  }
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) await buildLib();
