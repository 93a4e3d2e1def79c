// Rotation vectors (docs/rotations.md#rotation-vectors, #integrate): a rotation by θ about the
// unit axis u is the vector v = θ·u, and Quat.fromRotationVector(v) turns the airplane by it.
// With θ ≤ π every rotation is one point of the ball of radius π, except that the two ends of
// a diameter on its surface (θ = π about u and about −u) are the same half turn. A constant
// angular velocity, integrated step by step with Quat.integrate, draws a path through the
// ball; where it reaches the surface it reappears at the opposite point.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { ghostAirplane } from '../common/ghost.js';
import { fmt } from '../common/format.js';
import { notesLinks } from '../common/notes.js';
import { Transform, Mesh, Sphere, Polyline, Color, Quat } from '../../src/index.js';
import { solidProgram } from '../common/solid.js';
import { notesLink } from '../common/readouts.js';

const BALL_AT = [3.6, 0, 0]; // the centre of the ball of rotation vectors
const PLANE_AT = [-3.4, 0, 0];
const DT = 0.05; // seconds per integration step
const MAX_STEPS = 200; // 10 s
const RUNS = 10; // path pieces between crossings of the surface (enough for 10 s at the top speed)
const RIM_POINTS = 97;

// Page state that is not a parameter.
const q = new Quat();
const moving = new Quat();
const rv = [0, 0, 0];
let ghost = null;
let startDot = null;
let endDot = null;
let runs = [];
let writeNotes = null;
let crossings = 0;
let path = [];
const lines = [];

function flat(gl, hex, alpha = 1) {
  return solidProgram(gl, {
    color: new Color(hex),
    alpha,
    ambient: 0.65,
    twoSided: true,
    transparent: alpha < 1,
    depthWrite: alpha >= 1,
    cullFace: false,
  });
}

const vParam = (name, def) => ({
  type: 'number',
  min: -Math.PI,
  max: Math.PI,
  step: 0.01,
  default: def,
  decimals: 2,
  label: { en: `rotation vector ${name} (rad)`, zh: `旋转向量 ${name}（弧度）` },
});
const wParam = (name, def) => ({
  type: 'number',
  min: -3,
  max: 3,
  step: 0.1,
  default: def,
  label: { en: `angular velocity ω${name} (rad/s)`, zh: `角速度 ω${name}（弧度/秒）` },
});

