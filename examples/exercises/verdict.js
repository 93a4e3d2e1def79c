// The verdict on a student's function, computed by the page from the values the function
// returned (the student's code never decides whether it passed): the shape of each value,
// the comparison with the reference (tolerance 1e-9 on unit-scale values, quaternions up to
// sign where the statement allows it), and the first failing case with the hint that names
// the known mistake whose formula gives the same value on that case. DOM-free.
import { referenceYXZ } from './math.js';

export const TOLERANCE = 1e-9;
/** A known mistake explains a value when it matches it this closely (relative). */
const MISTAKE_TOLERANCE = 1e-7;
/** Cases per check: at least 20, fixed edge cases first (see catalog.js). */
export const SEED = 20260427;

/**
 * The Park-Miller sequence in (0, 1) from `seed`: the random cases, the same on every check.
 * @param {number} seed an integer in [1, 2^31 − 2]
 */
export function seededRandom(seed) {
  let s = seed;
  return () => (s = (s * 16807) % 2147483647) / 2147483647;
}

/** The cases of an exercise: argument lists, fixed then seeded random. */
export const casesOf = (exercise) => exercise.cases(seededRandom(SEED));

const SIZES = { matrix: [3, 3], quat: [4], quatExact: [4], vector: [3], angles: [3] };

/** A quaternion has one shape whether it is compared up to sign or exactly. */
const QUAT_SHAPE_TEXT = { en: 'a quaternion as an array [x, y, z, w]', zh: '四元数数组 [x, y, z, w]' };
const SHAPE_TEXT = {
  matrix: { en: 'a 3×3 matrix as an array of three rows, [[a, b, c], [d, e, f], [g, h, i]]', zh: '由三行组成的 3×3 矩阵数组 [[a, b, c], [d, e, f], [g, h, i]]' },
  quat: QUAT_SHAPE_TEXT,
  quatExact: QUAT_SHAPE_TEXT,
  vector: { en: 'a vector as an array [x, y, z]', zh: '向量数组 [x, y, z]' },
  angles: { en: 'three angles in radians, [alpha, beta, gamma]', zh: '三个弧度角 [alpha, beta, gamma]' },
};

/** What a snapshot (see harness.js) is, in words. */
function describeKind(v) {
  if (v === undefined || (v && v.kind === 'undefined')) return { en: 'nothing (undefined)', zh: '什么也没有（undefined）' };
  if (typeof v === 'number') return { en: `the number ${v}`, zh: `数字 ${v}` };
  if (Array.isArray(v)) return { en: `an array of ${v.length}`, zh: `长度为 ${v.length} 的数组` };
  if (v.kind === 'huge') return { en: `an array of ${v.length} entries`, zh: `含 ${v.length} 个元素的数组` };
  if (v.kind === 'deep') return { en: 'arrays nested too deeply', zh: '嵌套过深的数组' };
  return { en: `a value of type ${v.kind}`, zh: `类型为 ${v.kind} 的值` };
}

/**
 * Checks the shape of a returned value: null if it is right, else the problem in both languages.
 * @param {import('./catalog.js').Kind} kind
 * @param {any} v
 * @param {string} fn
 * @returns {{ en: string, zh: string } | null}
 */
export function shapeProblem(kind, v, fn) {
  const [n, m] = SIZES[kind];
  const want = SHAPE_TEXT[kind];
  const wrong = () => {
    const got = describeKind(v);
    return { en: `${fn} returned ${got.en}; expected ${want.en}.`, zh: `${fn} 返回了${got.zh}；应返回${want.zh}。` };
  };
  if (!Array.isArray(v) || v.length !== n) return wrong();
  for (let i = 0; i < n; i++) {
    const row = v[i];
    if (m === undefined) {
      if (typeof row !== 'number') return wrong();
      if (!Number.isFinite(row)) return notFinite(fn, row, `[${i}]`);
      continue;
    }
    if (!Array.isArray(row) || row.length !== m || row.some((c) => typeof c !== 'number')) return wrong();
    for (let j = 0; j < m; j++) if (!Number.isFinite(row[j])) return notFinite(fn, row[j], `[${i}][${j}]`);
  }
  return null;
}

function notFinite(fn, value, where) {
  const nan = Number.isNaN(value);
  return nan
    ? {
        en: `${fn} returned NaN at ${where}. NaN comes from 0/0, the square root of a negative number, or asin/acos of a value beyond ±1: find the line that computes it.`,
        zh: `${fn} 在 ${where} 处返回了 NaN。NaN 来自 0/0、负数的平方根，或超出 ±1 的 asin/acos：找到计算它的那一行。`,
      }
    : {
        en: `${fn} returned ${value} at ${where}: a division by zero?`,
        zh: `${fn} 在 ${where} 处返回了 ${value}：是不是除以了零？`,
      };
}

