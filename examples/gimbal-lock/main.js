// Gimbal lock (docs/lesson.md#gimbal-lock): the airplane inside three nested rings, one per
// Euler angle. The rings are a scene graph — outer ring → middle ring → inner ring →
// airplane — so the airplane's world rotation is the Euler product built physically. At
// β = ±90° the inner ring's axis lines up with the outer ring's: α and γ then turn the
// airplane about the same axis, and the Jacobian of (α, β, γ) → R has rank 2. A quaternion
// (slerp) path still reaches any orientation smoothly.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { LIT_TEXTURED_VERTEX, LIT_TEXTURED_INPUTS } from '../common/shaders.js';
import { upper3x3 } from '../common/format.js';
import { Mesh, Program, Polyline, Quat, Vec3, Color, quatFromEuler, eulerFromQuat } from '../../src/index.js';
import { createGimbal } from './rings.js';
import { degreesOfFreedom, rotationAxes, LOCK_SIGMA } from './jacobian.js';
import { lockSign, lockMatrixLatex } from './lock-matrix.js';
import './gimbal.css';

const DEG = Math.PI / 180;
const ORDERS = ['YXZ', 'XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX'];
const GREEK = ['\\alpha', '\\beta', '\\gamma'];
const NAMES = { en: ['alpha', 'beta', 'gamma'], zh: ['α', 'β', 'γ'] };
const RING = { en: ['outer ring', 'middle ring', 'inner ring'], zh: ['外环', '中环', '内环'] };
const LOCK_BAND_DEG = 1; // the indicator is lit within this many degrees of β = ±90°
const RADII = [3, 2.55, 2.1];
const SHOW_SWEEP_DEG = 60; // show-me swings α, then γ, by ± this much
const PATH_POINTS = 97;
// Directions in the airplane model (scripts/make-airplane.js: nose +z, up +y, wings along x).
const NOSE_LOCAL = new Vec3(0, 0, 1);
const WING_LOCAL = new Vec3(1, 0, 0);
// Paths are drawn where a ray from the centre along the nose (or wing) meets this sphere,
// just outside the stand, so the rings do not hide them.
const PATH_RADIUS = 3.9;
// The drawings' colours (the Euler path and its ray, the slerp path and the ghost's ray, the
// shared axis at the lock); the legend in the page's texts names them.
const EULER_HEX = '#e8590c';
const SLERP_HEX = '#7048e8';
const SHARED_AXIS_HEX = '#f59f00';

/** True when β is within 1° of ±90° (the indicator); degrees, so slider values are exact. */
const isLocked = (beta) => Math.abs(Math.abs(beta) - 90) <= LOCK_BAND_DEG + 1e-9;

/** 'YXZ' → ['y', 'x', 'z'] */
const axesOf = (seq) => [...seq.toLowerCase()];

function angleLabel(i) {
  return (state) => {
    const a = axesOf(state.order)[i];
    return {
      en: `${NAMES.en[i]} (${RING.en[i]}, about ${a}) °`,
      zh: `${NAMES.zh[i]}（${RING.zh[i]}，绕 ${a} 轴）°`,
    };
  };
}

const wrap180 = (d) => d - 360 * Math.round(d / 360);
const smooth = (t) => t * t * (3 - 2 * t);
const round2 = (v) => Math.round(v * 100) / 100;

// The ghost shares the airplane's shaders' inputs and light; only its colour differs: the
// texture tinted purple, half see-through.
const GHOST_FRAGMENT = LIT_TEXTURED_INPUTS + /* glsl */ `
void main() {
  float shade = 0.6 + 0.4 * max(dot(normalize(vNormal), normalize(LIGHT)), 0.0);
  vec3 tint = mix(texture2D(tMap, vUv).rgb, vec3(0.44, 0.28, 0.91), 0.6);
  gl_FragColor = vec4(tint * shade, 0.5);
}
`;

/**
 * The page's own state, beside the parameters: the scene's parts (set by init), the drawings
 * of the actions, and the running animation.
 */
