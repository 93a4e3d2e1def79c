// Beyond the lesson: why not just interpolate the Euler angles? Three airplanes go from key
// orientation 1 to key orientation 2 side by side, by Euler-angle lerp, quaternion nlerp and
// slerp; the nose of each traces its path on a sphere, and a chart plots how fast each turns.
// With four keys (keys = 4) two airplanes go through all of them, by piecewise slerp and by
// the rotation spline, and the chart shows slerp's speed jump at the keys where the spline's
// stays continuous.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { fmt } from '../common/format.js';
import { el } from '../common/dom.js';
import { Mesh, Transform, Polyline, Sphere, Color, Quat, Vec3 } from '../../src/index.js';
import { METHODS, makeKeys, orientationAt, turnedAngle, fillNosePath, nosePoint, speedCurves } from './interpolate.js';
import { PATHS, KEY_TIMES, makeKeyframes, pathAt, pathSpeed, keyframeSpeedCurves } from './keyframes.js';
import { describePose } from '../common/pose.js';
import { parseHash } from '../common/state.js';
import { drawSpeedChart } from './chart.js';
import { solidProgram } from '../common/solid.js';
import './interpolation.css';
import { pingPong } from '../common/motion.js';

const DEG = Math.PI / 180;
const SPACING = 3.9; // x distance between the three airplanes
const RADIUS = 1.7; // of the sphere the nose paths are drawn on (the airplane is 2.5 long)
const AIRPLANE_SCALE = 0.7;
const PATH_POINTS = 97;
const CHART_SAMPLES = 200;
const CHART_SAMPLES_PER_INTERVAL = 70;
/** Key dots of the four-key view, small (key 1) to large (key 4). */
const KEY_DOT_RADII = [0.06, 0.08, 0.1, 0.12];
const SWEEP_SECONDS = 4; // t from 0 to 1 while playing
const sweep = pingPong({ key: 't', from: 0, to: 1, seconds: SWEEP_SECONDS });

/** Legend colours, shared by the 3D paths, the labels and the chart. */
export const COLORS = { euler: '#e07b00', nlerp: '#8e44ad', slerp: '#00897b', piecewise: '#00897b', spline: '#c2185b' };
/**
 * Line styles, so that the curves of the chart differ by more than their colour; the legend
 * (interpolation.css, .swatch) draws the same: euler solid, nlerp dashed, slerp dotted;
 * piecewise slerp dotted as slerp, the spline solid.
 */
const DASHES = { euler: [], nlerp: [7, 4], slerp: [2, 3], piecewise: [2, 3], spline: [] };
const NAMES = {
  euler: { en: 'Euler-angle lerp', zh: '欧拉角线性插值' },
  nlerp: { en: 'quaternion nlerp', zh: '四元数 nlerp' },
  slerp: { en: 'quaternion slerp', zh: '四元数 slerp' },
  piecewise: { en: 'piecewise slerp', zh: '分段 slerp' },
  spline: { en: 'rotation spline', zh: '旋转样条' },
};
/** The picture's accessible name in each view. */
const CANVAS_LABELS = {
  two: {
    en: 'Three airplanes interpolating between two orientations, with the nose paths on spheres',
    zh: '三架飞机在两个朝向之间插值，机头路径画在球面上',
  },
  four: {
    en: 'Two airplanes through four key orientations, by piecewise slerp and by the rotation spline, with the nose paths on spheres',
    zh: '两架飞机经过四个关键朝向，分别用分段 slerp 和旋转样条，机头路径画在球面上',
  },
};
/** Every airplane of the page: the two-key view's three, then the four-key view's two. */
const ALL = [...METHODS, ...PATHS];
const fourKeys = (state) => state.keys === '4';
/** The airplanes shown in the state's view. */
const shownOf = (state) => (fourKeys(state) ? PATHS : METHODS);

