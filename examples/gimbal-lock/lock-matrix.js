// The gimbal-lock page's formulas at the lock (docs/lesson.md#gimbal-lock): which way α and
// γ combine at β = 90°, and the rotation matrix there, written from the symbolic product.
import { symbolicEulerMatrix } from '../common/symbolic.js';
import { rotationAxes } from './jacobian.js';

const DEG = Math.PI / 180;

/**
 * At β = +90°, R_b(90°) takes the third axis to ±(first axis): −1 for YXZ (so α and γ
 * cancel and (α + δ, γ + δ) is the invisible move), +1 for orders where they add.
 * @param {string} seq e.g. 'YXZ'
 * @returns {number} −1 or +1
 */
export function lockSign(seq) {
  const w = rotationAxes(new Array(9), seq, [0, 90 * DEG, 0]);
  return Math.round(w[0] * w[6] + w[1] * w[7] + w[2] * w[8]);
}

// ---- the matrix at β = 90°, from the symbolic product with c2 = 0, s2 = 1 ----

/** Substitutes c2 = 0, s2 = 1 in a polynomial (Map monomial → coefficient). */
function atLock(p) {
  const out = new Map();
  for (const [key, coef] of p) {
    if (key.includes('c2')) continue;
    const k = key.replace('s2', '');
    out.set(k, (out.get(k) ?? 0) + coef);
  }
  for (const [k, v] of out) if (v === 0) out.delete(k);
  return out;
}

const same = (a, b) => a.size === b.size && [...a].every(([k, v]) => b.get(k) === v);

/** A monomial key such as 'c1s3' as LaTeX ('c_{1}s_{3}'); the empty monomial is 1. */
const monomialLatex = (key) => (key === '' ? '1' : key.replace(/([cs])(\d)/g, '$1_{$2}'));

/** A polynomial in c1, s1, c3, s3 as LaTeX, using cos(α ± γ) and sin(α ± γ) where it can. */
function lockEntryLatex(p) {
  if (p.size === 0) return '0';
  if (p.size === 1) {
    const [[key, coef]] = [...p];
    return (coef < 0 ? '-' : '') + monomialLatex(key);
  }
  for (const sign of [1, -1]) {
    for (const s of [1, -1]) {
      const arg = s > 0 ? '\\alpha+\\gamma' : '\\alpha-\\gamma';
      // cos(α + sγ) = c1c3 − s·s1s3, sin(α + sγ) = s1c3 + s·c1s3 (monomial keys sorted by angle)
      const cos = new Map([['c1c3', sign], ['s1s3', -s * sign]]);
      const sin = new Map([['s1c3', sign], ['c1s3', s * sign]]);
      const pre = sign < 0 ? '-' : '';
      if (same(p, cos)) return `${pre}\\cos(${arg})`;
      if (same(p, sin)) return `${pre}\\sin(${arg})`;
    }
  }
  return [...p].map(([k, c]) => `${c < 0 ? '-' : '+'}${monomialLatex(k)}`).join('');
}

const lockLatexCache = new Map();

/**
 * The rotation matrix at β = 90° for a Tait-Bryan sequence, as LaTeX (a bmatrix whose entries
 * use cos(α ± γ), sin(α ± γ) where they can), from the symbolic product with c2 = 0, s2 = 1.
 * @param {string} seq e.g. 'YXZ'
 * @returns {string}
 */
export function lockMatrixLatex(seq) {
  if (!lockLatexCache.has(seq)) {
    const M = symbolicEulerMatrix(seq).map((row) => row.map(atLock));
    lockLatexCache.set(seq, '\\begin{bmatrix}' + M.map((row) => row.map(lockEntryLatex).join(' & ')).join(' \\\\ ') + '\\end{bmatrix}');
  }
  return lockLatexCache.get(seq);
}
