// The code exercises' checking (examples/exercises/): each student's text is put in the very
// worker script the page builds (harness.js) and run in a fresh node:vm context standing in for
// the worker, and the verdict is computed by verdict.js from the values posted back.
// The correct solutions are written here (other forms than the page's solutions: closed-form
// entries, Rodrigues' formula, the quaternion's matrix read back); each passes. At least two
// classic wrong solutions per exercise fail, with the hint naming their mistake.
import { describe, it, expect } from 'vitest';
import vm from 'node:vm';
import { readFileSync } from 'node:fs';
import { EXERCISES, exerciseById } from '../../examples/exercises/catalog.js';
import { judge, casesOf, shapeProblem, seededRandom } from '../../examples/exercises/verdict.js';
import { workerSource } from '../../examples/exercises/harness.js';
import { firstSyntaxError } from '../../examples/exercises/syntax.js';
import { validCode, MAX_CODE } from '../../examples/exercises/storage.js';

/** Runs `code` as the page's worker would, on the exercise's cases; returns the posted message. */
function runInWorkerScript(exercise, code, cases = casesOf(exercise)) {
  const { source, offset } = workerSource({ name: exercise.fn, code, cases, nonce: 'n0nce' });
  const posted = [];
  const context = vm.createContext({ self: { postMessage: (m) => posted.push(m) }, location: { href: 'blob:exercise-test' } });
  new vm.Script(source, { filename: 'blob:exercise-test' }).runInContext(context, { timeout: 5000 });
  return { posted, offset };
}

function check(id, code) {
  const exercise = exerciseById(id);
  const cases = casesOf(exercise);
  const { posted } = runInWorkerScript(exercise, code, cases);
  expect(posted).toHaveLength(1);
  expect(posted[0].nonce).toBe('n0nce');
  expect(posted[0].outcomes, JSON.stringify(posted[0])).toBeDefined();
  return judge(exercise, cases, posted[0].outcomes);
}

// Shared pieces of the students' code (each student text is self-contained).
const HAMILTON = `
const hamilton = (p, q) => [
  p[3] * q[0] + p[0] * q[3] + p[1] * q[2] - p[2] * q[1],
  p[3] * q[1] - p[0] * q[2] + p[1] * q[3] + p[2] * q[0],
  p[3] * q[2] + p[0] * q[1] - p[1] * q[0] + p[2] * q[3],
  p[3] * q[3] - p[0] * q[0] - p[1] * q[1] - p[2] * q[2],
];`;
const ABOUT = `const about = (x, y, z, a) => [x * Math.sin(a / 2), y * Math.sin(a / 2), z * Math.sin(a / 2), Math.cos(a / 2)];`;
// Ry·Rx·Rz written out entry by entry (docs/lesson.md#yxz-matrix), for the matrix exercises.
const YXZ_CLOSED = `
function yxz(a, b, g) {
  const ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b), cg = Math.cos(g), sg = Math.sin(g);
  return [
    [ca * cg + sa * sb * sg, -ca * sg + sa * sb * cg, sa * cb],
    [cb * sg, cb * cg, -sb],
    [-sa * cg + ca * sb * sg, sa * sg + ca * sb * cg, ca * cb],
  ];
}`;

/**
 * A student's eulerMatrixYXZ that builds Ry(α), Rx(β), Rz(γ) and returns `product` of them
 * (the source of a JavaScript expression in mul, Rx, Ry, Rz): a wrong answer when the order is.
 */
const elementaryProduct = (product) => `function eulerMatrixYXZ(a, b, g) {
  const mul = (A, B) => A.map((r) => B[0].map((_, j) => r.reduce((s, x, k) => s + x * B[k][j], 0)));
  const c = Math.cos, s = Math.sin;
  const Ry = [[c(a), 0, s(a)], [0, 1, 0], [-s(a), 0, c(a)]];
  const Rx = [[1, 0, 0], [0, c(b), -s(b)], [0, s(b), c(b)]];
  const Rz = [[c(g), -s(g), 0], [s(g), c(g), 0], [0, 0, 1]];
  return ${product};
}`;