startDemo({
  name: 'exp-map',
  text: {
    en: {
      title: 'Rotation vectors',
      lead:
        'Three numbers are enough for a rotation: the vector v = θ·u points along the axis u and is as long as the angle θ in radians. Quat.fromRotationVector(v) turns the airplane on the left. On the right, every rotation is a point of the ball of radius π; the pink dot is v. The teal path is a constant angular velocity ω applied for t seconds, step by step with Quat.integrate, starting from v; the blue ghost is where it ends.',
      try: [
        'Move vx alone: the airplane pitches, and the pink dot moves along the x axis of the ball. Its distance from the centre is the angle.',
        'Drag vx to π and then to −π: the dot jumps across the ball, yet the airplane does not move. The two ends of a diameter on the surface are the same half turn.',
        'Set ω = (0, 1, 0) and increase t: the path runs straight through the ball, and when it reaches the surface it goes on from the opposite point. The airplane’s motion has no jump at all.',
        'Start from v off the axis of ω (e.g. v = (1, 0, 0), ω = (0, 1.5, 0)): the path curves, because rotation vectors do not simply add.',
      ],
      see: [
        'The readouts give |v| = θ, the quaternion (u·sin(θ/2), cos(θ/2)), the integrated rotation vector toRotationVector() (always of length ≤ π) and how often the path crossed the surface.',
        'Each step multiplies by exp(ω·Δt): integrate() is exact for a constant ω, so the steps add up to the turn by |ω|·t about ω.',
      ],
      canvasLabel: 'The airplane turned by a rotation vector, and the ball of radius pi with the rotation vector and the path of a constant angular velocity',
    },
    zh: {
      title: '旋转向量',
      lead:
        '三个数就足以表示一个旋转：向量 v = θ·u 沿转轴 u 方向，长度等于以弧度计的角度 θ。Quat.fromRotationVector(v) 让左边的飞机转动。右边，每个旋转都是半径为 π 的球中的一个点；粉色点就是 v。青色路径是从 v 出发、以恒定角速度 ω 转动 t 秒的结果，用 Quat.integrate 一步一步积分；蓝色虚影是它的终点。',
      try: [
        '只拖动 vx：飞机俯仰，粉色点沿球的 x 轴移动。它离中心的距离就是角度。',
        '把 vx 拖到 π，再拖到 −π：点跳到球的另一侧，飞机却纹丝不动。球面上一条直径的两个端点是同一个转半圈。',
        '设 ω = (0, 1, 0) 并增大 t：路径笔直穿过球，到达球面时从对面的点继续。飞机的运动则没有任何跳变。',
        '让 v 偏离 ω 的方向出发（例如 v = (1, 0, 0)，ω = (0, 1.5, 0)）：路径变弯了，因为旋转向量不能简单相加。',
      ],
      see: [
        '读数给出 |v| = θ、四元数 (u·sin(θ/2), cos(θ/2))、积分后的旋转向量 toRotationVector()（长度总是 ≤ π），以及路径穿过球面的次数。',
        '每一步都乘以 exp(ω·Δt)：对于恒定的 ω，integrate() 是精确的，所以这些步合起来就是绕 ω 转过 |ω|·t。',
      ],
      canvasLabel: '由旋转向量转动的飞机，以及半径为 π 的球，其中有旋转向量和恒定角速度的路径',
    },
  },
  params: {
    vx: vParam('x', 0.8),
    vy: vParam('y', 0.6),
    vz: vParam('z', 0),
    wx: wParam('x', 0),
    wy: wParam('y', 1),
    wz: wParam('z', 0.5),
    time: { type: 'number', min: 0, max: MAX_STEPS * DT, step: DT, default: 4, decimals: 2, label: { en: 'time t (s)', zh: '时间 t（秒）' } },
  },
  view: { position: [0, 5, 17], target: [0, 0, 0], fov: 40, minAspect: 1.15, axesSize: 1.8 },

  async init(ctx) {
    const { gl, scene } = ctx;
    const mesh = await loadAirplane(gl);
    mesh.position.set(...PLANE_AT);
    mesh.setParent(scene);
    ghost = ghostAirplane(gl, mesh, { color: '#2557d6', alpha: 0.35 });
    ghost.position.set(...PLANE_AT);
    ghost.setParent(scene);

    const ball = new Transform();
    ball.position.set(...BALL_AT);
    ball.setParent(scene);
    const shell = new Mesh(gl, { geometry: new Sphere(gl, { radius: Math.PI, widthSegments: 48, heightSegments: 24 }), program: flat(gl, '#c3cad8', 0.18) });
    shell.setParent(ball);
    for (const [plane, color] of [['yz', '#d43c3c'], ['xz', '#2f9e44'], ['xy', '#2f6fd6']]) {
      const points = Array.from({ length: RIM_POINTS }, (_, i) => {
        const a = (2 * Math.PI * i) / (RIM_POINTS - 1);
        const c = Math.PI * Math.cos(a);
        const s = Math.PI * Math.sin(a);
        return plane === 'xy' ? [c, s, 0] : plane === 'xz' ? [c, 0, s] : [0, c, s];
      });
      const rim = new Polyline(gl, { points, uniforms: { uColor: { value: new Color(color) }, uThickness: { value: 1 } } });
      rim.mesh.setParent(ball);
      lines.push(rim);
    }
    runs = Array.from({ length: RUNS }, () => {
      const line = new Polyline(gl, {
        points: Array.from({ length: MAX_STEPS + 1 }, () => [0, 0, 0]),
        uniforms: { uColor: { value: new Color('#00897b') }, uThickness: { value: 3 } },
      });
      line.mesh.setParent(ball);
      lines.push(line);
      return line;
    });
    startDot = new Mesh(gl, { geometry: new Sphere(gl, { radius: 0.16, widthSegments: 16, heightSegments: 10 }), program: flat(gl, '#d6338a') });
    startDot.setParent(ball);
    endDot = new Mesh(gl, { geometry: new Sphere(gl, { radius: 0.12, widthSegments: 16, heightSegments: 10 }), program: flat(gl, '#2557d6') });
    endDot.setParent(ball);

    writeNotes = notesLinks([
      { anchor: 'rotation-vectors', label: { en: 'rotation vectors', zh: '旋转向量' } },
      { anchor: 'integrate', label: { en: 'integrating ω', zh: '角速度积分' } },
      { anchor: 'demo-exp-map', label: { en: 'this demo', zh: '本演示' } },
    ]);
    Object.defineProperty(ctx.demo, 'quaternion', { get: () => Array.from(q), enumerable: true });
    Object.defineProperty(ctx.demo, 'integrated', { get: () => Array.from(moving), enumerable: true });
    Object.defineProperty(ctx.demo, 'path', { get: () => path.map((p) => p.slice()), enumerable: true });
    Object.defineProperty(ctx.demo, 'crossings', { get: () => crossings, enumerable: true });
    ctx.demo.ghost = ghost;
    return { mesh };
  },

  resize() {
    for (const l of lines) l.resize();
  },

  apply(state, ctx) {
    const v = [state.vx, state.vy, state.vz];
    q.fromRotationVector(v);
    ctx.mesh.quaternion.copy(q);
    startDot.position.set(...v);

    // Step by step from v: the rotation vector of each step's rotation is a point of the ball.
    const omega = [state.wx, state.wy, state.wz];
    const steps = Math.round(state.time / DT);
    moving.copy(q);
    // The path starts at q's own point of the ball (v itself when |v| ≤ π).
    q.toRotationVector(rv);
    path = [rv.slice()];
    for (let i = 0; i < steps; i++) {
      moving.integrate(omega, DT, 'world');
      moving.toRotationVector(rv);
      path.push(rv.slice());
    }
    ghost.quaternion.copy(moving);
    endDot.position.set(...path[path.length - 1]);

    // Pieces between jumps across the ball (a jump: two steps far apart, near the surface).
    const pieces = [[path[0]]];
    for (let i = 1; i < path.length; i++) {
      const a = path[i - 1];
      const b = path[i];
      if (Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) > Math.PI) pieces.push([]);
      pieces[pieces.length - 1].push(b);
    }
    crossings = pieces.length - 1;
    runs.forEach((line, k) => {
      const piece = pieces[k];
      line.mesh.visible = !!piece && piece.length > 1;
      if (!line.mesh.visible) return;
      for (let i = 0; i <= MAX_STEPS; i++) {
        const p = piece[Math.min(i, piece.length - 1)];
        line.points[i][0] = p[0];
        line.points[i][1] = p[1];
        line.points[i][2] = p[2];
      }
      line.updateGeometry();
    });
  },

  readouts(state, ctx) {
    writeNotes(ctx.t);
    const v = [state.vx, state.vy, state.vz];
    const theta = Math.hypot(...v);
    const end = path[path.length - 1];
    const speed = Math.hypot(state.wx, state.wy, state.wz);
    const onSurface = Math.abs(theta - Math.PI) < 0.005 || theta > Math.PI;
    return [
      {
        id: 'theta',
        kind: 'text',
        notes: notesLink('rotation-vectors'),
        label: { en: 'angle θ = |v|', zh: '角度 θ = |v|' },
        className: onSurface ? 'value warn' : 'value',
        value: onSurface
          ? { en: `${fmt(theta, 3)} rad: on or past the surface, the same rotation as −v·(2π − θ)/θ`, zh: `${fmt(theta, 3)} 弧度：在球面上或球外，与 −v·(2π − θ)/θ 是同一个旋转` }
          : { en: `${fmt(theta, 3)} rad = ${fmt((theta * 180) / Math.PI, 1)}°`, zh: `${fmt(theta, 3)} 弧度 = ${fmt((theta * 180) / Math.PI, 1)}°` },
      },
      { id: 'quaternion', kind: 'vector', wide: true, names: ['x', 'y', 'z', 'w'], digits: 4, label: { en: 'q = fromRotationVector(v) = (u·sin(θ/2), cos(θ/2))', zh: 'q = fromRotationVector(v) = (u·sin(θ/2), cos(θ/2))' }, value: q },
      {
        id: 'integrated',
        kind: 'vector',
        wide: true,
        digits: 3,
        notes: notesLink('integrate'),
        label: { en: `after t = ${fmt(state.time, 2)} s (${path.length - 1} steps of ${DT} s): toRotationVector()`, zh: `t = ${fmt(state.time, 2)} 秒后（${path.length - 1} 步，每步 ${DT} 秒）：toRotationVector()` },
        value: end,
      },
      { id: 'turned', kind: 'text', label: { en: 'turned by ω in that time', zh: '这段时间内 ω 转过' }, value: { en: `|ω|·t = ${fmt(speed * state.time, 3)} rad`, zh: `|ω|·t = ${fmt(speed * state.time, 3)} 弧度` } },
      {
        id: 'crossings',
        kind: 'text',
        label: { en: 'crossings of the surface', zh: '穿过球面的次数' },
        className: crossings ? 'value warn' : 'value',
        value: crossings
          ? { en: `${crossings}: each time, the path goes on from the opposite point`, zh: `${crossings}：每一次路径都从对面的点继续` }
          : { en: 'none', zh: '没有' },
      },
    ];
  },

  formula() {
    return [
      'q = \\exp\\!\\left(\\tfrac{1}{2}\\,\\mathbf v\\right) = \\left(\\hat{\\mathbf u}\\,\\sin\\tfrac{\\theta}{2},\\; \\cos\\tfrac{\\theta}{2}\\right),\\quad \\theta = \\lVert \\mathbf v \\rVert,\\;\\; \\hat{\\mathbf u} = \\mathbf v / \\theta',
      'q_{k+1} = \\exp\\!\\left(\\tfrac{1}{2}\\,\\boldsymbol\\omega\\,\\Delta t\\right) q_k,\\qquad \\Delta t = ' + DT + '\\,\\mathrm{s}',
      'R(\\pi\\,\\hat{\\mathbf u}) = R(-\\pi\\,\\hat{\\mathbf u})',
    ];
  },
});