// Page state that is not a parameter.
let keys = null;
let keysId = '';
let curves = null;
let frames = null; // the four-key view's Keyframes
let framesId = '';
let frameCurves = null;
let shownId = ''; // the view the legend, labels and layout were made for
const parts = {}; // per method: { group, plane, path, points, marker }
const labels = {};
let chartCanvas = null;
const qNow = Object.fromEntries(ALL.map((m) => [m, new Quat()]));
const projected = new Vec3();
const polylines = [];
let column = false; // the airplanes one above the other (narrow stage)

function keysOf(state) {
  const id = [state.a1, state.b1, state.g1, state.a2, state.b2, state.g2, state.shortest].join(',');
  if (id !== keysId) {
    keys = makeKeys([state.a1, state.b1, state.g1], [state.a2, state.b2, state.g2], state.shortest);
    curves = speedCurves(keys, CHART_SAMPLES);
    keysId = id;
    for (const m of METHODS) {
      fillNosePath(parts[m].points, m, keys, RADIUS);
      parts[m].path.updateGeometry();
      nosePoint(parts[m].start.position, keys.q1, RADIUS);
      nosePoint(parts[m].end.position, keys.q2, RADIUS);
    }
  }
  return keys;
}

const eulersOf = (state) => [1, 2, 3, 4].map((n) => [state[`a${n}`], state[`b${n}`], state[`g${n}`]]);

function framesOf(state) {
  const eulers = eulersOf(state);
  const id = eulers.join(';');
  if (id !== framesId) {
    frames = makeKeyframes(eulers);
    frameCurves = keyframeSpeedCurves(frames, CHART_SAMPLES_PER_INTERVAL);
    framesId = id;
    for (const p of PATHS) {
      const pts = parts[p].points;
      const n = pts.length - 1;
      for (let i = 0; i <= n; i++) nosePoint(pts[i], pathAt(qNow[p], p, frames, i / n), RADIUS);
      parts[p].path.updateGeometry();
      parts[p].dots.forEach((d, i) => nosePoint(d.position, frames.quats[i], RADIUS));
    }
  }
  return frames;
}

function circle(gl, plane) {
  const points = [];
  for (let i = 0; i <= 96; i++) {
    const a = (i / 96) * 2 * Math.PI;
    const c = RADIUS * Math.cos(a);
    const s = RADIUS * Math.sin(a);
    points.push(plane === 'xy' ? [c, s, 0] : plane === 'xz' ? [c, 0, s] : [0, c, s]);
  }
  const line = new Polyline(gl, { points, uniforms: { uColor: { value: new Color('#c3c8d2') }, uThickness: { value: 1 } } });
  polylines.push(line);
  return line;
}

function angleLabel(key, which) {
  const axis = { a: 'y', b: 'x', g: 'z' }[which];
  const greek = { a: 'α', b: 'β', g: 'γ' }[which];
  const role = { a: { en: 'yaw', zh: '偏航' }, b: { en: 'pitch', zh: '俯仰' }, g: { en: 'roll', zh: '横滚' } }[which];
  return {
    en: `key ${key} ${greek}${key} (${role.en}, ${axis}) °`,
    zh: `关键帧 ${key} ${greek}${key}（${role.zh}，${axis} 轴）°`,
  };
}

const angleParam = (key, which, def) => ({
  type: 'number',
  min: -180,
  max: 180,
  step: 1,
  default: def,
  label: angleLabel(key, which),
});

