// The challenge page's own inputs under the lil-gui panel: a row of buttons, one per target of
// the level (ticked when solved), and at level 4 a box to type a 3×3 rotation matrix in.
// Built with nodes (no HTML strings); texts are set by relabel(t) on every language switch.
import { el } from '../common/dom.js';
import { fmt } from '../common/format.js';
import { Quat } from '../../src/index.js';

/** A typed matrix counts as a rotation when RᵀR = I and det R = 1 within this. */
const ROTATION_TOLERANCE = 0.01;

/**
 * @param {HTMLElement} after the node the picker goes after
 * @param {any} ctx the demo context (ctx.t)
 * @param {(i: number) => void} pick called with the 1-based target number
 */
export function buildTargetPicker(after, ctx, pick) {
  const box = el('section', { className: 'ch-targets' });
  after.after(box);
  const heading = box.appendChild(el('h2', { className: 'ch-heading', id: 'ch-targets-heading' }));
  const row = box.appendChild(el('div', { className: 'ch-target-row' }));
  row.setAttribute('role', 'group');
  row.setAttribute('aria-labelledby', heading.id);
  let marks = [];
  let current = 1;
  const write = () => {
    heading.textContent = ctx.t({ en: 'Targets at this level (✓ solved)', zh: '本级的目标（✓ 已完成）' });
    [...row.children].forEach((b, i) => {
      const done = marks[i];
      b.textContent = `${i + 1}${done ? ' ✓' : ''}`;
      b.setAttribute('aria-label', ctx.t({ en: `target ${i + 1}${done ? ', solved' : ''}`, zh: `第 ${i + 1} 个目标${done ? '，已完成' : ''}` }));
      b.setAttribute('aria-pressed', String(i + 1 === current));
    });
  };
  return {
    box,
    /** @param {boolean[]} solved one per target of the level @param {number} target 1-based */
    update(solved, target) {
      marks = solved;
      current = target;
      if (row.children.length !== solved.length) {
        const hadFocus = row.contains(document.activeElement);
        row.replaceChildren();
        solved.forEach((_, i) => {
          const b = row.appendChild(el('button', { type: 'button', className: 'ch-target' }));
          b.dataset.target = String(i + 1);
          b.addEventListener('click', () => pick(i + 1));
        });
        if (hadFocus) /** @type {HTMLElement} */ (row.children[Math.min(target, solved.length) - 1])?.focus();
      }
      write();
    },
    relabel: write,
  };
}

/**
 * Reads nine numbers, row by row, as a rotation matrix R; returns its quaternion, or what is
 * wrong with it in words.
 * @param {string} text
 * @returns {{ q: Quat } | { error: { en: string, zh: string } }}
 */
export function matrixToQuat(text) {
  const parts = String(text).trim().split(/[\s,;]+/).filter((s) => s !== '');
  const numbers = parts.map(Number);
  if (numbers.length !== 9) return { error: { en: `expected 9 numbers, got ${numbers.length}`, zh: `应有 9 个数，实际为 ${numbers.length} 个` } };
  const badAt = numbers.findIndex((v) => !Number.isFinite(v));
  if (badAt >= 0) return { error: { en: `entry ${badAt + 1} is not a number`, zh: `第 ${badAt + 1} 项不是数` } };
  const row = (r) => numbers.slice(3 * r, 3 * r + 3);
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  for (let r = 0; r < 3; r++) {
    const len = Math.sqrt(dot(row(r), row(r)));
    if (Math.abs(len - 1) > ROTATION_TOLERANCE) return { error: { en: `row ${r + 1} has length ${fmt(len, 3)}, not 1`, zh: `第 ${r + 1} 行的长度为 ${fmt(len, 3)}，不是 1` } };
  }
  for (const [a, b] of [[0, 1], [0, 2], [1, 2]]) {
    const d = dot(row(a), row(b));
    if (Math.abs(d) > ROTATION_TOLERANCE) return { error: { en: `rows ${a + 1} and ${b + 1} are not perpendicular (dot product ${fmt(d, 3)})`, zh: `第 ${a + 1} 行与第 ${b + 1} 行不垂直（点积为 ${fmt(d, 3)}）` } };
  }
  const [r0, r1, r2] = [row(0), row(1), row(2)];
  const det = r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) - r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) + r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
  if (det < 0) return { error: { en: 'its determinant is −1: a mirror, not a rotation', zh: '它的行列式为 −1：这是镜像，不是旋转' } };
  // Column-major for Quat.fromMatrix3: m[3c + r] = R[r][c].
  const m = [r0[0], r1[0], r2[0], r0[1], r1[1], r2[1], r0[2], r1[2], r2[2]];
  return { q: new Quat().fromMatrix3(m) };
}

