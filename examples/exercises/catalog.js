// The exercises, in the lesson's order. Each one: the function the student writes (its name
// and signature are fixed: students, teachers and tests rely on them), a statement, a starter,
// a solution shown on request, hints, the reference (the library's own functions), the cases
// (fixed edge cases, then seeded random ones) and the known mistakes, each a formula that is
// evaluated on the same case to tell the student which mistake the answer shows.
// DOM-free, so that test/unit/ checks it in Node.
import * as M from './math.js';

const { DEG } = M;
const PI = Math.PI;

/**
 * @typedef {{ en: string, zh: string }} Text
 * @typedef {'matrix' | 'quat' | 'quatExact' | 'vector' | 'angles'} Kind
 *   how a value is compared: a 3×3 matrix (rows), a quaternion up to sign, a quaternion
 *   exactly, a 3-vector, Euler angles read through the matrix they give
 * @typedef {object} Mistake
 * @property {string} id
 * @property {Text} hint  what the teacher says when the answer shows this mistake
 * @property {(...args: any[]) => any} formula  the mistaken formula, on the same inputs
 * @typedef {object} Exercise
 * @property {string} id
 * @property {string} fn  the function the student writes
 * @property {string[]} params
 * @property {Text} title
 * @property {Text} statement
 * @property {string} formula  LaTeX
 * @property {string} notes  anchor on the Notes page
 * @property {Kind} kind
 * @property {(...args: any[]) => any} reference
 * @property {(random: () => number) => any[][]} cases  argument lists
 * @property {Mistake[]} mistakes
 * @property {Text[]} hints
 * @property {string} starter
 * @property {string} solution
 */

/** A random angle in [-lim, lim) radians. */
const angle = (random, lim = PI) => (2 * random() - 1) * lim;
/** A random unit quaternion (uniform over rotations: normalised Gaussian-free 4-ball pick). */
function unitQuat(random) {
  for (;;) {
    const q = [0, 1, 2, 3].map(() => 2 * random() - 1);
    const l = Math.hypot(...q);
    if (l > 0.1 && l <= 1) return q.map((c) => c / l);
  }
}
/** Random cases until there are `total`. */
function fill(fixed, total, make) {
  const out = [...fixed];
  while (out.length < total) out.push(make());
  return out;
}

const TOTAL = 24;

const starter = (signature) => `function ${signature} {\n  // your code\n}\n`;

