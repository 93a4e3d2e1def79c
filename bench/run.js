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
import { runSize, sizeTable, fileTable } from './size.js';
import { median } from './median.js';

const here = dirname(fileURLToPath(import.meta.url));
const quick = process.argv.includes('--quick');
const onlyArg = process.argv.find((a) => a.startsWith('--only='));
// --from-json: rewrite RESULTS.md from bench/results.json without measuring again.
const fromJson = process.argv.includes('--from-json');
// --merge (with --only): measure the subset again, keep the other sections of
// bench/results.json, and write both files.
const merge = process.argv.includes('--merge');
const only = onlyArg ? onlyArg.slice(7).split(',') : ['math', 'render', 'size'];
const log = (s) => console.log(s);

// The project's speed and size goals: each math operation at least as fast as the fastest peer
// (at least 0.9× in the mixed mode); rendering JS time at most 0.8× OGL's and 2× a hand-written
// WebGL loop's; the math classes at most 9 KB and the core set at most 20 KB, min+gzip.
const GOALS = { mathSpeedup: 1.0, mathMixed: 0.9, renderVsOgl: 0.8, renderVsRaw: 2.0, mathClassesKB: 9, coreKB: 20 };

// Why the missed goals are missed: found by profiling (node --cpu-prof, Chrome CPU profiles
// through puppeteer) and by experiments on copies of src/ under /tmp; math texts re-checked
// at commit 0767b0b (2026-12-13), rendering and size texts after the core fixes.
// Printed under a goal only while that goal is missed; re-check when the code changes.
const DIAGNOSIS = {
  'mat4.multiply':
    "One textbook body for every matrix (64 products, a column of b at a time); the affine shortcut (36 products) it replaced won 5–10% on affine × affine only while nothing else was multiplied, and cost 15–25% on projective matrices and in the mixed mode. The fresh row's fastest peer is gl-matrix on its own Float32Arrays, and the gap is the storage, not the code: gl-matrix's multiply copied into the bench and run on gyrogl's Mat4s (an Array of doubles, as OGL's Mat4, which the OGL-compatible API keeps) takes 22–23 ns, the same as gyrogl, OGL and three.js, against 18–19 ns on Float32Arrays (three quick runs each, 2026-12-17). In the mixed mode, where gl-matrix's function has also seen plain arrays, gyrogl is the fastest but for three.js.",
  'mat4.multiplyProjective':
    'A perspective matrix times a model matrix (the viewProjection product): the same single body as the affine row, so the two rows now measure the same code on different numbers.',
  'quat.random':
    "The allocation is V8's Math.random: it returns a new 16-byte heap number on every call (a bare loop of three Math.random() calls and nothing else measured 48.9 B per iteration, Node 20, 2026-12-17), so three.js's random() shows the same 48 B. With a seeded JavaScript generator passed as randomQuat's second argument, the same loop measured 9 B per call.",
  'mat4.invert': 'Affine inputs take the 3×3 adjugate path (about half the products); within the noise of OGL if this row misses.',
  'mat4.invertProjective':
    'The general inverse is adj(m)/det (the same Laplace expansion as OGL) after the failed affine test; a determinant whose reciprocal is unsafe goes to a helper that rescales m by a power of two. Its range bounds are imported from src/math/rangeSafe.js; module-local copies measured 19.1 against 20.4 ns and were removed for readability (docs/performance.md).',
  'mat4.compose':
    'Unchanged since it met the goal (`Mat4.compose` computes the doubled products once, as three.js does); runs spread 0.91–1.21× against three.js with the same code, a tie within the noise.',
  'mat4.decompose':
    'Now one function: Shepperd\'s method on the scaled columns, one square root and one division, fast path for column lengths in [2^-150, 2^150] (870ec7c); the notification is a call of `q.onChange` where the old `instanceof Quat` cost more than the arithmetic. 1.08–1.11× gl-matrix in three full runs; gyrogl still does more (any finite scale, mirrors, a unit quaternion), so a miss here is noise.',
  'quat.fromEuler':
    "The textbook product of the three elementary half-angle quaternions (Math.sin/Math.cos of each half angle, docs/lesson.md#conversions); the former one-Math.tan-per-angle form was dropped for readability. A miss here is the cost of the three extra library calls.",
  'euler.fromMat4':
    "The textbook entries: Math.asin of the middle entry and Math.atan2 of two entries per outer angle. A pure rotation's unit columns (squared lengths within 1e-14 of 1) skip the three square roots of the rescale, and each order reads only its five entries; other matrices are normalised column by column (three.js assumes unit columns). Micro-benchmark (min of 60 alternated loops, loaded machine): 0.77 → 0.90–0.94× three.js.",
  'quat.slerp':
    'The weights drop the common 1/sin θ (the result is normalised anyway: one sine and two divisions fewer); the body is slerpInto in src/math/quatInterpolation.js. 1.08–1.14× three.js in full runs before the clean-up (docs/performance.md).',
  renderVsRaw:
    "Measured on 2026-12-24 (N = 1,000): 1.91× and then 1.93× raw in this session's two full runs, from 2.03× the run before. The change: a Transform keeps the sines and cosines of its rotation's half angles, so the bench's rotation.y = t · rate recomputes one pair instead of three (in Chrome, with a do-nothing WebGL context, the sync took 65 ns before and 35 ns after; the whole frame's JavaScript 221 → 184 ns per mesh), and Mesh.draw reads Mesh.prototype.draw once (9 ns a mesh). In two alternated runs of the old and new code (three pages each) the ratio went 1.93 → 1.77× and 1.80 → 1.64×. The ratio moves with the machine: the same code measured 1.64–2.28× raw in separate runs of one session (the code before it 1.80–2.50×), because gyrogl's per-mesh objects (about 30 cache lines a mesh: the node, its Euler, quaternion, position, scale, four matrices, children and callback arrays) must come back from memory while Chrome's WebGL calls run in between; the raw loop touches almost none. A test of that: the floor's loop given ten small per-mesh objects to read and write took 45 ns more a mesh in Chrome and 4 ns more in Node. What is left over the floor, in Chrome with a do-nothing context: the frustum test 21 ns a mesh (the floor does the same six planes), the sort check 10, the normal matrix 11, the uniform bookkeeping 6. Tried and not kept: uploading from one packed Float32Array in a second pass (slower), unrolled copies into the uniform data and in Mat4.copy (no gain in Chrome), and the earlier ones (skipping the camera's uniform stores in a run, an inlined affine frustum centre).",
  renderVsOgl:
    'Not expected: after the core fixes gyrogl measured 0.29× OGL\'s JS time at N = 1,000. A miss here means a regression in src/core; profile the gyrogl page first.',
  mathKB:
    "Measured per source file (the build's source map, list above). Quat.js is the largest (10.6 KB min against OGL's Quat + QuatFunc 3.9): besides input checks with errors that name the function, field and index, it now holds the rotation toolkit's methods, which are Quat methods by specification (fromUnitVectors, angleTo, rotateTowards, fromRotationVector/toRotationVector, pow, integrate, lookRotation: about 3.7 KB min with their exact near-opposite, near-zero and huge-input paths) and so cannot be tree-shaken; without them the eight classes measured 11.2 KB. Mat4 8.7 against 8.8, conventions.js 3.6 (all 24 Euler sequences and the exact near-lock path, which OGL does not have), Euler 3.5 against 2.2, Color 2.1 against 1.0 (named colours, parsing with errors), Vec4 2.0 against 1.0. 9 KB would need the toolkit moved out of Quat or about a third of the checks dropped, which the goals forbid.",
  instancedVsThree:
    'Per instance per frame gyrogl runs `euler.set` + `Quat.fromEuler` + `setQuaternionAt`; three.js runs `setFromEuler` + `compose` + `setMatrixAt`. `Quat.fromEuler` is now the closed form (about 41 ns, three.js\'s `setFromEuler` about 40 ns, see the math), so a remaining gap is in the Euler setter\'s notification and `setQuaternionAt`; not profiled again.',
  coreKB:
    "Measured per source file (list above). Against OGL the extra is in Quat (+6.7 KB min: the rotation toolkit's methods and the checks, see the math classes), Program (+2.8: uniform type checks, cached uploads, compile and link errors with numbered source), Geometry (+3.0: attribute validation naming the attribute and index), conventions.js (+3.6, needed by Euler for reorder and the exact near-lock path), Orbit (+1.7), Texture (+0.8) and the renderer (GLState.js + Renderer.js + RenderList.js + ResourceRegistry.js: 11.1 KB min against OGL's Renderer 7.4: the resource registry, automatic context-loss restore with the replay of direct settings, and the forwarding methods that keep the public API on Renderer after the split). 20 KB would need dropping the validation, the context-loss restore or the toolkit.",
};

