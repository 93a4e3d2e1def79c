// Number formatting for the readouts: fixed decimals, no "-0.000", aligned columns.

/**
 * @param {number} v
 * @param {number} [digits=3]
 */
export function fmt(v, digits = 3) {
  if (!Number.isFinite(v)) return String(v);
  const s = v.toFixed(digits);
  // -0.000 reads as a sign error to a student; show 0.000.
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

/**
 * Rows of a column-major matrix (3x3 from 9 numbers, 4x4 from 16), formatted.
 * @param {ArrayLike<number>} m
 * @param {number} n 3 or 4
 * @param {number} [digits=3]
 * @returns {string[][]}
 */
export function matrixRows(m, n, digits = 3) {
  const rows = [];
  for (let r = 0; r < n; r++) {
    const row = [];
    for (let c = 0; c < n; c++) row.push(fmt(m[c * n + r], digits));
    rows.push(row);
  }
  return rows;
}

/**
 * The upper-left 3x3 of a column-major 4x4, as 9 column-major numbers.
 * @param {ArrayLike<number>} m4
 */
export function upper3x3(m4) {
  return [m4[0], m4[1], m4[2], m4[4], m4[5], m4[6], m4[8], m4[9], m4[10]];
}
