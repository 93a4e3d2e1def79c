// Beyond the lesson (docs/lesson.md#conversions): one orientation held four ways — Euler angles in any of
// the 24 conventions, quaternion, rotation matrix, axis-angle. Edit any one; the others
// follow through gyrogl's conversions. Round-trip errors, a gimbal-lock warning, the same
// orientation in all 24 conventions, and the orientation as code for three libraries.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { fmt } from '../common/format.js';
import { el } from '../common/dom.js';
import { EULER_SEQUENCES, isGimbalLocked, parseSequence, Polyline, Color } from '../../src/index.js';
import {
  GROUPS,
  SOURCES,
  LOCK_TOLERANCE,
  sourceOf,
  derive,
  fill,
  currentQuat,
  quatFromEulerDeg,
  roundTrip,
  allConventions,
} from './convert.js';
import { LIBRARIES, snippet } from './snippets.js';
import './conversions.css';

const DEG = Math.PI / 180;
const ORDERS = ['YXZ', ...EULER_SEQUENCES.filter((s) => s !== 'YXZ')];
const GREEK = ['α', 'β', 'γ'];
const LIB_NAME = { gyrogl: 'gyrogl', three: 'three.js', 'gl-matrix': 'gl-matrix' };
const SOURCE_NAME = {
  euler: { en: 'Euler angles', zh: '欧拉角' },
  quaternion: { en: 'quaternion', zh: '四元数' },
  axis: { en: 'axis-angle', zh: '轴角' },
  matrix: { en: 'rotation matrix', zh: '旋转矩阵' },
};

// The default orientation, in every representation (they must agree from the start).
const START = fill(quatFromEulerDeg([40, 25, 15], 'YXZ'), 'YXZ');

// Page state that is not a parameter.
let lastGood = { ...START, source: 'euler' }; // the last consistent values (lil-gui writes the state before we see it)
let note = null; // message about the last edit
let shownLibrary = 'gyrogl';
const ui = {};

function eulerLabel(i) {
  return (state) => {
    const axis = state.order[i].toLowerCase();
    return { en: `Euler ${GREEK[i]} (about ${axis}) °`, zh: `欧拉角 ${GREEK[i]}（绕 ${axis} 轴）°` };
  };
}

const num = (min, max, step, decimals, key, label, extra = {}) => ({
  type: 'number',
  min,
  max,
  step,
  decimals,
  default: START[key],
  label,
  ...extra,
});

const params = {
  order: { type: 'select', options: ORDERS, default: 'YXZ', label: { en: 'Euler convention', zh: '欧拉角顺规' } },
  alpha: num(-180, 180, 0.1, 2, 'alpha', eulerLabel(0)),
  beta: num(-180, 180, 0.1, 2, 'beta', eulerLabel(1)),
  gamma: num(-180, 180, 0.1, 2, 'gamma', eulerLabel(2)),
  qx: num(-1, 1, 0.001, 4, 'qx', { en: 'quaternion x', zh: '四元数 x' }),
  qy: num(-1, 1, 0.001, 4, 'qy', { en: 'quaternion y', zh: '四元数 y' }),
  qz: num(-1, 1, 0.001, 4, 'qz', { en: 'quaternion z', zh: '四元数 z' }),
  qw: num(-1, 1, 0.001, 4, 'qw', { en: 'quaternion w', zh: '四元数 w' }),
  ux: num(-1, 1, 0.001, 4, 'ux', { en: 'axis x', zh: '轴 x' }),
  uy: num(-1, 1, 0.001, 4, 'uy', { en: 'axis y', zh: '轴 y' }),
  uz: num(-1, 1, 0.001, 4, 'uz', { en: 'axis z', zh: '轴 z' }),
  angle: num(-180, 180, 0.1, 2, 'angle', { en: 'angle θ about the axis °', zh: '绕轴转角 θ °' }),
  source: { type: 'select', options: SOURCES, default: 'euler', gui: false, label: { en: 'edited last', zh: '最后编辑' } },
};
for (const [i, key] of GROUPS.matrix.entries()) {
  const [r, c] = [Math.floor(i / 3) + 1, (i % 3) + 1];
  params[key] = num(-10, 10, 0.0001, 4, key, { en: `R row ${r} column ${c}`, zh: `R 第 ${r} 行第 ${c} 列` }, { gui: false });
}