const page = {
  gimbal: null,
  airplane: null,
  /** The slerp-driven, see-through copy of the airplane shown by "quaternion path". */
  ghost: null,
  planeScale: 1,
  /** Polylines: euler and quaternion nose paths, sharedAxis (at the lock), ray and ghostRay. */
  paths: null,
  /** Every Polyline (they need resize()). */
  lines: [],
  /** The lock lamp over the picture. */
  lamp: null,
  /** The order the rings are currently built for. */
  configured: '',
  /** The model direction the ray follows while an action's drawing is shown, or null. */
  pointerDir: null,
  /** The running animation, or null: { kind: 'show' | 'path', t, last, status, ... }. */
  anim: null,
  /** True while the page itself changes the state (so beforeSet does not cancel the animation). */
  internal: false,
};

const qTmp = new Quat();
const qA = new Quat();
const qB = new Quat();

function anglesRad(state) {
  return [state.alpha * DEG, state.beta * DEG, state.gamma * DEG];
}

/** Where the ray along model direction `dir` meets the path sphere, for Euler angles (degrees). */
function pointAtEuler(anglesDeg, seq, dir) {
  quatFromEuler(qTmp, anglesDeg.map((a) => a * DEG), seq);
  return pointAtQuat(qTmp, dir);
}
/** The same for an orientation given as a quaternion (a new Vec3). */
function pointAtQuat(q, dir) {
  return new Vec3().copy(dir).applyQuaternion(q).scale(PATH_RADIUS);
}

/** Shows a 2-point line from the centre to `tip`. */
function setRay(line, tip) {
  line.points[1][0] = tip[0];
  line.points[1][1] = tip[1];
  line.points[1][2] = tip[2];
  line.updateGeometry();
  line.mesh.visible = true;
}

function setPath(line, pts) {
  for (let i = 0; i < PATH_POINTS; i++) {
    const p = pts[i];
    line.points[i][0] = p[0];
    line.points[i][1] = p[1];
    line.points[i][2] = p[2];
  }
  line.updateGeometry();
  line.mesh.visible = true;
}

function clearExtras() {
  page.anim = null;
  page.pointerDir = null;
  const p = page.paths;
  if (p) for (const l of [p.euler, p.quaternion, p.ray, p.ghostRay]) l.mesh.visible = false;
  if (page.ghost) page.ghost.visible = false;
}

function status(text) {
  if (page.anim) page.anim.status = text;
}

// ---- the actions ----

function startShowMe(ctx) {
  clearExtras();
  const s = ctx.state;
  const a0 = s.alpha;
  const g0 = s.gamma;
  const b0 = s.beta;
  // At the lock the nose lies on the shared axis, so follow the wing: the arc its ray sweeps
  // while α swings at β = 90°. γ's swing sweeps the very same arc.
  const pts = [];
  for (let i = 0; i < PATH_POINTS; i++) {
    const d = -SHOW_SWEEP_DEG + (2 * SHOW_SWEEP_DEG * i) / (PATH_POINTS - 1);
    pts.push(pointAtEuler([a0 + d, 90, g0], s.order, WING_LOCAL));
  }
  setPath(page.paths.euler, pts);
  page.pointerDir = WING_LOCAL;
  page.anim = { kind: 'show', t: 0, last: performance.now(), a0, g0, b0, phase: 'beta', status: null };
}

