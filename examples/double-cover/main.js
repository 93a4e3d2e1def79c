// Quaternions turn twice (docs/rotations.md#double-cover): the airplane turned by α about an
// axis u is q = (u·sin(α/2), cos(α/2)). α + 360° gives −q and the same airplane; only
// α + 720° gives q again. The page shows q as a point on the unit 3-sphere (through a
// stereographic projection, in the inset) and a belt from a fixed wall to the airplane whose
// cross-section follows a quaternion path from 1 to q: one turn leaves it twisted, two can
// be relaxed to no twist at all.
import { startDemo } from '../common/demo.js';
import { pingPong } from '../common/motion.js';
import { loadAirplane } from '../common/airplane.js';
import { fmt } from '../common/format.js';
import { el } from '../common/dom.js';
import { notesLinks } from '../common/notes.js';
import { Mesh, Program, Geometry, Box, Quat, Vec3, Mat3 } from '../../src/index.js';
import { solidProgram } from '../common/solid.js';
import { stereographic, beltTurn } from './cover.js';
import { drawInset } from './inset.js';
import './double-cover.css';
import { quaternionReadout, warningReadout, notesLink } from '../common/readouts.js';
import { litVertex, LIT_INPUTS } from '../common/shaders.js';

const DEG = Math.PI / 180;
const PLANE_SCALE = 1.2;
/** Where the belt is tied to the airplane, model coordinates × scale: the tail. */
const TAIL = [0, 0, -1.15 * PLANE_SCALE];
const WALL_Z = -7;
const BELT_SEGMENTS = 96;
const BELT_HALF_WIDTH = 0.45;
const SWEEP_SECONDS = 12; // α from 0 to 720° while playing
const sweep = pingPong({ key: 'alpha', from: 0, to: 720, seconds: SWEEP_SECONDS });
const MIN_AXIS_LENGTH = 1e-9;

const BELT_VERTEX = litVertex('attribute float edge;\nvarying float vEdge;', 'vEdge = edge;');

// The two sides of the belt in two colours, and a dark stripe along one edge, so that a twist
// is seen as the colours swapping and the stripe winding round.
const BELT_FRAGMENT =
  LIT_INPUTS +
  /* glsl */ `
varying float vEdge;
void main() {
  vec3 front = vec3(0.91, 0.35, 0.05);
  vec3 back = vec3(0.18, 0.44, 0.84);
  vec3 color = gl_FrontFacing ? front : back;
  if (vEdge < 0.2) color *= 0.45;
  float shade = 0.6 + 0.4 * abs(dot(normalize(vNormal), normalize(LIGHT)));
  gl_FragColor = vec4(color * shade, 1.0);
}
`;

// Page state that is not a parameter.
const q = new Quat();
const frame = new Quat();
const rot = new Mat3();
const tail = new Vec3();
const wall = new Vec3(0, 0, WALL_Z + 0.16);
let lastU = [0, 0, 1];
let axisIsZero = false;
let belt = null;
let inset = null;
let writeNotes = null;
const pPlus = [0, 0, 0];
const pMinus = [0, 0, 0];

/** The frame of the belt at s ∈ [0, 1]: a turn by s·(belt angle) about u (a great arc from 1). */
function beltFrame(out, s, turnDeg) {
  return out.fromAxisAngle(lastU, s * turnDeg * DEG);
}

function buildBelt(gl) {
  const n = BELT_SEGMENTS + 1;
  const edge = new Float32Array(2 * n);
  for (let i = 0; i < n; i++) edge[2 * i + 1] = 1;
  const index = new Uint16Array(6 * BELT_SEGMENTS);
  for (let i = 0; i < BELT_SEGMENTS; i++) {
    const l0 = 2 * i;
    const r0 = l0 + 1;
    const l1 = l0 + 2;
    const r1 = l0 + 3;
    // Counter-clockwise seen from the belt's +y side (its front).
    index.set([l0, l1, r0, r0, l1, r1], 6 * i);
  }
  const geometry = new Geometry(gl, {
    position: { size: 3, data: new Float32Array(6 * n) },
    normal: { size: 3, data: new Float32Array(6 * n) },
    edge: { size: 1, data: edge },
    index: { data: index },
  });
  const program = new Program(gl, { vertex: BELT_VERTEX, fragment: BELT_FRAGMENT, cullFace: false });
  const mesh = new Mesh(gl, { geometry, program });
  // Its vertices are in world space and move every frame: no frustum culling on stale bounds.
  mesh.frustumCulled = false;
  return mesh;
}

/**
 * Centre line from the wall to the airplane's tail; the cross-section at s is the belt's
 * width vector (1, 0, 0) and normal (0, 1, 0) turned by the belt frame at s.
 */
