// Swing and twist (docs/rotations.md#swing-twist): any rotation q splits into q = swing · twist,
// where twist turns about one of the airplane's own axes (its nose, by default) and swing then
// tilts that axis, about an axis perpendicular to it. The two parts are drawn as ghosts beside
// the airplane. An application: a joint limit (a neck, a shoulder, a gun turret) that allows
// only ±45° of twist, done by clamping the twist and keeping the swing.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { ghostAirplane } from '../common/ghost.js';
import { fmt } from '../common/format.js';
import { el } from '../common/dom.js';
import { notesLinks } from '../common/notes.js';
import { Transform, Polyline, Color, Quat, Vec3, quatFromEuler, swingTwist } from '../../src/index.js';
import './swing-twist.css';
import { quaternionReadout, notesLink } from '../common/readouts.js';

const DEG = Math.PI / 180;
const SPACING = 4.2;
const LIMIT_DEG = 45;
const AXIS_LENGTH = 2.2;
const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const AXIS_NAMES = {
  x: { en: 'x (the wings: pitch)', zh: 'x（机翼方向：俯仰）' },
  y: { en: 'y (up: yaw)', zh: 'y（向上：偏航）' },
  z: { en: 'z (the nose: roll)', zh: 'z（机头方向：横滚）' },
};
const COLORS = { swing: '#c2410c', twist: '#2557d6' };

// Page state that is not a parameter.
const q = new Quat();
const swing = new Quat();
const twist = new Quat();
const twistRaw = new Quat();
const tmp = new Vec3();
const parts = {}; // main, swing, twist: { group, plane, axisLine }
const labels = {};
let writeNotes = null;
const lines = [];
const projected = new Vec3();

/** Signed angle (degrees) of a rotation about the unit axis a: 2·atan2(v·a, w). */
const angleAbout = (r, a) => (2 * Math.atan2(r[0] * a[0] + r[1] * a[1] + r[2] * a[2], r[3])) / DEG;

function setAxisLine(line, rotation, a) {
  tmp.set(a[0], a[1], a[2]).applyQuaternion(rotation);
  for (let k = 0; k < 3; k++) {
    line.points[0][k] = -AXIS_LENGTH * tmp[k];
    line.points[1][k] = AXIS_LENGTH * tmp[k];
  }
  line.updateGeometry();
}

const angleParam = (def, axis, role) => ({
  type: 'number',
  min: -180,
  max: 180,
  step: 1,
  default: def,
  label: { en: `${role.en} about ${axis} °`, zh: `绕 ${axis} 轴${role.zh} °` },
});