const CASES = {
  'rotation-matrices': {
    right: `function rotationMatrix(axis, angle) {
  // Rodrigues: R = I + sin θ K + (1 − cos θ) K², K the cross-product matrix of the unit axis.
  const u = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] }[axis];
  const K = [[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]];
  const K2 = K.map((r) => [0, 1, 2].map((j) => r[0] * K[0][j] + r[1] * K[1][j] + r[2] * K[2][j]));
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => (i === j ? 1 : 0) + Math.sin(angle) * K[i][j] + (1 - Math.cos(angle)) * K2[i][j]));
}`,
    wrong: [
      [
        'transpose',
        `function rotationMatrix(axis, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  if (axis === 'x') return [[1, 0, 0], [0, c, s], [0, -s, c]];
  if (axis === 'y') return [[c, 0, -s], [0, 1, 0], [s, 0, c]];
  return [[c, s, 0], [-s, c, 0], [0, 0, 1]];
}`,
        /transpose/,
      ],
      [
        'ry-signs',
        `function rotationMatrix(axis, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'y') return [[c, 0, -s], [0, 1, 0], [s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}`,
        /Ry/,
      ],
      [
        'degrees',
        `function rotationMatrix(axis, angle) {
  const r = angle * Math.PI / 180, c = Math.cos(r), s = Math.sin(r);
  if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}`,
        /radians/,
      ],
    ],
  },
  'yxz-matrix': {
    right: `${YXZ_CLOSED}
function eulerMatrixYXZ(alpha, beta, gamma) { return yxz(alpha, beta, gamma); }`,
    wrong: [
      [
        'reversed',
        elementaryProduct('mul(mul(Rz, Rx), Ry)'),
        /reverse order/,
      ],
      [
        'transposed',
        `${YXZ_CLOSED}
function eulerMatrixYXZ(a, b, g) { const m = yxz(a, b, g); return m[0].map((_, j) => m.map((r) => r[j])); }`,
        /transpose/,
      ],
      [
        'xyz',
        elementaryProduct('mul(mul(Rx, Ry), Rz)'),
        /x, y, z/,
      ],
    ],
  },
  'axis-angle': {
    right: `function quatFromAxisAngle(axis, degrees) {
  const n = Math.sqrt(axis[0] ** 2 + axis[1] ** 2 + axis[2] ** 2);
  const h = degrees * Math.PI / 360;
  return [axis[0] / n * Math.sin(h), axis[1] / n * Math.sin(h), axis[2] / n * Math.sin(h), Math.cos(h)];
}`,
    wrong: [
      [
        'full-angle',
        `function quatFromAxisAngle(axis, degrees) {
  const n = Math.hypot(...axis), t = degrees * Math.PI / 180;
  return [...axis.map((c) => c / n * Math.sin(t)), Math.cos(t)];
}`,
        /full angle/,
      ],
      [
        'radians',
        `function quatFromAxisAngle(axis, degrees) {
  const n = Math.hypot(...axis);
  return [...axis.map((c) => c / n * Math.sin(degrees / 2)), Math.cos(degrees / 2)];
}`,
        /degrees/,
      ],
      [
        'not-normalised',
        `function quatFromAxisAngle(axis, degrees) {
  const h = degrees * Math.PI / 360;
  return [...axis.map((c) => c * Math.sin(h)), Math.cos(h)];
}`,
        /not normalised/,
      ],
      [
        'w-first',
        `function quatFromAxisAngle(axis, degrees) {
  const n = Math.hypot(...axis), h = degrees * Math.PI / 360;
  return [Math.cos(h), ...axis.map((c) => c / n * Math.sin(h))];
}`,
        /\[w, x, y, z\]/,
      ],
    ],
  },
  'euler-to-quat': {
    // The quaternion read back from the closed-form matrix (the largest-diagonal method).
    right: `${YXZ_CLOSED}
function quatFromEulerYXZ(alpha, beta, gamma) {
  const m = yxz(alpha, beta, gamma);
  const t = m[0][0] + m[1][1] + m[2][2];
  if (t > 0) {
    const s = 2 * Math.sqrt(1 + t);
    return [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4];
  }
  if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    const s = 2 * Math.sqrt(1 + m[0][0] - m[1][1] - m[2][2]);
    return [s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s];
  }
  if (m[1][1] >= m[2][2]) {
    const s = 2 * Math.sqrt(1 + m[1][1] - m[0][0] - m[2][2]);
    return [(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s];
  }
  const s = 2 * Math.sqrt(1 + m[2][2] - m[0][0] - m[1][1]);
  return [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s];
}`,
    wrong: [
      ['reversed', `${HAMILTON}\n${ABOUT}\nfunction quatFromEulerYXZ(a, b, g) { return hamilton(hamilton(about(0, 0, 1, g), about(1, 0, 0, b)), about(0, 1, 0, a)); }`, /reversed/],
      ['full-angles', `${HAMILTON}\nconst full = (x, y, z, a) => [x * Math.sin(a), y * Math.sin(a), z * Math.sin(a), Math.cos(a)];\nfunction quatFromEulerYXZ(a, b, g) { return hamilton(hamilton(full(0, 1, 0, a), full(1, 0, 0, b)), full(0, 0, 1, g)); }`, /full angles/],
      ['xyz', `${HAMILTON}\n${ABOUT}\nfunction quatFromEulerYXZ(a, b, g) { return hamilton(hamilton(about(1, 0, 0, b), about(0, 1, 0, a)), about(0, 0, 1, g)); }`, /x, y, z/],
    ],
  },
  'quat-multiply': {
    // Through 4×4 left-multiplication matrix of a acting on b.
    right: `function quatMultiply(a, b) {
  const [x, y, z, w] = a;
  const L = [[w, -z, y, x], [z, w, -x, y], [-y, x, w, z], [-x, -y, -z, w]];
  return L.map((r) => r[0] * b[0] + r[1] * b[1] + r[2] * b[2] + r[3] * b[3]);
}`,
    wrong: [
      ['reversed', `${HAMILTON}\nfunction quatMultiply(a, b) { return hamilton(b, a); }`, /b·a/],
      [
        'no-cross',
        `function quatMultiply(a, b) {
  return [a[3] * b[0] + b[3] * a[0], a[3] * b[1] + b[3] * a[1], a[3] * b[2] + b[3] * a[2], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]];
}`,
        /cross product/,
      ],
      ['dot-sign', `${HAMILTON}\nfunction quatMultiply(a, b) { const p = hamilton(a, b); p[3] = a[3] * b[3] + a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; return p; }`, /wrong sign/],
    ],
  },
  'rotate-vector': {
    // v' = v + 2w (u × v) + 2 u × (u × v), u the vector part (the expanded sandwich).
    right: `function rotateVector(q, v) {
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const u = [q[0], q[1], q[2]];
  const c1 = cross(u, v);
  const c2 = cross(u, c1);
  return [0, 1, 2].map((i) => v[i] + 2 * q[3] * c1[i] + 2 * c2[i]);
}`,
    wrong: [
      ['inverse-first', `${HAMILTON}\nfunction rotateVector(q, v) { const qi = [-q[0], -q[1], -q[2], q[3]]; return hamilton(hamilton(qi, [...v, 0]), q).slice(0, 3); }`, /q⁻¹·v·q/],
      ['no-inverse', `${HAMILTON}\nfunction rotateVector(q, v) { return hamilton(hamilton(q, [...v, 0]), q).slice(0, 3); }`, /inverse is missing/],
    ],
  },
  'matrix-to-euler': {
    right: `function eulerFromMatrixYXZ(m) {
  const beta = Math.atan2(-m[1][2], Math.hypot(m[1][0], m[1][1]));
  if (Math.hypot(m[1][0], m[1][1]) > 1e-9) return [Math.atan2(m[0][2], m[2][2]), beta, Math.atan2(m[1][0], m[1][1])];
  // Locked: alpha + gamma (beta = +90°) or alpha − gamma (−90°) is all there is; gamma = 0.
  return [Math.atan2(-m[2][0], m[0][0]), beta, 0];
}`,
    wrong: [
      ['lock', `function eulerFromMatrixYXZ(m) { return [Math.atan2(m[0][2], m[2][2]), Math.asin(-m[1][2]), Math.atan2(m[1][0], m[1][1])]; }`, /gimbal lock/],
      [
        'transposed',
        `function eulerFromMatrixYXZ(m) {
  const b = Math.asin(Math.max(-1, Math.min(1, -m[2][1])));
  if (Math.abs(m[2][1]) < 1 - 1e-12) return [Math.atan2(m[2][0], m[2][2]), b, Math.atan2(m[0][1], m[1][1])];
  return [Math.atan2(-m[0][2], m[0][0]), b, 0];
}`,
        /transpose/,
      ],
      [
        'degrees',
        `function eulerFromMatrixYXZ(m) {
  const d = 180 / Math.PI, sb = Math.max(-1, Math.min(1, -m[1][2]));
  if (Math.abs(sb) < 1 - 1e-12) return [Math.atan2(m[0][2], m[2][2]) * d, Math.asin(sb) * d, Math.atan2(m[1][0], m[1][1]) * d];
  return [Math.atan2(-m[2][0], m[0][0]) * d, Math.asin(sb) * d, 0];
}`,
        /degrees/,
      ],
    ],
  },
  'spinning-top': {
    right: `${HAMILTON}\n${ABOUT}
function topQuaternion(t) {
  const turn = 2 * Math.PI;
  return hamilton(hamilton(about(0, 1, 0, 0.25 * turn * t), about(1, 0, 0, Math.PI / 9)), about(0, 1, 0, 2 * turn * t));
}`,
    wrong: [
      ['swapped', `${HAMILTON}\n${ABOUT}\nfunction topQuaternion(t) { return hamilton(hamilton(about(0, 1, 0, 4 * Math.PI * t), about(1, 0, 0, Math.PI / 9)), about(0, 1, 0, 0.5 * Math.PI * t)); }`, /swapped/],
      ['world-spin', `${HAMILTON}\n${ABOUT}\nfunction topQuaternion(t) { return hamilton(hamilton(about(0, 1, 0, 0.5 * Math.PI * t), about(0, 1, 0, 4 * Math.PI * t)), about(1, 0, 0, Math.PI / 9)); }`, /world’s y, not its own/],
      ['turns-as-radians', `${HAMILTON}\n${ABOUT}\nfunction topQuaternion(t) { return hamilton(hamilton(about(0, 1, 0, 0.25 * t), about(1, 0, 0, Math.PI / 9)), about(0, 1, 0, 2 * t)); }`, /2π/],
    ],
  },
  slerp: {
    // Through the exponential map: a·(a⁻¹·b)^t, with b on a's hemisphere.
    right: `${HAMILTON}
function slerp(a, b, t) {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const c = d < 0 ? b.map((x) => -x) : b;
  const r = hamilton([-a[0], -a[1], -a[2], a[3]], c);
  const s = Math.hypot(r[0], r[1], r[2]);
  const half = Math.atan2(s, r[3]);
  const k = s > 1e-15 ? Math.sin(t * half) / s : t;
  const p = [r[0] * k, r[1] * k, r[2] * k, Math.cos(t * half)];
  return hamilton(a, p);
}`,
    wrong: [
      [
        'no-flip',
        `function slerp(a, b, t) {
  const cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const th = Math.acos(Math.min(1, Math.max(-1, cos)));
  if (Math.sin(th) < 1e-9) { const q = a.map((x, i) => x + t * (b[i] - x)); const l = Math.hypot(...q); return q.map((x) => x / l); }
  return a.map((x, i) => (Math.sin((1 - t) * th) * x + Math.sin(t * th) * b[i]) / Math.sin(th));
}`,
        /long way/,
      ],
      [
        'nlerp',
        `function slerp(a, b, t) {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const c = d < 0 ? b.map((x) => -x) : b;
  const q = a.map((x, i) => (1 - t) * x + t * c[i]);
  const l = Math.hypot(...q);
  return q.map((x) => x / l);
}`,
        /nlerp/,
      ],
      [
        'lerp',
        `function slerp(a, b, t) {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const c = d < 0 ? b.map((x) => -x) : b;
  return a.map((x, i) => (1 - t) * x + t * c[i]);
}`,
        /not unit/,
      ],
    ],
  },
};