function describeOrder(seq) {
  const p = parseSequence(seq);
  const axes = [...seq.toLowerCase()];
  const factors = axes.map((a, i) => `R_${a}(${['\\alpha', '\\beta', '\\gamma'][i]})`);
  const product = p.intrinsic ? factors.join('\\,') : factors.slice().reverse().join('\\,');
  return { ...p, product };
}

startDemo({
  name: 'conversions',
  text: {
    en: {
      title: 'Conversions playground',
      lead:
        'One orientation, four ways to write it: Euler angles (in any of the 24 conventions), a quaternion, a rotation matrix and an axis with an angle. Change any one of them and the other three follow.',
      try: [
        'Drag an Euler angle, then a quaternion slider, then type into the matrix: every edit re-derives the others, and the airplane shows the one orientation they all describe.',
        'Set the convention to YXZ and β to 90°: gimbal lock. The warning lights, and converting back gives different α and γ for the same rotation.',
        'Give the quaternion a length other than 1 (e.g. all four sliders to 0.5 then w to 0.9): it is normalised before use.',
        'Type a matrix that is not a rotation: a scaled one is replaced by the nearest rotation; a mirror (det < 0) is refused.',
        'Copy the orientation as code for gyrogl, three.js or gl-matrix and paste it into your own program.',
      ],
      see: [
        'The table lists the same orientation in all 24 conventions: the same rotation needs different numbers in each.',
        'The round-trip errors are tiny (about 1e-14°): the conversions are exact up to floating point, even at gimbal lock.',
        'q and −q are the same rotation; the page shows the one with w ≥ 0, and the axis-angle with θ between 0° and 180°. The magenta line in the picture is the rotation axis u.',
      ],
      canvasLabel: 'The airplane in the orientation being converted, with its rotation axis',
    },
    zh: {
      title: '旋转表示换算',
      lead: '同一个朝向，四种写法：欧拉角（24 种顺规任选）、四元数、旋转矩阵、轴角。改动其中任何一种，其余三种随之更新。',
      try: [
        '拖动一个欧拉角，再拖动一个四元数滑块，再在矩阵里输入数字：每次修改都会重新推出其余表示，飞机显示它们共同描述的那个朝向。',
        '把顺规设为 YXZ、β 设为 90°：万向节死锁。警告亮起，换算回来的 α 和 γ 与原来不同，但旋转相同。',
        '让四元数的长度不为 1（例如四个滑块都设为 0.5，再把 w 设为 0.9）：使用前会先归一化。',
        '输入一个不是旋转的矩阵：带缩放的矩阵会被换成最接近的旋转矩阵；镜像（det < 0）会被拒绝。',
        '把当前朝向复制为 gyrogl、three.js 或 gl-matrix 代码，粘贴到自己的程序里。',
      ],
      see: [
        '表格列出同一朝向在全部 24 种顺规下的欧拉角：同一个旋转，在每种顺规下需要不同的数字。',
        '往返误差极小（约 1e-14°）：这些换算在浮点精度内是精确的，死锁时也一样。',
        'q 与 −q 表示同一个旋转；页面显示 w ≥ 0 的那个，轴角的 θ 取 0° 到 180°。图中洋红色的线就是旋转轴 u。',
      ],
      canvasLabel: '处于当前朝向的飞机及其旋转轴',
    },
  },
  params,
  view: { position: [3.5, 2.5, 8.5], fov: 35, axesSize: 2.4 },

  beforeSet(partial, state) {
    const order = partial.order ?? state.order;
    const src = sourceOf(partial, state.source);
    if (src === null) {
      // The convention alone changed: the same orientation, re-expressed in the new one.
      if ('order' in partial && partial.order !== state.order) {
        const v = fill(currentQuat(lastGood), order, lastGood);
        for (const k of GROUPS.euler) partial[k] = v[k];
        lastGood = { ...lastGood, ...pick(partial, GROUPS.euler) };
        note = null;
      }
      return;
    }
    const merged = { ...lastGood, ...partial };
    const d = derive(src, merged, order, lastGood);
    Object.assign(partial, d.values);
    partial.source = d.rejected ? lastGood.source ?? state.source : src;
    if (!d.rejected) lastGood = { ...d.values, source: src };
    else partial.order = state.order;
    note = d.note;
  },

  async init(ctx) {
    const { gl, scene } = ctx;
    const mesh = await loadAirplane(gl);
    mesh.setParent(scene);
    ui.axisPoints = [
      [0, 0, 0],
      [0, 0, 0],
    ];
    ui.axisLine = new Polyline(gl, {
      points: ui.axisPoints,
      uniforms: { uColor: { value: new Color('#b0288a') }, uThickness: { value: 3 } },
    });
    ui.axisLine.mesh.setParent(scene);
    buildPanel(ctx);
    ctx.demo.snippets = {};
    return { mesh };
  },

  resize() {
    ui.axisLine?.resize();
  },

  apply(state, ctx) {
    const q = currentQuat(state);
    ctx.mesh.quaternion.set(q[0], q[1], q[2], q[3]);
    const len = Math.hypot(state.ux, state.uy, state.uz) || 1;
    for (let k = 0; k < 3; k++) {
      const u = [state.ux, state.uy, state.uz][k] / len;
      ui.axisPoints[0][k] = -2.3 * u;
      ui.axisPoints[1][k] = 2.3 * u;
    }
    ui.axisLine.updateGeometry();
    updatePanelParts(state, ctx);
    ctx.demo.q = q;
    ctx.demo.note = note;
  },

  readouts(state, ctx) {
    // The language toggle refreshes readouts only; the page-made parts follow it from here.
    updatePanelParts(state, ctx);
    const q = currentQuat(state);
    const e = GROUPS.euler.map((k) => state[k]);
    const rt = roundTrip(q, e, state.order);
    const locked = isGimbalLocked(e.map((a) => a * DEG), state.order, LOCK_TOLERANCE);
    const { proper } = parseSequence(state.order);
    const out = [];
    if (note) {
      out.push({ id: 'note', kind: 'text', wide: true, className: note.kind === 'normalised' ? 'value' : 'value warn', label: { en: 'note on your edit', zh: '关于这次修改' }, value: note.text });
    }
    out.push(
      { id: 'quaternion', kind: 'vector', wide: true, digits: 4, names: ['x', 'y', 'z', 'w'], label: { en: 'the unit quaternion used (w ≥ 0)', zh: '实际使用的单位四元数（w ≥ 0）' }, value: q },
      {
        id: 'lock',
        kind: 'text',
        wide: true,
        className: locked ? 'value warn' : 'value ok',
        label: { en: 'gimbal lock', zh: '万向节死锁' },
        value: locked
          ? {
              en: `${state.order} is locked: the middle angle is at ${proper ? '0° or 180°' : '±90°'}, so the first and third turn about the same axis and only their sum or difference matters (eulerFromQuat then returns the third angle as 0).`,
              zh: `${state.order} 处于死锁：中间角为 ${proper ? '0° 或 180°' : '±90°'}，第一、三次转动绕同一根轴，只有它们的和或差起作用（此时 eulerFromQuat 把第三个角取为 0）。`,
            }
          : { en: `${state.order} is free: three independent turns`, zh: `${state.order} 未死锁：三次转动彼此独立` },
      },
      {
        id: 'roundtrip',
        kind: 'text',
        wide: true,
        label: { en: `round trips in ${state.order}`, zh: `${state.order} 下的往返误差` },
        value: {
          en: `quaternion → Euler → quaternion: ${sci(rt.quatError)}°;  matrix → Euler → matrix: ${sci(rt.matrixError)} (largest entry)`,
          zh: `四元数 → 欧拉角 → 四元数：${sci(rt.quatError)}°；矩阵 → 欧拉角 → 矩阵：${sci(rt.matrixError)}（最大元素）`,
        },
      },
      {
        id: 'eulerback',
        kind: 'text',
        wide: true,
        className: rt.same ? 'value' : 'value warn',
        label: { en: 'Euler → quaternion → Euler', zh: '欧拉角 → 四元数 → 欧拉角' },
        value: rt.same
          ? { en: `(${rt.eulerBack.map((v) => fmt(v, 2)).join(', ')})°: the same numbers come back`, zh: `(${rt.eulerBack.map((v) => fmt(v, 2)).join(', ')})°：得回同样的数字` }
          : {
              en: `(${rt.eulerBack.map((v) => fmt(v, 2)).join(', ')})°: different numbers, the same rotation`,
              zh: `(${rt.eulerBack.map((v) => fmt(v, 2)).join(', ')})°：数字不同，但旋转相同`,
            },
      },
      { id: 'source', kind: 'text', label: { en: 'edited last', zh: '最后编辑' }, value: SOURCE_NAME[state.source] },
    );
    return out;
  },

  formula(state) {
    const { product } = describeOrder(state.order);
    return [
      `R = ${product}`,
      `q = \\bigl(\\mathbf{u}\\sin\\tfrac{\\theta}{2},\\ \\cos\\tfrac{\\theta}{2}\\bigr),\\qquad \\mathbf{u} = \\frac{\\mathbf{a}}{\\lVert\\mathbf{a}\\rVert},\\quad q \\leftarrow \\frac{q}{\\lVert q\\rVert}`,
      `\\small R(q) = \\begin{bmatrix} 1-2y^2-2z^2 & 2xy-2zw & 2xz+2yw \\\\ 2xy+2zw & 1-2x^2-2z^2 & 2yz-2xw \\\\ 2xz-2yw & 2yz+2xw & 1-2x^2-2y^2 \\end{bmatrix}`,
    ];
  },
});