// One process per mode: the mixed mode's preparation must not reach the fresh timings.
function runMathChild(mode) {
  return new Promise((resolvePromise, reject) => {
    const args = ['--expose-gc', '--min-semi-space-size=64', '--max-semi-space-size=64', resolve(here, 'math.js'), '--json'];
    if (quick) args.push('--quick');
    if (mode === 'mixed') args.push('--mixed');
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

const MATH_PROCESSES = quick ? 1 : 5;

/**
 * One table from several processes of the same mode: per operation and library the median
 * ns/op, the largest allocation and every agreement check; the fastest peer chosen again.
 */
function mergeMathRuns(runs) {
  const rows = runs[0].rows.map((row) => {
    const same = runs.map((run) => run.rows.find((r) => r.id === row.id));
    const libs = Object.keys(row.ns);
    const ns = Object.fromEntries(libs.map((l) => [l, median(same.map((r) => r.ns[l]))]));
    const alloc = Object.fromEntries(libs.map((l) => [l, same.some((r) => r.alloc[l] === null) ? null : Math.max(...same.map((r) => r.alloc[l]))]));
    const agreement = Object.fromEntries(libs.map((l) => [l, same.every((r) => r.agreement[l])]));
    const deviations = Object.fromEntries(libs.map((l) => [l, Math.max(...same.map((r) => r.deviations[l]))]));
    const peers = libs.filter((l) => l !== 'gyrogl');
    const fastestPeer = peers.reduce((a, b) => (ns[a] <= ns[b] ? a : b));
    return { ...row, ns, alloc, agreement, deviations, fastestPeer, speedup: ns[fastestPeer] / ns.gyrogl, processes: runs.length };
  });
  return { ...runs[0], rows };
}


const f = (x, d = 1) => (x === null || x === undefined ? '—' : x.toFixed(d));
const kb = (b) => (b / 1024).toFixed(2);

function mathSection({ fresh, mixed }) {
  const libs = ['gyrogl', 'gl-matrix', 'ogl', 'three'];
  const lines = [
    '| operation | fresh: gyrogl ns/op | gl-matrix | OGL | three.js | vs fastest peer | mixed: gyrogl ns/op | gl-matrix | OGL | three.js | vs fastest peer | allocates, mixed (gyrogl / gl-matrix / OGL / three.js) |',
    '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|',
  ];
  const cells = (r) => libs.map((l) => (r.ns[l] === undefined ? 'n/a' : f(r.ns[l]))).join(' | ');
  const vs = (r) => `${r.speedup.toFixed(2)}× (${r.fastestPeer})`;
  for (const r of fresh.rows) {
    const m = mixed.rows.find((x) => x.id === r.id);
    const alloc = libs.map((l) => (m.alloc[l] === undefined ? 'n/a' : m.alloc[l] === null ? '?' : m.alloc[l] >= 1 ? `yes (${m.alloc[l].toFixed(0)} B/op)` : 'no')).join(' / ');
    lines.push(`| ${r.label} | ${cells(r)} | ${vs(r)} | ${cells(m)} | ${vs(m)} | ${alloc} |`);
  }
  const disagree = [...fresh.rows, ...mixed.rows].flatMap((r) => Object.entries(r.agreement).filter(([, ok]) => !ok).map(([l]) => `${r.label}: ${l} (error ${r.deviations[l].toExponential(1)})`));
  return { table: lines.join('\n'), disagree: [...new Set(disagree)] };
}

function renderSection(render) {
  const lines = [
    `| N | library | JS ms/frame (median) | × OGL | × raw | × floor | frame ms (timed, ${render.range}-vertex range) | fps (timed) | fps, full airplane | draw calls | GL error | frames |`,
    '|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|',
  ];
  for (const n of Object.keys(render.meshes)) {
    const m = render.meshes[n];
    for (const lib of RENDER_LIBS) {
      const r = m[lib];
      lines.push(`| ${n} | ${lib} | ${f(r.jsMs, 3)} | ${f(r.jsMs / m.ogl.jsMs, 2)} | ${f(r.jsMs / m.raw.jsMs, 2)} | ${m.floor ? f(r.jsMs / m.floor.jsMs, 2) : '—'} | ${f(r.frameMs, 2)} | ${f(r.fps)} | ${f(r.fullFps, 2)} | ${r.draws ?? '—'} | ${r.glError === 0 ? 'none' : r.glError} | ${r.frames} |`);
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
  // Each page's median where a library had several pages (older results have none).
  const spread = Object.entries(render.meshes)
    .filter(([, m]) => m.gyrogl.jsMsPages && m.gyrogl.jsMsPages.length > 1)
    .map(([n, m]) => `N = ${n}: ${RENDER_LIBS.map((lib) => `${lib} ${m[lib].jsMsPages.map((x) => f(x, 3)).join(' / ')}`).join('; ')}`);
  return { table: lines.join('\n'), instanced: ilines.join('\n'), spread };
}

function goalsSection({ math, render, size }) {
  const out = [];
  if (math) {
    for (const r of math.mixed.rows) {
      const fr = math.fresh.rows.find((x) => x.id === r.id);
      const met = r.speedup >= GOALS.mathMixed;
      const a = r.alloc.gyrogl;
      const allocMissed = a !== null && a >= 1;
      out.push(`- Math, ${r.label}, mixed: gyrogl ${f(r.ns.gyrogl)} ns/op vs ${r.fastestPeer} ${f(r.ns[r.fastestPeer])} ns/op = ${r.speedup.toFixed(2)}× — **${met ? 'met' : 'missed'}** (goal ≥ ${GOALS.mathMixed.toFixed(2)}×; fresh ${fr.speedup.toFixed(2)}× vs ${fr.fastestPeer}). No allocation: ${a === null ? '**not checked** (no --expose-gc)' : allocMissed ? `**missed** (${a.toFixed(0)} bytes per operation)` : '**met**'}.`);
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
      out.push(`- Rendering, N = 1,000, JS time ≤ ${GOALS.renderVsRaw.toFixed(1)}× the raw loop: ${vsRaw.toFixed(2)}× (${f(m.gyrogl.jsMs, 3)} vs ${f(m.raw.jsMs, 3)} ms) — **${vsRaw <= GOALS.renderVsRaw ? 'met' : 'missed'}**; three.js ${f(m.three.jsMs / m.raw.jsMs, 2)}×.${m.floor ? ` Against the floor (raw plus the per-mesh math, ${f(m.floor.jsMs, 3)} ms, ${f(m.floor.jsMs / m.raw.jsMs, 2)}× raw): gyrogl ${f(m.gyrogl.jsMs / m.floor.jsMs, 2)}×, three.js ${f(m.three.jsMs / m.floor.jsMs, 2)}×.` : ''}`);
      if (vsRaw > GOALS.renderVsRaw) out.push(`  - Why: ${DIAGNOSIS.renderVsRaw}`);
    }
    const i = render.instanced.libs;
    out.push(`- Instancing: gyrogl draws ${render.instanced.n} airplanes in ${i.gyrogl.draws ?? '?'} draw call(s) per frame — **${i.gyrogl.draws === 1 ? 'met' : 'missed'}**; JS time ${f(i.gyrogl.jsMs, 3)} ms vs OGL ${f(i.ogl.jsMs, 3)} ms (${f(i.gyrogl.jsMs / i.ogl.jsMs, 2)}×) and three.js ${f(i.three.jsMs, 3)} ms (${f(i.gyrogl.jsMs / i.three.jsMs, 2)}×).`);
    if (i.gyrogl.jsMs > i.three.jsMs) out.push(`  - Why slower than three.js: ${DIAGNOSIS.instancedVsThree}`);
  }
  if (size) {
    const g = (set) => size.find((r) => r.set === set && r.lib === 'gyrogl');
    const gm = g('math classes');
    const gc = g('core');
    out.push(`- Size, the math classes (Vec2, Vec3, Vec4, Mat3, Mat4, Quat, Euler, Color) ≤ ${GOALS.mathClassesKB} KB min+gzip: ${kb(gm.gzipBytes)} KB — **${gm.gzipBytes <= GOALS.mathClassesKB * 1024 ? 'met' : 'missed'}** (all of gyrogl/math: ${kb(g('math').gzipBytes)} KB).`);
    if (gm.gzipBytes > GOALS.mathClassesKB * 1024) out.push(`  - Why: ${DIAGNOSIS.mathKB}`);
    out.push(`- Size, core set ≤ ${GOALS.coreKB} KB min+gzip: ${kb(gc.gzipBytes)} KB — **${gc.gzipBytes <= GOALS.coreKB * 1024 ? 'met' : 'missed'}**.`);
    if (gc.gzipBytes > GOALS.coreKB * 1024) out.push(`  - Why: ${DIAGNOSIS.coreKB}`);
  }
  return out.join('\n');
}

let results;
if (fromJson) {
  results = JSON.parse(readFileSync(resolve(here, 'results.json'), 'utf8'));
} else {
  const kept = merge ? JSON.parse(readFileSync(resolve(here, 'results.json'), 'utf8')) : null;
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
    results.math = {};
    for (const mode of ['fresh', 'mixed']) {
      // Several processes per mode, their medians merged: one process's code layout can move
      // a single library's row by ±20% (measured: the same code 17 or 23 ns from run to run).
      const runs = [];
      for (let k = 0; k < MATH_PROCESSES; k++) runs.push(await runMathChild(mode));
      results.math[mode] = mergeMathRuns(runs);
      for (const r of results.math[mode].rows) log(`  ${mode} ${r.label}: gyrogl ${f(r.ns.gyrogl)} ns, ${r.fastestPeer} ${f(r.ns[r.fastestPeer])} ns (${r.speedup.toFixed(2)}×)`);
    }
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
  if (kept) {
    // The sections not measured now come from the earlier run; say so in the header.
    for (const key of ['math', 'render', 'size']) if (!only.includes(key)) results[key] = kept[key];
    if (!only.includes('render')) results.chrome = kept.chrome;
    results.merged = { sections: only, earlier: { date: kept.date, seconds: kept.seconds, loadavgAtStart: kept.machine.loadavgAtStart, loadavgAtEnd: kept.machine.loadavgAtEnd } };
  }
}

const md = [];
md.push('# gyrogl benchmarks');
md.push('');
md.push('Why the few fast paths in src/ exist, what each measured and what was tried and removed: [docs/performance.md](../docs/performance.md).');
md.push('');
md.push(`Written by \`npm run bench${results.quick ? ' -- --quick' : ''}\` on ${results.date}${results.quick ? ' (QUICK run: few samples, numbers are rough)' : ''}, in ${results.seconds.toFixed(0)} s.`);
md.push('');
if (results.merged) {
  const e = results.merged.earlier;
  md.push(`(Sections ${results.merged.sections.join(', ')} measured again at ${results.date} by \`--only=${results.merged.sections.join(',')} --merge\`, the machine and load figures below are that run's; the other sections are from the run of ${e.date} (${e.seconds.toFixed(0)} s, load ${e.loadavgAtStart.map((x) => x.toFixed(1)).join(' / ')} at the start, ${e.loadavgAtEnd.map((x) => x.toFixed(1)).join(' / ')} at the end).)`);
  md.push('');
}
md.push(`- Machine: ${results.machine.cpu}, ${results.machine.cores} cores, ${results.machine.memoryGB} GB, ${results.machine.platform}; load average ${results.machine.loadavgAtStart.map((x) => x.toFixed(1)).join(' / ')} at the start, ${results.machine.loadavgAtEnd.map((x) => x.toFixed(1)).join(' / ')} at the end (other jobs share the machine: medians and alternation keep the comparison fair, not the absolute numbers steady).`);
md.push(`- Node ${results.node}; ${results.chrome ?? 'Chrome not run'} (headless, SwiftShader WebGL 2 through ANGLE).`);
md.push('- Peers: gl-matrix 3.4.4, OGL 1.0.11, three.js r187.');
md.push('');
if (results.math) {
  const s = mathSection(results.math);
  const r0 = results.math.fresh.rows[0];
  md.push('## 1. Math (Node)');
  md.push('');
  md.push(`Each sample is a loop of ${r0.opsPerSample} operations over pre-built inputs, which one gc() first moves out of the young generation as a real program's long-lived data is (a compiled function per library and operation, so that no call site is shared); a round takes the median of ${r0.samplesPerRound} samples per library, the libraries in a rotated order each round; the table shows the median of ${r0.rounds} rounds in ns per operation${r0.processes > 1 ? `, and then the median over ${r0.processes} processes per mode (the code layout of one process can move one library's row by ±20%; allocation: the largest of the processes)` : ''}. Speed vs fastest peer > 1 means gyrogl is faster. Allocation: used-heap growth over 20,000 operations after gc() (young generation 64 MB, so no collection hides it), least of 5 trials; "yes" from 1 byte per operation. Every library's result is checked against an independent closed form first. Two modes, each in a process of its own: **fresh**, each operation timed where only the operations timed before it have run; **mixed**, as in a real program: before anything is timed, every operation of every library runs once on its library's objects and once on plain arrays (gyrogl, gl-matrix, OGL; three.js's methods take its objects only), in a shuffled order, so the engine's type feedback inside each library has seen both.${results.math.mixed.skipped.length ? ` Plain-array passes that cannot run (a method called on an input) were skipped: ${results.math.mixed.skipped.join(', ')}.` : ''}`);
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
  md.push(`N textured airplanes (assets/airplane.json, 5,160 vertices, and assets/airplane.png), each turning about y every frame (\`mesh.rotation.y = t · rate\`), one shared geometry, program and texture, the same GLSL for every library; default renderer settings (frustum culling and sorting on). Three pages per library at N = 100 and 1,000 (one at 10,000); every round times every page of every library, in a rotated order, and a library's JS time is the median of its pages' medians (one page's code layout alone can move its time by ±15%; the page medians are listed below the table). JS time = update + render of one frame; the frame then waits for the GPU (gl.finish and a 1-pixel readPixels: Chrome's gl.finish alone returns before SwiftShader has drawn). The timed frames draw only the first ${results.render.range} vertices of the airplane (setDrawRange: the same JS and WebGL calls, a 143rd of the vertex work), because SwiftShader needs about 0.7 s of CPU per 1,000 full airplanes on this machine — the same for every library — and 200-frame medians of full frames would take hours; "fps, full airplane" times a few full frames.${results.quick ? ' (--quick: no full-airplane frames.)' : ''} The raw loop is hand-written WebGL 2: state set once, then per airplane its modelView and normal matrices and the draw call. The floor is the raw loop plus, per airplane, the math any scene graph does, written out without a library (bench/pages/scene-floor.js): Euler angles to a quaternion, the TRS matrix, the general modelView product, the normal matrix by cofactors, the bounding-sphere frustum test, the sort depth and the float32 copies.`);
  md.push('');
  md.push(s.table);
  md.push('');
  if (s.spread.length) {
    md.push(`JS ms/frame, the median of each page: ${s.spread.join('. ')}.`);
    md.push('');
  }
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
  if (results.size[0].byFile) {
    md.push('Where the minified bytes are, per source file (from the build\'s source map), gyrogl and OGL:');
    md.push('');
    md.push(fileTable(results.size.filter((r) => (r.lib === 'gyrogl' || r.lib === 'ogl') && (r.set === 'math classes' || r.set === 'core'))));
    md.push('');
  }
}
md.push('## Goals');
md.push('');
md.push(goalsSection(results));
md.push('');

if (onlyArg && !merge) {
  log(md.join('\n'));
} else {
  writeFileSync(resolve(here, 'RESULTS.md'), md.join('\n'));
  if (!fromJson) writeFileSync(resolve(here, 'results.json'), JSON.stringify(results, null, 1) + '\n');
  log(`wrote bench/RESULTS.md and bench/results.json in ${results.seconds.toFixed(0)} s`);
}
