// A small symbolic product of elementary rotation matrices, so that a page can show the
// composed matrix of any Euler sequence in terms of c1 = cos(first angle), s1 = sin(first
// angle), ... without the 24 matrices being typed in by hand.
//
// A polynomial is a Map from a monomial key to an integer coefficient. A monomial is a
// product of at most one factor per angle (c or s), written as e.g. "c1s2c3"; the empty
// key "" is the constant 1.

const AXIS = { x: 0, y: 1, z: 2 };

function monomial(factors) {
  // factors: array of [angleIndex, 'c'|'s'], at most one per angle; sorted by angle index
  return factors
    .slice()
    .sort((a, b) => a[0] - b[0])
    .map(([i, f]) => `${f}${i}`)
    .join('');
}

function poly(entries) {
  const p = new Map();
  for (const [key, coef] of entries) if (coef !== 0) p.set(key, (p.get(key) ?? 0) + coef);
  return p;
}

function parseKey(key) {
  const out = [];
  for (let i = 0; i < key.length; i += 2) out.push([Number(key[i + 1]), key[i]]);
  return out;
}

function mulPoly(a, b) {
  const out = new Map();
  for (const [ka, ca] of a) {
    for (const [kb, cb] of b) {
      const key = monomial([...parseKey(ka), ...parseKey(kb)]);
      const v = (out.get(key) ?? 0) + ca * cb;
      if (v === 0) out.delete(key);
      else out.set(key, v);
    }
  }
  return out;
}

function addPoly(a, b) {
  const out = new Map(a);
  for (const [k, c] of b) {
    const v = (out.get(k) ?? 0) + c;
    if (v === 0) out.delete(k);
    else out.set(k, v);
  }
  return out;
}

/** Elementary rotation about `axis` by angle number `i` (1-based), as 3x3 of polynomials. */
function elementary(axis, i) {
  const one = poly([['', 1]]);
  const zero = new Map();
  const c = poly([[`c${i}`, 1]]);
  const s = poly([[`s${i}`, 1]]);
  const ms = poly([[`s${i}`, -1]]);
  // Right-handed rotations, column vectors (docs/lesson.md#elementary-rotations).
  if (axis === 0) return [[one, zero, zero], [zero, c, ms], [zero, s, c]];
  if (axis === 1) return [[c, zero, s], [zero, one, zero], [ms, zero, c]];
  return [[c, ms, zero], [s, c, zero], [zero, zero, one]];
}

function mulMat(A, B) {
  const out = [];
  for (let r = 0; r < 3; r++) {
    out.push([]);
    for (let c = 0; c < 3; c++) {
      let acc = new Map();
      for (let k = 0; k < 3; k++) acc = addPoly(acc, mulPoly(A[r][k], B[k][c]));
      out[r].push(acc);
    }
  }
  return out;
}

/**
 * The rotation matrix of an Euler sequence as 3x3 (row-major) polynomials in c1, s1, ...,
 * where angle 1 is the first angle of the sequence. Uppercase = intrinsic
 * (R = R1·R2·R3), lowercase = extrinsic (R = R3·R2·R1), as in gyrogl/math.
 * @param {string} seq e.g. 'YXZ'
 * @returns {Map<string, number>[][]}
 */
export function symbolicEulerMatrix(seq) {
  if (!/^([XYZ]{3}|[xyz]{3})$/.test(seq) || seq[0].toLowerCase() === seq[1].toLowerCase() || seq[1].toLowerCase() === seq[2].toLowerCase()) {
    throw new RangeError(`symbolicEulerMatrix: bad sequence "${seq}"`);
  }
  const axes = [...seq.toLowerCase()].map((a) => AXIS[a]);
  const R = axes.map((axis, i) => elementary(axis, i + 1));
  const intrinsic = seq === seq.toUpperCase();
  return intrinsic ? mulMat(mulMat(R[0], R[1]), R[2]) : mulMat(mulMat(R[2], R[1]), R[0]);
}

/** Terms of a polynomial in a stable order: fewer factors first, then by key. */
function terms(p) {
  return [...p].sort((a, b) => a[0].length - b[0].length || (a[0] < b[0] ? -1 : a[0] > b[0] ? 1 : 0));
}

/**
 * Plain text of a polynomial, e.g. "c1c3 + s1s2s3" or "-s2".
 * @param {Map<string, number>} p
 */
export function polyToText(p) {
  if (p.size === 0) return '0';
  return terms(p)
    .map(([key, coef], i) => {
      const mag = Math.abs(coef);
      const body = key === '' ? String(mag) : (mag === 1 ? '' : String(mag)) + key;
      if (i === 0) return (coef < 0 ? '-' : '') + body;
      return (coef < 0 ? ' - ' : ' + ') + body;
    })
    .join('');
}

/**
 * LaTeX of a polynomial with subscripts: c_1 c_3 + s_1 s_2 s_3.
 * @param {Map<string, number>} p
 */
export function polyToLatex(p) {
  return polyToText(p).replace(/([cs])(\d)/g, '$1_{$2}');
}

/**
 * LaTeX of the whole matrix as a bmatrix.
 * @param {Map<string, number>[][]} M
 */
export function matrixToLatex(M) {
  return '\\begin{bmatrix}' + M.map((row) => row.map(polyToLatex).join(' & ')).join(' \\\\ ') + '\\end{bmatrix}';
}

/**
 * Parses text such as "c3s1s2 - c1s3" back into a polynomial (factors in any order), so a
 * test can compare a typed-in matrix with a generated one.
 * @param {string} text
 */
export function parsePoly(text) {
  const entries = [];
  const src = text.replace(/\s+/g, '');
  if (src === '0') return new Map();
  const re = /([+-]?)(\d*)((?:[cs]\d)*)/g;
  let m;
  while ((m = re.exec(src)) && m[0] !== '') {
    const coef = (m[1] === '-' ? -1 : 1) * (m[2] ? Number(m[2]) : 1);
    const factors = [];
    for (let i = 0; i < m[3].length; i += 2) factors.push([Number(m[3][i + 1]), m[3][i]]);
    entries.push([monomial(factors), coef]);
  }
  return poly(entries);
}

/**
 * Evaluates a polynomial at angles [a1, a2, a3] (radians).
 * @param {Map<string, number>} p
 * @param {number[]} angles
 */
export function evalPoly(p, angles) {
  let sum = 0;
  for (const [key, coef] of p) {
    let v = coef;
    for (const [i, f] of parseKey(key)) v *= f === 'c' ? Math.cos(angles[i - 1]) : Math.sin(angles[i - 1]);
    sum += v;
  }
  return sum;
}