function updatePanelParts(state, ctx) {
  updateMatrixEditor(state, ctx);
  updateSnippets(state, ctx);
  updateTable(state, ctx);
}

function pick(o, keys) {
  const out = {};
  for (const k of keys) out[k] = o[k];
  return out;
}

function sci(v) {
  return v === 0 ? '0' : v.toExponential(1);
}

// ---- page-made panel sections (DOM nodes only) ----

function buildPanel(ctx) {
  const panel = document.querySelector('.panel');

  // Matrix editor, right after the sliders.
  const mSection = el('section', { className: 'conv-matrix' });
  panel.insertBefore(mSection, panel.querySelector('.actions'));
  ui.mTitle = mSection.appendChild(el('h2'));
  ui.mHint = mSection.appendChild(el('p', { className: 'conv-hint' }));
  const grid = mSection.appendChild(el('div', { className: 'conv-grid' }));
  grid.setAttribute('role', 'group');
  ui.mInputs = GROUPS.matrix.map((key, i) => {
    const input = grid.appendChild(el('input', { type: 'text', inputMode: 'decimal', className: 'conv-cell', spellcheck: false }));
    input.dataset.key = key;
    input.dataset.index = String(i);
    // Only Enter (or the button) applies: a student typing a whole matrix cell by cell must
    // not have it re-orthonormalised after every cell.
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') commitMatrix(ctx);
    });
    return input;
  });
  ui.mApply = mSection.appendChild(el('button', { type: 'button', className: 'conv-apply' }));
  ui.mApply.addEventListener('click', () => commitMatrix(ctx));
  ui.mStatus = mSection.appendChild(el('p', { className: 'conv-status' }));
  ui.mStatus.setAttribute('role', 'status');

  // Copy as code, after the readouts.
  const cSection = el('section', { className: 'conv-code' });
  panel.insertBefore(cSection, panel.querySelector('.formula'));
  ui.cTitle = cSection.appendChild(el('h2'));
  const buttons = cSection.appendChild(el('div', { className: 'conv-buttons' }));
  ui.cButtons = LIBRARIES.map((lib) => {
    const b = buttons.appendChild(el('button', { type: 'button', className: 'conv-copy' }));
    b.dataset.library = lib;
    b.addEventListener('click', () => copySnippet(lib, ctx));
    return b;
  });
  ui.pre = cSection.appendChild(el('pre', { className: 'conv-snippet', tabIndex: 0 }));
  ui.cStatus = cSection.appendChild(el('p', { className: 'conv-status' }));
  ui.cStatus.setAttribute('role', 'status');

  // All 24 conventions, before the explanation.
  const tSection = el('section', { className: 'conv-table' });
  panel.insertBefore(tSection, panel.querySelector('.explain'));
  ui.tTitle = tSection.appendChild(el('h2'));
  ui.tCaption = tSection.appendChild(el('p', { className: 'conv-hint' }));
  const table = tSection.appendChild(el('table'));
  const head = table.appendChild(el('thead')).appendChild(el('tr'));
  ui.tHead = ['', '', 'θ₁ °', 'θ₂ °', 'θ₃ °', ''].map((text) => {
    const th = head.appendChild(el('th'));
    th.textContent = text;
    th.scope = 'col';
    return th;
  });
  const body = table.appendChild(el('tbody'));
  ui.rows = EULER_SEQUENCES.map((seq) => {
    const tr = body.appendChild(el('tr'));
    tr.dataset.seq = seq;
    const use = tr.appendChild(el('td')).appendChild(el('button', { type: 'button', className: 'conv-seq' }));
    use.textContent = seq;
    use.addEventListener('click', () => ctx.set({ order: seq }));
    const cells = [tr.appendChild(el('td', { className: 'conv-kind' }))];
    for (let i = 0; i < 3; i++) cells.push(tr.appendChild(el('td', { className: 'num' })));
    cells.push(tr.appendChild(el('td', { className: 'conv-lock' })));
    return { tr, use, cells };
  });
}

