// The six orders in which T, R and S can be multiplied, in words (en, zh) and in the block
// form [[M3, t'], [0, 1]] of their product. Pure and DOM-free.

/** The composition orders offered by the page, the usual one first. */
export const ORDERS = ['TRS', 'TSR', 'RTS', 'RST', 'STR', 'SRT'];

/**
 * What each order does, read from right to left (the rightmost factor acts first), and
 * why it can still equal T·R·S in special cases.
 * @type {Record<string, { en: string, zh: string, sameEn: string, sameZh: string }>}
 */
export const ORDER_TEXT = {
  TRS: {
    en: 'Scale along the airplane’s own axes, turn it about its own origin, then move it to t. It turns in place; this is what position / rotation / scale do.',
    zh: '先沿飞机自身的轴缩放，再绕它自己的原点转动，最后移到 t。飞机原地转动；这正是 position / rotation / scale 的做法。',
    sameEn: '',
    sameZh: '',
  },
  TSR: {
    en: 'Turn first, then scale along the world axes, then move to t. A non-uniform scale after a rotation stretches the airplane along world directions: it shears.',
    zh: '先转动，再沿世界坐标轴缩放，最后移到 t。先旋转后做非均匀缩放，会沿世界方向拉伸飞机：产生切变。',
    sameEn: 'here S·R = R·S (for example the scale is uniform, or there is no turn).',
    sameZh: '此处 S·R = R·S（例如缩放是均匀的，或没有转动）。',
  },
  RTS: {
    en: 'Scale, move to t, then turn everything about the world origin. The airplane swings around the origin: it ends at R·t, not at t.',
    zh: '先缩放，再移到 t，然后绕世界原点转动一切。飞机绕原点摆动：它最终位于 R·t，而不是 t。',
    sameEn: 'here R·t = t (no turn, t = 0, or t along the rotation axis).',
    sameZh: '此处 R·t = t（没有转动、t = 0，或 t 沿着旋转轴）。',
  },
  RST: {
    en: 'Move to t first, then scale about the world origin (the offset is scaled too: S·t), then turn about the origin. The airplane ends at R·S·t.',
    zh: '先移到 t，再以世界原点为中心缩放（平移量也被缩放：S·t），然后绕原点转动。飞机最终位于 R·S·t。',
    sameEn: 'here R·S·t = t (for example t = 0).',
    sameZh: '此处 R·S·t = t（例如 t = 0）。',
  },
  STR: {
    en: 'Turn, move to t, then scale everything about the world origin: the offset becomes S·t, and a non-uniform scale after the turn shears the airplane.',
    zh: '先转动，再移到 t，然后以世界原点为中心缩放一切：平移量变为 S·t，而转动之后的非均匀缩放会使飞机切变。',
    sameEn: 'here S·R = R·S and S·t = t (for example no turn and t = 0).',
    sameZh: '此处 S·R = R·S 且 S·t = t（例如没有转动且 t = 0）。',
  },
  SRT: {
    en: 'Move to t first, turn about the world origin, then scale about the origin: the airplane ends at S·R·t, and a non-uniform scale shears it.',
    zh: '先移到 t，再绕世界原点转动，最后以原点为中心缩放：飞机最终位于 S·R·t，非均匀缩放还会使它切变。',
    sameEn: 'here S·R = R·S and S·R·t = t (for example uniform scale and t = 0).',
    sameZh: '此处 S·R = R·S 且 S·R·t = t（例如均匀缩放且 t = 0）。',
  },
};

/**
 * LaTeX of the product, e.g. 'T\\,R\\,S'.
 * @param {string} order
 */
export function productLatex(order) {
  return order.split('').join('\\,');
}

/**
 * LaTeX of the product in block form: the 3×3 part is the product of the linear factors
 * (T has I there), the last column is the product of the linear factors left of T times t.
 * @param {string} order
 */
export function blockLatex(order) {
  const sub = (f) => `${f}_3`;
  const linear = order.replace('T', '').split('').map(sub).join('\\,');
  const left = order.slice(0, order.indexOf('T')).split('').map(sub).join('\\,');
  const column = left ? `${left}\\,\\mathbf t` : '\\mathbf t';
  return String.raw`\begin{bmatrix} ${linear} & ${column} \\ \mathbf 0^{\mathsf T} & 1 \end{bmatrix}`;
}

/**
 * Whether the columns of the upper-left 3×3 block of a column-major 4×4 are mutually
 * perpendicular (no shear), relative to their lengths.
 * @param {ArrayLike<number>} m
 * @param {number} [tolerance=1e-9]
 */
export function columnsOrthogonal(m, tolerance = 1e-9) {
  const col = (j) => [m[4 * j], m[4 * j + 1], m[4 * j + 2]];
  const cols = [col(0), col(1), col(2)];
  for (let i = 0; i < 3; i++) {
    for (let j = i + 1; j < 3; j++) {
      const a = cols[i];
      const b = cols[j];
      const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      const n = Math.hypot(...a) * Math.hypot(...b);
      if (Math.abs(d) > tolerance * n) return false;
    }
  }
  return true;
}
