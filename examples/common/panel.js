// The live part of the demo panel: the readouts (text, vectors, matrices) and the key
// formulas, typeset with KaTeX.
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { matrixRows, fmt } from './format.js';
import { el } from './dom.js';

/**
 * @param {{ readoutBox: HTMLElement, formulaBox: HTMLElement }} boxes
 * @param {(text: any) => string} t the current language's text of a { en, zh } pair
 * @returns {(readouts: any[], formulas: string | string[] | undefined) => void} redraws the panel
 */
export function createPanel({ readoutBox, formulaBox }, t) {
  let lastFormula = null;
  return function update(readouts, formulas) {
    readoutBox.replaceChildren(...readouts.map((r) => renderReadout(r, t)));
    const list = formulas ? (Array.isArray(formulas) ? formulas : [formulas]) : [];
    // Animated pages update the panel every frame; typeset only when the LaTeX changed.
    const key = list.join('\n');
    if (key === lastFormula) return;
    lastFormula = key;
    formulaBox.replaceChildren();
    for (const latex of list) {
      const div = formulaBox.appendChild(el('div', { className: 'katex-block' }));
      katex.render(latex, div, { displayMode: true, throwOnError: false, output: 'htmlAndMathml' });
    }
  };
}

/** Marks in front of a status value, so that colour is never the only signal. */
const STATUS_MARK = { ok: '✓ ', warn: '⚠ ' };

/**
 * One readout: { id?, kind: 'text' | 'vector' | 'matrix', label, value, className?, wide?,
 * names?, digits?, size? }. A text value with class "ok" or "warn" gets a ✓ or ⚠ in front.
 */
function renderReadout(r, t) {
  const box = el('div', { className: `readout readout-${r.kind ?? 'text'}` });
  if (r.id) box.dataset.readout = r.id;
  if (r.wide) box.classList.add('readout-wide'); // spans both columns of the readout grid
  const label = box.appendChild(el('div', { className: 'readout-label', textContent: t(r.label) }));
  // A readout may cite its formula: a link to that section of the Notes page.
  if (r.notes) label.appendChild(el('a', { href: `../notes/#${r.notes.anchor}`, className: 'notes-link', textContent: t(r.notes.text) }));
  if (r.kind === 'matrix') box.appendChild(matrixTable(r.value, r.size ?? 4, r.digits ?? 3));
  else if (r.kind === 'vector') box.appendChild(el('div', { className: 'vector', textContent: vectorText(r) }));
  else {
    const line = box.appendChild(el('div', { className: r.className ?? 'value' }));
    const status = line.classList.contains('warn') ? 'warn' : line.classList.contains('ok') ? 'ok' : null;
    if (status) line.appendChild(el('span', { className: 'status-mark', textContent: STATUS_MARK[status] })).setAttribute('aria-hidden', 'true');
    line.appendChild(document.createTextNode(typeof r.value === 'string' ? r.value : t(r.value)));
  }
  return box;
}

function matrixTable(value, n, digits) {
  const table = el('table', { className: 'matrix' });
  for (const row of matrixRows(value, n, digits)) {
    const tr = table.appendChild(el('tr'));
    for (const cell of row) tr.appendChild(el('td')).textContent = cell;
  }
  return table;
}

function vectorText(r) {
  const names = r.names ?? ['x', 'y', 'z', 'w'];
  return Array.from(r.value, (v, i) => `${names[i]} ${fmt(v, r.digits ?? 3)}`).join('   ');
}