startDemo({
  name: 'interpolation',
  text: {
    en: {
      title: 'Interpolating rotations',
      lead:
        'How do you turn smoothly from one orientation to another? Three airplanes go from key 1 to key 2 in step with t, each its own way (see the labels): by interpolating the three Euler angles, by quaternion nlerp and by quaternion slerp. Each coloured line is the path of that airplane’s nose. With “keys” set to 4, two airplanes pass through four keys instead: piecewise slerp and the rotation spline.',
      try: [
        'Press play (or drag t). All three start at key 1 and end at key 2, but they do not agree in between.',
        'Watch the chart: slerp’s line is flat, it turns at a constant speed θ per unit of t; nlerp is slow at the ends and fast in the middle; Euler lerp can do anything.',
        'Set α₁ = −170° and α₂ = 170° (everything else 0): the two keys are only 20° apart, yet the Euler-angle lerp swings 340° the long way.',
        'Untick “shortest”: q₂ and −q₂ are the same orientation, and heading for the other one makes nlerp and slerp go the long way round (360° − θ).',
        'Set “keys” to 4: now two airplanes pass through four keys at t = 0, ⅓, ⅔ and 1, one by slerp from key to key, one along the rotation spline. On the chart slerp’s speed jumps at keys 2 and 3; the spline’s line has no step.',
      ],
      see: [
        'On each sphere the grey dots are the nose at key 1 (small) and key 2 (large). nlerp and slerp draw the same arc (a turn about one fixed axis); the Euler path usually bulges away from it.',
        'The numbers below: the quaternion of each airplane at t, and how far each has turned from key 1. For slerp it is exactly t·θ.',
        'With four keys: piecewise slerp turns at a constant speed between two keys, 3θᵢ per unit of t for a step of θᵢ, so its speed changes all at once at a key (an airplane would feel a jolt). The spline bends its path so that both the angular velocity and its rate of change are continuous.',
      ],
      canvasLabel: CANVAS_LABELS.two.en,
    },
    zh: {
      title: '旋转插值',
      lead: '怎样从一个朝向平滑地转到另一个朝向？三架飞机随 t 同步地从关键帧 1 转向关键帧 2，各用一种方法（见标签）：对三个欧拉角做线性插值、四元数 nlerp、四元数 slerp。彩色曲线是每架飞机机头走过的路径。把“关键帧数”设为 4，则改为两架飞机经过四个关键帧：分段 slerp 与旋转样条。',
      try: [
        '按“播放”（或拖动 t）。三架飞机都从关键帧 1 出发、到关键帧 2 结束，但中途并不一致。',
        '看下面的图：slerp 是一条水平线，每单位 t 匀速转过 θ；nlerp 两端慢、中间快；欧拉角插值的速度则可能忽快忽慢。',
        '令 α₁ = −170°、α₂ = 170°（其余为 0）：两个关键帧只差 20°，欧拉角插值却绕远路转了 340°。',
        '取消“最短路径”：q₂ 与 −q₂ 表示同一个朝向，朝另一个插值时 nlerp 和 slerp 会绕远路（360° − θ）。',
        '把“关键帧数”设为 4：两架飞机在 t = 0、⅓、⅔、1 依次经过四个关键帧，一架在相邻关键帧之间做 slerp，另一架沿旋转样条。图中 slerp 的速度在关键帧 2 和 3 处突变；样条的曲线没有台阶。',
      ],
      see: [
        '每个球面上，灰色小点是关键帧 1 时的机头，大点是关键帧 2 时的机头。nlerp 与 slerp 画出同一段圆弧（绕一根固定轴转动）；欧拉角插值的路径通常会偏离它。',
        '下面的数字：每架飞机在 t 时刻的四元数，以及它离关键帧 1 已经转过的角度。对 slerp 来说恰好是 t·θ。',
        '四个关键帧时：分段 slerp 在两个关键帧之间匀速转动，转角为 θᵢ 的一段每单位 t 转 3θᵢ，所以它的速度在关键帧处一下子改变（飞机会感到一次冲击）。样条则弯曲自己的路径，使角速度和角加速度都连续。',
      ],
      canvasLabel: CANVAS_LABELS.two.zh,
    },
  },
  params: {
    keys: {
      type: 'select',
      options: ['2', '4'],
      default: '2',
      label: { en: 'keys (2: three methods, 4: slerp and spline)', zh: '关键帧数（2：三种方法，4：slerp 与样条）' },
    },
    a1: angleParam(1, 'a', -30),
    b1: angleParam(1, 'b', -20),
    g1: angleParam(1, 'g', 0),
    a2: angleParam(2, 'a', 120),
    b2: angleParam(2, 'b', 50),
    g2: angleParam(2, 'g', 90),
    a3: angleParam(3, 'a', 150),
    b3: angleParam(3, 'b', 20),
    g3: angleParam(3, 'g', 30),
    a4: angleParam(4, 'a', 60),
    b4: angleParam(4, 'b', -10),
    g4: angleParam(4, 'g', -40),
    t: {
      type: 'number',
      min: 0,
      max: 1,
      step: 0.01,
      default: 0.5,
      label: (state) =>
        fourKeys(state)
          ? { en: 't (0 = key 1, 1 = key 4)', zh: 't（0 = 关键帧 1，1 = 关键帧 4）' }
          : { en: 't (0 = key 1, 1 = key 2)', zh: 't（0 = 关键帧 1，1 = 关键帧 2）' },
    },
    // motion: a shared link that plays starts paused when the reader asks for reduced motion.
    playing: { type: 'boolean', default: false, motion: true, label: { en: 'playing', zh: '播放中' } },
    // Two keys only: Slerp and RotationSpline take the short way between neighbouring keys.
    shortest: { type: 'boolean', default: true, label: { en: 'shortest path (q₂ or −q₂)', zh: '最短路径（q₂ 或 −q₂）' } },
  },
  view: { position: [0, 4, 16.5], target: [0, -0.3, 0], fov: 35, axesSize: 2.2 },

  beforeSet(partial) {
    // Moving t by hand (slider, URL, demo.set) pauses the animation, unless playing is set too.
    if ('t' in partial && !('playing' in partial)) partial.playing = false;
  },

  async init(ctx) {
    const { gl, scene } = ctx;
    const plane = await loadAirplane(gl);
    const stage = ctx.canvas.parentElement;
    const dotProgram = solidProgram(gl, { color: new Color('#59606e') });
    const smallDot = new Sphere(gl, { radius: 0.07, widthSegments: 12 });
    const bigDot = new Sphere(gl, { radius: 0.11, widthSegments: 12 });
    const markerDot = new Sphere(gl, { radius: 0.12, widthSegments: 16 });
    const keyDots = KEY_DOT_RADII.map((radius) => new Sphere(gl, { radius, widthSegments: 12 }));
    ALL.forEach((m, i) => {
      const group = new Transform();
      group.position.set((i - 1) * SPACING, 0, 0);
      group.setParent(scene);
      const airplane = m === 'slerp' ? plane : new Mesh(gl, { geometry: plane.geometry, program: plane.program });
      // Smaller than the sphere, so that the nose path is seen around the airplane.
      airplane.scale.set(AIRPLANE_SCALE, AIRPLANE_SCALE, AIRPLANE_SCALE);
      airplane.setParent(group);
      for (const p of ['xy', 'xz', 'yz']) circle(gl, p).mesh.setParent(group);
      const points = Array.from({ length: PATH_POINTS }, () => [0, 0, 0]);
      const path = new Polyline(gl, { points, uniforms: { uColor: { value: new Color(COLORS[m]) }, uThickness: { value: 4 } } });
      path.mesh.setParent(group);
      polylines.push(path);
      // Two keys: key 1 small, key 2 large; four keys: growing from key 1 to key 4.
      const dots = METHODS.includes(m)
        ? [smallDot, bigDot].map((geometry) => new Mesh(gl, { geometry, program: dotProgram }))
        : keyDots.map((geometry) => new Mesh(gl, { geometry, program: dotProgram }));
      const marker = new Mesh(gl, { geometry: markerDot, program: solidProgram(gl, { color: new Color(COLORS[m]) }) });
      for (const d of [...dots, marker]) d.setParent(group);
      parts[m] = { group, airplane, path, points, start: dots[0], end: dots[1], dots, marker };
      // On the stage only while its airplane is shown (showView).
      const label = el('div', { className: 'interp-label' });
      label.dataset.method = m;
      labels[m] = label;
    });
    ctx.stage = stage;

    // The legend and the speed chart, between the buttons and the readouts.
    const panel = document.querySelector('.panel');
    const section = el('section', { className: 'interp-chart' });
    panel.insertBefore(section, panel.querySelector('.readouts'));
    const legend = section.appendChild(el('ul', { className: 'interp-legend' }));
    const caption = section.appendChild(el('div', { className: 'readout-label chart-caption' }));
    chartCanvas = section.appendChild(el('canvas', { className: 'speed-chart' }));
    chartCanvas.setAttribute('role', 'img');
    ctx.chartCaption = caption;
    ctx.legend = legend;

    ctx.demo.meshes = Object.fromEntries(ALL.map((m) => [m, parts[m].airplane]));
    ctx.demo.paths = Object.fromEntries(ALL.map((m) => [m, parts[m].points]));
    noticeIgnoredHash(ctx);
    return { mesh: plane };
  },

  resize(w, h, ctx) {
    // Polyline widths are in CSS pixels: they need the new drawing-buffer size.
    for (const line of polylines) line.resize();
    if (!parts.slerp) return;
    column = w < h * 0.95;
    layoutGroups(ctx.state);
  },

  apply(state, ctx) {
    const k = keysOf(state);
    const f = framesOf(state);
    for (const m of METHODS) orientationAt(qNow[m], m, k, state.t);
    for (const p of PATHS) pathAt(qNow[p], p, f, state.t);
    for (const m of ALL) {
      parts[m].airplane.quaternion.copy(qNow[m]);
      nosePoint(parts[m].marker.position, qNow[m], RADIUS);
    }
    showView(state, ctx);
    const speedAt = (p) => pathSpeed(p, f, state.t) / DEG;
    ctx.demo.info = {
      theta: k.theta / DEG,
      travel: k.travel / DEG,
      turned: Object.fromEntries(METHODS.map((m) => [m, turnedAngle(k.q1, qNow[m]) / DEG])),
      quaternions: Object.fromEntries(ALL.map((m) => [m, Array.from(qNow[m])])),
      keys: { q1: Array.from(k.q1), q2: Array.from(k.q2), target: Array.from(k.target) },
      // The four-key view (computed in both views; shown when keys = 4).
      keyframes: {
        times: Array.from(KEY_TIMES),
        quats: f.quats.map((q) => Array.from(q)),
        steps: f.steps.map((a) => a / DEG),
      },
      // degrees per unit of t; at a key, slerp's speed of the interval that starts there
      speeds: Object.fromEntries(PATHS.map((p) => [p, speedAt(p)])),
      // what the four-key chart plots: |ω| in degrees per unit of t at the times t
      keyframeChart: { t: Array.from(frameCurves.t), speeds: Object.fromEntries(PATHS.map((p) => [p, Array.from(frameCurves.speeds[p])])) },
    };
    placeLabels(ctx);
  },

  poseText(state, ctx) {
    if (!ctx.mesh) return '';
    if (!fourKeys(state)) return describePose(worldMatrixOf(ctx.mesh));
    const [a, b] = PATHS.map((p) => describePose(worldMatrixOf(parts[p].airplane)));
    return {
      en: `${NAMES.piecewise.en}: ${a.en}; ${NAMES.spline.en}: ${b.en}`,
      zh: `${NAMES.piecewise.zh}：${a.zh}；${NAMES.spline.zh}：${b.zh}`,
    };
  },

  tick(dt, state, ctx) {
    placeLabels(ctx);
    return sweep.step(dt, state);
  },

  actions: [
    sweep.playAction,
    { id: 'start', label: { en: 't = 0', zh: 't = 0' }, run: (ctx) => ctx.set({ t: 0 }) },
    { id: 'end', label: { en: 't = 1', zh: 't = 1' }, run: (ctx) => ctx.set({ t: 1 }) },
  ],

  readouts(state, ctx) {
    panelTexts(state, ctx);
    drawChart(state, ctx);
    if (fourKeys(state)) return keyframeReadouts(state);
    const k = keysOf(state);
    const theta = k.theta / DEG;
    const out = [
      {
        id: 'theta',
        kind: 'text',
        label: { en: 'angle between the keys', zh: '两个关键帧之间的夹角' },
        value: state.shortest
          ? { en: `θ = ${fmt(theta, 2)}° (the shortest turn from key 1 to key 2)`, zh: `θ = ${fmt(theta, 2)}°（从关键帧 1 到关键帧 2 的最小转角）` }
          : {
              en: `θ = ${fmt(theta, 2)}°; the long way round turns 360° − θ = ${fmt(360 - theta, 2)}°`,
              zh: `θ = ${fmt(theta, 2)}°；绕远路要转 360° − θ = ${fmt(360 - theta, 2)}°`,
            },
        className: state.shortest ? 'value' : 'value warn',
      },
      {
        id: 'turned',
        kind: 'vector',
        wide: true,
        names: ['Euler', 'nlerp', 'slerp'],
        digits: 2,
        label: { en: `turned from key 1 at t = ${fmt(state.t, 2)} (degrees)`, zh: `t = ${fmt(state.t, 2)} 时离关键帧 1 转过的角度（度）` },
        value: METHODS.map((m) => turnedAngle(k.q1, qNow[m]) / DEG),
      },
    ];
    for (const m of METHODS) {
      out.push({ id: `q-${m}`, kind: 'vector', wide: true, names: ['x', 'y', 'z', 'w'], label: { en: `${NAMES[m].en}: q(t)`, zh: `${NAMES[m].zh}：q(t)` }, value: qNow[m] });
    }
    out.push({
      id: 'keys',
      kind: 'vector',
      wide: true,
      names: ['x', 'y', 'z', 'w'],
      label: { en: 'key 2 quaternion the quaternion methods head for', zh: '四元数方法所趋向的关键帧 2 四元数' },
      value: k.target,
    });
    return out;
  },

  formula(state) {
    if (fourKeys(state)) return keyframeFormulas(state);
    const k = keysOf(state);
    const omega = k.travel / 2 / DEG;
    return [
      `\\operatorname{slerp}(t) = \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}\\,q_1 + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}\\,q_2`,
      `\\cos\\Omega = q_1\\cdot q_2,\\quad \\Omega = ${fmt(omega, 2)}^\\circ,\\quad \\text{turned}_{\\text{slerp}} = 2t\\Omega`,
      `\\operatorname{nlerp}(t) = \\frac{(1-t)\\,q_1 + t\\,q_2}{\\lVert (1-t)\\,q_1 + t\\,q_2 \\rVert}`,
      `\\text{turned}_{\\text{nlerp}} = 2\\operatorname{atan2}\\bigl(t\\sin\\Omega,\\; 1 - t + t\\cos\\Omega\\bigr)`,
      `(\\alpha,\\beta,\\gamma)(t) = (1-t)\\,(\\alpha_1,\\beta_1,\\gamma_1) + t\\,(\\alpha_2,\\beta_2,\\gamma_2)`,
    ];
  },
});