function updateMatrixEditor(state, ctx) {
  ui.mTitle.textContent = ctx.t({ en: 'Rotation matrix R (edit cells, then Enter)', zh: '旋转矩阵 R（改好后按回车）' });
  ui.mApply.textContent = ctx.t({ en: 'use this matrix', zh: '使用这个矩阵' });
  ui.mHint.textContent = ctx.t({
    en: 'Rows and columns as in the lesson (column vectors): the columns are where x, y and z end up.',
    zh: '行列与课程一致（列向量）：三列分别是 x、y、z 轴转到的方向。',
  });
  for (const input of ui.mInputs) {
    const i = Number(input.dataset.index);
    input.setAttribute('aria-label', ctx.t({ en: `R row ${Math.floor(i / 3) + 1}, column ${(i % 3) + 1}`, zh: `R 第 ${Math.floor(i / 3) + 1} 行第 ${(i % 3) + 1} 列` }));
    input.value = fmt(state[input.dataset.key], 4);
    input.removeAttribute('aria-invalid');
  }
  ui.mStatus.textContent = '';
}

function commitMatrix(ctx) {
  const values = {};
  for (const input of ui.mInputs) {
    const text = input.value.trim().replace(/−/g, '-');
    const v = text === '' ? NaN : Number(text);
    if (!Number.isFinite(v) || Math.abs(v) > 10) {
      input.setAttribute('aria-invalid', 'true');
      const i = Number(input.dataset.index);
      ui.mStatus.textContent = ctx.t({
        en: `Row ${Math.floor(i / 3) + 1}, column ${(i % 3) + 1}: “${input.value}” is not a number between −10 and 10.`,
        zh: `第 ${Math.floor(i / 3) + 1} 行第 ${(i % 3) + 1} 列：“${input.value}”不是 −10 到 10 之间的数。`,
      });
      input.focus();
      return;
    }
    values[input.dataset.key] = v;
  }
  // Nothing changed (a blur after Enter): keep the shown, rounded values from re-deriving.
  const same = GROUPS.matrix.every((k) => fmt(values[k], 4) === fmt(ctx.state[k], 4));
  if (same) return;
  ctx.set({ ...values, source: 'matrix' });
}