describe('the exercises', () => {
  it('are the nine of the issue, in the lesson’s order, each with at least 20 cases and two known mistakes', () => {
    expect(EXERCISES.map((e) => [e.id, e.fn])).toEqual([
      ['rotation-matrices', 'rotationMatrix'],
      ['yxz-matrix', 'eulerMatrixYXZ'],
      ['axis-angle', 'quatFromAxisAngle'],
      ['euler-to-quat', 'quatFromEulerYXZ'],
      ['quat-multiply', 'quatMultiply'],
      ['rotate-vector', 'rotateVector'],
      ['matrix-to-euler', 'eulerFromMatrixYXZ'],
      ['spinning-top', 'topQuaternion'],
      ['slerp', 'slerp'],
    ]);
    for (const e of EXERCISES) {
      expect(casesOf(e).length, e.id).toBeGreaterThanOrEqual(20);
      expect(e.mistakes.length, e.id).toBeGreaterThanOrEqual(2);
      for (const lang of ['en', 'zh']) {
        expect(e.title[lang] && e.statement[lang]).toBeTruthy();
        for (const m of e.mistakes) expect(m.hint[lang].length, `${e.id} ${m.id}`).toBeGreaterThan(20);
      }
      expect(e.starter).toMatch(new RegExp(`function ${e.fn}\\(${e.params.join(', ')}\\)`));
      expect(e.starter).toMatch(/\/\/ your code/);
    }
  });

  it('the cases are the same on every check (seeded) and include the edge cases the issue lists', () => {
    for (const e of EXERCISES) expect(JSON.stringify(casesOf(e))).toBe(JSON.stringify(casesOf(e)));
    const angles = casesOf(exerciseById('rotation-matrices')).map((c) => c[1]);
    for (const a of [0, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI, 2 * Math.PI]) expect(angles).toContain(a);
    const degrees = casesOf(exerciseById('axis-angle'));
    for (const d of [0, 90, -90, 180, -180, 360]) expect(degrees.map((c) => c[1])).toContain(d);
    expect(degrees.some(([axis]) => Math.abs(Math.hypot(...axis) - 1) > 0.5)).toBe(true);
    const times = casesOf(exerciseById('spinning-top')).map((c) => c[0]);
    expect(times).toContain(0);
    expect(times).toContain(4); // a full turn of the precession (and 8 of the spin)
    const slerps = casesOf(exerciseById('slerp'));
    expect(slerps.some(([a, b]) => a.every((c, i) => c === -b[i]))).toBe(true);
    // Gimbal lock as exact matrices: m12 = ∓1, exact zeros where cos β = 0, both signs, α ≠ ±γ.
    const locks = casesOf(exerciseById('matrix-to-euler')).map((c) => c[0]).filter((m) => Math.abs(m[1][2]) === 1);
    expect(new Set(locks.map((m) => m[1][2]))).toEqual(new Set([1, -1]));
    for (const m of locks) for (const [i, j] of [[0, 2], [2, 2], [1, 0], [1, 1]]) expect(Math.abs(m[i][j])).toBe(0);
  });

  it('each links a section of the notes that exists (docs/lesson.md anchors)', () => {
    const lesson = readFileSync(new URL('../../docs/lesson.md', import.meta.url), 'utf8');
    const zh = readFileSync(new URL('../../docs/lesson.zh.md', import.meta.url), 'utf8');
    for (const e of EXERCISES) {
      expect(lesson, e.id).toContain(`<a id="${e.notes}"></a>`);
      expect(zh, e.id).toContain(`<a id="${e.notes}"></a>`);
    }
  });

  it('the seeded random sequence is Park-Miller from the seed', () => {
    const r = seededRandom(1);
    expect(r()).toBe(16807 / 2147483647);
    expect(r()).toBe((16807 * 16807) % 2147483647 / 2147483647);
  });
});