/**
 * The matrix box of level 4.
 * @param {HTMLElement} after
 * @param {any} ctx
 * @param {(q: Quat) => void} use called with the typed matrix's quaternion
 */
export function buildMatrixForm(after, ctx, use) {
  const form = el('form', { className: 'ch-matrix' });
  after.after(form);
  const label = form.appendChild(el('label', { htmlFor: 'ch-matrix-input' }));
  const input = form.appendChild(el('textarea', { id: 'ch-matrix-input', rows: 3, cols: 24, spellcheck: false }));
  const button = form.appendChild(el('button', { type: 'submit' }));
  const status = form.appendChild(el('p', { className: 'ch-matrix-status' }));
  status.setAttribute('aria-live', 'polite');
  let message = null;
  const write = () => {
    label.textContent = ctx.t({ en: 'or type the rotation matrix R, row by row (9 numbers):', zh: '或者逐行输入旋转矩阵 R（9 个数）：' });
    button.textContent = ctx.t({ en: 'use this matrix', zh: '使用这个矩阵' });
    status.textContent = message ? ctx.t(message) : '';
  };
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const r = matrixToQuat(input.value);
    if ('error' in r) {
      message = { en: `Not used: ${r.error.en}.`, zh: `未采用：${r.error.zh}。` };
      status.classList.add('warn');
    } else {
      message = { en: 'Used: the quaternion sliders now hold the q of this matrix.', zh: '已采用：四元数滑块现在是这个矩阵的 q。' };
      status.classList.remove('warn');
      use(r.q);
    }
    write();
  });
  return {
    show(on) {
      form.hidden = !on;
    },
    relabel: write,
  };
}

/**
 * For teachers: a link to this page with their own targets (targets.js reads it), built one
 * pose at a time with "add my pose" while the page keeps its own set on screen, and shown to
 * copy. Each target is the airplane's quaternion to 4 decimals and the level it was made at.
 * @param {HTMLElement} after
 * @param {any} ctx
 * @param {number} max the most targets a set may hold
 */
export function buildClassLink(after, ctx, max) {
  /** @type {Array<{ q: number[], level: number }>} */
  const list = [];
  const box = el('div', { className: 'ch-class' });
  after.after(box);
  const label = box.appendChild(el('label', { htmlFor: 'ch-class-link' }));
  const input = box.appendChild(el('input', { id: 'ch-class-link', type: 'text', readOnly: true, spellcheck: false }));
  const row = box.appendChild(el('div', { className: 'ch-class-row' }));
  const copy = row.appendChild(el('button', { type: 'button', className: 'ch-class-copy' }));
  const clear = row.appendChild(el('button', { type: 'button', className: 'ch-class-clear' }));
  const status = box.appendChild(el('p', { className: 'ch-class-status' }));
  status.setAttribute('aria-live', 'polite');
  let message = null;
  const link = () => `${location.origin}${location.pathname}#set=${encodeURIComponent(JSON.stringify(list))}`;
  const write = () => {
    box.hidden = list.length === 0;
    label.textContent = ctx.t({ en: `Link for your class (${list.length} of at most ${max} targets):`, zh: `给学生的链接（${list.length} 个目标，最多 ${max} 个）：` });
    input.value = list.length ? link() : '';
    copy.textContent = ctx.t({ en: 'copy the link', zh: '复制链接' });
    clear.textContent = ctx.t({ en: 'start over', zh: '重新开始' });
    status.textContent = message ? ctx.t(message) : '';
  };
  copy.addEventListener('click', async () => {
    input.select();
    try {
      await navigator.clipboard.writeText(input.value);
      message = { en: 'Copied.', zh: '已复制。' };
    } catch {
      message = { en: 'Selected: press Ctrl+C to copy it.', zh: '已选中：按 Ctrl+C 复制。' };
    }
    write();
  });
  clear.addEventListener('click', () => {
    list.length = 0;
    message = null;
    write();
  });
  write();
  return {
    /**
     * @param {ArrayLike<number>} q
     * @param {string} level
     */
    add(q, level) {
      if (list.length >= max) {
        message = { en: `A set holds at most ${max} targets.`, zh: `一个目标集最多有 ${max} 个目标。` };
      } else {
        list.push({ q: Array.from(q, (v) => Number(v.toFixed(4))), level: Number(level) });
        message = { en: `Added as target ${list.length}, level ${level}.`, zh: `已加为第 ${list.length} 个目标（第 ${level} 级）。` };
      }
      write();
    },
    /** @returns {string | null} */
    link: () => (list.length ? link() : null),
    relabel: write,
  };
}