function updateSnippets(state, ctx) {
  ui.cTitle.textContent = ctx.t({ en: 'Copy as code', zh: '复制为代码' });
  const angles = GROUPS.euler.map((k) => state[k]);
  for (const lib of LIBRARIES) ctx.demo.snippets[lib] = snippet(lib, angles, state.order);
  for (const b of ui.cButtons) {
    const lib = b.dataset.library;
    b.textContent = ctx.t({ en: `copy ${LIB_NAME[lib]}`, zh: `复制 ${LIB_NAME[lib]}` });
    b.setAttribute('aria-pressed', String(lib === shownLibrary));
  }
  ui.pre.textContent = ctx.demo.snippets[shownLibrary];
  ui.pre.setAttribute('aria-label', ctx.t({ en: `${LIB_NAME[shownLibrary]} code`, zh: `${LIB_NAME[shownLibrary]} 代码` }));
}

function copySnippet(lib, ctx) {
  shownLibrary = lib;
  updateSnippets(ctx.state, ctx);
  const text = ctx.demo.snippets[lib];
  const selectIt = () => {
    const range = document.createRange();
    range.selectNodeContents(ui.pre);
    const sel = window.getSelection();
    sel.removeAllRanges();
    sel.addRange(range);
    ui.pre.focus();
    ui.cStatus.textContent = ctx.t({ en: 'The code is selected: press Ctrl+C (⌘C) to copy it.', zh: '代码已选中：按 Ctrl+C（⌘C）复制。' });
  };
  ctx.demo.copied = null;
  if (navigator.clipboard && navigator.clipboard.writeText) {
    navigator.clipboard.writeText(text).then(
      () => {
        ctx.demo.copied = text;
        ui.cStatus.textContent = ctx.t({ en: `Copied the ${LIB_NAME[lib]} code.`, zh: `已复制 ${LIB_NAME[lib]} 代码。` });
      },
      () => selectIt(),
    );
  } else selectIt();
}

