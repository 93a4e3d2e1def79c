// Write the code: the student writes the lesson's functions in the page (CodeMirror), Run
// draws the result beside a ghost of the reference, Check runs the function on at least 20
// cases in a worker (runner.js) and the page judges the values (verdict.js). The exercises
// are in catalog.js, what Run draws in pictures.js. Test hook: window.exercises.
import { startDemo, showNotice } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { ghostAirplane } from '../common/ghost.js';
import { solidProgram } from '../common/solid.js';
import { fmt } from '../common/format.js';
import { el } from '../common/dom.js';
import { Mesh, Transform, Cone, Cylinder, Color } from '../../src/index.js';
import { EXERCISES, exerciseById } from './catalog.js';
import { PICTURES } from './pictures.js';
import { judge, casesOf } from './verdict.js';
import { runInWorker, LIMIT_MS } from './runner.js';
import { createEditor } from './editor.js';
import { createStore, validCode, MAX_CODE } from './storage.js';
import { TEXT, failureText } from './texts.js';
import { firstSyntaxError } from './syntax.js';
import './exercises.css';

const only = (...ids) => (s) => ids.includes(s.exercise);
const deg = (en, zh) => ({ en: `${en} (°)`, zh: `${zh}（°）` });
const angleParam = (label, def, used, min = -180, max = 180) => ({ type: 'number', min, max, step: 1, default: def, label, visible: used });
const forEuler = only('yxz-matrix', 'euler-to-quat', 'rotate-vector', 'matrix-to-euler');
const forPair = only('quat-multiply', 'slerp');
const forAxisAngle = only('axis-angle');

const params = {
  exercise: { type: 'select', options: EXERCISES.map((e) => e.id), default: EXERCISES[0].id, gui: false },
  axis: { type: 'select', options: ['x', 'y', 'z'], default: 'y', label: { en: 'axis', zh: '轴' }, visible: only('rotation-matrices') },
  angle: angleParam(deg('angle', '角度'), 40, only('rotation-matrices')),
  alpha: angleParam(deg('α (yaw, about y)', 'α（偏航，绕 y）'), 30, forEuler),
  beta: angleParam(deg('β (pitch, about x)', 'β（俯仰，绕 x）'), 20, forEuler, -90, 90),
  gamma: angleParam(deg('γ (roll, about z)', 'γ（横滚，绕 z）'), 10, forEuler),
  ux: { type: 'number', min: -2, max: 2, step: 0.1, default: 1, label: { en: 'axis x', zh: '轴 x' }, visible: forAxisAngle },
  uy: { type: 'number', min: -2, max: 2, step: 0.1, default: 1, label: { en: 'axis y', zh: '轴 y' }, visible: forAxisAngle },
  uz: { type: 'number', min: -2, max: 2, step: 0.1, default: 0, label: { en: 'axis z', zh: '轴 z' }, visible: forAxisAngle },
  degrees: angleParam(deg('angle', '角度'), 60, forAxisAngle, -360, 360),
  turnA: angleParam(deg('a: turn about y', 'a：绕 y 转'), 50, forPair),
  turnB: angleParam(deg('b: turn about x', 'b：绕 x 转'), -40, forPair),
  t: { type: 'number', min: 0, max: 1, step: 0.01, default: 0.5, label: { en: 't (slerp)', zh: 't（插值参数）' }, visible: only('slerp') },
  time: { type: 'number', min: 0, max: 8, step: 0.01, default: 0.3, label: { en: 'time t (s)', zh: '时间 t（秒）' }, visible: only('spinning-top') },
  // A shared link's code (see share()); read once at load and checked by validCode (at most
  // MAX_CODE characters, no control characters), then cleared from the hash.
  code: { type: 'text', default: '', gui: false },
};

let scene3d = null; // { airplane, ghost, top, topGhost } once WebGL is up
/** The last Run: the exercise, the calls and the values, to draw while the inputs stay the same. */
let lastRun = null;
/** Exercises the student has pressed Run on: their picture follows the sliders. */
const following = new Set();
let currentId = null;