/** Texts of the page-made panel parts; also run from readouts(), which the language toggle calls. */
function panelTexts(state, ctx) {
  for (const li of ctx.legend.querySelectorAll('.legend-name')) li.textContent = ctx.t(NAMES[li.dataset.method]);
  ctx.chartCaption.textContent = ctx.t({
    en: 'angular speed (degrees per unit of t) against t',
    zh: '角速度（度 / 单位 t）随 t 的变化',
  });
  // The picture's name follows the view (the frame sets the two-key one from text.canvasLabel).
  ctx.canvas.setAttribute('aria-label', ctx.t(fourKeys(state) ? CANVAS_LABELS.four : CANVAS_LABELS.two));
  chartCanvas.setAttribute(
    'aria-label',
    ctx.t(
      fourKeys(state)
        ? { en: 'Chart of the angular speed of piecewise slerp and of the rotation spline against t, with the key times marked', zh: '分段 slerp 与旋转样条的角速度随 t 变化的图，标出了关键帧的时刻' }
        : { en: 'Chart of the angular speed of the three methods against t', zh: '三种方法的角速度随 t 变化的图' },
    ),
  );
}

function drawChart(state, ctx) {
  const style = { t: state.t, colors: COLORS, dashes: DASHES, xLabel: 't', yLabel: '°/t' };
  if (fourKeys(state)) {
    framesOf(state); // brings frameCurves up to date
    const { t, speeds } = frameCurves;
    drawSpeedChart(chartCanvas, { ...style, curves: speeds, times: t, methods: PATHS, marks: KEY_TIMES.slice(1, -1), markLabel: ctx.t({ en: 'key', zh: '关键帧' }) });
  } else {
    drawSpeedChart(chartCanvas, { ...style, curves, methods: METHODS, constant: keysOf(state).travel / DEG });
  }
}