function updateTable(state, ctx) {
  ui.tTitle.textContent = ctx.t({ en: 'The same orientation in all 24 conventions', zh: '同一朝向在全部 24 种顺规下' });
  ui.tCaption.textContent = ctx.t({
    en: 'Uppercase: intrinsic (about the moving axes); lowercase: extrinsic (about the fixed axes). θ₁, θ₂, θ₃ belong to the letters in order. Press a convention to use it.',
    zh: '大写：内旋（绕动轴）；小写：外旋（绕定轴）。θ₁、θ₂、θ₃ 依次对应三个字母。点击顺规即可选用。',
  });
  ui.tHead[0].textContent = ctx.t({ en: 'convention', zh: '顺规' });
  ui.tHead[1].textContent = ctx.t({ en: 'kind', zh: '类型' });
  ui.tHead[5].textContent = ctx.t({ en: 'lock', zh: '死锁' });
  const rows = allConventions(currentQuat(state));
  rows.forEach((r, i) => {
    const { tr, use, cells } = ui.rows[i];
    const current = r.seq === state.order;
    tr.classList.toggle('current', current);
    if (current) use.setAttribute('aria-current', 'true');
    else use.removeAttribute('aria-current');
    use.setAttribute('aria-label', ctx.t({ en: `use ${r.seq}`, zh: `使用 ${r.seq}` }));
    cells[0].textContent = ctx.t({ en: r.proper ? 'proper' : 'Tait-Bryan', zh: r.proper ? '经典' : '泰特-布莱恩' });
    for (let k = 0; k < 3; k++) cells[k + 1].textContent = fmt(r.angles[k], 2);
    cells[4].textContent = r.locked ? '⚠' : '';
    cells[4].title = r.locked ? ctx.t({ en: 'gimbal lock', zh: '万向节死锁' }) : '';
  });
}
