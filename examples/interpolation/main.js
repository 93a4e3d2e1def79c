// Beyond the lesson: why not just interpolate the Euler angles? Three airplanes go from key
// orientation 1 to key orientation 2 side by side, by Euler-angle lerp, quaternion nlerp and
// slerp; the nose of each traces its path on a sphere, and a chart plots how fast each turns.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { fmt } from '../common/format.js';
import { el } from '../common/dom.js';
import { Mesh, Program, Transform, Polyline, Sphere, Color, Quat, Vec3 } from '../../src/index.js';
import { METHODS, makeKeys, orientationAt, turnedAngle, fillNosePath, nosePoint, speedCurves } from './interpolate.js';
import { drawSpeedChart } from './chart.js';
import { NORMAL_VERTEX } from '../common/shaders.js';
import './interpolation.css';
import { playLabel } from '../common/motion.js';

const DEG = Math.PI / 180;
const SPACING = 3.9; // x distance between the three airplanes
const RADIUS = 1.7; // of the sphere the nose paths are drawn on (the airplane is 2.5 long)
const AIRPLANE_SCALE = 0.7;
const PATH_POINTS = 97;
const CHART_SAMPLES = 200;
const SWEEP_SECONDS = 4; // t from 0 to 1 while playing

/** Legend colours, shared by the 3D paths, the labels and the chart. */
export const COLORS = { euler: '#e07b00', nlerp: '#8e44ad', slerp: '#00897b' };
/**
 * Line styles, so that the curves of the chart differ by more than their colour; the legend
 * (interpolation.css, .swatch) draws the same: euler solid, nlerp dashed, slerp dotted.
 */
const DASHES = { euler: [], nlerp: [7, 4], slerp: [2, 3] };
const NAMES = {
  euler: { en: 'Euler-angle lerp', zh: '欧拉角线性插值' },
  nlerp: { en: 'quaternion nlerp', zh: '四元数 nlerp' },
  slerp: { en: 'quaternion slerp', zh: '四元数 slerp' },
};

const COLOR_VERTEX = NORMAL_VERTEX;
const COLOR_FRAGMENT = /* glsl */ `
precision highp float;
uniform vec3 uColor;
varying vec3 vNormal;
void main() {
  float shade = 0.6 + 0.4 * max(dot(normalize(vNormal), normalize(vec3(0.4, 0.8, 0.6))), 0.0);
  gl_FragColor = vec4(uColor * shade, 1.0);
}
`;

// Page state that is not a parameter.
let keys = null;
let keysId = '';
let curves = null;
let direction = 1; // ping-pong while playing
const parts = {}; // per method: { group, plane, path, points, marker }
const labels = {};
let chartCanvas = null;
const qNow = { euler: new Quat(), nlerp: new Quat(), slerp: new Quat() };
const projected = new Vec3();
const polylines = [];
let column = false; // the three airplanes one above the other (narrow stage)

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