function updateBelt(turnDeg) {
  const pos = belt.geometry.attributes.position.data;
  const nor = belt.geometry.attributes.normal.data;
  const frames = [];
  for (let i = 0; i <= BELT_SEGMENTS; i++) {
    const s = i / BELT_SEGMENTS;
    beltFrame(frame, s, turnDeg);
    frames.push(Array.from(frame));
    rot.fromQuaternion(frame);
    const c = [0, 1, 2].map((k) => wall[k] + s * (tail[k] - wall[k]));
    // Columns of the rotation matrix: the turned x (width) and y (normal) directions.
    const wx = [rot[0], rot[1], rot[2]].map((v) => v * BELT_HALF_WIDTH);
    const ny = [rot[3], rot[4], rot[5]];
    for (let k = 0; k < 3; k++) {
      pos[6 * i + k] = c[k] - wx[k];
      pos[6 * i + 3 + k] = c[k] + wx[k];
      nor[6 * i + k] = ny[k];
      nor[6 * i + 3 + k] = ny[k];
    }
  }
  belt.geometry.attributes.position.needsUpdate = true;
  belt.geometry.attributes.normal.needsUpdate = true;
  return frames;
}

const AXIS_PARAM = (name, def) => ({
  type: 'number',
  min: -1,
  max: 1,
  step: 0.05,
  default: def,
  label: { en: `axis ${name}`, zh: `轴 ${name}` },
});

