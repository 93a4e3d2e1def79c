// Pointing the airplane (docs/rotations.md#shortest-arc, #look-rotation): the nose (+z) turns
// to a target the student moves. The shortest arc, Quat.fromUnitVectors(+z, d), is the
// smallest turn that does it, about the axis +z × d; it knows nothing of "up", so the wings
// come out banked. Quat.lookRotation(d, up) points the nose the same way with the wings level.
// The two answers differ by a roll about the nose. Straight behind, the shortest arc is a
// half turn about any axis across the nose: the smallest move of the target then flips it.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { ghostAirplane } from '../common/ghost.js';
import { fmt } from '../common/format.js';
import { notesLinks } from '../common/notes.js';
import { Mesh, Sphere, Polyline, Color, Quat, Vec3 } from '../../src/index.js';
import { solidProgram } from '../common/solid.js';
import { quaternionReadout, warningReadout, notesLink } from '../common/readouts.js';

const DEG = Math.PI / 180;
const PLANE_SCALE = 1.5;
const NOSE = [0, 0, 1];
const UP = [0, 1, 0];
const ARC_RADIUS = 2.5; // the nose's path is drawn on a sphere of this radius
const ARC_POINTS = 65;
const MIN_TARGET_DISTANCE = 1e-6;
const PICK_PIXELS = 18; // a press this close to the target marker drags it

// Page state that is not a parameter.
const shortest = new Quat();
const look = new Quat();
const partial = new Quat();
const tmp = new Vec3();
let lastDir = [0, 0, 1];
let targetIsZero = false;
let ghost = null;
let marker = null;
let arc = null;
let sight = null;
let writeNotes = null;
const lines = [];

/** Column i (0 = wings x, 1 = up y, 2 = nose z) of the rotation of q, in world axes. */
function axisOf(q, i) {
  const e = [0, 0, 0];
  e[i] = 1;
  tmp.set(e[0], e[1], e[2]).applyQuaternion(q);
  return [tmp[0], tmp[1], tmp[2]];
}

/** The bank of an airplane: the angle (degrees) its wing axis makes with the horizontal plane. */
const bankOf = (q) => Math.asin(Math.max(-1, Math.min(1, axisOf(q, 0)[1]))) / DEG;

function setPoint(line, i, v) {
  line.points[i][0] = v[0];
  line.points[i][1] = v[1];
  line.points[i][2] = v[2];
}

const targetParam = (name, def) => ({
  type: 'number',
  min: -8,
  max: 8,
  step: 0.1,
  default: def,
  label: { en: `target ${name}`, zh: `目标 ${name}` },
});