/** @type {Exercise[]} */
export const EXERCISES = [
  {
    id: 'rotation-matrices',
    fn: 'rotationMatrix',
    params: ['axis', 'angle'],
    title: { en: 'Elementary rotations', zh: '基本旋转矩阵' },
    statement: {
      en: "Write rotationMatrix(axis, angle): the 3×3 matrix that turns by angle (radians) about the x, y or z axis (axis is 'x', 'y' or 'z'). Return it as an array of three rows, [[a, b, c], [d, e, f], [g, h, i]].",
      zh: "编写 rotationMatrix(axis, angle)：绕 x、y 或 z 轴（axis 为 'x'、'y' 或 'z'）转过 angle 弧度的 3×3 矩阵。以三行组成的数组返回：[[a, b, c], [d, e, f], [g, h, i]]。",
    },
    formula:
      'R_x=\\begin{pmatrix}1&0&0\\\\0&\\cos\\theta&-\\sin\\theta\\\\0&\\sin\\theta&\\cos\\theta\\end{pmatrix}\\;R_y=\\begin{pmatrix}\\cos\\theta&0&\\sin\\theta\\\\0&1&0\\\\-\\sin\\theta&0&\\cos\\theta\\end{pmatrix}\\;R_z=\\begin{pmatrix}\\cos\\theta&-\\sin\\theta&0\\\\\\sin\\theta&\\cos\\theta&0\\\\0&0&1\\end{pmatrix}',
    notes: 'elementary-rotations',
    kind: 'matrix',
    reference: M.referenceRotation,
    cases(random) {
      const fixed = [];
      for (const a of [PI / 2, 0, -PI / 2, PI, -PI, 2 * PI]) for (const axis of ['x', 'y', 'z']) fixed.push([axis, a]);
      return fill(fixed, TOTAL, () => [['x', 'y', 'z'][Math.floor(random() * 3)], angle(random, 2 * PI)]);
    },
    mistakes: [
      {
        id: 'ry-signs',
        hint: {
          en: 'Only your Ry is off: it is the transpose of the right one. Ry is the odd one out, its +sin is in the top-right corner (row 1, column 3) and −sin bottom-left, because z × x = y.',
          zh: '只有 Ry 不对：它是正确矩阵的转置。Ry 是个例外，+sin 在右上角（第 1 行第 3 列），−sin 在左下角，因为 z × x = y。',
        },
        formula: (axis, a) => (axis === 'y' ? M.transpose(M.elementary('y', a)) : M.elementary(axis, a)),
      },
      {
        id: 'transpose',
        hint: {
          en: 'Your matrix is the transpose of the right one: the sine’s sign is on the wrong side, so it turns by −angle. In Rx and Rz, −sin θ is above the diagonal; in Ry it is below.',
          zh: '你的矩阵是正确矩阵的转置：正弦的符号放反了，于是转成了 −angle。Rx 和 Rz 中 −sin θ 在对角线上方；Ry 中在下方。',
        },
        formula: (axis, a) => M.transpose(M.elementary(axis, a)),
      },
      {
        id: 'degrees',
        hint: {
          en: 'The angle is already in radians: converting it with π/180 makes every turn 57 times too small. Use Math.cos(angle) directly.',
          zh: '角度本来就是弧度：再乘 π/180 会让转角小 57 倍。直接用 Math.cos(angle)。',
        },
        formula: (axis, a) => M.elementary(axis, a * DEG),
      },
    ],
    hints: [
      { en: 'The axis you turn about keeps its coordinate: its row and column are (1, 0, 0) patterns.', zh: '转轴方向的坐标不变：它所在的行和列是 1 和 0。' },
      { en: 'Check with angle = 90° about z: x = (1, 0, 0) must go to y = (0, 1, 0), so column 1 is (0, 1, 0).', zh: '用绕 z 轴 90° 检查：x = (1, 0, 0) 必须变成 y = (0, 1, 0)，所以第 1 列是 (0, 1, 0)。' },
    ],
    starter: starter('rotationMatrix(axis, angle)'),
    solution: `function rotationMatrix(axis, angle) {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  if (axis === 'x') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}
`,
  },
  {
    id: 'yxz-matrix',
    fn: 'eulerMatrixYXZ',
    params: ['alpha', 'beta', 'gamma'],
    title: { en: 'The y-x-z Euler matrix', zh: 'y-x-z 欧拉角矩阵' },
    statement: {
      en: 'Write eulerMatrixYXZ(alpha, beta, gamma) (radians): the matrix R = Ry(α)·Rx(β)·Rz(γ) of the lesson’s Euler angles (yaw, pitch, roll), as three rows.',
      zh: '编写 eulerMatrixYXZ(alpha, beta, gamma)（弧度）：本课欧拉角（偏航、俯仰、横滚）的矩阵 R = Ry(α)·Rx(β)·Rz(γ)，以三行返回。',
    },
    formula: 'R = R_y(\\alpha)\\,R_x(\\beta)\\,R_z(\\gamma)',
    notes: 'yxz-matrix',
    kind: 'matrix',
    reference: M.referenceYXZ,
    cases(random) {
      const fixed = [
        [0, 0, 0],
        [PI / 2, 0, 0],
        [0, PI / 2, 0],
        [0, 0, PI / 2],
        [0.5, 0.3, 0.2],
        [-PI / 2, PI / 4, PI],
        [PI, -PI / 2, 0.7],
        [2 * PI, 0.4, -PI],
        [0.3, PI / 2, -0.8],
      ];
      return fill(fixed, TOTAL, () => [angle(random), angle(random, PI / 2), angle(random)]);
    },
    mistakes: [
      {
        id: 'reversed',
        hint: {
          en: 'You multiplied in the reverse order, Rz(γ)·Rx(β)·Ry(α). Matrix products do not commute: R = Ry(α)·Rx(β)·Rz(γ), the yaw on the left.',
          zh: '你把乘法顺序写反了，成了 Rz(γ)·Rx(β)·Ry(α)。矩阵乘法不可交换：R = Ry(α)·Rx(β)·Rz(γ)，偏航在最左边。',
        },
        formula: (a, b, g) => M.mul3(M.mul3(M.elementary('z', g), M.elementary('x', b)), M.elementary('y', a)),
      },
      {
        id: 'transposed',
        hint: {
          en: 'Your matrix is the transpose of R: rows and columns are swapped (or each elementary matrix has its sine on the wrong side). The transpose is the inverse rotation.',
          zh: '你的矩阵是 R 的转置：行与列交换了（或每个基本矩阵的正弦符号放反了）。转置就是逆旋转。',
        },
        formula: (a, b, g) => M.transpose(M.referenceYXZ(a, b, g)),
      },
      {
        id: 'xyz',
        hint: {
          en: 'You multiplied in the order of the letters x, y, z: Rx(β)·Ry(α)·Rz(γ). The lesson’s order is y-x-z: Ry(α)·Rx(β)·Rz(γ).',
          zh: '你按 x、y、z 的字母顺序相乘：Rx(β)·Ry(α)·Rz(γ)。本课的顺序是 y-x-z：Ry(α)·Rx(β)·Rz(γ)。',
        },
        formula: (a, b, g) => M.mul3(M.mul3(M.elementary('x', b), M.elementary('y', a)), M.elementary('z', g)),
      },
    ],
    hints: [
      { en: 'Write a helper that multiplies two 3×3 matrices, and reuse your elementary rotations.', zh: '写一个 3×3 矩阵乘法的辅助函数，再复用基本旋转矩阵。' },
      { en: 'Entry (row i, column j) of A·B is the sum over k of A[i][k]·B[k][j].', zh: 'A·B 的第 i 行第 j 列是 A[i][k]·B[k][j] 对 k 求和。' },
    ],
    starter: starter('eulerMatrixYXZ(alpha, beta, gamma)'),
    solution: `function eulerMatrixYXZ(alpha, beta, gamma) {
  const mul = (A, B) => A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
  const ca = Math.cos(alpha), sa = Math.sin(alpha);
  const cb = Math.cos(beta), sb = Math.sin(beta);
  const cg = Math.cos(gamma), sg = Math.sin(gamma);
  const Ry = [[ca, 0, sa], [0, 1, 0], [-sa, 0, ca]];
  const Rx = [[1, 0, 0], [0, cb, -sb], [0, sb, cb]];
  const Rz = [[cg, -sg, 0], [sg, cg, 0], [0, 0, 1]];
  return mul(mul(Ry, Rx), Rz);
}
`,
  },
  {
    id: 'axis-angle',
    fn: 'quatFromAxisAngle',
    params: ['axis', 'degrees'],
    title: { en: 'Axis-angle to a quaternion', zh: '轴角转四元数' },
    statement: {
      en: 'Write quatFromAxisAngle(axis, degrees): the lesson’s updateQuaternion. axis is [x, y, z] of any non-zero length, the angle is in degrees; return the quaternion [x, y, z, w].',
      zh: '编写 quatFromAxisAngle(axis, degrees)：即本课的 updateQuaternion。axis 为任意非零长度的 [x, y, z]，角度以度为单位；返回四元数 [x, y, z, w]。',
    },
    formula: 'q = \\left(\\mathbf u\\,\\sin\\tfrac{\\theta}{2},\\ \\cos\\tfrac{\\theta}{2}\\right),\\quad \\mathbf u = \\frac{\\mathbf a}{|\\mathbf a|},\\quad \\theta = \\text{degrees}\\cdot\\frac{\\pi}{180}',
    notes: 'axis-angle',
    kind: 'quat',
    reference: (axis, deg) => M.referenceAxisAngle(axis, deg * DEG),
    cases(random) {
      const fixed = [
        [[0, 0, 1], 90],
        [[1, 0, 0], 0],
        [[0, 1, 0], -90],
        [[1, 0, 0], 180],
        [[0, 0, 1], -180],
        [[0, 1, 0], 360],
        [[2, 0, 0], 90],
        [[1, 2, 2], 60],
        [[0.3, -0.4, 1.2], -135],
        [[0, 0, 5], 45],
      ];
      return fill(fixed, TOTAL, () => {
        const axis = [0, 1, 2].map(() => 6 * random() - 3);
        return [axis, Math.round(1440 * random() - 720)];
      });
    },
    mistakes: [
      {
        id: 'full-angle',
        hint: {
          en: 'You used the full angle where the half belongs: a quaternion holds sin(θ/2) and cos(θ/2), so your rotation turns twice as far.',
          zh: '该用半角的地方你用了整角：四元数里是 sin(θ/2) 和 cos(θ/2)，所以你的旋转转了两倍。',
        },
        formula: (axis, deg) => {
          const u = M.normalize(axis);
          const t = deg * DEG;
          return [...u.map((c) => c * Math.sin(t)), Math.cos(t)];
        },
      },
      {
        id: 'radians',
        hint: {
          en: 'The angle comes in degrees, and Math.sin wants radians: multiply by π/180 first (then halve it).',
          zh: '角度以度给出，而 Math.sin 要弧度：先乘 π/180（再取一半）。',
        },
        formula: (axis, deg) => M.quatAxis(M.normalize(axis), deg),
      },
      {
        id: 'not-normalised',
        hint: {
          en: 'The axis is not normalised: divide it by its length first. With a longer axis your quaternion is longer than 1 and no longer a rotation.',
          zh: '轴没有归一化：先除以它的长度。轴越长，你的四元数长度就超过 1，不再是旋转。',
        },
        formula: (axis, deg) => M.quatAxis(axis, deg * DEG),
      },
      {
        id: 'w-first',
        hint: {
          en: 'Your numbers are right but in the order [w, x, y, z]: this page (and gyrogl, OGL, three.js) writes [x, y, z, w], w last.',
          zh: '数值对了，但顺序是 [w, x, y, z]：本页（以及 gyrogl、OGL、three.js）用 [x, y, z, w]，w 在最后。',
        },
        formula: (axis, deg) => {
          const q = M.quatAxis(M.normalize(axis), deg * DEG);
          return [q[3], q[0], q[1], q[2]];
        },
      },
    ],
    hints: [
      { en: 'Three steps: θ = degrees·π/180; u = axis / |axis|; q = (u·sin(θ/2), cos(θ/2)).', zh: '三步：θ = degrees·π/180；u = axis / |axis|；q = (u·sin(θ/2), cos(θ/2))。' },
      { en: 'Math.hypot(x, y, z) gives the length of the axis.', zh: 'Math.hypot(x, y, z) 给出轴的长度。' },
    ],
    starter: starter('quatFromAxisAngle(axis, degrees)'),
    solution: `function quatFromAxisAngle(axis, degrees) {
  const half = (degrees * Math.PI) / 180 / 2;
  const len = Math.hypot(axis[0], axis[1], axis[2]);
  const s = Math.sin(half) / len;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(half)];
}
`,
  },
  {
    id: 'euler-to-quat',
    fn: 'quatFromEulerYXZ',
    params: ['alpha', 'beta', 'gamma'],
    title: { en: 'Euler angles to a quaternion', zh: '欧拉角转四元数' },
    statement: {
      en: 'Write quatFromEulerYXZ(alpha, beta, gamma) (radians): the quaternion of R = Ry(α)·Rx(β)·Rz(γ), [x, y, z, w]. Build it as a product of three elementary quaternions.',
      zh: '编写 quatFromEulerYXZ(alpha, beta, gamma)（弧度）：R = Ry(α)·Rx(β)·Rz(γ) 的四元数 [x, y, z, w]。用三个基本四元数的乘积来构造。',
    },
    formula: 'q = q_y(\\alpha)\\,q_x(\\beta)\\,q_z(\\gamma),\\quad q_x(\\beta) = (\\sin\\tfrac{\\beta}{2}, 0, 0, \\cos\\tfrac{\\beta}{2})',
    notes: 'conversions',
    kind: 'quat',
    reference: M.referenceQuatYXZ,
    cases(random) {
      const fixed = [
        [0, 0, 0],
        [PI / 2, 0, 0],
        [0, PI / 2, 0],
        [0, 0, -PI / 2],
        [0.5, 0.3, 0.2],
        [PI, 0.2, -0.4],
        [-PI, PI / 2, 0.3],
        [2 * PI, -PI / 2, 1],
        [0.7, -0.2, PI],
      ];
      return fill(fixed, TOTAL, () => [angle(random), angle(random, PI / 2), angle(random)]);
    },
    mistakes: [
      {
        id: 'reversed',
        hint: {
          en: 'The product is reversed: you computed qz(γ)·qx(β)·qy(α). Like matrices, quaternions do not commute: q = qy(α)·qx(β)·qz(γ).',
          zh: '乘积写反了：你算的是 qz(γ)·qx(β)·qy(α)。和矩阵一样，四元数乘法不可交换：q = qy(α)·qx(β)·qz(γ)。',
        },
        formula: (a, b, g) => M.qmul(M.qmul(M.qz(g), M.qx(b)), M.qy(a)),
      },
      {
        id: 'full-angles',
        hint: {
          en: 'You used full angles where halves belong: each elementary quaternion is (sin(θ/2)·axis, cos(θ/2)).',
          zh: '该用半角的地方你用了整角：每个基本四元数都是 (sin(θ/2)·轴, cos(θ/2))。',
        },
        formula: (a, b, g) => M.qmul(M.qmul(M.qy(2 * a), M.qx(2 * b)), M.qz(2 * g)),
      },
      {
        id: 'xyz',
        hint: {
          en: 'You multiplied in the order x, y, z: qx(β)·qy(α)·qz(γ). The lesson’s order is y-x-z.',
          zh: '你按 x、y、z 的顺序相乘：qx(β)·qy(α)·qz(γ)。本课的顺序是 y-x-z。',
        },
        formula: (a, b, g) => M.qmul(M.qmul(M.qx(b), M.qy(a)), M.qz(g)),
      },
    ],
    hints: [
      { en: 'Write the three elementary quaternions, then a Hamilton product, and multiply left to right.', zh: '写出三个基本四元数，再写一个哈密顿乘积，从左到右相乘。' },
      { en: 'a·b = (a_w·b_v + b_w·a_v + a_v × b_v, a_w·b_w − a_v·b_v).', zh: 'a·b = (a_w·b_v + b_w·a_v + a_v × b_v, a_w·b_w − a_v·b_v)。' },
    ],
    starter: starter('quatFromEulerYXZ(alpha, beta, gamma)'),
    solution: `function quatFromEulerYXZ(alpha, beta, gamma) {
  const mul = ([ax, ay, az, aw], [bx, by, bz, bw]) => [
    aw * bx + bw * ax + ay * bz - az * by,
    aw * by + bw * ay + az * bx - ax * bz,
    aw * bz + bw * az + ax * by - ay * bx,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
  const qy = [0, Math.sin(alpha / 2), 0, Math.cos(alpha / 2)];
  const qx = [Math.sin(beta / 2), 0, 0, Math.cos(beta / 2)];
  const qz = [0, 0, Math.sin(gamma / 2), Math.cos(gamma / 2)];
  return mul(mul(qy, qx), qz);
}
`,
  },
  {
    id: 'quat-multiply',
    fn: 'quatMultiply',
    params: ['a', 'b'],
    title: { en: 'Multiplying quaternions', zh: '四元数乘法' },
    statement: {
      en: 'Write quatMultiply(a, b): the Hamilton product a·b of two quaternions [x, y, z, w] (not necessarily unit). The exact product is wanted, sign included.',
      zh: '编写 quatMultiply(a, b)：两个四元数 [x, y, z, w]（不一定是单位四元数）的哈密顿乘积 a·b。要求精确的乘积，符号也要对。',
    },
    formula: 'a\\,b = \\left(a_w\\mathbf b_v + b_w\\mathbf a_v + \\mathbf a_v\\times\\mathbf b_v,\\ a_w b_w - \\mathbf a_v\\cdot\\mathbf b_v\\right)',
    notes: 'quaternions',
    kind: 'quatExact',
    reference: M.referenceProduct,
    cases(random) {
      const i = [1, 0, 0, 0];
      const j = [0, 1, 0, 0];
      const k = [0, 0, 1, 0];
      const one = [0, 0, 0, 1];
      const q = [0.1, -0.5, 0.3, 0.8];
      const fixed = [
        [i, j],
        [one, q],
        [q, one],
        [j, i],
        [i, i],
        [k, [0.5, 0.5, 0.5, 0.5]],
        [q, M.conjugate(q)],
        [q, q.map((c) => -c)],
        [[1, 2, 3, 4], [-2, 0.5, 1, -1]],
      ];
      return fill(fixed, TOTAL, () => [
        [0, 1, 2, 3].map(() => 4 * random() - 2),
        [0, 1, 2, 3].map(() => 4 * random() - 2),
      ]);
    },
    mistakes: [
      {
        id: 'reversed',
        hint: {
          en: 'You computed b·a instead of a·b: the cross product a_v × b_v changes sign when the order changes. Check: i·j must be +k.',
          zh: '你算的是 b·a 而不是 a·b：交换次序时叉积 a_v × b_v 会变号。检查：i·j 必须等于 +k。',
        },
        formula: (a, b) => M.qmul(b, a),
      },
      {
        id: 'no-cross',
        hint: {
          en: 'The cross product a_v × b_v is missing: without it the product would commute, and i·j would be 0 instead of k.',
          zh: '缺少叉积 a_v × b_v：没有它乘法就可交换了，i·j 会等于 0 而不是 k。',
        },
        formula: (a, b) => {
          const ab = M.qmul(a, b);
          const ba = M.qmul(b, a);
          return ab.map((c, n) => (c + ba[n]) / 2);
        },
      },
      {
        id: 'dot-sign',
        hint: {
          en: 'The scalar part has the wrong sign on the dot product: w = a_w·b_w − a_v·b_v (minus, because i² = j² = k² = −1).',
          zh: '标量部分的点积符号错了：w = a_w·b_w − a_v·b_v（是减号，因为 i² = j² = k² = −1）。',
        },
        formula: (a, b) => {
          const p = M.qmul(a, b);
          return [p[0], p[1], p[2], a[3] * b[3] + a[0] * b[0] + a[1] * b[1] + a[2] * b[2]];
        },
      },
    ],
    hints: [
      { en: 'Split each quaternion into its vector part (x, y, z) and its scalar w.', zh: '把每个四元数拆成向量部分 (x, y, z) 和标量 w。' },
      { en: 'The cross product: (a_y·b_z − a_z·b_y, a_z·b_x − a_x·b_z, a_x·b_y − a_y·b_x).', zh: '叉积：(a_y·b_z − a_z·b_y, a_z·b_x − a_x·b_z, a_x·b_y − a_y·b_x)。' },
    ],
    starter: starter('quatMultiply(a, b)'),
    solution: `function quatMultiply(a, b) {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + bw * ax + (ay * bz - az * by),
    aw * by + bw * ay + (az * bx - ax * bz),
    aw * bz + bw * az + (ax * by - ay * bx),
    aw * bw - (ax * bx + ay * by + az * bz),
  ];
}
`,
  },
  {
    id: 'rotate-vector',
    fn: 'rotateVector',
    params: ['q', 'v'],
    title: { en: 'Turning a vector', zh: '用四元数旋转向量' },
    statement: {
      en: 'Write rotateVector(q, v): the vector v = [x, y, z] turned by the unit quaternion q = [x, y, z, w], that is the vector part of q·(v, 0)·q⁻¹, as [x, y, z].',
      zh: '编写 rotateVector(q, v)：用单位四元数 q = [x, y, z, w] 旋转向量 v = [x, y, z]，即 q·(v, 0)·q⁻¹ 的向量部分，返回 [x, y, z]。',
    },
    formula: "\\mathbf v' = q\\,(\\mathbf v, 0)\\,q^{-1},\\qquad q^{-1} = (-\\mathbf q_v, q_w)\\ \\text{for a unit } q",
    notes: 'quaternions',
    kind: 'vector',
    reference: M.referenceRotate,
    cases(random) {
      const s = Math.SQRT1_2;
      const fixed = [
        [[0, 0, s, s], [1, 0, 0]],
        [[0, 0, 0, 1], [1, 2, 3]],
        [[1, 0, 0, 0], [0, 1, 0]],
        [[0, -s, 0, s], [0, 0, 1]],
        [[0, 0, -s, -s], [1, 0, 0]],
        [[0.5, 0.5, 0.5, 0.5], [1, 0, 0]],
        [[s, 0, 0, s], [0, 0, -2]],
      ];
      return fill(fixed, TOTAL, () => [unitQuat(random), [0, 1, 2].map(() => 4 * random() - 2)]);
    },
    mistakes: [
      {
        id: 'inverse-first',
        hint: {
          en: 'You computed q⁻¹·v·q: that turns the vector the other way (by the inverse rotation). The quaternion goes on the left: q·v·q⁻¹.',
          zh: '你算的是 q⁻¹·v·q：这会反方向旋转（逆旋转）。四元数应放在左边：q·v·q⁻¹。',
        },
        formula: (q, v) => M.qmul(M.qmul(M.conjugate(q), [...v, 0]), q).slice(0, 3),
      },
      {
        id: 'no-inverse',
        hint: {
          en: 'The inverse is missing: q·v·q is not a rotation. Multiply by q⁻¹ = (−x, −y, −z, w) on the right.',
          zh: '缺少逆：q·v·q 不是旋转。在右边乘 q⁻¹ = (−x, −y, −z, w)。',
        },
        formula: (q, v) => M.qmul(M.qmul(q, [...v, 0]), q).slice(0, 3),
      },
    ],
    hints: [
      { en: 'Reuse a Hamilton product: p = (v, 0), then q·p, then (q·p)·q⁻¹; keep x, y, z.', zh: '复用哈密顿乘积：p = (v, 0)，先算 q·p，再算 (q·p)·q⁻¹；取 x, y, z。' },
      { en: 'For a unit quaternion the inverse is the conjugate: (−x, −y, −z, w).', zh: '单位四元数的逆就是共轭：(−x, −y, −z, w)。' },
    ],
    starter: starter('rotateVector(q, v)'),
    solution: `function rotateVector(q, v) {
  const mul = ([ax, ay, az, aw], [bx, by, bz, bw]) => [
    aw * bx + bw * ax + ay * bz - az * by,
    aw * by + bw * ay + az * bx - ax * bz,
    aw * bz + bw * az + ax * by - ay * bx,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
  const inverse = [-q[0], -q[1], -q[2], q[3]];
  return mul(mul(q, [v[0], v[1], v[2], 0]), inverse).slice(0, 3);
}
`,
  },
  {
    id: 'matrix-to-euler',
    fn: 'eulerFromMatrixYXZ',
    params: ['m'],
    title: { en: 'Reading the Euler angles back', zh: '从矩阵读回欧拉角' },
    statement: {
      en: 'Write eulerFromMatrixYXZ(m): from a rotation matrix m (three rows), angles [alpha, beta, gamma] in radians with β in [−π/2, π/2] such that Ry(α)·Rx(β)·Rz(γ) = m. Any angles that give m back count, at the gimbal lock too (where only α ± γ is fixed).',
      zh: '编写 eulerFromMatrixYXZ(m)：由旋转矩阵 m（三行）求角度 [alpha, beta, gamma]（弧度），β 在 [−π/2, π/2] 内，使 Ry(α)·Rx(β)·Rz(γ) = m。只要能得回 m 的角度都算对，万向节死锁处也一样（那里只有 α ± γ 是确定的）。',
    },
    formula: '\\beta = \\arcsin(-m_{12}),\\quad \\alpha = \\operatorname{atan2}(m_{02}, m_{22}),\\quad \\gamma = \\operatorname{atan2}(m_{10}, m_{11})',
    notes: 'yxz-matrix',
    kind: 'angles',
    reference: M.referenceAnglesYXZ,
    cases(random) {
      // Exact matrices at the lock: Rx(±π/2) written with its exact zeros and ones.
      const lockX = (sign) => [[1, 0, 0], [0, 0, -sign], [0, sign, 0]];
      const lock = (a, sign, g) => M.mul3(M.mul3(M.elementary('y', a), lockX(sign)), M.elementary('z', g));
      const fixed = [
        [M.referenceYXZ(0, 0, 0)],
        [M.referenceYXZ(0.5, 0.3, 0.2)],
        [M.referenceYXZ(PI / 2, 0, 0)],
        [M.referenceYXZ(0, 0, PI)],
        [M.referenceYXZ(-2.5, -1.2, 2.9)],
        [M.referenceYXZ(PI, 0.4, 0)],
        [lock(0.6, 1, 0.2)],
        [lock(-0.9, -1, 0.4)],
        [lock(2.1, 1, -0.5)],
        [lock(0.3, -1, 1.7)],
      ];
      return fill(fixed, TOTAL, () => [M.referenceYXZ(angle(random), angle(random, PI / 2), angle(random))]);
    },
    mistakes: [
      {
        id: 'lock',
        hint: {
          en: 'At the gimbal lock (m₁₂ = ∓1) cos β = 0, so m₀₂, m₂₂, m₁₀ and m₁₁ are all zero and atan2 of two zeros says nothing. Set γ = 0 there and read α from the entries that remain: α = atan2(−m₂₀, m₀₀).',
          zh: '在万向节死锁处（m₁₂ = ∓1）cos β = 0，于是 m₀₂、m₂₂、m₁₀、m₁₁ 全为零，两个零的 atan2 没有意义。此时令 γ = 0，再从剩下的元素读 α：α = atan2(−m₂₀, m₀₀)。',
        },
        formula: (m) => [Math.atan2(m[0][2], m[2][2]), Math.asin(Math.max(-1, Math.min(1, -m[1][2]))), Math.atan2(m[1][0], m[1][1])],
      },
      {
        id: 'transposed',
        hint: {
          en: 'You read the entries of the transpose (row and column swapped, e.g. m[2][0] for m₀₂): your angles build mᵀ, the inverse rotation. mᵢⱼ is m[i][j], row i.',
          zh: '你读的是转置矩阵的元素（行列互换，例如用 m[2][0] 当 m₀₂）：你的角度构成 mᵀ，也就是逆旋转。mᵢⱼ 是 m[i][j]，第 i 行。',
        },
        formula: (m) => M.referenceAnglesYXZ(M.transpose(m)),
      },
      {
        id: 'degrees',
        hint: {
          en: 'Your angles are in degrees: the function returns radians, as Math.atan2 and Math.asin give them.',
          zh: '你的角度是以度为单位的：本函数应返回弧度，Math.atan2 和 Math.asin 给出的就是弧度。',
        },
        formula: (m) => M.referenceAnglesYXZ(m).map((a) => a / DEG),
      },
    ],
    hints: [
      { en: 'Write out the product Ry·Rx·Rz symbolically: m₁₂ = −sin β, and m₀₂/m₂₂ = tan α, m₁₀/m₁₁ = tan γ.', zh: '把 Ry·Rx·Rz 符号展开：m₁₂ = −sin β，m₀₂/m₂₂ = tan α，m₁₀/m₁₁ = tan γ。' },
      { en: 'Clamp before asin: a rounded −m₁₂ may be 1.0000000000000002.', zh: '求 asin 前先截断：舍入后的 −m₁₂ 可能是 1.0000000000000002。' },
    ],
    starter: starter('eulerFromMatrixYXZ(m)'),
    solution: `function eulerFromMatrixYXZ(m) {
  const sb = Math.max(-1, Math.min(1, -m[1][2]));
  const beta = Math.asin(sb);
  if (Math.abs(sb) < 1 - 1e-12) {
    return [Math.atan2(m[0][2], m[2][2]), beta, Math.atan2(m[1][0], m[1][1])];
  }
  // Gimbal lock: only alpha ± gamma is determined; take gamma = 0.
  return [Math.atan2(-m[2][0], m[0][0]), beta, 0];
}
`,
  },
  {
    id: 'spinning-top',
    fn: 'topQuaternion',
    params: ['t'],
    title: { en: 'The spinning top', zh: '陀螺' },
    statement: {
      en: 'The lesson’s exercise. Write topQuaternion(t): the orientation [x, y, z, w] of a top at time t (seconds). The top’s own axis is its +y; it is tilted 20° about x, spins 2 turns a second about its own axis, and its axis precesses 0.25 turns a second about the world’s y.',
      zh: '本课的练习。编写 topQuaternion(t)：陀螺在时刻 t（秒）的姿态 [x, y, z, w]。陀螺自身的轴是它的 +y；它绕 x 轴倾斜 20°，每秒绕自身轴自转 2 圈，同时自转轴每秒绕世界的 y 轴进动 0.25 圈。',
    },
    formula: 'q(t) = q_y(2\\pi\\cdot 0.25\\,t)\\;q_x(20^\\circ)\\;q_y(2\\pi\\cdot 2\\,t)',
    notes: 'spinning-top',
    kind: 'quat',
    reference: (t) => M.referenceProduct(M.referenceProduct(M.referenceAxisAngle([0, 1, 0], 2 * PI * 0.25 * t), M.referenceAxisAngle([1, 0, 0], 20 * DEG)), M.referenceAxisAngle([0, 1, 0], 2 * PI * 2 * t)),
    cases(random) {
      const fixed = [[0], [0.1], [0.5], [1], [4], [0.125], [2.3], [-0.7]];
      return fill(fixed, TOTAL, () => [8 * random()]);
    },
    mistakes: [
      {
        id: 'swapped',
        hint: {
          en: 'Spin and precession are swapped: the spin (2 turns/s) is about the top’s own axis, so it is the rightmost factor; the precession (0.25 turns/s) about the world’s y is the leftmost.',
          zh: '自转和进动弄反了：自转（每秒 2 圈）绕陀螺自身的轴，是最右边的因子；进动（每秒 0.25 圈）绕世界 y 轴，是最左边的因子。',
        },
        formula: (t) => M.qmul(M.qmul(M.qy(2 * PI * 2 * t), M.qx(20 * DEG)), M.qy(2 * PI * 0.25 * t)),
      },
      {
        id: 'world-spin',
        hint: {
          en: 'Your top spins about the world’s y, not its own axis: apply the spin first (rightmost), before the tilt, q = qy(precession)·qx(20°)·qy(spin).',
          zh: '你的陀螺绕世界 y 轴自转，而不是绕自身的轴：自转要最先作用（最右边），在倾斜之前，q = qy(进动)·qx(20°)·qy(自转)。',
        },
        formula: (t) => M.qmul(M.qmul(M.qy(2 * PI * 0.25 * t), M.qy(2 * PI * 2 * t)), M.qx(20 * DEG)),
      },
      {
        id: 'turns-as-radians',
        hint: {
          en: 'Turns are not radians: one turn is 2π. 2 turns a second is 4π·t radians.',
          zh: '圈数不是弧度：一圈是 2π。每秒 2 圈就是 4π·t 弧度。',
        },
        formula: (t) => M.qmul(M.qmul(M.qy(0.25 * t), M.qx(20 * DEG)), M.qy(2 * t)),
      },
      {
        id: 'tilt-degrees',
        hint: {
          en: 'The tilt of 20° must be converted to radians (20·π/180) before the sine and cosine.',
          zh: '倾角 20° 要先换成弧度（20·π/180）再取正弦和余弦。',
        },
        formula: (t) => M.qmul(M.qmul(M.qy(2 * PI * 0.25 * t), M.qx(20)), M.qy(2 * PI * 2 * t)),
      },
    ],
    hints: [
      { en: 'Read the rotations from the body outwards: spin about its own y, then tilt about x, then precess about the world’s y. Each new one goes on the left.', zh: '从陀螺自身往外读：先绕自身 y 自转，再绕 x 倾斜，最后绕世界 y 进动。每个新的旋转乘在左边。' },
      { en: 'You need an axis-angle quaternion and a Hamilton product: write both as helpers inside your function.', zh: '你需要轴角四元数和哈密顿乘积：把两者写成函数里的辅助函数。' },
    ],
    starter: starter('topQuaternion(t)'),
    solution: `function topQuaternion(t) {
  const mul = ([ax, ay, az, aw], [bx, by, bz, bw]) => [
    aw * bx + bw * ax + ay * bz - az * by,
    aw * by + bw * ay + az * bx - ax * bz,
    aw * bz + bw * az + ax * by - ay * bx,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
  const about = (axis, angle) => [...axis.map((c) => c * Math.sin(angle / 2)), Math.cos(angle / 2)];
  const precession = about([0, 1, 0], 2 * Math.PI * 0.25 * t);
  const tilt = about([1, 0, 0], (20 * Math.PI) / 180);
  const spin = about([0, 1, 0], 2 * Math.PI * 2 * t);
  return mul(mul(precession, tilt), spin);
}
`,
  },
  {
    id: 'slerp',
    fn: 'slerp',
    params: ['a', 'b', 't'],
    title: { en: 'Slerp', zh: '球面线性插值' },
    statement: {
      en: 'Write slerp(a, b, t): the spherical linear interpolation from the unit quaternion a (t = 0) to b (t = 1), along the shorter arc, returning a unit quaternion [x, y, z, w].',
      zh: '编写 slerp(a, b, t)：从单位四元数 a（t = 0）到 b（t = 1）沿较短弧的球面线性插值，返回单位四元数 [x, y, z, w]。',
    },
    formula: '\\operatorname{slerp}(a, b, t) = \\frac{\\sin((1-t)\\theta)}{\\sin\\theta}\\,a + \\frac{\\sin(t\\theta)}{\\sin\\theta}\\,b,\\quad \\cos\\theta = a\\cdot b \\ge 0',
    notes: 'interpolation',
    kind: 'quat',
    reference: M.referenceSlerp,
    cases(random) {
      const s = Math.SQRT1_2;
      const a = [0, 0, 0, 1];
      const b = [0, s, 0, s];
      const far = [0.5, 0.5, 0.5, -0.5];
      const q = [0.1, 0.7, -0.1, 0.7];
      const fixed = [
        [a, b, 0.25],
        [a, b, 0],
        [a, b, 1],
        [a, [s, 0, 0, s], 0.7],
        [a, far, 0.3],
        [b, [0, -s, 0, -s], 0.4],
        [[0, 0, s, s], [s, 0, 0, -s], 0.8],
        [a, [0, 0, 1, 0], 0.5],
        [M.normalize(q), M.normalize(q).map((c) => -c), 0.5],
        [a, a, 0.6],
      ];
      return fill(fixed, TOTAL, () => [unitQuat(random), unitQuat(random), random()]);
    },
    mistakes: [
      {
        id: 'no-flip',
        hint: {
          en: 'When a·b < 0 you went the long way round: b and −b are the same rotation, so negate b first (then cos θ ≥ 0) to take the shorter arc.',
          zh: '当 a·b < 0 时你走了远路：b 和 −b 是同一个旋转，所以先把 b 取反（使 cos θ ≥ 0），走较短的弧。',
        },
        formula: M.slerpNoFlip,
      },
      {
        id: 'nlerp',
        hint: {
          en: 'This is nlerp (a straight line, then normalised): it has the right ends and path but not the constant speed. Use the sine weights sin((1−t)θ)/sin θ and sin(tθ)/sin θ.',
          zh: '这是 nlerp（先直线插值再归一化）：起点、终点和路径都对，但速度不均匀。请用正弦权重 sin((1−t)θ)/sin θ 和 sin(tθ)/sin θ。',
        },
        formula: (a, b, t) => {
          const c = M.sameHemisphere(a, b);
          return M.normalize(a.map((x, i) => x + t * (c[i] - x)));
        },
      },
      {
        id: 'lerp',
        hint: {
          en: 'Your result is not unit: a straight-line mix of two quaternions is shorter than 1. Use the slerp weights (or at least normalise).',
          zh: '你的结果不是单位长度：两个四元数的直线混合比 1 短。请用 slerp 的权重（至少也要归一化）。',
        },
        formula: (a, b, t) => {
          const c = M.sameHemisphere(a, b);
          return a.map((x, i) => x + t * (c[i] - x));
        },
      },
    ],
    hints: [
      { en: 'cos θ = a·b (the 4D dot product). If it is negative, use −b and −cos θ.', zh: 'cos θ = a·b（四维点积）。若为负，改用 −b 和 −cos θ。' },
      { en: 'When θ is tiny (a ≈ b), sin θ ≈ 0: fall back to a normalised straight-line mix.', zh: '当 θ 很小（a ≈ b）时 sin θ ≈ 0：改用归一化的直线插值。' },
    ],
    starter: starter('slerp(a, b, t)'),
    solution: `function slerp(a, b, t) {
  let cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const c = cos < 0 ? b.map((x) => -x) : b;
  cos = Math.min(1, Math.abs(cos));
  const theta = Math.acos(cos);
  const s = Math.sin(theta);
  const wa = s < 1e-9 ? 1 - t : Math.sin((1 - t) * theta) / s;
  const wb = s < 1e-9 ? t : Math.sin(t * theta) / s;
  const q = a.map((x, i) => wa * x + wb * c[i]);
  const len = Math.hypot(...q);
  return q.map((x) => x / len);
}
`,
  },
];

/** The exercise with this id, or undefined. */
export const exerciseById = (id) => EXERCISES.find((e) => e.id === id);
