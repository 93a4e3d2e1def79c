// Axis-angle and quaternions (docs/lesson.md#quaternions, #axis-angle), the lesson's second demo: three sliders give
// an axis, which is normalised and drawn as a red thick line from the origin to 10·u; a
// fourth gives the angle α; the quaternion q = (u·sin(α/2), cos(α/2)) is assigned to the
// airplane, which turns about the drawn axis.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { fmt } from '../common/format.js';
import { warningReadout } from '../common/readouts.js';
import { Polyline, Color, Quat } from '../../src/index.js';
import './axis.css';

const DEG = Math.PI / 180;
const AXIS_LENGTH = 10; // the lesson draws the axis from the origin to 10·u
const CIRCLE_POINTS = 129;
// The airplane is drawn 1.6 times its model size, so that it is not lost next to the
// 10-unit axis; its nose in model coordinates is (0, 0, 1.25) (scripts/make-airplane.js).
const PLANE_SCALE = 1.6;
const NOSE = [0, 0, 1.25 * PLANE_SCALE];
/** Below this length the slider axis has no usable direction. */
const MIN_AXIS_LENGTH = 1e-9;

let axisLine = null;
let backLine = null;
let circle = null;
let lines = [];
const quat = new Quat();
/** The last axis that had a direction (unit); kept when the sliders give (0, 0, 0). */
let lastU = [Math.SQRT1_2, Math.SQRT1_2, 0];
let axisIsZero = false;
/** The notice on the picture for a zero axis. */
let notice = null;

/**
 * The rotation matrix of a unit quaternion, docs/lesson.md#quaternion-matrix, column-major 3x3.
 * @param {ArrayLike<number>} q [x, y, z, w]
 */
function matrixOfQuat(q) {
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  // rows of R(q) (docs/lesson.md#quaternion-matrix), stored by column
  return [
    1 - 2 * y * y - 2 * z * z, 2 * x * y + 2 * z * w, 2 * x * z - 2 * y * w,
    2 * x * y - 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z + 2 * x * w,
    2 * x * z + 2 * y * w, 2 * y * z - 2 * x * w, 1 - 2 * x * x - 2 * y * y,
  ];
}

/** m (column-major 3x3) times v. */
const mulMV = (m, v) => [0, 1, 2].map((r) => m[r] * v[0] + m[3 + r] * v[1] + m[6 + r] * v[2]);

/** Two unit vectors perpendicular to u and to each other. */
function perpendiculars(u) {
  const a = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const d = a[0] * u[0] + a[1] * u[1] + a[2] * u[2];
  const e1 = [a[0] - d * u[0], a[1] - d * u[1], a[2] - d * u[2]];
  const l = Math.hypot(...e1);
  const p = e1.map((c) => c / l);
  const q = [u[1] * p[2] - u[2] * p[1], u[2] * p[0] - u[0] * p[2], u[0] * p[1] - u[1] * p[0]];
  return [p, q];
}

function setPoint(line, i, v) {
  line.points[i][0] = v[0];
  line.points[i][1] = v[1];
  line.points[i][2] = v[2];
}