function startPath(ctx) {
  clearExtras();
  const s = ctx.state;
  const e0 = [s.alpha, s.beta, s.gamma];
  quatFromEuler(qA, e0.map((a) => a * DEG), s.order);
  // Target: 90° about the direction the gimbal serves worst, n = ω0 × ω1 (at the lock this is
  // exactly the lost direction; the rings cannot turn the airplane about it directly).
  const w = rotationAxes(new Array(9), s.order, e0.map((a) => a * DEG));
  const n = new Vec3().cross(new Vec3().fromArray(w, 0), new Vec3().fromArray(w, 3)).normalize();
  qTmp.fromAxisAngle(n, 90 * DEG);
  qB.multiply(qTmp, qA);
  const e1rad = eulerFromQuat([0, 0, 0], qB, s.order);
  const e1 = e1rad.map((a) => a / DEG);
  const d = [wrap180(e1[0] - e0[0]), e1[1] - e0[1], wrap180(e1[2] - e0[2])];
  const eulerAt = (t) => e0.map((v, i) => v + t * d[i]);
  const quatAt = (t) => new Quat().copy(qA).slerp(qB, t);
  const ep = [];
  const qp = [];
  for (let i = 0; i < PATH_POINTS; i++) {
    const t = i / (PATH_POINTS - 1);
    ep.push(pointAtEuler(eulerAt(t), s.order, NOSE_LOCAL));
    qp.push(pointAtQuat(quatAt(t), NOSE_LOCAL));
  }
  setPath(page.paths.euler, ep);
  setPath(page.paths.quaternion, qp);
  page.ghost.quaternion.copy(qA);
  page.ghost.visible = true;
  setRay(page.paths.ghostRay, pointAtQuat(qA, NOSE_LOCAL));
  page.pointerDir = NOSE_LOCAL;
  page.anim = { kind: 'path', t: 0, last: performance.now(), eulerAt, q0: new Quat().copy(qA), q1: new Quat().copy(qB), e1, status: null };
}

/** Applies a state change made by the page itself (keeps the animation running). */
function internalSet(ctx, partial) {
  page.internal = true;
  try {
    ctx.set(partial);
  } finally {
    page.internal = false;
  }
}

// ---- the scene ----

/** The airplane's radius in model units, so that it fits inside the inner ring. */
function modelRadius(mesh) {
  const pos = mesh.geometry.attributes.position.data;
  let r = 0;
  for (let i = 0; i < pos.length; i += 3) r = Math.max(r, Math.hypot(pos[i], pos[i + 1], pos[i + 2]));
  return r || 1;
}

/** The ghost: the same model, tinted and see-through, driven by slerp. */
function makeGhost(gl, airplane) {
  const ghost = new Mesh(gl, {
    geometry: airplane.geometry,
    program: new Program(gl, {
      vertex: LIT_TEXTURED_VERTEX,
      fragment: GHOST_FRAGMENT,
      uniforms: { tMap: airplane.program.uniforms.tMap },
      transparent: true,
      depthWrite: false,
    }),
    renderOrder: 10,
  });
  ghost.visible = false;
  return ghost;
}

/** A hidden Polyline of `points` in the scene, listed in page.lines. */
function makeLine(gl, scene, points, hex, thickness) {
  const l = new Polyline(gl, { points, uniforms: { uColor: { value: new Color(hex) }, uThickness: { value: thickness } } });
  l.mesh.visible = false;
  l.mesh.setParent(scene);
  page.lines.push(l);
  return l;
}

function makePaths(gl, scene) {
  const path = (hex) => makeLine(gl, scene, Array.from({ length: PATH_POINTS }, (_, i) => [i, 0, 0]), hex, 4);
  const ray = (hex) => makeLine(gl, scene, [[0, 0, 0], [0, 0, 1]], hex, 2);
  return {
    euler: path(EULER_HEX),
    quaternion: path(SLERP_HEX),
    ray: ray(EULER_HEX),
    ghostRay: ray(SLERP_HEX),
    sharedAxis: makeLine(gl, scene, [[0, -4.2, 0], [0, 4.2, 0]], SHARED_AXIS_HEX, 5),
  };
}