/** The largest |a − b| over matching entries, relative to max(1, |b|). */
function distance(a, b) {
  const fa = a.flat();
  const fb = b.flat();
  let d = 0;
  for (let i = 0; i < fa.length; i++) d = Math.max(d, Math.abs(fa[i] - fb[i]) / Math.max(1, Math.abs(fb[i])));
  return d;
}

/**
 * How far a (well-shaped) value is from the expected one, in the exercise's sense.
 * @param {import('./catalog.js').Kind} kind
 * @param {any} got
 * @param {any} expected
 * @param {any[]} args
 */
export function mismatch(kind, got, expected, args) {
  if (kind === 'quat') return Math.min(distance(got, expected), distance(got.map((c) => -c), expected));
  if (kind === 'angles') {
    // Any angles that give m back, with β in [−π/2, π/2].
    if (Math.abs(got[1]) > Math.PI / 2 + TOLERANCE) return Infinity;
    return distance(referenceYXZ(got[0], got[1], got[2]), args[0]);
  }
  return distance(got, expected);
}

/** The known mistake whose formula gives `got` on this case and explains the most cases. */
function findMistake(exercise, cases, values, at) {
  let best = null;
  let bestScore = 0;
  for (const mistake of exercise.mistakes) {
    const explains = (k) => {
      const v = values[k];
      if (v === undefined || shapeProblem(exercise.kind, v, exercise.fn)) return false;
      let wrong;
      try {
        wrong = mistake.formula(...structuredClone(cases[k]));
      } catch {
        return false;
      }
      if (shapeProblem(exercise.kind, wrong, exercise.fn)) return false;
      return exercise.kind === 'angles'
        ? distance(referenceYXZ(v[0], v[1], v[2]), referenceYXZ(wrong[0], wrong[1], wrong[2])) <= MISTAKE_TOLERANCE
        : mismatch(exercise.kind, v, wrong, cases[k]) <= MISTAKE_TOLERANCE;
    };
    if (!explains(at)) continue;
    let score = 0;
    for (let k = 0; k < cases.length; k++) if (explains(k)) score++;
    if (score > bestScore) {
      best = mistake;
      bestScore = score;
    }
  }
  return best;
}

/**
 * @typedef {{ value?: any, error?: { message: string, line?: number, column?: number } }} Outcome
 *   one case's result from the worker: the returned value (a snapshot) or what was thrown
 * @typedef {object} Verdict
 * @property {boolean} passed
 * @property {number} cases
 * @property {{ index: number, input: any[], expected: any, got: any, hint?: { en: string, zh: string }, mistake?: string }} [failure]
 * @property {{ message: { en: string, zh: string } | string, line?: number, column?: number }} [error]
 */

/**
 * The verdict on the outcomes of one run over `cases` (casesOf(exercise)).
 * @param {import('./catalog.js').Exercise} exercise
 * @param {any[][]} cases
 * @param {Outcome[]} outcomes  one per case, in order (anything else is a problem of the run)
 * @returns {Verdict}
 */
export function judge(exercise, cases, outcomes) {
  const values = outcomes.map((o) => (o && 'value' in o ? o.value : undefined));
  for (let k = 0; k < cases.length; k++) {
    const o = outcomes[k];
    if (!o) return { passed: false, cases: cases.length, error: { message: { en: `no answer for case ${k + 1}`, zh: `第 ${k + 1} 个用例没有结果` } } };
    if (o.error) return { passed: false, cases: cases.length, error: { ...o.error } };
    const expected = exercise.reference(...structuredClone(cases[k]));
    const shape = shapeProblem(exercise.kind, o.value, exercise.fn);
    const failure = { index: k, input: cases[k], expected, got: o.value };
    if (shape) return { passed: false, cases: cases.length, failure: { ...failure, hint: shape } };
    if (mismatch(exercise.kind, o.value, expected, cases[k]) > TOLERANCE) {
      const mistake = findMistake(exercise, cases, values, k);
      const hint = mistake ? mistake.hint : exercise.kind === 'angles' && Math.abs(o.value[1]) > Math.PI / 2 + TOLERANCE ? BETA_RANGE : GENERIC;
      return { passed: false, cases: cases.length, failure: { ...failure, hint, ...(mistake ? { mistake: mistake.id } : {}) } };
    }
  }
  return { passed: true, cases: cases.length };
}

const GENERIC = {
  en: 'This is not a mistake I recognise. Work this case by hand from the formula above and compare with your code, one step at a time.',
  zh: '这不是我认得的常见错误。按上面的公式手算这个用例，再逐步与代码对照。',
};
const BETA_RANGE = { en: 'β must be in [−π/2, π/2]: asin gives such an angle.', zh: 'β 必须在 [−π/2, π/2] 内：asin 给出的正是这样的角。' };