const demo = startDemo({
  name: 'exercises',
  text: TEXT.frame,
  params,
  view: { position: [3.4, 2.6, 7.2], target: [0, 0.2, 0], fov: 40, axesSize: 2.4 },
  async init(ctx) {
    const airplane = await loadAirplane(ctx.gl);
    const ghost = ghostAirplane(ctx.gl, airplane);
    const top = buildTop(ctx.gl, { color: '#f5a623', alpha: 1 });
    const topGhost = buildTop(ctx.gl, { color: '#2557d6', alpha: 0.35 });
    for (const m of [airplane, ghost, top, topGhost]) {
      m.matrixAutoUpdate = false;
      m.setParent(ctx.scene);
    }
    scene3d = { airplane, ghost, top, topGhost };
    return { mesh: airplane };
  },
  apply: (state) => drawPicture(state),
  readouts: (state, ctx) => readouts(state, ctx.t),
  formula: (state) => exerciseById(state.exercise)?.formula ?? '',
  poseText: (state) => poseWords(state),
});

/** A top: a cone standing on its tip, its own axis +y, and a stem. */
function buildTop(gl, { color, alpha }) {
  const program = solidProgram(gl, { color: new Color(color), alpha, twoSided: alpha < 1, transparent: alpha < 1, depthWrite: alpha === 1, cullFace: alpha === 1 ? gl.BACK : false });
  const root = new Transform();
  const cone = new Mesh(gl, { geometry: new Cone(gl, { radius: 0.6, height: 1.1, radialSegments: 9 }), program });
  cone.rotation.x = Math.PI;
  cone.position.y = 0.55;
  cone.setParent(root);
  const stem = new Mesh(gl, { geometry: new Cylinder(gl, { radiusTop: 0.06, radiusBottom: 0.09, height: 0.6, radialSegments: 12 }), program });
  stem.position.y = 1.4;
  stem.setParent(root);
  return root;
}

/** Sets a node's local matrix from three rows (any 3×3, drawn as it is). */
function setPose(node, rows, visible) {
  node.visible = visible;
  if (!rows) return;
  const m = node.matrix;
  m.set(rows[0][0], rows[1][0], rows[2][0], 0, rows[0][1], rows[1][1], rows[2][1], 0, rows[0][2], rows[1][2], rows[2][2], 0, 0, 0, 0, 1);
  node.worldMatrixNeedsUpdate = true;
}

function referencePose(exercise, state) {
  const picture = PICTURES[exercise.id];
  const calls = picture.calls(state);
  return { calls, rows: picture.pose(calls.map((args) => exercise.reference(...structuredClone(args))), calls) };
}

/** Whether the last Run was of this exercise's current code on these calls. */
const ranOn = (exercise, calls) => !!lastRun && lastRun.id === exercise.id && lastRun.code === editor.text && JSON.stringify(lastRun.calls) === JSON.stringify(calls);

/** The student's pose for these calls, or null (not run yet, other inputs, or not a matrix). */
const studentPose = (exercise, calls) => (ranOn(exercise, calls) ? lastRun.rows : null);

function drawPicture(state) {
  // The exercise came from the URL or demo.set: show it.
  if (state.exercise !== currentId && currentId !== null) show(state.exercise);
  if (!scene3d) return;
  const exercise = exerciseById(state.exercise);
  const picture = PICTURES[exercise.id];
  const ref = referencePose(exercise, state);
  const mine = studentPose(exercise, ref.calls);
  if (!ranOn(exercise, ref.calls) && following.has(exercise.id) && !running) queueMicrotask(() => run({ quiet: true }));
  const top = picture.model === 'top';
  setPose(scene3d.ghost, ref.rows, !top);
  setPose(scene3d.topGhost, ref.rows, top);
  setPose(scene3d.airplane, mine, !top && !!mine);
  setPose(scene3d.top, mine, top && !!mine);
}

// ---- the panel: list, statement, editor, buttons, result ----

// The page's language is the frame's (it sets <html lang> on every switch).
const lang = () => (document.documentElement.lang === 'zh-CN' ? 'zh' : 'en');
const t = (text) => (typeof text === 'string' ? text : text[lang()] ?? text.en);