describe.each(Object.entries(CASES))('%s', (id, { right, wrong }) => {
  it('a correct solution written here passes every case', () => {
    const v = check(id, right);
    expect(v.failure?.hint?.en ?? v.error, JSON.stringify(v.failure ?? v.error)).toBeUndefined();
    expect(v.passed).toBe(true);
    expect(v.cases).toBeGreaterThanOrEqual(20);
  });

  it('the page’s own solution passes too', () => {
    expect(check(id, exerciseById(id).solution).passed).toBe(true);
  });

  it('the starter (an empty body) fails, saying what was expected', () => {
    const v = check(id, exerciseById(id).starter);
    expect(v.passed).toBe(false);
    expect(v.failure.hint.en).toMatch(/returned nothing \(undefined\); expected/);
  });

  it.each(wrong)('the classic mistake "%s" fails with the hint that names it', (mistake, code, words) => {
    const v = check(id, code);
    expect(v.passed).toBe(false);
    expect(v.failure, JSON.stringify(v.error)).toBeDefined();
    expect(v.failure.mistake).toBe(mistake);
    expect(v.failure.hint.en).toMatch(words);
    expect(v.failure.hint.zh).toMatch(/[\u4e00-\u9fff]/);
    // The failure carries the input, the expected value and what the code returned.
    expect(v.failure.input).toEqual(casesOf(exerciseById(id))[v.failure.index]);
    expect(v.failure.expected).toBeDefined();
    expect(v.failure.got).toBeDefined();
  });
});