startDemo({
  name: 'swing-twist',
  text: {
    en: {
      title: 'Swing and twist',
      lead:
        'Any orientation of the airplane is a twist about one of its own axes (the nose, by default), followed by a swing that tilts that axis somewhere else. The airplane in the middle has q = swing · twist; the orange ghost on the left is the swing alone, the blue ghost on the right the twist alone. The angles are y-x-z Euler angles.',
      try: [
        'Set only γ (roll): all of it is twist, and the swing is the identity. Set only α or β: all of it is swing, the twist is zero.',
        'Now set α = 60°, β = 40°, γ = 0: a yaw then a pitch, no roll, and yet there is some twist about the nose. The twist is not the Euler roll angle: it is what is left after the shortest swing that points the nose.',
        'Change the twist axis to y or x: the same airplane, split in another way.',
        'Tick “limit the twist to ±45°” and roll past 45°: the airplane stops twisting but keeps following the swing, as a neck or a shoulder joint does.',
      ],
      see: [
        'The swing’s axis is always perpendicular to the twist axis (readout: its component along the axis is 0), and the twist’s axis is the twist axis itself. These two conditions fix the split.',
        'The thick lines are the twist axis of each airplane, turned by that airplane’s rotation: the twist leaves it in place, the swing moves it where the airplane’s axis points.',
      ],
      canvasLabel: 'The airplane in the middle, with a ghost of its swing on the left and a ghost of its twist on the right',
    },
    zh: {
      title: '摆动与扭转',
      lead:
        '飞机的任何朝向都可以看作先绕自身的一根轴（默认为机头方向）扭转，再摆动（swing）把这根轴倾斜到别处。中间的飞机为 q = swing · twist；左边的橙色虚影只有摆动，右边的蓝色虚影只有扭转。角度是 y-x-z 欧拉角。',
      try: [
        '只设 γ（横滚）：全部都是扭转，摆动为单位旋转。只设 α 或 β：全部都是摆动，扭转为零。',
        '再设 α = 60°、β = 40°、γ = 0：先偏航再俯仰，没有横滚，但绕机头仍有一些扭转。扭转并不是欧拉横滚角，而是用最短的摆动对准机头之后剩下的部分。',
        '把扭转轴改为 y 或 x：同一架飞机，换一种方式拆分。',
        '勾选“扭转限制在 ±45°”，把横滚转过 45°：飞机不再继续扭转，但仍跟随摆动，就像颈部或肩关节那样。',
      ],
      see: [
        '摆动的转轴总是与扭转轴垂直（读数：它沿扭转轴的分量为 0），而扭转的转轴就是扭转轴本身。这两个条件确定了拆分。',
        '粗线是每架飞机的扭转轴经该飞机的旋转后的位置：扭转不改变它，摆动把它带到飞机那根轴所指的方向。',
      ],
      canvasLabel: '中间是飞机，左边是它的摆动部分的虚影，右边是它的扭转部分的虚影',
    },
  },
  params: {
    alpha: angleParam(50, 'y', { en: 'yaw α', zh: '偏航 α' }),
    beta: angleParam(35, 'x', { en: 'pitch β', zh: '俯仰 β' }),
    gamma: angleParam(60, 'z', { en: 'roll γ', zh: '横滚 γ' }),
    twistAxis: { type: 'select', options: ['x', 'y', 'z'], default: 'z', label: { en: 'twist axis (the airplane’s own)', zh: '扭转轴（飞机自身的轴）' } },
    limit: { type: 'boolean', default: false, label: { en: `limit the twist to ±${LIMIT_DEG}°`, zh: `扭转限制在 ±${LIMIT_DEG}°` } },
  },
  view: { position: [0, 3.6, 12.5], target: [0, 0.3, 0], fov: 40, minAspect: 1.3, axesSize: 1.6 },

  async init(ctx) {
    const { gl, scene } = ctx;
    const plane = await loadAirplane(gl);
    const make = (name, x, mesh) => {
      const group = new Transform();
      group.position.set(x, 0, 0);
      group.setParent(scene);
      mesh.setParent(group);
      const axisLine = new Polyline(gl, {
        points: [
          [0, 0, -1],
          [0, 0, 1],
        ],
        uniforms: { uColor: { value: new Color(name === 'main' ? '#1d2330' : COLORS[name]) }, uThickness: { value: 4 } },
      });
      axisLine.mesh.setParent(group);
      lines.push(axisLine);
      parts[name] = { group, plane: mesh, axisLine };
      const label = ctx.canvas.parentElement.appendChild(el('div', { className: 'st-label' }));
      label.style.color = name === 'main' ? '#1d2330' : COLORS[name];
      labels[name] = label;
    };
    make('swing', -SPACING, ghostAirplane(gl, plane, { color: COLORS.swing, alpha: 0.55 }));
    make('main', 0, plane);
    make('twist', SPACING, ghostAirplane(gl, plane, { color: COLORS.twist, alpha: 0.55 }));
    writeNotes = notesLinks([
      { anchor: 'swing-twist', label: { en: 'swing-twist decomposition', zh: '摆动-扭转分解' } },
      { anchor: 'demo-swing-twist', label: { en: 'this demo', zh: '本演示' } },
    ]);
    Object.defineProperty(ctx.demo, 'swing', { get: () => Array.from(swing), enumerable: true });
    Object.defineProperty(ctx.demo, 'twist', { get: () => Array.from(twist), enumerable: true });
    Object.defineProperty(ctx.demo, 'twistUnlimited', { get: () => Array.from(twistRaw), enumerable: true });
    Object.defineProperty(ctx.demo, 'rotation', { get: () => Array.from(q), enumerable: true });
    ctx.demo.ghosts = { swing: parts.swing.plane, twist: parts.twist.plane };
    return { mesh: plane };
  },

  resize() {
    for (const l of lines) l.resize();
  },

  apply(state, ctx) {
    quatFromEuler(q, [state.alpha * DEG, state.beta * DEG, state.gamma * DEG], 'YXZ');
    const a = AXES[state.twistAxis];
    swingTwist(q, a, swing, twistRaw);
    twist.copy(twistRaw);
    if (state.limit) {
      const angle = angleAbout(twistRaw, a);
      if (Math.abs(angle) > LIMIT_DEG) twist.fromAxisAngle(a, Math.sign(angle) * LIMIT_DEG * DEG);
    }
    // The airplane is swing · twist (with the limit, the clamped twist).
    ctx.mesh.quaternion.multiply(swing, twist);
    parts.swing.plane.quaternion.copy(swing);
    parts.twist.plane.quaternion.copy(twist);
    setAxisLine(parts.main.axisLine, ctx.mesh.quaternion, a);
    setAxisLine(parts.swing.axisLine, swing, a);
    setAxisLine(parts.twist.axisLine, twist, a);
    placeLabels(ctx);
  },

  tick(dt, state, ctx) {
    placeLabels(ctx);
    return false;
  },

  readouts(state, ctx) {
    writeNotes(ctx.t);
    const a = AXES[state.twistAxis];
    const swingAlong = swing[0] * a[0] + swing[1] * a[1] + swing[2] * a[2];
    const swingAngle = 2 * Math.atan2(Math.hypot(swing[0], swing[1], swing[2]), Math.abs(swing[3])) / DEG;
    const rawAngle = angleAbout(twistRaw, a);
    const limited = state.limit && Math.abs(rawAngle) > LIMIT_DEG;
    return [
      quaternionReadout({ id: 'q', label: { en: 'q from y-x-z Euler angles', zh: 'q（由 y-x-z 欧拉角得到）' }, value: q }),
      quaternionReadout({
        id: 'swing',
        notes: notesLink('swing-twist'),
        label: { en: `swing (orange): turns ${fmt(swingAngle, 2)}°, component along ${state.twistAxis} = ${fmt(swingAlong, 4)}`, zh: `摆动（橙色）：转过 ${fmt(swingAngle, 2)}°，沿 ${state.twistAxis} 的分量 = ${fmt(swingAlong, 4)}` },
        value: swing,
      }),
      quaternionReadout({
        id: 'twist',
        notes: notesLink('swing-twist'),
        label: { en: `twist (blue): ${fmt(angleAbout(twist, a), 2)}° about ${state.twistAxis}`, zh: `扭转（蓝色）：绕 ${state.twistAxis} 转 ${fmt(angleAbout(twist, a), 2)}°` },
        value: twist,
      }),
      { id: 'axis', kind: 'text', label: { en: 'twist axis', zh: '扭转轴' }, value: AXIS_NAMES[state.twistAxis] },
      {
        id: 'limit',
        kind: 'text',
        label: { en: 'joint limit', zh: '关节限制' },
        className: limited ? 'value warn' : 'value',
        value: !state.limit
          ? { en: 'off', zh: '关闭' }
          : limited
            ? { en: `twist ${fmt(rawAngle, 1)}° clamped to ${fmt(Math.sign(rawAngle) * LIMIT_DEG, 0)}°`, zh: `扭转 ${fmt(rawAngle, 1)}° 被限制为 ${fmt(Math.sign(rawAngle) * LIMIT_DEG, 0)}°` }
            : { en: `twist ${fmt(rawAngle, 1)}° is within ±${LIMIT_DEG}°`, zh: `扭转 ${fmt(rawAngle, 1)}° 在 ±${LIMIT_DEG}° 以内` },
      },
      quaternionReadout({ id: 'mesh', label: { en: 'mesh.quaternion = swing · twist', zh: 'mesh.quaternion = swing · twist' }, value: ctx.mesh.quaternion }),
    ];
  },

  formula(state) {
    const a = `\\hat ${state.twistAxis === 'x' ? 'x' : state.twistAxis === 'y' ? 'y' : 'z'}`;
    return [
      'q = (\\mathbf v, w) = q_{\\text{swing}}\\, q_{\\text{twist}}',
      `q_{\\text{twist}} = \\frac{\\left(${a}\\,(\\mathbf v\\cdot ${a}),\\; w\\right)}{\\left\\lVert \\left(\\mathbf v\\cdot ${a},\\; w\\right) \\right\\rVert},\\qquad q_{\\text{swing}} = q\\, q_{\\text{twist}}^{-1}`,
      `q_{\\text{swing}} = (\\mathbf s, s_w),\\quad \\mathbf s \\perp ${a}`,
      state.limit ? `\\text{limit: } \\tau = \\operatorname{clamp}(\\tau, -${LIMIT_DEG}^\\circ, ${LIMIT_DEG}^\\circ)` : `\\tau = 2\\operatorname{atan2}(\\mathbf v\\cdot ${a},\\; w)`,
    ];
  },
});

function placeLabels(ctx) {
  if (!ctx.camera || !labels.main) return;
  const w = ctx.canvas.clientWidth;
  const h = ctx.canvas.clientHeight;
  const names = {
    swing: { en: 'swing', zh: '摆动 swing' },
    main: { en: 'q = swing · twist', zh: 'q = swing · twist' },
    twist: { en: 'twist', zh: '扭转 twist' },
  };
  for (const name of ['swing', 'main', 'twist']) {
    const p = parts[name].group.position;
    projected.set(p[0], p[1] + 2.3, p[2]);
    ctx.camera.project(projected);
    const x = ((projected[0] + 1) / 2) * w;
    const y = ((1 - projected[1]) / 2) * h;
    labels[name].style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px) translate(-50%, -100%)`;
    const text = ctx.t(names[name]);
    if (labels[name].textContent !== text) labels[name].textContent = text;
  }
}
