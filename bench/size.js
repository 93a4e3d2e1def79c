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
  // The eight math classes OGL has, by the same names (Vec2, Vec3, Vec4, Mat3, Mat4, Quat, Euler, Color).
  { set: 'math classes', lib: 'gyrogl', what: OGL_MATH.join(', '), source: `export { ${OGL_MATH.join(', ')} } from ${JSON.stringify(resolve(root, 'src/math/index.js'))};` },
  { set: 'math classes', lib: 'ogl', what: OGL_MATH.join(', '), source: `export { ${OGL_MATH.join(', ')} } from 'ogl';` },
  // The three types most programs import, in each library (gl-matrix's set above is exactly these).
  { set: 'vec3+mat4+quat', lib: 'gyrogl', what: 'Vec3, Mat4, Quat', source: `export { Vec3, Mat4, Quat } from ${JSON.stringify(resolve(root, 'src/math/index.js'))};` },
  { set: 'vec3+mat4+quat', lib: 'ogl', what: 'Vec3, Mat4, Quat', source: `export { Vec3, Mat4, Quat } from 'ogl';` },
  { set: 'vec3+mat4+quat', lib: 'gl-matrix', what: 'vec3, mat4, quat', source: `export { vec3, mat4, quat } from 'gl-matrix';` },
  { set: 'vec3+mat4+quat', lib: 'three', what: 'Vector3, Matrix4, Quaternion', source: `export { Vector3, Matrix4, Quaternion } from 'three';` },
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
        // The map attributes every minified byte to its source file (byFile below).
        sourcemap: true,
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
    const byFile = {};
    for (const f of files) {
      const map = JSON.parse(readFileSync(resolve(outDir, f + '.map'), 'utf8'));
      for (const [file, n] of Object.entries(attribute(readFileSync(resolve(outDir, f), 'utf8'), map))) byFile[file] = (byFile[file] || 0) + n;
    }
    const row = { set: s.set, lib: s.lib, what: s.what, minBytes: code.length, gzipBytes: gz.length, byFile };
    rows.push(row);
    log(`  ${s.set} ${s.lib}: ${(row.minBytes / 1024).toFixed(1)} KB min, ${(row.gzipBytes / 1024).toFixed(2)} KB min+gzip`);
  }
  return rows;
}

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/**
 * Minified characters per source file, from a source map (version 3): every generated
 * segment up to the next one belongs to the source its mapping names. File names are made
 * relative to src/ or to the package folder in node_modules.
 * @param {string} code
 * @param {{sources: string[], mappings: string}} map
 * @returns {Record<string, number>}
 */
export function attribute(code, map) {
  const lines = code.split('\n');
  const names = map.sources.map((p) => p.replace(/^.*?\/(src|node_modules)\//, '').replace(/^ogl\/src\//, 'ogl/'));
  const out = {};
  let source = 0;
  map.mappings.split(';').forEach((group, lineNo) => {
    const line = lines[lineNo] || '';
    let col = 0;
    let prevCol = 0;
    let prevSource = -1;
    for (const seg of group ? group.split(',') : []) {
      // base64 VLQ: 5 bits per character, bit 5 continues, the lowest bit of a value is its sign
      const fields = [];
      let value = 0;
      let shift = 0;
      for (const ch of seg) {
        const d = B64.indexOf(ch);
        value += (d & 31) << shift;
        if (d & 32) shift += 5;
        else {
          fields.push(value & 1 ? -(value >>> 1) : value >>> 1);
          value = 0;
          shift = 0;
        }
      }
      col += fields[0];
      if (prevSource >= 0) out[names[prevSource]] = (out[names[prevSource]] || 0) + col - prevCol;
      if (fields.length > 1) source += fields[1];
      prevSource = fields.length > 1 ? source : -1;
      prevCol = col;
    }
    if (prevSource >= 0) out[names[prevSource]] = (out[names[prevSource]] || 0) + line.length - prevCol;
  });
  return out;
}

/**
 * Markdown table: minified KB per source file for the given rows (the files of each library
 * side by side, largest first), e.g. gyrogl's and OGL's core sets.
 * @param {{lib: string, byFile: Record<string, number>}[]} rows
 */
export function fileTable(rows) {
  const lines = [];
  for (const r of rows) {
    const entries = Object.entries(r.byFile).sort((a, b) => b[1] - a[1]);
    const total = entries.reduce((a, [, n]) => a + n, 0);
    lines.push(`${r.lib}, ${r.set} set: ` + entries.map(([file, n]) => `${file} ${(n / 1024).toFixed(1)}`).join(', ') + ` (KB min; mapped ${(total / 1024).toFixed(1)} KB)`);
  }
  return lines.join('\n\n');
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
  console.log('\nMinified KB per source file (from the source maps):\n');
  console.log(fileTable(rows.filter((r) => (r.lib === 'gyrogl' || r.lib === 'ogl') && r.set !== 'vec3+mat4+quat')));
}