/**
 * Shows the airplanes, labels and legend of the state's view (two keys: three methods; four
 * keys: piecewise slerp and spline); the others are hidden, their labels off the stage.
 */
function showView(state, ctx) {
  const shown = shownOf(state);
  for (const m of ALL) parts[m].group.visible = shown.includes(m);
  const id = shown.join();
  if (id === shownId) return;
  shownId = id;
  for (const m of ALL) {
    if (shown.includes(m)) ctx.stage.appendChild(labels[m]);
    else labels[m].remove();
  }
  ctx.legend.replaceChildren();
  for (const m of shown) {
    const li = ctx.legend.appendChild(el('li'));
    li.appendChild(el('span', { className: 'swatch' })).dataset.method = m;
    li.appendChild(el('span', { className: 'legend-name' })).dataset.method = m;
  }
  layoutGroups(state);
}

/** Side by side on a wide stage, one above the other on a narrow (phone) one. */
function layoutGroups(state) {
  const shown = shownOf(state);
  const scale = column ? 0.8 : 1;
  // Two airplanes stand a little further apart than three, so that each has room.
  const spacing = (shown.length === 2 ? 1.25 : 1) * SPACING * scale;
  shown.forEach((m, i) => {
    const d = (i - (shown.length - 1) / 2) * spacing;
    parts[m].group.position.set(column ? 0 : d, column ? -d : 0, 0);
    parts[m].group.scale.set(scale, scale, scale);
  });
}