const panel = /** @type {HTMLElement} */ (document.querySelector('.panel'));
const lead = /** @type {HTMLElement} */ (panel.querySelector('.lead'));
const section = el('section', { className: 'exercise' });
lead.after(section);
const listNav = section.appendChild(el('nav', { className: 'exercise-list' }));
const listTitle = listNav.appendChild(el('h2', { id: 'exercise-list-title' }));
listNav.setAttribute('aria-labelledby', 'exercise-list-title');
const listOl = listNav.appendChild(el('ol'));
const items = EXERCISES.map((e) => {
  const li = listOl.appendChild(el('li'));
  const button = li.appendChild(el('button', { type: 'button', className: 'exercise-item' }));
  button.dataset.exercise = e.id;
  button.addEventListener('click', () => open(e.id));
  return { exercise: e, button };
});
const title = section.appendChild(el('h2', { className: 'exercise-title' }));
const statement = section.appendChild(el('p', { className: 'statement' }));
const formulaBox = /** @type {HTMLElement} */ (panel.querySelector('.formula'));
section.appendChild(formulaBox);
const notesLine = section.appendChild(el('p', { className: 'notes-links' }));
const notesLink = el('a');
notesLine.append(notesLink);
const editorLabel = section.appendChild(el('p', { className: 'editor-label', id: 'editor-label' }));
const editorBox = section.appendChild(el('div', { className: 'editor' }));
const buttons = section.appendChild(el('div', { className: 'exercise-buttons' }));
const button = (id, action) => {
  const b = buttons.appendChild(el('button', { type: 'button', className: `exercise-${id}` }));
  b.addEventListener('click', action);
  return b;
};
const runButton = button('run', () => run());
const checkButton = button('check', () => check());
const resetButton = button('reset', () => reset());
const hintButton = button('hint', () => showHint());
const solutionButton = button('solution', () => showSolution());
const shareButton = button('share', () => share());
const result = section.appendChild(el('div', { className: 'result' }));
result.setAttribute('role', 'status');
result.setAttribute('aria-live', 'polite');
const hintsList = section.appendChild(el('ul', { className: 'hints' }));
const shareBox = section.appendChild(el('p', { className: 'share', hidden: true }));
const shareLabel = shareBox.appendChild(el('label', { htmlFor: 'share-link' }));
const shareInput = shareBox.appendChild(el('input', { id: 'share-link', type: 'text', readOnly: true }));

const store = createStore(() => showNotice(TEXT.storage));
/** Code loaded from a shared link: shown, but saved only once the student edits it. */
let fromLink = null;
let hintsShown = 0;
let lastVerdict = null;

const editor = createEditor(editorBox, {
  label: () => t(TEXT.editorLabel),
  onChange(text) {
    if (!currentId) return;
    if (fromLink !== null && text === fromLink) return;
    fromLink = null;
    store.saveCode(currentId, text);
    if (lastVerdict) showVerdict(null);
  },
});

function current() {
  return /** @type {import('./catalog.js').Exercise} */ (exerciseById(currentId));
}

/** Shows exercise `id`: its statement, its saved code (or the starter) and its picture. */
function show(id, code = null) {
  currentId = id;
  const e = current();
  fromLink = code;
  hintsShown = 0;
  lastRun = null;
  shareBox.hidden = true;
  editor.set(code ?? store.code(id) ?? e.starter);
  editor.mark(null);
  if (demo.state.exercise !== id) demo.set({ exercise: id });
  showVerdict(null);
  relabel();
}

async function open(id) {
  if (!exerciseById(id)) throw new RangeError(`exercises.open: no exercise "${id}"; expected one of ${EXERCISES.map((e) => e.id).join(', ')}`);
  show(id);
  await demo.ready;
}

function relabel() {
  const e = current();
  listTitle.textContent = t(TEXT.list);
  for (const { exercise, button: b } of items) {
    b.textContent = `${store.isSolved(exercise.id) ? '✓ ' : ''}${t(exercise.title)}`;
    if (exercise.id === currentId) b.setAttribute('aria-current', 'true');
    else b.removeAttribute('aria-current');
    b.classList.toggle('solved', store.isSolved(exercise.id));
  }
  title.textContent = t(e.title);
  statement.textContent = t(e.statement);
  notesLink.href = `../notes/#${e.notes}`;
  notesLink.textContent = t(TEXT.notes);
  editorLabel.textContent = t(TEXT.editorLabel);
  for (const [b, text] of [[runButton, TEXT.run], [checkButton, TEXT.check], [resetButton, TEXT.reset], [hintButton, TEXT.hint], [solutionButton, TEXT.solution], [shareButton, TEXT.share]]) b.textContent = t(text);
  shareLabel.textContent = t(TEXT.shareLabel);
  hintsList.replaceChildren(...e.hints.slice(0, hintsShown).map((h) => el('li', { textContent: t(h) })));
  hintButton.disabled = hintsShown >= e.hints.length;
  editor.relabel();
  if (lastVerdict) showVerdict(lastVerdict);
}