startDemo({
  name: 'gimbal-lock',
  text: {
    en: {
      title: 'Gimbal lock',
      lead:
        'A real gimbal: the outer ring turns by α about a fixed axis, the middle ring (hung inside it) by β, the inner ring by γ, and the airplane rides in the inner ring. With the lesson’s order YXZ that is R = Ry(α)·Rx(β)·Rz(γ). At β = ±90° the inner ring’s axis lines up with the outer ring’s, and one of the three freedoms is gone.',
      try: [
        'Press “show me”: at β = 90° it swings α, then γ. Both turn the airplane about the same vertical axis — the ring axes readout shows ω₁ = ±ω₃.',
        'Set β = 90° and move α and γ by the same amount (e.g. α = γ = 40°): the outer and middle rings turn, yet the airplane does not move at all.',
        'Set β = 45°: now every slider moves the airplane in a different way, and dof reads 3.',
        'Press “quaternion path”: the target is the current orientation turned 90° about ω₁ × ω₂, the direction the rings serve worst. The purple nose path (slerp) is a clean arc; the orange one (interpolated Euler angles) wanders.',
        'Change the order: the ring colours follow the axis each ring turns about; every Tait-Bryan order locks when its middle angle is ±90°.',
      ],
      see: [
        'Ring colours match the axes helper: a ring turning about x is red, about y green, about z blue.',
        'dof is the rank of the Jacobian of (α, β, γ) → R, computed numerically: the singular values of the three ring axes ω₁, ω₂, ω₃ (world frame). For these orders the smallest is √(1 − |sin β|); a value below √(1 − cos 1°) ≈ 0.0123 counts as zero, so dof = 2 exactly where the lock lamp is lit (within 1° of ±90°). Strictly the rank drops only at ±90°; in the band around it a real gimbal would need huge ring speeds.',
        'The matrix at β = 90° depends on α − γ only (for YXZ): that is the lesson’s identity R(α + δ, 90°, γ + δ) = R(α, 90°, γ).',
      ],
      canvasLabel: 'The airplane inside three nested gimbal rings',
    },
    zh: {
      title: '万向节死锁',
      lead:
        '一个真实的万向节：外环绕固定轴转 α，挂在它里面的中环转 β，内环转 γ，飞机固定在内环里。按本课的顺规 YXZ，就是 R = Ry(α)·Rx(β)·Rz(γ)。当 β = ±90° 时，内环的轴与外环的轴重合，三个自由度少了一个。',
      try: [
        '点击“演示给我看”：在 β = 90° 时先摆动 α，再摆动 γ。两者都让飞机绕同一根竖直轴转动——“环轴”读数显示 ω₁ = ±ω₃。',
        '把 β 设为 90°，再让 α 和 γ 改变相同的量（例如 α = γ = 40°）：外环和中环转了，飞机却纹丝不动。',
        '把 β 设为 45°：现在每个滑块都以不同方式转动飞机，自由度显示 3。',
        '点击“四元数路径”：目标是把当前朝向绕 ω₁ × ω₂（万向节最难转动的方向）转 90°。紫色机头轨迹（slerp）是一段干净的圆弧；橙色轨迹（欧拉角插值）则绕来绕去。',
        '换一种顺规：环的颜色跟随它所绕的轴；每种泰特-布莱恩顺规都在中间角为 ±90° 时死锁。',
      ],
      see: [
        '环的颜色与坐标轴一致：绕 x 轴转的环为红色，绕 y 轴为绿色，绕 z 轴为蓝色。',
        '自由度是映射 (α, β, γ) → R 的雅可比矩阵的秩，用数值方法求得：三根环轴 ω₁、ω₂、ω₃（世界坐标）的奇异值。对这些顺规，最小奇异值为 √(1 − |sin β|)；小于 √(1 − cos 1°) ≈ 0.0123 即视为零，因此自由度恰好在死锁指示灯亮起处（距 ±90° 不超过 1°）为 2。严格地说，秩只在 ±90° 处下降；在其附近，真实的万向节需要极快的转速。',
        '在 β = 90° 时矩阵只与 α − γ 有关（YXZ）：这正是本课的恒等式 R(α + δ, 90°, γ + δ) = R(α, 90°, γ)。',
      ],
      canvasLabel: '三层嵌套万向节环中的飞机',
    },
  },
  params: {
    alpha: { type: 'number', min: -180, max: 180, step: 1, default: 20, label: angleLabel(0) },
    beta: { type: 'number', min: -180, max: 180, step: 1, default: -25, label: angleLabel(1) },
    gamma: { type: 'number', min: -180, max: 180, step: 1, default: 15, label: angleLabel(2) },
    order: { type: 'select', options: ORDERS, default: 'YXZ', label: { en: 'order (intrinsic)', zh: '顺规（内旋）' } },
    dof: { type: 'number', readonly: true, default: 3, min: 1, max: 3, step: 1, label: { en: 'degrees of freedom (read-only)', zh: '自由度（只读）' } },
  },
  view: { position: [11, 6, 5.2], fov: 35, axesSize: 3.6 },

  async init(ctx) {
    const { gl, scene } = ctx;
    const gimbal = createGimbal(gl, { radii: RADII });
    gimbal.root.setParent(scene);
    const airplane = await loadAirplane(gl);
    // Fit the airplane inside the inner ring (whatever units the model uses).
    const planeScale = (RADII[2] - 0.25) / modelRadius(airplane);
    airplane.scale.set(planeScale, planeScale, planeScale);
    airplane.setParent(gimbal.mount);
    const ghost = makeGhost(gl, airplane);
    ghost.scale.set(planeScale, planeScale, planeScale);
    ghost.setParent(gimbal.root);
    const paths = makePaths(gl, scene);

    const lamp = document.createElement('div');
    lamp.className = 'lock-lamp';
    lamp.setAttribute('role', 'status');
    ctx.canvas.parentElement.appendChild(lamp);
    Object.assign(page, { gimbal, airplane, ghost, planeScale, paths, lamp });

    Object.assign(ctx.demo, { gimbal, airplane, ghost, paths, noseLocal: Array.from(NOSE_LOCAL) });
    ctx.demo.animation = () => (page.anim ? { kind: page.anim.kind, phase: page.anim.phase ?? null, t: page.anim.t } : null);
    return { mesh: airplane };
  },

  resize() {
    for (const l of page.lines) l.resize();
  },

  beforeSet(partial) {
    // Anything the student does stops an animation and clears its drawings.
    if (!page.internal && Object.keys(partial).length) clearExtras();
  },

  apply(state) {
    const { gimbal, paths } = page;
    if (page.configured !== state.order) gimbal.configure((page.configured = state.order));
    gimbal.setAngles(anglesRad(state));
    state.dof = degreesOfFreedom(state.order, anglesRad(state)).dof;
    // At the lock, draw the shared axis of the outer and inner rings.
    const locked = isLocked(state.beta);
    paths.sharedAxis.mesh.visible = locked;
    if (locked) {
      const w = gimbal.worldAxes()[0];
      paths.sharedAxis.points[0] = w.map((c) => -4.2 * c);
      paths.sharedAxis.points[1] = w.map((c) => 4.2 * c);
      paths.sharedAxis.updateGeometry();
    }
    // During (and after) an action, a ray shows where the nose (or wing) points now.
    if (page.pointerDir) setRay(paths.ray, pointAtEuler([state.alpha, state.beta, state.gamma], state.order, page.pointerDir));
  },

  tick(_dt, state, ctx) {
    const anim = page.anim;
    if (!anim) return false;
    // Wall-clock time, not the frame's clamped dt: the sweep takes its ~2 s even when frames
    // are slow (software rendering), at the price of bigger steps.
    const now = performance.now();
    anim.t += (now - anim.last) / 1000;
    anim.last = now;
    return anim.kind === 'show' ? tickShowMe(anim, state, ctx) : tickPath(anim, state, ctx);
  },

  actions: [
    { id: 'show-me', label: { en: 'show me (β = 90°)', zh: '演示给我看（β = 90°）' }, run: (ctx) => startShowMe(ctx) },
    { id: 'quaternion-path', label: { en: 'quaternion path vs Euler path', zh: '四元数路径 vs 欧拉角路径' }, run: (ctx) => startPath(ctx) },
  ],

  readouts(state, ctx) {
    const locked = isLocked(state.beta);
    updateLamp(ctx, state, locked);
    const { sigma } = degreesOfFreedom(state.order, anglesRad(state));
    const worldAxes = page.gimbal.worldAxes();
    const m = upper3x3(page.airplane.worldMatrix).map((v) => v / page.planeScale);
    const q = quatFromEuler([0, 0, 0, 1], anglesRad(state), state.order);
    const cos02 = new Vec3().fromArray(worldAxes[0]).dot(new Vec3().fromArray(worldAxes[2]));
    const between = Math.acos(Math.min(1, Math.abs(cos02))) / DEG;
    const ax = axesOf(state.order);
    const out = [
      {
        id: 'lock',
        kind: 'text',
        className: locked ? 'value warn' : 'value ok',
        label: { en: 'gimbal lock (β within 1° of ±90°)', zh: '万向节死锁（β 距 ±90° 不超过 1°）' },
        value: locked
          ? { en: `LOCKED: α and γ both turn the airplane about the outer ring’s axis (${ax[0]})`, zh: `已锁定：α 与 γ 都让飞机绕外环的轴（${ax[0]}）转动` }
          : { en: 'free: three independent turns', zh: '未锁定：三个转动彼此独立' },
      },
      {
        id: 'dof',
        kind: 'text',
        className: state.dof < 3 ? 'value warn' : 'value ok',
        label: { en: 'degrees of freedom = rank J', zh: '自由度 = 雅可比矩阵的秩' },
        value: { en: `${state.dof} of 3`, zh: `${state.dof} / 3` },
      },
      {
        id: 'sigma',
        kind: 'vector',
        wide: true,
        names: ['σ₁', 'σ₂', 'σ₃'],
        digits: 4,
        label: { en: `singular values of [ω₁ ω₂ ω₃] (zero below ${LOCK_SIGMA.toFixed(4)})`, zh: `[ω₁ ω₂ ω₃] 的奇异值（小于 ${LOCK_SIGMA.toFixed(4)} 视为零）` },
        value: sigma,
      },
      { id: 'matrix', kind: 'matrix', size: 3, label: { en: 'rotation matrix R of the airplane (3 decimals)', zh: '飞机的旋转矩阵 R（保留 3 位小数）' }, value: m },
      { id: 'quaternion', kind: 'vector', wide: true, names: ['x', 'y', 'z', 'w'], label: { en: 'quaternion (x, y, z, w)', zh: '四元数 (x, y, z, w)' }, value: q },
    ];
    for (let k = 0; k < 3; k++) {
      out.push({
        id: `axis${k}`,
        kind: 'vector',
        wide: true,
        label: { en: `ω${'₁₂₃'[k]}: world axis of the ${RING.en[k]} (${NAMES.en[k]}, local ${ax[k]})`, zh: `ω${'₁₂₃'[k]}：${RING.zh[k]}的世界轴（${NAMES.zh[k]}，局部 ${ax[k]} 轴）` },
        value: worldAxes[k],
      });
    }
    out.push({
      id: 'between',
      kind: 'text',
      className: between < 1.5 ? 'value warn' : 'value',
      label: { en: 'angle between ω₁ and ω₃ (outer and inner axes)', zh: 'ω₁ 与 ω₃（外环轴与内环轴）的夹角' },
      value: { en: `${between.toFixed(2)}°${between < 1e-6 ? ' — the same line' : ''}`, zh: `${between.toFixed(2)}°${between < 1e-6 ? '——同一条直线' : ''}` },
    });
    if (page.anim && page.anim.status) out.unshift({ id: 'status', kind: 'text', className: 'value', label: { en: 'animation', zh: '动画' }, value: page.anim.status });
    return out;
  },

  formula(state) {
    const ax = axesOf(state.order);
    const s = lockSign(state.order);
    const pm = s < 0 ? '+' : '-';
    const mp = s < 0 ? '-' : '+';
    return [
      `R = R_${ax[0]}(\\alpha)\\,R_${ax[1]}(\\beta)\\,R_${ax[2]}(\\gamma)`,
      `R(\\alpha+\\delta,\\,90^\\circ,\\,\\gamma${pm}\\delta) = R(\\alpha,\\,90^\\circ,\\,\\gamma)`,
      `R(\\alpha+\\delta,\\,-90^\\circ,\\,\\gamma${mp}\\delta) = R(\\alpha,\\,-90^\\circ,\\,\\gamma)`,
      `R(\\alpha,\\,90^\\circ,\\,\\gamma) = ${lockMatrixLatex(state.order)}`,
      `J = \\begin{bmatrix}\\omega_1 & \\omega_2 & \\omega_3\\end{bmatrix},\\quad \\sigma_{\\mathrm{min}}(J) = \\sqrt{1-|\\sin\\beta|}`,
      `\\mathrm{dof} = \\operatorname{rank} J = \\#\\{\\,i : \\sigma_i > \\sqrt{1-\\cos 1^\\circ} \\approx ${LOCK_SIGMA.toFixed(4)}\\,\\}`,
      `${GREEK[0]} = ${state.alpha.toFixed(1)}^\\circ,\\; ${GREEK[1]} = ${state.beta.toFixed(1)}^\\circ,\\; ${GREEK[2]} = ${state.gamma.toFixed(1)}^\\circ`,
    ];
  },
});