/** The mesh's world matrix, brought up to date (the state is drawn on the next frame). */
function worldMatrixOf(mesh) {
  mesh.updateMatrixWorld(true);
  return mesh.worldMatrix;
}

/** The readouts of the four-key view. */
function keyframeReadouts(state) {
  const f = framesOf(state);
  const steps = f.steps.map((a) => a / DEG);
  const slerpAt = (i, side) => pathSpeed('piecewise', f, KEY_TIMES[i], side) / DEG;
  const splineAt = (i) => pathSpeed('spline', f, KEY_TIMES[i]) / DEG;
  const out = [
    {
      id: 'steps',
      kind: 'vector',
      wide: true,
      names: ['θ₁ (1→2)', 'θ₂ (2→3)', 'θ₃ (3→4)'],
      digits: 2,
      label: { en: 'angle from each key to the next (degrees)', zh: '相邻关键帧之间的转角（度）' },
      value: steps,
    },
    {
      id: 'speeds',
      kind: 'vector',
      wide: true,
      names: ['slerp', 'spline'],
      digits: 1,
      label: { en: `angular speed |ω| at t = ${fmt(state.t, 2)} (degrees per unit of t)`, zh: `t = ${fmt(state.t, 2)} 时的角速度 |ω|（度 / 单位 t）` },
      value: PATHS.map((p) => pathSpeed(p, f, state.t) / DEG),
    },
    {
      id: 'jumps',
      kind: 'text',
      wide: true,
      label: { en: 'at the keys 2 and 3', zh: '在关键帧 2 和 3 处' },
      value: {
        en: `slerp jumps from ${fmt(slerpAt(1, -1), 1)} to ${fmt(slerpAt(1, 1), 1)} and from ${fmt(slerpAt(2, -1), 1)} to ${fmt(slerpAt(2, 1), 1)} °/t; the spline passes at ${fmt(splineAt(1), 1)} and ${fmt(splineAt(2), 1)} °/t without a jump`,
        zh: `slerp 从 ${fmt(slerpAt(1, -1), 1)} 跳到 ${fmt(slerpAt(1, 1), 1)}，又从 ${fmt(slerpAt(2, -1), 1)} 跳到 ${fmt(slerpAt(2, 1), 1)} °/t；样条以 ${fmt(splineAt(1), 1)} 和 ${fmt(splineAt(2), 1)} °/t 连续通过`,
      },
    },
  ];
  for (const p of PATHS) {
    out.push({ id: `q-${p}`, kind: 'vector', wide: true, names: ['x', 'y', 'z', 'w'], label: { en: `${NAMES[p].en}: q(t)`, zh: `${NAMES[p].zh}：q(t)` }, value: qNow[p] });
  }
  return out;
}