// The frame rewrites its own texts on a language switch; ours follow.
new MutationObserver(relabel).observe(document.documentElement, { attributes: true, attributeFilter: ['lang'] });

// ---- Run and Check ----

let running = null;

/** The RunResult of the worker as the hook's verdict (in the current language). */
function verdictOf(e, cases, r, code) {
  const msg = (text) => t(text);
  if (r.kind === 'timeout') return { passed: false, cases: 0, timedOut: true, error: { message: msg(TEXT.timeout(r.seconds)) } };
  if (r.kind === 'error' && r.uncaught && r.error.line === undefined) {
    // The browser gave no position (Firefox, for a worker's syntax error): the editor's parser finds it.
    const at = firstSyntaxError(code);
    if (at) return { passed: false, cases: 0, error: { message: /syntax/i.test(r.error.message) ? r.error.message : `SyntaxError: ${r.error.message}`, ...at } };
  }
  if (r.kind === 'error') return { passed: false, cases: 0, error: r.error };
  if (r.foreign) return { passed: false, cases: 0, error: { message: msg(TEXT.foreign(e.fn)) } };
  if (r.kind === 'missing') return { passed: false, cases: 0, error: { message: msg(TEXT.missing(e)) } };
  const v = judge(e, cases, r.outcomes);
  if (v.error) return { passed: false, cases: v.cases, error: { ...v.error, message: typeof v.error.message === 'string' ? v.error.message : msg(v.error.message) } };
  if (v.failure) {
    const { input, expected, got, hint } = v.failure;
    return { passed: false, cases: v.cases, failure: { input, expected, got, ...(hint ? { hint: msg(hint) } : {}) }, index: v.failure.index };
  }
  return { passed: true, cases: v.cases };
}

function busy(on) {
  for (const b of [runButton, checkButton]) b.disabled = on;
  section.classList.toggle('busy', on);
}

async function check() {
  const e = current();
  const cases = casesOf(e);
  busy(true);
  result.textContent = t(TEXT.checking);
  const code = editor.text;
  const r = await runInWorker({ name: e.fn, code, cases });
  busy(false);
  const v = verdictOf(e, cases, r, code);
  if (v.passed) {
    store.solve(e.id);
  }
  showVerdict(v);
  relabel();
  const { index: _index, ...hook } = v;
  return hook;
}

/** Runs the code on the picture's inputs and draws it; `quiet` keeps the result line. */
async function run({ quiet = false } = {}) {
  const e = current();
  const picture = PICTURES[e.id];
  const calls = picture.calls(demo.state);
  const code = editor.text;
  following.add(e.id);
  busy(true);
  running = runInWorker({ name: e.fn, code, cases: calls });
  const r = await running;
  running = null;
  busy(false);
  const v = verdictOf(e, calls, r, code);
  /** @type {{ ok: boolean, error?: string }} */
  let answer;
  if (v.error) {
    lastRun = { id: e.id, calls, code, rows: null, values: [] };
    answer = { ok: false, error: v.error.message };
  }
  else {
    const values = r.kind === 'done' ? r.outcomes.map((o) => o.value) : [];
    let rows = null;
    try {
      rows = picture.pose(values, calls);
    } catch {
      rows = null;
    }
    const finite = Array.isArray(rows) && rows.length === 3 && rows.every((row) => Array.isArray(row) && row.length === 3 && row.every(Number.isFinite));
    lastRun = { id: e.id, calls, code, rows: finite ? rows : null, values };
    answer = finite ? { ok: true } : { ok: false, error: t(TEXT.cannotDraw(e.fn)) };
  }
  if (!quiet || !answer.ok) {
    if (v.error) showVerdict(v);
    else {
      lastVerdict = null;
      editor.mark(null);
      result.replaceChildren(el('p', { className: answer.ok ? 'ran' : 'warn', textContent: answer.ok ? t(TEXT.ran) : answer.error }));
    }
  }
  demoRender();
  return answer;
}

