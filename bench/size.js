// Bundle size: min+gzip of the same sets of names from gyrogl, OGL, gl-matrix and three.js,
// each built with Vite's library mode (ES module, minified, tree-shaken) into a folder under
// the OS temp dir (not the project: `eslint .` would lint the bundles) and gzipped with
// node:zlib at level 9. `npm run size` prints the table.
import { build } from 'vite';
import { mkdirSync, writeFileSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { gzipSync, constants } from 'node:zlib';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { tmpdir } from 'node:os';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const outRoot = resolve(tmpdir(), 'gyrogl-bench-size');

const CORE = ['Renderer', 'Camera', 'Transform', 'Program', 'Geometry', 'Mesh', 'Texture', 'Vec3', 'Mat4', 'Quat', 'Euler', 'Polyline', 'Orbit'];
const OGL_MATH = ['Vec2', 'Vec3', 'Vec4', 'Mat3', 'Mat4', 'Quat', 'Euler', 'Color'];

/**
 * The sets: `set` groups the rows of one comparison; `source` is the entry module.
 * three.js has other names for the same things: Object3D for Transform, ShaderMaterial for
 * Program, BufferGeometry for Geometry, Line2 (+ LineMaterial, LineGeometry: its screen-space
 * wide line) for Polyline, OrbitControls for Orbit.
 */
export const SETS = [
  { set: 'math', lib: 'gyrogl', what: "gyrogl/math (everything)", source: `export * from ${JSON.stringify(resolve(root, 'src/math/index.js'))};` },
  { set: 'math', lib: 'ogl', what: OGL_MATH.join(', '), source: `export { ${OGL_MATH.join(', ')} } from 'ogl';` },
  { set: 'math', lib: 'gl-matrix', what: 'vec3, mat4, quat', source: `export { vec3, mat4, quat } from 'gl-matrix';` },
  {
    set: 'math',
    lib: 'three',
    what: 'Vector2, Vector3, Vector4, Matrix3, Matrix4, Quaternion, Euler, Color',
    source: `export { Vector2, Vector3, Vector4, Matrix3, Matrix4, Quaternion, Euler, Color } from 'three';`,
  },
  { set: 'core', lib: 'gyrogl', what: CORE.join(', '), source: `export { ${CORE.join(', ')} } from ${JSON.stringify(resolve(root, 'src/index.js'))};` },
  { set: 'core', lib: 'ogl', what: CORE.join(', '), source: `export { ${CORE.join(', ')} } from 'ogl';` },
  {
    set: 'core',
    lib: 'three',
    what: 'WebGLRenderer, PerspectiveCamera, Object3D, ShaderMaterial, BufferGeometry, Mesh, Texture, Vector3, Matrix4, Quaternion, Euler, Line2 (+LineMaterial, LineGeometry), OrbitControls',
    source: [
      `export { WebGLRenderer, PerspectiveCamera, Object3D, ShaderMaterial, BufferGeometry, Mesh, Texture, Vector3, Matrix4, Quaternion, Euler } from 'three';`,
      `export { Line2 } from 'three/examples/jsm/lines/Line2.js';`,
      `export { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';`,
      `export { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';`,
      `export { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';`,
    ].join('\n'),
  },
];

/**
 * Builds every set and measures it.
 * @param {{log?: (s: string) => void}} [options]
 * @returns {Promise<{set: string, lib: string, what: string, minBytes: number, gzipBytes: number}[]>}
 */
export async function runSize({ log = () => {} } = {}) {
  rmSync(outRoot, { recursive: true, force: true });
  mkdirSync(resolve(outRoot, 'entries'), { recursive: true });
  const rows = [];
  for (const s of SETS) {
    const name = `${s.set}-${s.lib}`;
    const entry = resolve(outRoot, 'entries', `${name}.js`);
    writeFileSync(entry, s.source + '\n');
    const outDir = resolve(outRoot, name);
    await build({
      configFile: false,
      root,
      logLevel: 'silent',
      publicDir: false,
      // The entries live outside the project, so bare imports are pointed at its node_modules.
      resolve: {
        alias: [
          { find: /^ogl$/, replacement: resolve(root, 'node_modules/ogl/src/index.js') },
          { find: /^gl-matrix$/, replacement: resolve(root, 'node_modules/gl-matrix/esm/index.js') },
          { find: /^three$/, replacement: resolve(root, 'node_modules/three/build/three.module.js') },
          { find: /^three\/examples\//, replacement: resolve(root, 'node_modules/three/examples') + '/' },
        ],
      },
      build: {
        outDir,
        emptyOutDir: true,
        target: 'es2022',
        minify: true,
        sourcemap: false,
        reportCompressedSize: false,
        lib: { entry, formats: ['es'], fileName: () => `${name}.js` },
        // Library mode keeps whitespace in ES output (for other bundlers' sake); a size
        // measurement wants the full minification a site build would apply.
        rollupOptions: { output: { minify: true } },
      },
    });
    const files = readdirSync(outDir).filter((f) => f.endsWith('.js'));
    // Library mode may split shared chunks; count them all.
    const code = Buffer.concat(files.map((f) => readFileSync(resolve(outDir, f))));
    const gz = gzipSync(code, { level: constants.Z_BEST_COMPRESSION });
    const row = { set: s.set, lib: s.lib, what: s.what, minBytes: code.length, gzipBytes: gz.length };
    rows.push(row);
    log(`  ${s.set} ${s.lib}: ${(row.minBytes / 1024).toFixed(1)} KB min, ${(row.gzipBytes / 1024).toFixed(2)} KB min+gzip`);
  }
  return rows;
}

/** Markdown table of the size rows. */
export function sizeTable(rows) {
  const lines = ['| set | library | names | min (KB) | min+gzip (KB) |', '|---|---|---|---:|---:|'];
  for (const r of rows) lines.push(`| ${r.set} | ${r.lib} | ${r.what} | ${(r.minBytes / 1024).toFixed(1)} | ${(r.gzipBytes / 1024).toFixed(2)} |`);
  return lines.join('\n');
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const rows = await runSize();
  console.log(sizeTable(rows));
}