/** The lamp over the picture: lit at the lock, with the words (not only the colour). */
function updateLamp(ctx, state, locked) {
  if (!page.lamp) return;
  page.lamp.textContent = ctx.t(locked ? { en: '⚠ GIMBAL LOCK · dof 2', zh: '⚠ 万向节死锁 · 自由度 2' } : { en: `free · dof ${state.dof}`, zh: `未锁定 · 自由度 ${state.dof}` });
  page.lamp.classList.toggle('locked', locked);
}

/** "show me": β swings to 90°, then α swings, then γ; the state is back where it started. */
function tickShowMe(anim, state, ctx) {
  const T = 2;
  if (anim.phase === 'beta') {
    const T0 = Math.abs(90 - anim.b0) < 1e-9 ? 0 : 1;
    const u = T0 ? Math.min(1, anim.t / T0) : 1;
    state.beta = anim.b0 + (90 - anim.b0) * smooth(u);
    status({ en: 'β → 90°: the inner ring’s axis swings onto the outer ring’s', zh: 'β → 90°：内环的轴转到与外环的轴重合' });
    if (u >= 1) (anim.phase = 'alpha'), (anim.t = 0);
    return true;
  }
  const u = Math.min(1, anim.t / T);
  const d = SHOW_SWEEP_DEG * Math.sin(2 * Math.PI * u);
  if (anim.phase === 'alpha') {
    state.alpha = wrap180(anim.a0 + d);
    status({ en: 'now α swings (outer ring): the wing sweeps the orange arc…', zh: '现在摆动 α（外环）：机翼扫过橙色圆弧……' });
  } else {
    state.gamma = wrap180(anim.g0 + d);
    status({ en: '…and γ swings (inner ring): the same arc, about the same axis!', zh: '……再摆动 γ（内环）：同一段圆弧，绕同一根轴！' });
  }
  if (u < 1) return true;
  if (anim.phase === 'alpha') {
    state.alpha = anim.a0;
    anim.phase = 'gamma';
    anim.t = 0;
    return true;
  }
  state.gamma = anim.g0;
  page.anim = null;
  internalSet(ctx, { alpha: anim.a0, beta: 90, gamma: anim.g0 });
  return false;
}

/** "quaternion path": the airplane follows interpolated Euler angles, the ghost slerp. */
function tickPath(anim, state, ctx) {
  const u = Math.min(1, anim.t / 3);
  const t = smooth(u);
  const e = anim.eulerAt(t);
  state.alpha = wrap180(e[0]);
  state.beta = e[1];
  state.gamma = wrap180(e[2]);
  page.ghost.quaternion.copy(anim.q0).slerp(anim.q1, t);
  setRay(page.paths.ghostRay, pointAtQuat(page.ghost.quaternion, NOSE_LOCAL));
  status({ en: 'airplane in the rings: Euler angles interpolated (orange); ghost: slerp (purple)', zh: '万向节中的飞机：欧拉角插值（橙色）；半透明飞机：slerp（紫色）' });
  if (u < 1) return true;
  page.anim = null;
  page.ghost.visible = false;
  internalSet(ctx, { alpha: round2(anim.e1[0]), beta: round2(anim.e1[1]), gamma: round2(anim.e1[2]) });
  return false;
}
