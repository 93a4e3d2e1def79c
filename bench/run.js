// `npm run bench [-- --quick]`: the math (Node, in a child process with --expose-gc),
// rendering (headless Chrome) and size benchmarks, written to bench/RESULTS.md and
// bench/results.json. --quick: the same tables from fewer samples (under a minute).
// --only=math,render,size runs a subset (the files are then not written).
import { spawn } from 'node:child_process';
import { writeFileSync, readFileSync } from 'node:fs';
import os from 'node:os';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runRender, RENDER_LIBS, INSTANCED_LIBS } from './render.js';
import { runSize, sizeTable } from './size.js';

const here = dirname(fileURLToPath(import.meta.url));
const quick = process.argv.includes('--quick');
const onlyArg = process.argv.find((a) => a.startsWith('--only='));
// --from-json: rewrite RESULTS.md from bench/results.json without measuring again.
const fromJson = process.argv.includes('--from-json');
const only = onlyArg ? onlyArg.slice(7).split(',') : ['math', 'render', 'size'];
const log = (s) => console.log(s);

// Goals of issue 6.
const GOALS = { mathSpeedup: 1.0, renderVsOgl: 0.8, renderVsRaw: 1.25, mathKB: 5, coreKB: 15 };

// Why the missed goals are missed: found by profiling (node --cpu-prof, Chrome CPU profiles
// through puppeteer) and by experiments on copies of src/ under /tmp, at commit 9432542.
// Printed under a goal only while that goal is missed; re-check when the code changes.
const DIAGNOSIS = {
  'mat4.multiply':
    'Same algorithm as OGL (column-major products, no validation); the gap moves between 0.80× and 0.96× from run to run on this loaded machine. Unrolling the column loop of `mul4` (Mat4.js) measured no gain (20.8 vs 20.4 ns/op). Candidate, not confirmed: the dispatch in `Mat4.multiply` (`typeof ma === \'number\'`, optional `mb`) before `mul4`.',
  'mat4.invert': 'Same Laplace-expansion algorithm as OGL; 0.98–1.03× between runs, i.e. a tie within the noise.',
  'mat4.compose':
    '`Mat4.compose` (Mat4.js) recomputes `2 * (x * y + z * w) * sx` and the like for every element. Fix: precompute x2 = x + x, y2, z2 and the nine products xx = x·x2, xy = x·y2, …, wz = w·z2 once (the usual factorisation), then scale the columns: 12 + 9 multiplications instead of about 30.',
  'mat4.decompose':
    '(1) `Math.hypot` (Mat4.decompose, getRotation, getScaling; also conventions.eulerFromMat4 and eulerFromQuatParts, Mat4.rotate/lookAt, Quat.fromAxisAngle/toAxisAngle): V8 does not inline it, allocates for its arguments and boxes the result. Replacing it by `Math.sqrt(x * x + y * y + z * z)` in a /tmp copy: 138 → 81 ns/op, 328 → 48 bytes/op. (2) `writeRotation(q, m, sx, sy, sz)` passes three doubles to a function that is not inlined: three HeapNumbers (48 bytes). Passing them through a module-level Float64Array scratch: 0.5 bytes/op. (3) `Quat.fromMatrix3` validates all nine entries with `Number.isFinite` on every call; without that loop 55 ns/op. gl-matrix (19.7 ns) neither validates nor normalises.',
  'quat.fromEuler':
    '`Quat.fromEuler` runs a RegExp test on the order, then the generic `conventions.quatFromEuler` (Map lookup of the sequence, `checkFinite`, three `quatRotateAxis` calls that each take a double argument and are not inlined: the boxing is the 32 bytes/op). Fix: in `Quat.fromEuler`, a `switch (order)` with the closed form of each of the six Tait–Bryan orders (products of the half-angle cosines and sines; the default branch throws the existing error), keeping `conventions.quatFromEuler` for the 24-sequence API. The YXZ closed form in a /tmp copy: 107 → 41 ns/op, 0 bytes/op (three.js 35 ns).',
  'euler.fromMat4':
    '`Euler.fromRotationMatrix` iterates `for (const i of UPPER_3X3)` over a frozen array with a finite check each, then `conventions.eulerFromMat4` checks the nine entries again, takes three `Math.hypot` (see decompose), builds a quaternion (Shepperd) and calls `eulerFromQuatParts(out, x, y, z, w, p)` with four doubles (boxed), which takes two more `Math.hypot` and three or four `atan2`. Replacing `Math.hypot` alone: 395 → 214 ns/op, 963 → 512 bytes/op. Fix: for the six Tait–Bryan orders, the closed form (the clamped asin of the middle element and two atan2 of normalised columns, LESSON.md §3), using the generic quaternion path only within 1e-7 of the lock where asin loses digits; one index loop for validation.',
  'quat.slerp':
    'OGL\'s API, which gyrogl keeps, interpolates in place, so the benchmark pays `copy` + `slerp` (both notify); three.js has `slerpQuaternions`. `Quat.slerp` allocates about 13–16 bytes/op even with a constant t (`copy` alone: 0); moving the antipodal branch out of line and replacing `|| 1` did not change that, so the allocating node is not located yet (next step: `--trace-turbo` on slerp).',
  renderVsRaw:
    'Chrome CPU profile (N = 1,000): `gl.uniformMatrix4fv` + `gl.uniformMatrix3fv` are half of gyrogl\'s JS time, because `Program.uploadArray` (Program.js) hands WebGL the Mat4 / Mat3 themselves — JS Arrays, which Chrome converts element by element; the raw loop and three.js pass Float32Arrays. Fix 1: in `uploadArray`, after the cache comparison, copy the values into a Float32Array (Int32Array / Uint32Array for int kinds) kept on the ActiveUniform and pass that. Fix 2: no allocation per draw — `Mesh.draw` builds `{ flipFaces }` and `{ mode, program }` literals, `Geometry.draw` builds the key `${this.id}_${program.attributeOrder}` and runs `attributeLocations.forEach` with a destructuring closure every draw (3% GC): use module-level option objects, cache the key per attribute order, keep an array of attribute names from `Program.introspect`. Fix 3: the rotation sync goes through the generic `Quat.fromEuler` (see the math). All three in a /tmp copy, alternated with the current code in one run at N = 1,000: 3.48 → 1.83 ms (0.30× OGL, 0.86× three.js, 4.4× raw). What is left is what a scene graph does and the raw loop does not: per mesh a TRS compose, the world and modelView products, the normal-matrix inverse, the frustum test, the depth for sorting, the sort, the uniform cache comparisons and about twelve cached state setters. The raw loop spends 0.4 µs per airplane on its three GL calls, so 1.25× leaves 0.1 µs per mesh for all of that; the matrix work alone takes about 80 ns in Node. Three.js is at 4.5×. With these fixes gyrogl would lead OGL and three.js, but 1.25× the raw loop is out of reach for a retained-mode scene graph with per-mesh uniforms; the goal needs revisiting (e.g. a floor that does the same matrix work).',
  renderVsOgl:
    'See the next point: the same three fixes take gyrogl from 0.75–0.99× to 0.30× of OGL\'s JS time at N = 1,000 (measured in one alternated run on a /tmp copy).',
  mathKB:
    'Standalone min+gzip per module: Mat4 5.08 KB (Mat4 imports Quat for `instanceof Quat` and a scratch Quat in `writeRotation`, and Quat imports the generic conventions.js, 2.19 KB: any user of Mat4 pays for both), Quat 2.75, Euler 2.68, conventions 2.19, Mat3 1.22, Color 1.11, Vec3 1.06, Vec2 0.68, Vec4 0.63. String literals (mostly error messages) are 3.2 KB of the 31 KB minified. Fixes: (1) Mat4 without Quat (Shepperd written into an array-like `q`, then `q.onChange` if present); (2) one short message builder, e.g. `fail(where, field, got, expected)`, instead of about 60 long template literals; (3) shared bodies for Vec2/Vec3/Vec4. Even so, 5 KB for everything (the 24 Euler sequences, Color, four vector and matrix sizes) means cutting 46%, while OGL\'s smaller set is 7.25 KB by this measure: not reachable without dropping features; the goal needs revisiting.',
  instancedVsThree:
    'Per instance per frame gyrogl runs `euler.set` + `Quat.fromEuler` (the generic path, about 107 ns: see the math) + `setQuaternionAt`; three.js runs `setFromEuler` (35 ns) + `compose` + `setMatrixAt`. The closed-form `Quat.fromEuler` (41 ns measured) removes the difference.',
  coreKB:
    'The core set carries all of the math (Transform imports Euler and Quat, so conventions.js too: about 9 KB), plus standalone Renderer 3.48 KB, Geometry 3.31, Orbit 3.23, Program 3.06, Texture 1.81. The math fixes above and one message builder for the core\'s error texts are the levers; 15 KB against OGL\'s 17.65 KB for the same names is not reachable while the math alone is 9 KB.',
};