/** The formulas of the four-key view: the spline (docs/rotations.md#rotation-spline) and piecewise slerp. */
function keyframeFormulas(state) {
  const f = framesOf(state);
  const rates = f.steps.map((a) => fmt((3 * a) / DEG, 1)).join(',\\; ');
  return [
    `\\text{spline: } q(t) = q_i \\exp\\bigl(\\mathbf r(\\tau)\\bigr),\\quad \\tau = t - t_i`,
    `\\mathbf r(\\tau) = \\mathbf c_0\\tau^3 + \\mathbf c_1\\tau^2 + \\mathbf c_2\\tau,\\quad \\boldsymbol\\omega = J(\\mathbf r)\\,\\dot{\\mathbf r}`,
    `\\boldsymbol\\omega,\\ \\dot{\\boldsymbol\\omega} \\text{ continuous at } t_2 = \\tfrac13,\\ t_3 = \\tfrac23`,
    `\\text{slerp: } q(t) = q_i \\exp\\Bigl(\\tfrac{t - t_i}{\\Delta t}\\log(q_i^{-1} q_{i+1})\\Bigr)`,
    `\\lvert\\boldsymbol\\omega\\rvert = \\frac{\\theta_i}{\\Delta t} = 3\\theta_i = ${rates}\\ {}^\\circ\\!/t`,
  ];
}