startDemo({
  name: 'axis-angle',
  text: {
    en: {
      title: 'Axis-angle and quaternions',
      lead:
        'Any rotation is one turn by an angle α about one axis u. The sliders x, y, z give the axis (it is normalised to unit length and drawn in red from the origin to 10·u); α gives the angle. The quaternion q = (u·sin(α/2), cos(α/2)) is assigned to the airplane, which turns about the red line.',
      try: [
        'Move α alone: the airplane turns about the red axis, and its nose runs along the orange circle around that axis.',
        'Set α = 180° and then α = −180°: the picture is identical. q changes sign, and q and −q are the same rotation.',
        'Make the axis (1, 0, 0), (0, 1, 0) or (0, 0, 1): the rotation becomes a pitch, a yaw or a roll, and the matrix becomes the elementary rotation of that axis.',
        'Scale the axis, e.g. (2, 2, 0) instead of (1, 1, 0): u, q and the picture do not change, only the direction counts.',
        'Set all three axis sliders to 0: there is no direction to turn about, so the page says so and keeps the last valid axis.',
      ],
      see: [
        'q has four numbers: the vector part u·sin(α/2) lies along the axis, the scalar part is cos(α/2); x² + y² + z² + w² = 1.',
        'The matrix is R(q) of the notes (section “The quaternion’s matrix”) evaluated at q. Every entry is quadratic in q, which is why −q gives the same matrix.',
        'R·u = u: points on the axis do not move; that is what makes u the axis.',
      ],
      canvasLabel: 'The airplane turned about the red axis by the angle alpha',
    },
    zh: {
      title: '轴角与四元数',
      lead:
        '任何旋转都是绕某一根轴 u 转过一个角度 α。滑块 x、y、z 给出轴（归一化为单位长度，并用红线从原点画到 10·u）；α 给出角度。四元数 q = (u·sin(α/2), cos(α/2)) 赋给飞机，飞机便绕红线转动。',
      try: [
        '只拖动 α：飞机绕红色轴转动，机头沿着绕该轴的橙色圆周移动。',
        '先设 α = 180°，再设 α = −180°：画面完全相同。q 变号了，而 q 与 −q 表示同一个旋转。',
        '把轴设为 (1, 0, 0)、(0, 1, 0) 或 (0, 0, 1)：旋转变成俯仰、偏航或横滚，矩阵也变成绕该轴的基本旋转矩阵。',
        '把轴放大，例如用 (2, 2, 0) 代替 (1, 1, 0)：u、q 和画面都不变，只有方向有意义。',
        '把三个轴滑块都设为 0：没有可以绕着转的方向，页面会提示，并保留上一根有效的轴。',
      ],
      see: [
        'q 有四个数：向量部分 u·sin(α/2) 沿着轴，标量部分为 cos(α/2)；x² + y² + z² + w² = 1。',
        '矩阵就是讲义“四元数的矩阵”一节的 R(q) 在 q 处的取值。每一项都是 q 的二次式，所以 −q 给出同一个矩阵。',
        'R·u = u：轴上的点不动，这正是 u 被称为转轴的原因。',
      ],
      canvasLabel: '飞机绕红色轴转过角度 α',
    },
  },
  params: {
    x: { type: 'number', min: -10, max: 10, step: 0.1, default: 1, label: { en: 'axis x', zh: '轴 x' } },
    y: { type: 'number', min: -10, max: 10, step: 0.1, default: 1, label: { en: 'axis y', zh: '轴 y' } },
    z: { type: 'number', min: -10, max: 10, step: 0.1, default: 0, label: { en: 'axis z', zh: '轴 z' } },
    alpha: { type: 'number', min: -180, max: 180, step: 1, default: 60, label: { en: 'angle α °', zh: '角度 α °' } },
  },
  view: { position: [9, 6.5, 14], fov: 35, axesSize: 4 },

  async init(ctx) {
    const { gl, scene } = ctx;
    const mesh = await loadAirplane(gl);
    mesh.scale.set(PLANE_SCALE, PLANE_SCALE, PLANE_SCALE);
    mesh.setParent(scene);

    // The lesson's line: a Polyline, thickness 3, red.
    axisLine = new Polyline(gl, {
      points: [
        [0, 0, 0],
        [AXIS_LENGTH, 0, 0],
      ],
      uniforms: { uColor: { value: new Color('#f00') }, uThickness: { value: 3 } },
    });
    axisLine.mesh.setParent(scene);
    // The rest of the axis line (the rotation is about the whole line), faint.
    backLine = new Polyline(gl, {
      points: [
        [0, 0, 0],
        [-AXIS_LENGTH, 0, 0],
      ],
      uniforms: { uColor: { value: new Color('#f2b8b8') }, uThickness: { value: 1.5 } },
    });
    backLine.mesh.setParent(scene);
    // The circle the nose tip runs along as α goes round.
    circle = new Polyline(gl, {
      points: Array.from({ length: CIRCLE_POINTS }, (_, i) => [Math.cos(i), Math.sin(i), 0]),
      uniforms: { uColor: { value: new Color('#e8590c') }, uThickness: { value: 2 } },
    });
    circle.mesh.setParent(scene);
    lines = [axisLine, backLine, circle];
    notice = document.createElement('div');
    notice.className = 'axis-notice';
    notice.setAttribute('role', 'status');
    notice.hidden = true;
    ctx.canvas.parentElement.appendChild(notice);
    ctx.demo.axisLine = axisLine;
    ctx.demo.axisLength = AXIS_LENGTH;
    ctx.demo.axis = () => ({ u: lastU.slice(), zero: axisIsZero });
    return { mesh };
  },

  resize() {
    for (const l of lines) l.resize();
  },

  apply(state, ctx) {
    const len = Math.hypot(state.x, state.y, state.z);
    axisIsZero = !(len > MIN_AXIS_LENGTH);
    if (!axisIsZero) lastU = [state.x / len, state.y / len, state.z / len];
    const u = lastU;

    // The lesson's code path: a quaternion from axis and angle, assigned to the mesh.
    quat.fromAxisAngle(u, state.alpha * DEG);
    ctx.mesh.quaternion = quat;
    ctx.mesh.updateMatrixWorld(true);

    setPoint(axisLine, 1, u.map((c) => AXIS_LENGTH * c));
    axisLine.updateGeometry();
    setPoint(backLine, 1, u.map((c) => -AXIS_LENGTH * c));
    backLine.updateGeometry();

    // Circle of the nose about the axis: centre (p·u)u, radius |p − (p·u)u|.
    const d = NOSE[0] * u[0] + NOSE[1] * u[1] + NOSE[2] * u[2];
    const c = u.map((v) => v * d);
    const r = Math.hypot(NOSE[0] - c[0], NOSE[1] - c[1], NOSE[2] - c[2]);
    const [p, q] = perpendiculars(u);
    for (let i = 0; i < CIRCLE_POINTS; i++) {
      const t = (2 * Math.PI * i) / (CIRCLE_POINTS - 1);
      setPoint(circle, i, [0, 1, 2].map((k) => c[k] + r * (Math.cos(t) * p[k] + Math.sin(t) * q[k])));
    }
    circle.updateGeometry();
    circle.mesh.visible = r > 1e-3;
  },

  readouts(state, ctx) {
    const q = Array.from(ctx.mesh.quaternion);
    const m = matrixOfQuat(q);
    const u = lastU;
    const len = Math.hypot(state.x, state.y, state.z);
    const out = [];
    // (The notice's words follow the language: readouts are rebuilt on every language switch.)
    notice.hidden = !axisIsZero;
    notice.textContent = axisIsZero
      ? ctx.t({ en: 'Axis (0, 0, 0) has no direction: keeping the last valid axis.', zh: '轴 (0, 0, 0) 没有方向：保留上一根有效的轴。' })
      : '';
    if (axisIsZero) {
      out.push(warningReadout({
        id: 'axis-warning',
        label: { en: 'axis', zh: '轴' },
        value: {
          en: `The axis (0, 0, 0) has no direction, so it cannot be normalised. Still using the last valid axis u = (${u.map((v) => fmt(v)).join(', ')}). Move x, y or z away from 0.`,
          zh: `轴 (0, 0, 0) 没有方向，无法归一化。仍使用上一根有效的轴 u = (${u.map((v) => fmt(v)).join(', ')})。请把 x、y 或 z 调离 0。`,
        },
      }));
    }
    out.push(
      {
        id: 'u',
        kind: 'vector',
        wide: true,
        label: axisIsZero
          ? { en: 'unit axis u (the last valid one)', zh: '单位轴 u（上一根有效的轴）' }
          : { en: `unit axis u = (x, y, z) / ${fmt(len)}`, zh: `单位轴 u = (x, y, z) / ${fmt(len)}` },
        value: u,
      },
      {
        id: 'angle',
        kind: 'text',
        label: { en: 'angle α', zh: '角度 α' },
        value: { en: `${fmt(state.alpha, 1)}° = ${fmt(state.alpha * DEG, 4)} rad`, zh: `${fmt(state.alpha, 1)}° = ${fmt(state.alpha * DEG, 4)} 弧度` },
      },
      {
        id: 'half',
        kind: 'text',
        label: { en: 'sin(α/2), cos(α/2)', zh: 'sin(α/2)，cos(α/2)' },
        value: `${fmt(Math.sin((state.alpha * DEG) / 2), 4)}, ${fmt(Math.cos((state.alpha * DEG) / 2), 4)}`,
      },
      { id: 'quaternion', kind: 'vector', wide: true, names: ['x', 'y', 'z', 'w'], digits: 4, label: { en: 'q = mesh.quaternion (x, y, z, w)', zh: 'q = mesh.quaternion (x, y, z, w)' }, value: q },
      {
        id: 'minus-q',
        kind: 'vector',
        wide: true,
        names: ['x', 'y', 'z', 'w'],
        digits: 4,
        label: { en: '−q: the same rotation (angle α ± 360° about u, or −α about −u)', zh: '−q：同一个旋转（绕 u 转 α ± 360°，或绕 −u 转 −α）' },
        value: q.map((v) => -v),
      },
      { id: 'matrix', kind: 'matrix', size: 3, label: { en: 'R(q) (same for −q)', zh: 'R(q)（−q 也一样）' }, notes: { anchor: 'quaternion-matrix', text: { en: 'notes §quaternion matrix', zh: '讲义 §四元数矩阵' } }, value: m },
      { id: 'Ru', kind: 'vector', wide: true, label: { en: 'R·u (equals u: the axis stays put)', zh: 'R·u（等于 u：转轴不动）' }, value: mulMV(m, u) },
    );
    return out;
  },

  formula(state) {
    const u = lastU;
    const h = (state.alpha * DEG) / 2;
    const n = (v) => fmt(v, 3);
    return [
      `\\mathbf u = \\frac{(x, y, z)}{\\sqrt{x^2+y^2+z^2}} = (${u.map(n).join(',\\,')})`,
      `\\alpha = ${fmt(state.alpha, 1)}^\\circ,\\quad \\tfrac{\\alpha}{2} = ${fmt(state.alpha / 2, 1)}^\\circ`,
      `q = \\left(\\mathbf u \\sin\\tfrac{\\alpha}{2},\\; \\cos\\tfrac{\\alpha}{2}\\right) = (${u.map((c) => n(c * Math.sin(h))).join(',\\,')},\\; ${n(Math.cos(h))})`,
      '\\small R(q) = \\begin{bmatrix} 1-2y^2-2z^2 & 2xy-2zw & 2xz+2yw \\\\ 2xy+2zw & 1-2x^2-2z^2 & 2yz-2xw \\\\ 2xz-2yw & 2yz+2xw & 1-2x^2-2y^2 \\end{bmatrix}',
      'R(-q) = R(q)',
    ];
  },
});