function demoRender() {
  // The frame draws on a state change; a Run changes no state, so ask for a frame.
  demo.set({});
}

function showVerdict(v) {
  lastVerdict = v;
  if (!v) {
    result.replaceChildren();
    editor.mark(null);
    return;
  }
  const e = current();
  const nodes = [];
  if (v.passed) {
    nodes.push(el('p', { className: 'ok', textContent: t(TEXT.passed(v.cases)) }));
    editor.mark(null);
  } else if (v.error) {
    const where = v.error.line ? t(TEXT.at(v.error.line, v.error.column)) : '';
    nodes.push(el('p', { className: 'warn', textContent: `✗ ${where}${v.error.message}` }));
    editor.mark(v.error);
  } else {
    editor.mark(null);
    const f = failureText(e, v, t, fmt);
    nodes.push(el('p', { className: 'warn', textContent: f.head }));
    const dl = el('dl', { className: 'failure' });
    for (const [k, val] of f.rows) dl.append(el('dt', { textContent: k }), el('dd', { textContent: val }));
    nodes.push(dl);
    if (v.failure.hint) nodes.push(el('p', { className: 'teacher', textContent: v.failure.hint }));
  }
  result.replaceChildren(...nodes);
}

function reset() {
  const e = current();
  store.forget(e.id);
  fromLink = null;
  editor.set(e.starter);
  lastRun = null;
  showVerdict(null);
  drawPicture(demo.state);
  demoRender();
}

function showHint() {
  hintsShown = Math.min(current().hints.length, hintsShown + 1);
  relabel();
}

function showSolution() {
  const e = current();
  editor.set(e.solution);
  result.replaceChildren(el('p', { textContent: t(TEXT.solutionShown) }));
}

function share() {
  const code = editor.text;
  shareBox.hidden = false;
  if (!validCode(code)) {
    shareInput.value = '';
    result.replaceChildren(el('p', { className: 'warn', textContent: t(TEXT.tooLong(MAX_CODE)) }));
    return;
  }
  const params = new URLSearchParams({ exercise: currentId, code });
  shareInput.value = `${location.origin}${location.pathname}#${params}`;
  shareInput.focus();
  shareInput.select();
}

// ---- readouts and the pose in words ----

function readouts(state, tr) {
  const e = exerciseById(state.exercise);
  const ref = referencePose(e, state);
  const mine = studentPose(e, ref.calls);
  const rowsText = (rows) => rows.map((r) => r.map((v) => fmt(v, 3)).join('  ')).join('\n');
  return [
    { id: 'ghost', kind: 'text', wide: true, label: TEXT.ghostLabel, value: { en: rowsText(ref.rows), zh: rowsText(ref.rows) }, className: 'value matrix-text' },
    {
      id: 'mine',
      kind: 'text',
      wide: true,
      label: TEXT.mineLabel,
      value: mine ? { en: rowsText(mine), zh: rowsText(mine) } : TEXT.notRun,
      className: mine ? 'value matrix-text' : 'value',
    },
  ].map((r) => ({ ...r, label: tr(r.label) }));
}

function poseWords(state) {
  const e = exerciseById(state.exercise);
  const ref = referencePose(e, state);
  const mine = studentPose(e, ref.calls);
  if (!mine) return TEXT.poseNotRun;
  const same = mine.every((row, i) => row.every((v, j) => Math.abs(v - ref.rows[i][j]) < 1e-6));
  return same ? TEXT.poseSame : TEXT.poseDiffers;
}

// ---- start ----

const initialCode = validCode(demo.state.code);
const linked = initialCode !== null;
const badLink = !linked && demo.state.code !== '';
if (demo.state.code) demo.set({ code: '' });
show(demo.state.exercise, initialCode);
if (linked) demo.ready.then(() => showNotice(TEXT.fromLink));
else if (badLink) demo.ready.then(() => showNotice(TEXT.badLink(MAX_CODE)));

/** The test hook. */
// @ts-ignore
window.exercises = {
  ready: demo.ready.then(() => true),
  list: EXERCISES.map((e) => ({ id: e.id, title: t(e.title) })),
  open,
  setCode: (text) => editor.set(String(text)),
  getCode: () => editor.text,
  check,
  run: () => run(),
  limitMs: LIMIT_MS,
};