function placeLabels(ctx) {
  if (!ctx.camera || !labels.slerp) return;
  const canvas = ctx.canvas;
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  for (const m of shownOf(ctx.state)) {
    const g = parts[m].group;
    const p = g.position;
    const r = RADIUS * g.scale[0];
    // Above each sphere when side by side; to the left of it when stacked.
    if (column) projected.set(p[0] - r, p[1] + 0.6 * r, p[2]);
    else projected.set(p[0], p[1] + r + 0.45, p[2]);
    ctx.camera.project(projected);
    const x = ((projected[0] + 1) / 2) * w;
    const y = ((1 - projected[1]) / 2) * h;
    const label = labels[m];
    const shift = column ? 'translate(-85%, -50%)' : 'translate(-50%, -100%)';
    label.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px) ${shift}`;
    const text = ctx.t(NAMES[m]);
    if (label.textContent !== text) label.textContent = text;
  }
}

/**
 * A shared link whose parameters could not all be used (unknown names, values that are not
 * numbers or options) opens with the defaults for those, and says so over the picture.
 */
function noticeIgnoredHash(ctx) {
  const { rejected } = parseHash(ctx.demo.schema, location.hash);
  if (!rejected.length) return;
  // Names come from the URL: shown as text (the notice writes textContent), and kept short.
  const names = rejected.slice(0, 10).map((n) => (n.length > 24 ? `${n.slice(0, 24)}…` : n));
  if (rejected.length > names.length) names.push('…');
  ctx.notice({
    en: `This link’s ${names.join(', ')} could not be used (not a parameter of this page, or not a valid value); the defaults are shown instead.`,
    zh: `链接中的 ${names.join('、')} 无法使用（不是本页的参数，或取值无效），已改用默认值。`,
  });
}