startDemo({
  name: 'look-at',
  text: {
    en: {
      title: 'Pointing the airplane',
      lead:
        'Point the airplane’s nose (+z) at the pink target: move it with the sliders, or drag the pink ball in the picture. Two quaternions do it. The shortest arc, fromUnitVectors(+z, d), is the smallest turn that takes the nose to the direction d; lookRotation(d, up) turns the nose the same way and keeps the wings level. The blue ghost is the method not chosen.',
      try: [
        'Move the target up and to the side, behind the airplane (try the default): with the shortest arc the wings bank steeply; switch the method to lookRotation and they are level. The ghost shows the other answer: the same nose, another roll.',
        'Put the target straight ahead, then anywhere on the horizon: the shortest arc is a pure yaw there and the two methods agree.',
        'Press “straight behind”: the shortest arc is a half turn, and every axis across the nose would do; the library picks the vertical one. Now move the target a tenth to the side, then a tenth up: the airplane flips between upright and upside down.',
        'Press “straight above”: there is no level wing direction left, so lookRotation falls back to the shortest arc. Nothing breaks: every number stays finite.',
      ],
      see: [
        'The teal arc is the path of the nose during the shortest turn: a great circle from +z to d, in the plane of both. Its axis is +z × d, which is horizontal only when d is level or straight up.',
        'The readouts give both quaternions, the bank of each (how far the wing axis tilts from horizontal) and the roll between them (angleTo).',
      ],
      canvasLabel: 'The airplane at the origin pointing its nose at a pink target, with the arc of the shortest turn and a ghost of the other method',
    },
    zh: {
      title: '让飞机指向目标',
      lead:
        '让飞机的机头（+z）指向粉色目标：用滑块移动它，或在画面中拖动粉色小球。有两个四元数能做到。最短弧 fromUnitVectors(+z, d) 是把机头转到方向 d 的最小转动；lookRotation(d, up) 同样转动机头，但保持机翼水平。蓝色虚影是未选用的那种方法。',
      try: [
        '把目标移到飞机后方、偏上偏侧（试试默认位置）：用最短弧时机翼大幅倾斜；把方法切换为 lookRotation，机翼就水平了。虚影显示另一个答案：机头相同，横滚不同。',
        '把目标放在正前方，再放到地平线上的任意位置：这时最短弧是纯偏航，两种方法一致。',
        '按“正后方”：最短弧是转半圈，任何与机头垂直的轴都可以；本库选用竖直轴。再把目标向旁边移动 0.1，然后向上移动 0.1：飞机在正飞与倒飞之间翻转。',
        '按“正上方”：已经没有水平的机翼方向可选，lookRotation 退回到最短弧。没有任何东西出错：所有数值都保持有限。',
      ],
      see: [
        '青色弧线是最短转动中机头走过的路径：从 +z 到 d 的大圆弧，位于两者所在的平面内。它的转轴是 +z × d，只有当 d 水平或竖直向上时才是水平的。',
        '读数给出两个四元数、各自的倾斜角（机翼轴偏离水平面的角度），以及两者之间的横滚差（angleTo）。',
      ],
      canvasLabel: '位于原点的飞机把机头指向粉色目标，图中有最短转动的弧线和另一种方法的虚影',
    },
  },
  params: {
    tx: targetParam('x', -4),
    ty: targetParam('y', 3),
    tz: targetParam('z', -2),
    method: {
      type: 'select',
      options: ['fromUnitVectors', 'lookRotation'],
      default: 'fromUnitVectors',
      label: { en: 'method (the ghost is the other)', zh: '方法（虚影为另一种）' },
    },
  },
  view: { position: [7.5, 5.5, 10], target: [-0.6, 0.8, 0], fov: 40, axesSize: 2 },

  async init(ctx) {
    const { gl, scene } = ctx;
    const mesh = await loadAirplane(gl);
    mesh.scale.set(PLANE_SCALE, PLANE_SCALE, PLANE_SCALE);
    mesh.setParent(scene);
    ghost = ghostAirplane(gl, mesh, { color: '#2557d6', alpha: 0.3 });
    ghost.scale.set(PLANE_SCALE, PLANE_SCALE, PLANE_SCALE);
    ghost.setParent(scene);
    marker = new Mesh(gl, {
      geometry: new Sphere(gl, { radius: 0.28, widthSegments: 20, heightSegments: 12 }),
      program: solidProgram(gl, { color: [0.84, 0.2, 0.54] }),
    });
    marker.setParent(scene);
    arc = new Polyline(gl, {
      points: Array.from({ length: ARC_POINTS }, () => [0, 0, 0]),
      uniforms: { uColor: { value: new Color('#00897b') }, uThickness: { value: 4 } },
    });
    arc.mesh.setParent(scene);
    sight = new Polyline(gl, {
      points: [
        [0, 0, 0],
        [0, 0, 1],
      ],
      uniforms: { uColor: { value: new Color('#d6338a') }, uThickness: { value: 1.5 } },
    });
    sight.mesh.setParent(scene);
    lines.push(arc, sight);
    writeNotes = notesLinks([
      { anchor: 'shortest-arc', label: { en: 'the shortest arc', zh: '最短弧' } },
      { anchor: 'look-rotation', label: { en: 'look rotation', zh: 'lookRotation' } },
      { anchor: 'demo-look-at', label: { en: 'this demo', zh: '本演示' } },
    ]);
    enableTargetDrag(ctx);
    Object.defineProperty(ctx.demo, 'shortestArc', { get: () => Array.from(shortest), enumerable: true });
    Object.defineProperty(ctx.demo, 'lookRotation', { get: () => Array.from(look), enumerable: true });
    ctx.demo.ghost = ghost;
    ctx.demo.marker = marker;
    ctx.demo.arc = arc.points;
    return { mesh };
  },

  resize() {
    for (const l of lines) l.resize();
  },

  apply(state, ctx) {
    const t = [state.tx, state.ty, state.tz];
    const len = Math.hypot(...t);
    targetIsZero = !(len > MIN_TARGET_DISTANCE);
    if (!targetIsZero) lastDir = t.map((c) => c / len);
    const d = lastDir;
    shortest.fromUnitVectors(NOSE, d);
    look.lookRotation(d, UP);
    const chosen = state.method === 'lookRotation' ? look : shortest;
    const other = chosen === look ? shortest : look;
    ctx.mesh.quaternion.copy(chosen);
    ghost.quaternion.copy(other);
    marker.position.set(...(targetIsZero ? d.map((c) => c * ARC_RADIUS) : t));
    // The nose's path during the shortest turn: +z turned by the fraction s of the arc.
    for (let i = 0; i < ARC_POINTS; i++) {
      partial.copy(shortest).pow(i / (ARC_POINTS - 1));
      const p = axisOf(partial, 2);
      setPoint(arc, i, p.map((c) => c * ARC_RADIUS));
    }
    arc.updateGeometry();
    setPoint(sight, 1, targetIsZero ? d.map((c) => c * ARC_RADIUS) : t);
    sight.updateGeometry();
  },

  actions: [
    { id: 'ahead', label: { en: 'straight ahead', zh: '正前方' }, run: (ctx) => ctx.set({ tx: 0, ty: 0, tz: 5 }) },
    { id: 'behind', label: { en: 'straight behind', zh: '正后方' }, run: (ctx) => ctx.set({ tx: 0, ty: 0, tz: -5 }) },
    { id: 'above', label: { en: 'straight above', zh: '正上方' }, run: (ctx) => ctx.set({ tx: 0, ty: 5, tz: 0 }) },
  ],

  readouts(state, ctx) {
    writeNotes(ctx.t);
    const d = lastDir;
    const arcAngle = shortest.angleTo([0, 0, 0, 1]) / DEG;
    const roll = shortest.angleTo(look) / DEG;
    const upParallel = Math.hypot(d[0], d[2]) < 1e-12;
    const out = [];
    if (targetIsZero) {
      out.push(warningReadout({
        id: 'target-warning',
        label: { en: 'target', zh: '目标' },
        value: {
          en: 'The target is at the airplane itself: there is no direction to point at. Keeping the last direction.',
          zh: '目标就在飞机所在处：没有可以指向的方向。保留上一个方向。',
        },
      }));
    }
    out.push(
      { id: 'direction', kind: 'vector', wide: true, label: { en: 'direction d = target / |target|', zh: '方向 d = 目标 / |目标|' }, value: d },
      quaternionReadout({
        id: 'shortest',
        notes: notesLink('shortest-arc'),
        label: { en: 'shortest arc q₁ = fromUnitVectors(+z, d)', zh: '最短弧 q₁ = fromUnitVectors(+z, d)' },
        value: shortest,
      }),
      quaternionReadout({
        id: 'look',
        notes: notesLink('look-rotation'),
        label: { en: 'q₂ = lookRotation(d, up = +y)', zh: 'q₂ = lookRotation(d, up = +y)' },
        value: look,
      }),
      { id: 'arc-angle', kind: 'text', label: { en: 'turn of the shortest arc', zh: '最短弧的转角' }, value: `${fmt(arcAngle, 2)}°` },
      {
        id: 'roll',
        kind: 'text',
        notes: notesLink('angle-between'),
        label: { en: 'roll between them, q₁.angleTo(q₂)', zh: '两者的横滚差 q₁.angleTo(q₂)' },
        value: `${fmt(roll, 2)}°`,
      },
      {
        id: 'bank',
        kind: 'text',
        wide: true,
        label: { en: 'bank (wing axis against the horizon)', zh: '倾斜角（机翼轴相对地平面）' },
        className: Math.abs(bankOf(shortest)) > 1 ? 'value warn' : 'value',
        value: {
          en: `shortest arc ${fmt(bankOf(shortest), 2)}°, lookRotation ${fmt(bankOf(look), 2)}°`,
          zh: `最短弧 ${fmt(bankOf(shortest), 2)}°，lookRotation ${fmt(bankOf(look), 2)}°`,
        },
      },
    );
    if (d[2] < -1 + 1e-9) {
      out.push(warningReadout({
        id: 'behind-note',
        label: { en: 'straight behind', zh: '正后方' },
        value: {
          en: 'd = −z: every half turn about an axis across the nose takes +z to d. fromUnitVectors picks the half turn about +y; a target a hair off to the side or above picks a very different one.',
          zh: 'd = −z：绕任何与机头垂直的轴转半圈都能把 +z 转到 d。fromUnitVectors 选用绕 +y 的半圈；目标向旁边或向上偏一点点，结果就大不相同。',
        },
      }));
    }
    if (upParallel) {
      out.push(warningReadout({
        id: 'up-note',
        label: { en: 'straight up or down', zh: '正上方或正下方' },
        value: {
          en: 'd is parallel to up: up × d = 0 leaves no direction for the wings, so lookRotation returns the shortest arc.',
          zh: 'd 与 up 平行：up × d = 0，机翼没有方向可选，所以 lookRotation 返回最短弧。',
        },
      }));
    }
    return out;
  },

  formula() {
    return [
      'q_1 = \\frac{\\left(\\hat z \\times \\hat d,\\; 1 + \\hat z\\cdot\\hat d\\right)}{\\lVert \\left(\\hat z \\times \\hat d,\\; 1 + \\hat z\\cdot\\hat d\\right) \\rVert}',
      'q_1 = \\left(\\hat n \\sin\\tfrac{\\theta}{2},\\; \\cos\\tfrac{\\theta}{2}\\right),\\quad \\hat n = \\frac{\\hat z \\times \\hat d}{\\lVert \\hat z \\times \\hat d \\rVert},\\quad \\cos\\theta = \\hat z\\cdot\\hat d',
      'q_2:\\quad z = \\hat d,\\quad x = \\frac{\\mathrm{up}\\times z}{\\lVert \\mathrm{up}\\times z \\rVert},\\quad y = z \\times x',
      'R(q_2) = [\\,x\\;\\; y\\;\\; z\\,]',
      `q_2 = q_1 \\cdot \\left(\\hat z \\sin\\tfrac{\\varphi}{2},\\; \\cos\\tfrac{\\varphi}{2}\\right),\\quad \\lvert\\varphi\\rvert = \\angle(q_1, q_2)`,
    ];
  },
});