function colorProgram(gl, hex) {
  return new Program(gl, { vertex: COLOR_VERTEX, fragment: COLOR_FRAGMENT, uniforms: { uColor: { value: new Color(hex) } } });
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
        'How do you turn smoothly from one orientation to another? Three airplanes go from key 1 to key 2 in step with t, each its own way (see the labels): by interpolating the three Euler angles, by quaternion nlerp and by quaternion slerp. Each coloured line is the path of that airplane’s nose.',
      try: [
        'Press play (or drag t). All three start at key 1 and end at key 2, but they do not agree in between.',
        'Watch the chart: slerp’s line is flat, it turns at a constant speed θ per unit of t; nlerp is slow at the ends and fast in the middle; Euler lerp can do anything.',
        'Set α₁ = −170° and α₂ = 170° (everything else 0): the two keys are only 20° apart, yet the Euler-angle lerp swings 340° the long way.',
        'Untick “shortest”: q₂ and −q₂ are the same orientation, and heading for the other one makes nlerp and slerp go the long way round (360° − θ).',
      ],
      see: [
        'On each sphere the grey dots are the nose at key 1 (small) and key 2 (large). nlerp and slerp draw the same arc (a turn about one fixed axis); the Euler path usually bulges away from it.',
        'The numbers below: the quaternion of each airplane at t, and how far each has turned from key 1. For slerp it is exactly t·θ.',
      ],
      canvasLabel: 'Three airplanes interpolating between two orientations, with the nose paths on spheres',
    },
    zh: {
      title: '旋转插值',
      lead: '怎样从一个朝向平滑地转到另一个朝向？三架飞机随 t 同步地从关键帧 1 转向关键帧 2，各用一种方法（见标签）：对三个欧拉角做线性插值、四元数 nlerp、四元数 slerp。彩色曲线是每架飞机机头走过的路径。',
      try: [
        '按“播放”（或拖动 t）。三架飞机都从关键帧 1 出发、到关键帧 2 结束，但中途并不一致。',
        '看下面的图：slerp 是一条水平线，每单位 t 匀速转过 θ；nlerp 两端慢、中间快；欧拉角插值的速度则可能忽快忽慢。',
        '令 α₁ = −170°、α₂ = 170°（其余为 0）：两个关键帧只差 20°，欧拉角插值却绕远路转了 340°。',
        '取消“最短路径”：q₂ 与 −q₂ 表示同一个朝向，朝另一个插值时 nlerp 和 slerp 会绕远路（360° − θ）。',
      ],
      see: [
        '每个球面上，灰色小点是关键帧 1 时的机头，大点是关键帧 2 时的机头。nlerp 与 slerp 画出同一段圆弧（绕一根固定轴转动）；欧拉角插值的路径通常会偏离它。',
        '下面的数字：每架飞机在 t 时刻的四元数，以及它离关键帧 1 已经转过的角度。对 slerp 来说恰好是 t·θ。',
      ],
      canvasLabel: '三架飞机在两个朝向之间插值，机头路径画在球面上',
    },
  },
  params: {
    a1: angleParam(1, 'a', -30),
    b1: angleParam(1, 'b', -20),
    g1: angleParam(1, 'g', 0),
    a2: angleParam(2, 'a', 120),
    b2: angleParam(2, 'b', 50),
    g2: angleParam(2, 'g', 90),
    t: { type: 'number', min: 0, max: 1, step: 0.01, default: 0.5, label: { en: 't (0 = key 1, 1 = key 2)', zh: 't（0 = 关键帧 1，1 = 关键帧 2）' } },
    // motion: a shared link that plays starts paused when the reader asks for reduced motion.
    playing: { type: 'boolean', default: false, motion: true, label: { en: 'playing', zh: '播放中' } },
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
    const dotProgram = colorProgram(gl, '#59606e');
    const smallDot = new Sphere(gl, { radius: 0.07, widthSegments: 12 });
    const bigDot = new Sphere(gl, { radius: 0.11, widthSegments: 12 });
    const markerDot = new Sphere(gl, { radius: 0.12, widthSegments: 16 });
    METHODS.forEach((m, i) => {
      const group = new Transform();
      group.position.set((i - 1) * SPACING, 0, 0);
      group.setParent(scene);
      const airplane = i === 2 ? plane : new Mesh(gl, { geometry: plane.geometry, program: plane.program });
      // Smaller than the sphere, so that the nose path is seen around the airplane.
      airplane.scale.set(AIRPLANE_SCALE, AIRPLANE_SCALE, AIRPLANE_SCALE);
      airplane.setParent(group);
      for (const p of ['xy', 'xz', 'yz']) circle(gl, p).mesh.setParent(group);
      const points = Array.from({ length: PATH_POINTS }, () => [0, 0, 0]);
      const path = new Polyline(gl, { points, uniforms: { uColor: { value: new Color(COLORS[m]) }, uThickness: { value: 4 } } });
      path.mesh.setParent(group);
      polylines.push(path);
      const start = new Mesh(gl, { geometry: smallDot, program: dotProgram });
      const end = new Mesh(gl, { geometry: bigDot, program: dotProgram });
      const marker = new Mesh(gl, { geometry: markerDot, program: colorProgram(gl, COLORS[m]) });
      for (const d of [start, end, marker]) d.setParent(group);
      parts[m] = { group, airplane, path, points, start, end, marker };
      const label = stage.appendChild(el('div', { className: 'interp-label' }));
      label.dataset.method = m;
      labels[m] = label;
    });

    // The legend and the speed chart, between the buttons and the readouts.
    const panel = document.querySelector('.panel');
    const section = el('section', { className: 'interp-chart' });
    panel.insertBefore(section, panel.querySelector('.readouts'));
    const legend = section.appendChild(el('ul', { className: 'interp-legend' }));
    for (const m of METHODS) {
      const li = legend.appendChild(el('li'));
      li.appendChild(el('span', { className: 'swatch' })).dataset.method = m;
      li.appendChild(el('span', { className: 'legend-name' })).dataset.method = m;
    }
    const caption = section.appendChild(el('div', { className: 'readout-label chart-caption' }));
    chartCanvas = section.appendChild(el('canvas', { className: 'speed-chart' }));
    chartCanvas.setAttribute('role', 'img');
    ctx.chartCaption = caption;
    ctx.legend = legend;

    ctx.demo.meshes = Object.fromEntries(METHODS.map((m) => [m, parts[m].airplane]));
    ctx.demo.paths = Object.fromEntries(METHODS.map((m) => [m, parts[m].points]));
    return { mesh: plane };
  },

  resize(w, h) {
    // Polyline widths are in CSS pixels: they need the new drawing-buffer size.
    for (const line of polylines) line.resize();
    // Side by side on a wide stage, one above the other on a narrow (phone) one.
    if (!parts.slerp) return;
    column = w < h * 0.95;
    const scale = column ? 0.8 : 1;
    METHODS.forEach((m, i) => {
      const d = (i - 1) * SPACING * scale;
      parts[m].group.position.set(column ? 0 : d, column ? -d : 0, 0);
      parts[m].group.scale.set(scale, scale, scale);
    });
  },

  apply(state, ctx) {
    const k = keysOf(state);
    for (const m of METHODS) {
      orientationAt(qNow[m], m, k, state.t);
      parts[m].airplane.quaternion.copy(qNow[m]);
      nosePoint(parts[m].marker.position, qNow[m], RADIUS);
    }
    panelTexts(ctx);
    drawSpeedChart(chartCanvas, {
      curves,
      t: state.t,
      colors: COLORS,
      dashes: DASHES,
      methods: METHODS,
      constant: (k.travel / DEG),
      xLabel: 't',
      yLabel: '°/t',
    });
    ctx.demo.info = {
      theta: k.theta / DEG,
      travel: k.travel / DEG,
      turned: Object.fromEntries(METHODS.map((m) => [m, turnedAngle(k.q1, qNow[m]) / DEG])),
      quaternions: Object.fromEntries(METHODS.map((m) => [m, Array.from(qNow[m])])),
      keys: { q1: Array.from(k.q1), q2: Array.from(k.q2), target: Array.from(k.target) },
    };
    placeLabels(ctx);
  },

  tick(dt, state, ctx) {
    placeLabels(ctx);
    if (!state.playing) return false;
    let t = state.t + (direction * dt) / SWEEP_SECONDS;
    if (t >= 1) (t = 1), (direction = -1);
    if (t <= 0) (t = 0), (direction = 1);
    state.t = t;
    return true;
  },

  actions: [
    {
      id: 'play',
      label: (state, ctx) => playLabel(state.playing, ctx.motion.held),
      run(ctx) {
        const playing = !ctx.state.playing;
        if (playing && ctx.state.t >= 1) direction = -1;
        if (playing && ctx.state.t <= 0) direction = 1;
        ctx.set({ playing });
      },
    },
    { id: 'start', label: { en: 't = 0', zh: 't = 0' }, run: (ctx) => ctx.set({ t: 0 }) },
    { id: 'end', label: { en: 't = 1', zh: 't = 1' }, run: (ctx) => ctx.set({ t: 1 }) },
  ],

  readouts(state, ctx) {
    panelTexts(ctx);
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
function panelTexts(ctx) {
    for (const li of ctx.legend.querySelectorAll('.legend-name')) li.textContent = ctx.t(NAMES[li.dataset.method]);
    ctx.chartCaption.textContent = ctx.t({
      en: 'angular speed (degrees per unit of t) against t',
      zh: '角速度（度 / 单位 t）随 t 的变化',
    });
    chartCanvas.setAttribute(
      'aria-label',
      ctx.t({ en: 'Chart of the angular speed of the three methods against t', zh: '三种方法的角速度随 t 变化的图' }),
    );
}

function placeLabels(ctx) {
  if (!ctx.camera || !labels.slerp) return;
  const canvas = ctx.canvas;
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  for (const m of METHODS) {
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