startDemo({
  name: 'double-cover',
  text: {
    en: {
      title: 'Quaternions turn twice',
      lead:
        'Turn the airplane by α about the axis u: its quaternion is q = (u·sin(α/2), cos(α/2)). Because of the half angle, q needs α = 720° to come back; at α = 360° it is −q, and yet the airplane looks exactly as at the start. The inset shows q as a point on the unit 3-sphere; the belt, tied to a fixed wall and to the airplane’s tail, remembers what the airplane alone cannot show.',
      try: [
        'Press play, or drag α from 0 to 720°, and watch the point q in the inset: it runs out along the axis line, reaches infinity at α = 360° (q = −1 is the point the projection starts from) and comes back from the other side.',
        'Compare α = 30° and α = 390°: the same airplane, but q and −q, the two opposite points of the inset.',
        'Set α = 360° and tick “relaxed belt”: the belt still has a full twist, and no way of moving the belt with both ends held removes it.',
        'Now set α = 720° with the belt relaxed: no twist is left. Two turns can be undone, one cannot: the belt (or plate) trick.',
        'Change the axis: the rule is the same for every axis, only the line in the inset and the way the belt winds change.',
      ],
      see: [
        'The belt’s cross-section at a distance s along it (s = 0 at the wall, 1 at the airplane) is turned by the quaternion path from 1 to q. As turned, that path is the whole history, a turn by s·α. Relaxed, it is the shortest arc on the 3-sphere from 1 to q, s·α for α ≤ 360° and s·(α − 720°) above: for α = 720° it is no turn at all.',
        'The inset is honest about what it is: a stereographic projection, p = (x, y, z) / (1 + w), of the 3-sphere from −1 onto ordinary space. The centre is q = 1, the grey sphere |p| = 1 is the half turns (w = 0), and −1 is infinitely far away.',
      ],
      canvasLabel: 'The airplane turned by alpha about an axis, a belt from a wall to its tail, and an inset with the quaternion on the 3-sphere',
    },
    zh: {
      title: '四元数要转两圈',
      lead:
        '让飞机绕轴 u 转过 α：它的四元数是 q = (u·sin(α/2), cos(α/2))。由于半角，q 要到 α = 720° 才回到原处；在 α = 360° 时它是 −q，而飞机看起来却和开始时完全一样。小图把 q 画成单位三维球面上的一个点；一条皮带连接固定的墙和飞机尾部，它记住了飞机本身显示不出的东西。',
      try: [
        '按“播放”，或把 α 从 0 拖到 720°，看小图中的点 q：它沿着轴线向外跑，在 α = 360° 时到达无穷远（q = −1 正是投影的出发点），再从另一侧回来。',
        '比较 α = 30° 和 α = 390°：飞机相同，但分别是 q 和 −q，即小图中相对的两个点。',
        '设 α = 360° 并勾选“放松皮带”：皮带仍然扭了整整一圈，两端固定时无论怎样移动皮带都去不掉它。',
        '再把 α 设为 720° 并放松皮带：一点扭转都不剩。转两圈可以解开，转一圈不行：这就是皮带（或托盘）戏法。',
        '改变转轴：规律对每根轴都一样，变的只是小图中的直线和皮带缠绕的方式。',
      ],
      see: [
        '皮带上距离墙 s 处（墙处 s = 0，飞机处 s = 1）的截面，按从 1 到 q 的四元数路径转动。“按实际转动”时，这条路径就是全部历史，即转过 s·α。放松后，它是三维球面上从 1 到 q 的最短弧：α ≤ 360° 时为 s·α，超过时为 s·(α − 720°)；α = 720° 时根本不转。',
        '小图如实标明它是什么：三维球面从 −1 出发到普通空间的球极投影 p = (x, y, z) / (1 + w)。中心是 q = 1，灰色球面 |p| = 1 是所有转半圈的旋转（w = 0），而 −1 在无穷远处。',
      ],
      canvasLabel: '飞机绕轴转过角度 α，一条皮带从墙连到飞机尾部，小图显示四元数在三维球面上的位置',
    },
  },
  params: {
    x: AXIS_PARAM('x', 0),
    y: AXIS_PARAM('y', 0),
    z: AXIS_PARAM('z', 1),
    alpha: { type: 'number', min: 0, max: 720, step: 1, default: 300, label: { en: 'angle α °', zh: '角度 α °' } },
    relaxed: { type: 'boolean', default: false, label: { en: 'relaxed belt (shortest path)', zh: '放松皮带（最短路径）' } },
    // motion: a shared link that plays starts paused when the reader asks for reduced motion.
    playing: { type: 'boolean', default: false, motion: true, label: { en: 'playing', zh: '播放中' } },
  },
  view: { position: [14, 8.5, 5], target: [0, 1.2, -3.2], fov: 35, axesSize: 2.2 },

  beforeSet(partial) {
    // Moving α by hand (slider, URL, demo.set) pauses the animation, unless playing is set too.
    if ('alpha' in partial && !('playing' in partial)) partial.playing = false;
  },

  async init(ctx) {
    const { gl, scene } = ctx;
    const mesh = await loadAirplane(gl);
    mesh.scale.set(PLANE_SCALE, PLANE_SCALE, PLANE_SCALE);
    mesh.setParent(scene);
    const wallMesh = new Mesh(gl, {
      geometry: new Box(gl, { width: 3.2, height: 2.6, depth: 0.3 }),
      program: solidProgram(gl, { color: [0.62, 0.64, 0.69], ambient: 0.65 }),
    });
    wallMesh.position.set(0, 0, WALL_Z);
    wallMesh.setParent(scene);
    belt = buildBelt(gl);
    belt.setParent(scene);
    ctx.demo.beltMesh = belt;

    inset = ctx.canvas.parentElement.appendChild(el('canvas', { className: 'cover-inset' }));
    inset.setAttribute('role', 'img');
    writeNotes = notesLinks([
      { anchor: 'double-cover', label: { en: 'the double cover', zh: '双重覆盖' } },
      { anchor: 'demo-double-cover', label: { en: 'this demo', zh: '本演示' } },
    ]);
    Object.defineProperty(ctx.demo, 'quaternion', { get: () => Array.from(q), enumerable: true });
    return { mesh };
  },

  resize() {
    if (inset) drawNow();
  },

  apply(state, ctx) {
    const len = Math.hypot(state.x, state.y, state.z);
    axisIsZero = !(len > MIN_AXIS_LENGTH);
    if (!axisIsZero) lastU = [state.x / len, state.y / len, state.z / len];
    // Exactly (u sin(α/2), cos(α/2)), not sign-normalised: α and α + 360° give q and −q.
    q.fromAxisAngle(lastU, state.alpha * DEG);
    ctx.mesh.quaternion.copy(q);
    ctx.mesh.updateMatrixWorld(true);
    tail.set(...TAIL).applyQuaternion(q);
    const turn = beltTurn(state.alpha, state.relaxed);
    const frames = updateBelt(turn);
    const plus = stereographic(q, pPlus);
    const minus = stereographic([-q[0], -q[1], -q[2], -q[3]], pMinus);
    ctx.demo.belt = { turn, frames, wall: Array.from(wall), tail: Array.from(tail) };
    ctx.demo.projection = { q: plus && plus.slice(), minusQ: minus && minus.slice() };
    ctx.demo.axis = lastU.slice();
    drawNow(ctx);
  },

  tick(dt, state) {
    return sweep.step(dt, state);
  },

  actions: [
    sweep.playAction,
    { id: 'one-turn', label: { en: 'α = 360°', zh: 'α = 360°' }, run: (ctx) => ctx.set({ alpha: 360 }) },
    { id: 'two-turns', label: { en: 'α = 720°', zh: 'α = 720°' }, run: (ctx) => ctx.set({ alpha: 720 }) },
  ],

  readouts(state, ctx) {
    writeNotes(ctx.t);
    const turn = beltTurn(state.alpha, state.relaxed);
    const turns = Math.abs(turn) / 360;
    const out = [];
    if (axisIsZero) {
      out.push(warningReadout({
        id: 'axis-warning',
        label: { en: 'axis', zh: '轴' },
        value: {
          en: `The axis (0, 0, 0) has no direction; still using the last valid axis u = (${lastU.map((v) => fmt(v)).join(', ')}).`,
          zh: `轴 (0, 0, 0) 没有方向；仍使用上一根有效的轴 u = (${lastU.map((v) => fmt(v)).join(', ')})。`,
        },
      }));
    }
    out.push(
      { id: 'u', kind: 'vector', label: { en: 'unit axis u', zh: '单位轴 u' }, value: lastU },
      { id: 'angle', kind: 'text', label: { en: 'turned by α', zh: '转过 α' }, value: `${fmt(state.alpha, 1)}° = ${fmt(state.alpha / 360, 3)} × 360°` },
      quaternionReadout({
        id: 'quaternion',
        notes: notesLink('double-cover'),
        label: { en: 'q = (u·sin(α/2), cos(α/2)), not sign-normalised', zh: 'q = (u·sin(α/2), cos(α/2))，不做符号归一' },
        value: q,
      }),
      {
        id: 'sheet',
        kind: 'text',
        wide: true,
        label: { en: 'which of the two quaternions of this airplane', zh: '这架飞机的两个四元数中的哪一个' },
        value:
          q[3] >= 0
            ? { en: `w = ${fmt(q[3], 4)} ≥ 0: the one near 1 (inside the grey sphere)`, zh: `w = ${fmt(q[3], 4)} ≥ 0：靠近 1 的那个（在灰色球面内）` }
            : { en: `w = ${fmt(q[3], 4)} < 0: the one near −1 (outside the grey sphere); −q is the same airplane`, zh: `w = ${fmt(q[3], 4)} < 0：靠近 −1 的那个（在灰色球面外）；−q 是同一架飞机` },
      },
      {
        id: 'projection',
        kind: 'text',
        wide: true,
        notes: notesLink('double-cover'),
        label: { en: 'inset: p = (x, y, z) / (1 + w) = u·tan(α/4)', zh: '小图：p = (x, y, z) / (1 + w) = u·tan(α/4)' },
        value: pointText(stereographic(q, [0, 0, 0]), ctx),
      },
      {
        id: 'belt',
        kind: 'text',
        wide: true,
        notes: notesLink('demo-double-cover'),
        label: state.relaxed ? { en: 'relaxed belt: shortest arc from 1 to q', zh: '放松的皮带：从 1 到 q 的最短弧' } : { en: 'belt as turned: the whole path from 1 to q', zh: '按实际转动的皮带：从 1 到 q 的整条路径' },
        className: turns > 0.5 + 1e-9 ? 'value warn' : 'value',
        value: {
          en: `twist ${fmt(turn, 1)}° (${fmt(turns, 3)} turns)${state.relaxed && state.alpha >= 720 ? ': none left' : ''}`,
          zh: `扭转 ${fmt(turn, 1)}°（${fmt(turns, 3)} 圈）${state.relaxed && state.alpha >= 720 ? '：完全解开' : ''}`,
        },
      },
    );
    return out;
  },

  formula(state) {
    const a = state.alpha;
    return [
      `q(\\alpha) = \\left(\\mathbf u \\sin\\tfrac{\\alpha}{2},\\; \\cos\\tfrac{\\alpha}{2}\\right),\\quad \\alpha = ${fmt(a, 1)}^\\circ`,
      'q(\\alpha + 360^\\circ) = -q(\\alpha),\\qquad R(-q) = R(q)',
      'q(\\alpha + 720^\\circ) = q(\\alpha)',
      `p = \\frac{(x, y, z)}{1 + w} = \\mathbf u \\tan\\tfrac{\\alpha}{4}`,
    ];
  },
});

function pointText(p, ctx) {
  if (!p) return ctx.t({ en: 'q = −1: at infinity (α = 360°)', zh: 'q = −1：在无穷远处（α = 360°）' });
  return `(${p.map((v) => fmt(v, 3)).join(', ')}), |p| = ${fmt(Math.hypot(...p), 3)}`;
}

let lastCtx = null;
function drawNow(ctx = lastCtx) {
  if (!ctx) return;
  lastCtx = ctx;
  const state = ctx.state;
  inset.setAttribute('aria-label', ctx.t({ en: 'The quaternion q and −q on the 3-sphere, in stereographic projection from −1', zh: '四元数 q 与 −q 在三维球面上的位置（从 −1 出发的球极投影）' }));
  drawInset(inset, {
    u: lastU,
    alpha: state.alpha,
    title: ctx.t({ en: 'q on the 3-sphere (stereographic, from −1)', zh: 'q 在三维球面上（从 −1 球极投影）' }),
    labels: {
      q: 'q',
      minusQ: '−q',
      one: '1',
      sphere: ctx.t({ en: 'w = 0', zh: 'w = 0' }),
      infinity: ctx.t({ en: '−1 at ∞', zh: '−1 在 ∞' }),
    },
  });
}