function runMathChild() {
  return new Promise((resolvePromise, reject) => {
    const args = ['--expose-gc', '--min-semi-space-size=64', '--max-semi-space-size=64', resolve(here, 'math.js'), '--json'];
    if (quick) args.push('--quick');
    const child = spawn(process.execPath, args, { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    child.stdout.on('data', (d) => (out += d));
    child.on('error', reject);
    child.on('close', (code) => {
      if (code !== 0) reject(new Error(`bench/math.js exited with ${code}`));
      else resolvePromise(JSON.parse(out));
    });
  });
}

const f = (x, d = 1) => (x === null || x === undefined ? '—' : x.toFixed(d));
const kb = (b) => (b / 1024).toFixed(2);

function mathSection(rows) {
  const libs = ['gyrogl', 'gl-matrix', 'ogl', 'three'];
  const lines = [
    '| operation | gyrogl ns/op | gl-matrix | OGL | three.js | fastest peer | gyrogl speed vs fastest peer | allocates (gyrogl / gl-matrix / OGL / three.js) |',
    '|---|---:|---:|---:|---:|---|---:|---|',
  ];
  for (const r of rows) {
    const cell = (l) => (r.ns[l] === undefined ? 'n/a' : f(r.ns[l]));
    const alloc = libs.map((l) => (r.alloc[l] === undefined ? 'n/a' : r.alloc[l] === null ? '?' : r.alloc[l] >= 1 ? `yes (${r.alloc[l].toFixed(0)} B/op)` : 'no')).join(' / ');
    lines.push(`| ${r.label} | ${cell('gyrogl')} | ${cell('gl-matrix')} | ${cell('ogl')} | ${cell('three')} | ${r.fastestPeer} | ${r.speedup.toFixed(2)}× | ${alloc} |`);
  }
  const disagree = rows.flatMap((r) => Object.entries(r.agreement).filter(([, ok]) => !ok).map(([l]) => `${r.label}: ${l} (error ${r.deviations[l].toExponential(1)})`));
  return { table: lines.join('\n'), disagree };
}

function renderSection(render) {
  const lines = [
    `| N | library | JS ms/frame (median) | × OGL | × raw | frame ms (timed, ${render.range}-vertex range) | fps (timed) | fps, full airplane | draw calls | GL error | frames |`,
    '|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---:|',
  ];
  for (const n of Object.keys(render.meshes)) {
    const m = render.meshes[n];
    for (const lib of RENDER_LIBS) {
      const r = m[lib];
      lines.push(`| ${n} | ${lib} | ${f(r.jsMs, 3)} | ${f(r.jsMs / m.ogl.jsMs, 2)} | ${f(r.jsMs / m.raw.jsMs, 2)} | ${f(r.frameMs, 2)} | ${f(r.fps)} | ${f(r.fullFps, 2)} | ${r.draws ?? '—'} | ${r.glError === 0 ? 'none' : r.glError} | ${r.frames} |`);
    }
  }
  const inst = render.instanced;
  const ilines = [
    `| N | library | JS ms/frame (median) | × OGL | × three.js | frame ms (timed) | fps (timed) | fps, full airplanes | draw calls | GL error | frames |`,
    '|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---:|',
  ];
  for (const lib of INSTANCED_LIBS) {
    const r = inst.libs[lib];
    ilines.push(`| ${inst.n} | ${lib} | ${f(r.jsMs, 3)} | ${f(r.jsMs / inst.libs.ogl.jsMs, 2)} | ${f(r.jsMs / inst.libs.three.jsMs, 2)} | ${f(r.frameMs, 2)} | ${f(r.fps)} | ${f(r.fullFps, 3)} | ${r.draws ?? '—'} | ${r.glError === 0 ? 'none' : r.glError} | ${r.frames} |`);
  }
  return { table: lines.join('\n'), instanced: ilines.join('\n') };
}

function goalsSection({ math, render, size }) {
  const out = [];
  if (math) {
    for (const r of math) {
      const met = r.speedup >= GOALS.mathSpeedup;
      const a = r.alloc.gyrogl;
      const allocMissed = a !== null && a >= 1;
      out.push(`- Math, ${r.label}: gyrogl ${f(r.ns.gyrogl)} ns/op vs ${r.fastestPeer} ${f(r.ns[r.fastestPeer])} ns/op = ${r.speedup.toFixed(2)}× — **${met ? 'met' : 'missed'}** (goal ≥ 1.00×). No allocation: ${a === null ? '**not checked** (no --expose-gc)' : allocMissed ? `**missed** (${a.toFixed(0)} bytes per operation)` : '**met**'}.`);
      if ((!met || allocMissed) && DIAGNOSIS[r.id]) out.push(`  - Why: ${DIAGNOSIS[r.id]}`);
    }
  }
  if (render) {
    const m = render.meshes[1000];
    if (m) {
      const vsOgl = m.gyrogl.jsMs / m.ogl.jsMs;
      const vsRaw = m.gyrogl.jsMs / m.raw.jsMs;
      out.push(`- Rendering, N = 1,000, JS time ≤ 0.8× OGL: ${vsOgl.toFixed(2)}× (${f(m.gyrogl.jsMs, 3)} vs ${f(m.ogl.jsMs, 3)} ms) — **${vsOgl <= GOALS.renderVsOgl ? 'met' : 'missed'}**.`);
      if (vsOgl > GOALS.renderVsOgl) out.push(`  - Why: ${DIAGNOSIS.renderVsOgl}`);
      out.push(`- Rendering, N = 1,000, JS time ≤ 1.25× the raw loop: ${vsRaw.toFixed(2)}× (${f(m.gyrogl.jsMs, 3)} vs ${f(m.raw.jsMs, 3)} ms) — **${vsRaw <= GOALS.renderVsRaw ? 'met' : 'missed'}**.`);
      if (vsRaw > GOALS.renderVsRaw) out.push(`  - Why: ${DIAGNOSIS.renderVsRaw}`);
    }
    const i = render.instanced.libs;
    out.push(`- Instancing: gyrogl draws ${render.instanced.n} airplanes in ${i.gyrogl.draws ?? '?'} draw call(s) per frame — **${i.gyrogl.draws === 1 ? 'met' : 'missed'}**; JS time ${f(i.gyrogl.jsMs, 3)} ms vs OGL ${f(i.ogl.jsMs, 3)} ms (${f(i.gyrogl.jsMs / i.ogl.jsMs, 2)}×) and three.js ${f(i.three.jsMs, 3)} ms (${f(i.gyrogl.jsMs / i.three.jsMs, 2)}×).`);
    if (i.gyrogl.jsMs > i.three.jsMs) out.push(`  - Why slower than three.js: ${DIAGNOSIS.instancedVsThree}`);
  }
  if (size) {
    const g = (set) => size.find((r) => r.set === set && r.lib === 'gyrogl');
    const gm = g('math');
    const gc = g('core');
    out.push(`- Size, gyrogl/math ≤ 5 KB min+gzip: ${kb(gm.gzipBytes)} KB — **${gm.gzipBytes <= GOALS.mathKB * 1024 ? 'met' : 'missed'}**.`);
    if (gm.gzipBytes > GOALS.mathKB * 1024) out.push(`  - Why: ${DIAGNOSIS.mathKB}`);
    out.push(`- Size, core set ≤ 15 KB min+gzip: ${kb(gc.gzipBytes)} KB — **${gc.gzipBytes <= GOALS.coreKB * 1024 ? 'met' : 'missed'}**.`);
    if (gc.gzipBytes > GOALS.coreKB * 1024) out.push(`  - Why: ${DIAGNOSIS.coreKB}`);
  }
  return out.join('\n');
}

let results;
if (fromJson) {
  results = JSON.parse(readFileSync(resolve(here, 'results.json'), 'utf8'));
} else {
  const started = Date.now();
  results = {
    date: new Date().toISOString(),
    quick,
    machine: { cpu: os.cpus()[0].model, cores: os.cpus().length, memoryGB: +(os.totalmem() / 2 ** 30).toFixed(1), platform: `${os.type()} ${os.release()} ${os.arch()}`, loadavgAtStart: os.loadavg() },
    node: process.version,
    chrome: null,
    math: null,
    render: null,
    size: null,
  };

  if (only.includes('math')) {
    log('math (Node) ...');
    results.math = await runMathChild();
    for (const r of results.math) log(`  ${r.label}: gyrogl ${f(r.ns.gyrogl)} ns, ${r.fastestPeer} ${f(r.ns[r.fastestPeer])} ns (${r.speedup.toFixed(2)}×)`);
  }
  if (only.includes('render')) {
    log('rendering (headless Chrome) ...');
    results.render = await runRender({ quick, log });
    results.chrome = results.render.chrome;
  }
  if (only.includes('size')) {
    log('size (Vite library mode, gzip -9) ...');
    results.size = await runSize({ log });
  }
  results.machine.loadavgAtEnd = os.loadavg();
  results.seconds = (Date.now() - started) / 1000;
}

const md = [];
md.push('# gyrogl benchmarks');
md.push('');
md.push(`Written by \`npm run bench${results.quick ? ' -- --quick' : ''}\` on ${results.date}${results.quick ? ' (QUICK run: few samples, numbers are rough)' : ''}, in ${results.seconds.toFixed(0)} s.`);
md.push('');
md.push(`- Machine: ${results.machine.cpu}, ${results.machine.cores} cores, ${results.machine.memoryGB} GB, ${results.machine.platform}; load average ${results.machine.loadavgAtStart.map((x) => x.toFixed(1)).join(' / ')} at the start, ${results.machine.loadavgAtEnd.map((x) => x.toFixed(1)).join(' / ')} at the end (other jobs share the machine: medians and alternation keep the comparison fair, not the absolute numbers steady).`);
md.push(`- Node ${results.node}; ${results.chrome ?? 'Chrome not run'} (headless, SwiftShader WebGL 2 through ANGLE).`);
md.push('- Peers: gl-matrix 3.4.4, OGL 1.0.11, three.js r187.');
md.push('');
if (results.math) {
  const s = mathSection(results.math);
  const r0 = results.math[0];
  md.push('## 1. Math (Node)');
  md.push('');
  md.push(`Each sample is a loop of ${r0.opsPerSample} operations over pre-built inputs (a compiled function per library and operation, so that no call site is shared); a round takes the median of ${r0.samplesPerRound} samples per library, the libraries in a rotated order each round; the table shows the median of ${r0.rounds} rounds in ns per operation. Speed vs fastest peer > 1 means gyrogl is faster. Allocation: used-heap growth over 20,000 operations after gc() (young generation 64 MB, so no collection hides it), least of 5 trials; "yes" from 1 byte per operation. Every library's result is checked against an independent closed form first.`);
  md.push('');
  md.push(s.table);
  md.push('');
  md.push('Notes: OGL and gyrogl interpolate in place (`q.copy(a).slerp(b, t)`); three.js uses `slerpQuaternions(a, b, t)`; three.js inverts in place (`m.copy(a).invert()`); vec3 ops on objects are `o.copy(v).applyMatrix4(m)` (gl-matrix: `vec3.transformMat4(o, v, m)`); gl-matrix takes Euler angles in degrees and has no Euler-from-matrix.');
  if (s.disagree.length) md.push(`\n**Results that disagree with the closed form** (largest error relative to max(1, |value|); float32 gl-matrix is allowed 1e-5, the others 1e-9): ${s.disagree.join('; ')}. The timing of such a row still stands, but that library does not compute the same thing.`);
  md.push('');
}
if (results.render) {
  const s = renderSection(results.render);
  md.push('## 2. Rendering (headless Chrome, SwiftShader)');
  md.push('');
  md.push(`N textured airplanes (assets/airplane.json, 5,160 vertices, and assets/airplane.png), each turning about y every frame (\`mesh.rotation.y = t · rate\`), one shared geometry, program and texture, the same GLSL for every library; default renderer settings (frustum culling and sorting on). One page per library, the pages alternate in rounds. JS time = update + render of one frame; the frame then waits for the GPU (gl.finish and a 1-pixel readPixels: Chrome's gl.finish alone returns before SwiftShader has drawn). The timed frames draw only the first ${results.render.range} vertices of the airplane (setDrawRange: the same JS and WebGL calls, a 143rd of the vertex work), because SwiftShader needs about 0.7 s of CPU per 1,000 full airplanes on this machine — the same for every library — and 200-frame medians of full frames would take hours; "fps, full airplane" times a few full frames.${results.quick ? ' (--quick: no full-airplane frames.)' : ''} The raw loop is hand-written WebGL 2: state set once, then per airplane its modelView and normal matrices and the draw call.`);
  md.push('');
  md.push(s.table);
  md.push('');
  md.push(`### Instancing: ${results.render.instanced.n} airplanes in one draw call`);
  md.push('');
  md.push('gyrogl: `InstancedMesh` with `instancePosition` and `instanceQuaternion` (each frame: Euler → quaternion per instance, `setQuaternionAt`). OGL: its `InstancedMesh` with an `instanceMatrix` attribute (Euler → quaternion → `Mat4.compose` → `toArray`). three.js: `InstancedMesh.setMatrixAt` (Euler → quaternion → `Matrix4.compose`).');
  md.push('');
  md.push(s.instanced);
  md.push('');
  const problems = [];
  for (const [n, m] of Object.entries(results.render.meshes)) for (const [lib, r] of Object.entries(m)) if (r.problems.length) problems.push(`${lib} N=${n}: ${r.problems.join(' | ')}`);
  for (const [lib, r] of Object.entries(results.render.instanced.libs)) if (r.problems.length) problems.push(`${lib} instanced: ${r.problems.join(' | ')}`);
  if (problems.length) md.push(`Page errors or warnings: ${problems.join('; ')}\n`);
}
if (results.size) {
  md.push('## 3. Size (min+gzip)');
  md.push('');
  md.push('Each set is an entry module re-exporting the names, built with Vite 8 library mode (ES module, tree-shaken, fully minified), gzipped with node:zlib level 9.');
  md.push('');
  md.push(sizeTable(results.size));
  md.push('');
}
md.push('## Goals');
md.push('');
md.push(goalsSection(results));
md.push('');

if (onlyArg) {
  log(md.join('\n'));
} else {
  writeFileSync(resolve(here, 'RESULTS.md'), md.join('\n'));
  if (!fromJson) writeFileSync(resolve(here, 'results.json'), JSON.stringify(results, null, 1) + '\n');
  log(`wrote bench/RESULTS.md and bench/results.json in ${results.seconds.toFixed(0)} s`);
}