/**
 * Dragging the target marker: a press within PICK_PIXELS of it takes the pointer from the
 * orbit camera (the listener runs first, in the capture phase of the stage) and moves the
 * target in the plane through it that faces the camera.
 */
function enableTargetDrag(ctx) {
  const stage = ctx.canvas.parentElement;
  const screenOf = (p) => {
    const v = new Vec3(p[0], p[1], p[2]);
    ctx.camera.project(v);
    const r = ctx.canvas.getBoundingClientRect();
    return [r.left + ((v[0] + 1) / 2) * r.width, r.top + ((1 - v[1]) / 2) * r.height];
  };
  let dragging = null;
  stage.addEventListener(
    'pointerdown',
    (e) => {
      const p = [marker.position[0], marker.position[1], marker.position[2]];
      const [x, y] = screenOf(p);
      if (Math.hypot(e.clientX - x, e.clientY - y) > PICK_PIXELS) return;
      e.stopPropagation();
      e.preventDefault();
      dragging = { id: e.pointerId };
      stage.style.cursor = 'grabbing';
    },
    { capture: true },
  );
  window.addEventListener('pointermove', (e) => {
    if (!dragging || e.pointerId !== dragging.id) return;
    const r = ctx.canvas.getBoundingClientRect();
    const nx = ((e.clientX - r.left) / r.width) * 2 - 1;
    const ny = 1 - ((e.clientY - r.top) / r.height) * 2;
    const near = new Vec3(nx, ny, -1);
    const far = new Vec3(nx, ny, 1);
    ctx.camera.unproject(near);
    ctx.camera.unproject(far);
    // Plane through the target, facing the camera: n·(x − target) = 0, n the view direction.
    const cam = ctx.camera.worldMatrix;
    const n = [-cam[8], -cam[9], -cam[10]];
    const p = [marker.position[0], marker.position[1], marker.position[2]];
    const dir = [far[0] - near[0], far[1] - near[1], far[2] - near[2]];
    const denom = n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2];
    if (Math.abs(denom) < 1e-9) return;
    const s = (n[0] * (p[0] - near[0]) + n[1] * (p[1] - near[1]) + n[2] * (p[2] - near[2])) / denom;
    const hit = [0, 1, 2].map((k) => Math.round((near[k] + s * dir[k]) * 10) / 10);
    if (hit.every(Number.isFinite)) ctx.set({ tx: hit[0], ty: hit[1], tz: hit[2] });
  });
  const end = (e) => {
    if (!dragging || e.pointerId !== dragging.id) return;
    dragging = null;
    stage.style.cursor = '';
  };
  window.addEventListener('pointerup', end);
  window.addEventListener('pointercancel', end);
}