describe('values of the wrong kind, and errors', () => {
  const ex = exerciseById('axis-angle');
  it('NaN is a failure that says NaN and where', () => {
    const v = check('axis-angle', 'function quatFromAxisAngle(axis, d) { return [0, 0, 0, Math.sqrt(-1)]; }');
    expect(v.passed).toBe(false);
    expect(v.failure.hint.en).toMatch(/NaN at \[3\]/);
  });
  it('a huge array, a string, an object and a short array each name what was expected', () => {
    for (const [body, what] of [
      ['return new Array(100000).fill(0);', /an array of 100000 entries/],
      ["return 'q';", /type string/],
      ['return { x: 0, y: 0, z: 0, w: 1 };', /type object/],
      ['return [0, 0, 1];', /an array of 3/],
    ]) {
      const v = check('axis-angle', `function quatFromAxisAngle(axis, d) { ${body} }`);
      expect(v.failure.hint.en).toMatch(what);
      expect(v.failure.hint.en).toMatch(/expected a quaternion as an array \[x, y, z, w\]/);
    }
  });
  it('a missing function is reported as missing', () => {
    const { posted } = runInWorkerScript(ex, 'function quatFromAxisangle(axis, d) { return [0, 0, 0, 1]; }');
    expect(posted).toEqual([{ nonce: 'n0nce', missing: true }]);
  });
  it('a runtime error is reported with the line in the editor (the wrapper’s lines offset)', () => {
    const code = 'function quatFromAxisAngle(axis, d) {\n  const u = axis.normalized();\n  return u;\n}';
    const { posted } = runInWorkerScript(ex, code);
    const [{ error }] = posted[0].outcomes;
    expect(error.message).toMatch(/TypeError/);
    expect(error.line).toBe(2);
    expect(error.column).toBe(18);
  });
  it('an error at the top level of the code is reported with its line', () => {
    const { posted } = runInWorkerScript(ex, '\n\nnull.x;\nfunction quatFromAxisAngle() {}');
    expect(posted[0].error.line).toBe(3);
  });
  it('a syntax error names the line: the wrapper adds lines only before the code', () => {
    const { source, offset } = workerSource({ name: 'slerp', code: 'function slerp(a, b, t) {\n  return [;\n}', cases: [], nonce: 'x' });
    let err;
    try {
      new vm.Script(source, { filename: 'w.js' });
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(SyntaxError);
    expect(Number(/w\.js:(\d+)/.exec(err.stack)[1]) - offset).toBe(2);
  });
  it('where the browser gives a syntax error no line, the editor’s parser finds it', () => {
    expect(firstSyntaxError('function f(a) {\n  const h = a / 2;\n  return [0, 0, 0 h];\n}\n')).toEqual({ line: 3, column: 19 });
    expect(firstSyntaxError('function f() {\n  if (x {\n  }\n}')?.line).toBe(2);
    expect(firstSyntaxError('function f(a) {\n  return [a, 1];\n}\n')).toBeNull();
  });
  it('a thrown non-Error is described, not crashed on', () => {
    const { posted } = runInWorkerScript(ex, "function quatFromAxisAngle() { throw { toString() { throw 1; } }; }");
    expect(posted[0].outcomes[0].error.message).toMatch(/which is not an Error/);
  });
  it('the code cannot change the built-ins the harness uses, nor see the cases’ originals', () => {
    const code = 'function quatFromAxisAngle(axis, d) { axis[0] = 99; Array.isArray = () => false; JSON.parse = () => []; return [0, 0, 0, 1]; }';
    const { posted } = runInWorkerScript(ex, code);
    expect(posted[0].outcomes).toHaveLength(casesOf(ex).length);
    expect(posted[0].outcomes[1]).toEqual({ value: [0, 0, 0, 1] });
  });
  it('a shared link’s code is used only if it is text of at most MAX_CODE characters without control characters', () => {
    expect(validCode('function f() {\n\treturn 1; // 代码\r\n}')).toBe('function f() {\n\treturn 1; // 代码\r\n}');
    expect(validCode('x'.repeat(MAX_CODE))).toHaveLength(MAX_CODE);
    for (const bad of ['', 'x'.repeat(MAX_CODE + 1), 'a\u0000b', 'a\u001bb', 'a\u007fb', null, 42, ['x']]) expect(validCode(bad)).toBeNull();
  });
  it('the function name must be an identifier', () => {
    expect(() => workerSource({ name: 'a b', code: '', cases: [], nonce: '' })).toThrow(/not an identifier/);
  });
  it('shapeProblem accepts the right shape and rejects others', () => {
    expect(shapeProblem('matrix', [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'f')).toBeNull();
    expect(shapeProblem('matrix', [[1, 0, 0], [0, 1, 0]], 'f').en).toMatch(/an array of 2/);
    expect(shapeProblem('vector', [1, 0, Infinity], 'f').en).toMatch(/division by zero/);
  });
});
