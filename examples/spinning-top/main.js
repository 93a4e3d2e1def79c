// docs/lesson.md#spinning-top, the exercise: a spinning top built from affine transforms. The top's model
// matrix is M(t) = Ry(φ) · Rx(θ) · Ry(ψ) with spin angle ψ = ωs·t and precession angle
// φ = ωp·t, pivot at the tip (the origin of the top's model space). The pose is a pure
// function of the simulated time t, so it is the same at any frame rate.
import { startDemo } from '../common/demo.js';
import './spinning-top.css';
import { Mat4, Transform, Mesh, Program, Cone, Cylinder, Plane, Polyline, GridHelper, Color, quatFromEuler } from '../../src/index.js';
import { playLabel, HELD_REASON } from '../common/motion.js';
import { TOP_VERTEX, TOP_FRAGMENT, GROUND_VERTEX, GROUND_FRAGMENT, FAINT_LINE_FRAGMENT } from './shaders.js';

const DEG = Math.PI / 180;
const STEP = 1 / 30; // seconds per "step"
const CONE_HEIGHT = 1.6;
const CONE_RADIUS = 0.9;
const AXIS_LENGTH = 2.8; // the drawn body axis, from the tip

// Scratch matrices (apply() runs every frame while playing).
const P = new Mat4(); // Ry(φ), precession
const K = new Mat4(); // Rx(θ), tilt
const W = new Mat4(); // Ry(ψ), spin
const Y_AXIS = [0, 1, 0];
const quaternion = [0, 0, 0, 1];
const angles = [0, 0, 0];
const X_AXIS = [1, 0, 0];

/**
 * M = Ry(φ)·Rx(θ)·Ry(ψ) for the state at its time; the factors stay in P, K, W.
 * @param {Mat4} out
 * @param {Record<string, any>} state
 */
function topMatrix(out, state) {
  P.identity().rotate(precessionAngle(state) * DEG, Y_AXIS);
  K.identity().rotate(state.tilt * DEG, X_AXIS);
  W.identity().rotate(spinAngle(state) * DEG, Y_AXIS);
  return out.multiply(P, K).multiply(out, W);
}

/**
 * The same rotation as a quaternion: Ry(φ)·Rx(θ)·Ry(ψ) is the proper Euler sequence YXY.
 * @param {Record<string, any>} state
 */
function topQuaternion(state) {
  angles[0] = precessionAngle(state) * DEG;
  angles[1] = state.tilt * DEG;
  angles[2] = spinAngle(state) * DEG;
  return quatFromEuler(quaternion, angles, 'YXY');
}

/** Spin angle ψ in degrees (unbounded). */
const spinAngle = (state) => state.spin * state.time;
/** Precession angle φ in degrees (unbounded). */
const precessionAngle = (state) => state.precession * state.time;

/** The same angle reduced to (-180°, 180°]. */
function wrap(deg) {
  const r = deg - 360 * Math.round(deg / 360);
  return r === -180 ? 180 : r;
}

const f1 = (v) => (Math.abs(v) < 0.05 ? '0.0' : v.toFixed(1));

/** Advances the simulated time while playing: the only thing a frame does. */
function tick(dt, state) {
  if (!state.playing) return false;
  state.time += dt;
  return true;
}

const label = (en, zh) => ({ en, zh });

/**
 * A straight line as two Polylines: a solid one (depth-tested) and a faint one drawn over
 * everything, so that the part inside the top still shows.
 * @returns {Polyline[]}
 */
function axisLines(gl, from, to, color, thickness, parent) {
  const solid = new Polyline(gl, { points: [from, to], uniforms: { uColor: { value: new Color(color) }, uThickness: { value: thickness } } });
  const faint = new Polyline(gl, {
    points: [from, to],
    fragment: FAINT_LINE_FRAGMENT,
    uniforms: { uColor: { value: new Color(color) }, uThickness: { value: thickness }, uAlpha: { value: 0.35 } },
  });
  faint.program.transparent = true;
  faint.program.depthTest = false;
  faint.program.depthWrite = false;
  faint.program.setBlendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
  solid.mesh.setParent(parent);
  faint.mesh.setParent(parent);
  return [solid, faint];
}

startDemo({
  name: 'spinning-top',
  text: {
    en: {
      title: 'Spinning top',
      lead:
        'The lesson’s exercise: a top spins about its own axis while that axis turns slowly about the fixed vertical axis (precession). Both motions are rotations, and the top’s whole pose is one product of three of them: M = Ry(φ)·Rx(θ)·Ry(ψ).',
      try: [
        'Press pause, then step: each step adds 1/30 s; the spin angle grows by spin/30 degrees and the precession angle by precession/30.',
        'Set spin to 0: the stripes stop, but the orange axis still sweeps around the grey one. Set precession to 0: the axis stands still and only the stripes turn.',
        'Set tilt to 0: the two axes coincide, and spin and precession add up to one turn about y.',
        'Type a time, e.g. 2.5: the top stops in exactly the pose of t = 2.5 s, whatever the frame rate. Copy the link to share that moment.',
        'Keys: Space plays or pauses, the full stop (.) steps one frame.',
      ],
      see: [
        'Read M from right to left: first spin the upright top about its own axis (ψ), then tilt it by θ about x, then turn the tilted top about the vertical axis (φ).',
        'The orange line is the top’s own axis, a = M·(0, 1, 0); the spin drops out, because Ry(ψ) leaves the y axis where it is. Its tip runs along the light orange circle.',
        'The tip of the top is the origin of its model space, so every factor keeps it on the floor: it is the pivot.',
        'Precession φ, tilt θ and spin ψ are the classical Euler angles of a top: M is the proper Euler sequence Y-X-Y, and its quaternion is shown too.',
      ],
      canvasLabel: 'A striped cone spinning on its tip while its axis precesses about the vertical axis',
    },
    zh: {
      title: '陀螺',
      lead:
        '本课练习：陀螺绕自身的轴自转，同时这根轴绕固定的竖直轴缓慢转动（进动）。两种运动都是旋转，陀螺的整体姿态是三个旋转的乘积：M = Ry(φ)·Rx(θ)·Ry(ψ)。',
      try: [
        '先暂停，再单步：每一步增加 1/30 秒；自转角增加 自转速度/30 度，进动角增加 进动速度/30 度。',
        '把自转速度设为 0：条纹停止了，但橙色的轴仍绕灰色的轴转动。把进动速度设为 0：轴静止，只有条纹在转。',
        '把倾角设为 0：两根轴重合，自转与进动合成绕 y 轴的一次转动。',
        '输入一个时间，例如 2.5：陀螺正好停在 t = 2.5 秒的姿态，与帧率无关。复制链接即可分享这一刻。',
        '键盘：空格键播放或暂停，句点（.）前进一帧。',
      ],
      see: [
        '从右往左读 M：先让直立的陀螺绕自身轴自转 ψ，再绕 x 轴倾斜 θ，最后让倾斜的陀螺绕竖直轴转过 φ。',
        '橙色的线是陀螺自身的轴 a = M·(0, 1, 0)；自转不影响它，因为 Ry(ψ) 不改变 y 轴。它的端点沿着浅橙色的圆运动。',
        '陀螺的尖端是其模型空间的原点，每个因子都让它留在地面上：它就是支点。',
        '进动角 φ、倾角 θ 与自转角 ψ 正是陀螺的经典欧拉角：M 是经典欧拉顺规 Y-X-Y，页面也给出了它的四元数。',
      ],
      canvasLabel: '一个带条纹的圆锥以尖端着地自转，同时其轴绕竖直轴进动',
    },
  },
  params: {
    spin: { type: 'number', min: -1440, max: 1440, step: 10, default: 720, label: label('spin ωs (°/s)', '自转速度 ωs（°/秒）') },
    precession: { type: 'number', min: -360, max: 360, step: 5, default: 60, label: label('precession ωp (°/s)', '进动速度 ωp（°/秒）') },
    tilt: { type: 'number', min: 0, max: 60, step: 1, default: 20, label: label('tilt θ (°)', '倾角 θ（°）') },
    // motion: the frame starts it paused when the reader asks for reduced motion (motion.js).
    playing: { type: 'boolean', default: true, motion: true, label: label('playing', '播放中') },
    time: { type: 'number', min: 0, max: 86400, slider: false, step: 0.01, decimals: 3, default: 0, label: label('time t (s)', '时间 t（秒）') },
  },
  view: { position: [4.5, 3.6, 6.5], target: [0, 1, 0], fov: 40, axesSize: 2.5 },

  // Setting the time (slider box, URL, demo.set) stops the top at that moment.
  beforeSet(partial) {
    if ('time' in partial && !('playing' in partial)) partial.playing = false;
  },

  init(ctx) {
    const { gl, scene } = ctx;

    const ground = new Mesh(gl, {
      geometry: new Plane(gl, { width: 8, height: 8 }),
      program: new Program(gl, { vertex: GROUND_VERTEX, fragment: GROUND_FRAGMENT, cullFace: null }),
    });
    ground.rotation.x = -Math.PI / 2;
    // Floor, grid and the axes helper's lines would share y = 0; stack them slightly apart.
    ground.position.y = -0.02;
    ground.setParent(scene);
    const grid = new GridHelper(gl, { size: 8, divisions: 16 });
    grid.position.y = -0.005;
    grid.setParent(scene);

    // The top: everything below is drawn in the top's model space, which M maps to the world.
    const top = new Transform();
    top.matrixAutoUpdate = false;
    top.setParent(scene);

    const topProgram = new Program(gl, { vertex: TOP_VERTEX, fragment: TOP_FRAGMENT, uniforms: { uStripes: { value: 12 } } });
    const cone = new Mesh(gl, { geometry: new Cone(gl, { radius: CONE_RADIUS, height: CONE_HEIGHT, radialSegments: 64 }), program: topProgram });
    // The Cone's apex is at +height/2: turn it over and lift it so that the apex is the origin.
    cone.rotation.x = Math.PI;
    cone.position.y = CONE_HEIGHT / 2;
    cone.setParent(top);
    const stem = new Mesh(gl, {
      geometry: new Cylinder(gl, { radiusTop: 0.09, radiusBottom: 0.12, height: 0.5, radialSegments: 24 }),
      program: topProgram,
    });
    stem.position.y = CONE_HEIGHT + 0.25;
    stem.setParent(top);

    // The body axis moves with the top; the precession axis is the world's y axis. Each is
    // drawn twice: solid where visible, and faintly through the top where it is hidden.
    const bodyAxis = axisLines(gl, [0, -0.3, 0], [0, AXIS_LENGTH, 0], '#f08c00', 4, top);
    const fixedAxis = axisLines(gl, [0, -0.3, 0], [0, 3.4, 0], '#495057', 3, scene);

    // The circle the tip of the body axis runs along: a unit circle, scaled and lifted.
    const ring = new Transform();
    ring.setParent(scene);
    const circle = [];
    for (let i = 0; i <= 96; i++) {
      const a = (i / 96) * Math.PI * 2;
      circle.push([Math.cos(a), 0, Math.sin(a)]);
    }
    const path = new Polyline(gl, {
      points: circle,
      uniforms: { uColor: { value: new Color('#f5b461') }, uThickness: { value: 2 } },
    });
    path.mesh.setParent(ring);

    const lines = [...bodyAxis, ...fixedAxis, path];
    Object.assign(ctx, { top, ring, lines });

    // Test hook: run n frames of dt seconds through the page's own tick, then pause.
    ctx.demo.runFrames = (n, dt) => {
      ctx.set({ playing: true });
      for (let i = 0; i < n; i++) {
        tick(dt, ctx.state);
        ctx.set({ time: ctx.state.time, playing: true });
      }
      return ctx.set({ playing: false });
    };

    window.addEventListener('keydown', (e) => {
      const t = /** @type {HTMLElement} */ (e.target);
      if (t && t.closest && t.closest('input, select, textarea, button, [role="slider"]')) return;
      if (e.key === ' ') {
        e.preventDefault();
        ctx.set({ playing: !ctx.state.playing });
      } else if (e.key === '.') {
        ctx.set({ time: ctx.state.time + STEP });
      }
    });
    for (const [id, keys] of [['play', 'Space'], ['step', '.']]) {
      document.querySelector(`[data-action="${id}"]`)?.setAttribute('aria-keyshortcuts', keys);
    }
    return { mesh: top };
  },

  resize(w, h, ctx) {
    for (const line of ctx.lines ?? []) line.resize();
  },

  apply(state, ctx) {
    const { top, ring } = ctx;
    topMatrix(top.matrix, state);
    top.worldMatrixNeedsUpdate = true;
    const M = top.matrix;
    ctx.demo.axis = [M[4], M[5], M[6]]; // the body axis M·(0, 1, 0), as the readout shows it
    const r = AXIS_LENGTH * Math.sin(state.tilt * DEG);
    ring.visible = r > 1e-3;
    ring.scale.set(Math.max(r, 1e-3), 1, Math.max(r, 1e-3));
    ring.position.y = AXIS_LENGTH * Math.cos(state.tilt * DEG);
    ctx.scene.updateMatrixWorld(true);
  },

  tick,

  // The pose in words: a top has an axis, not a nose and wings.
  poseText(state) {
    const tilt = Math.round(state.tilt);
    const phi = Math.round(wrap(precessionAngle(state)));
    const psi = Math.round(wrap(spinAngle(state)));
    return {
      en: `the top's axis leans ${tilt}° from the vertical; precession angle ${phi}°, spin angle ${psi}°`,
      zh: `陀螺的轴偏离竖直方向 ${tilt}°；进动角 ${phi}°，自转角 ${psi}°`,
    };
  },

  actions: [
    {
      id: 'play',
      label: (state, ctx) => playLabel(state.playing, ctx.motion.held),
      run: (ctx) => ctx.set({ playing: !ctx.state.playing }),
    },
    { id: 'step', label: label('step +1/30 s', '单步 +1/30 秒'), run: (ctx) => ctx.set({ time: ctx.state.time + STEP }) },
    { id: 'reset-time', label: label('reset time', '时间归零'), run: (ctx) => ctx.set({ time: 0, playing: ctx.state.playing }) },
  ],

  readouts(state, ctx) {
    const M = ctx.top.matrix;
    const axis = [M[4], M[5], M[6]]; // M·(0, 1, 0): the second column
    const length = Math.hypot(axis[0], axis[1], axis[2]);
    const psi = spinAngle(state);
    const phi = precessionAngle(state);
    return [
      { id: 'time', kind: 'text', label: label('time t', '时间 t'), value: { en: `${state.time.toFixed(3)} s`, zh: `${state.time.toFixed(3)} 秒` } },
      {
        id: 'state',
        kind: 'text',
        className: state.playing ? 'value ok' : 'value',
        label: label('motion', '运动'),
        value: state.playing ? label('playing', '播放中') : ctx.motion.held ? HELD_REASON : label('paused', '已暂停'),
      },
      {
        id: 'spin-angle',
        kind: 'text',
        label: label('spin angle ψ = ωs·t', '自转角 ψ = ωs·t'),
        value: `${f1(psi)}° (≡ ${f1(wrap(psi))}°)`,
      },
      {
        id: 'precession-angle',
        kind: 'text',
        label: label('precession angle φ = ωp·t', '进动角 φ = ωp·t'),
        value: `${f1(phi)}° (≡ ${f1(wrap(phi))}°)`,
      },
      { id: 'axis', kind: 'vector', names: ['x', 'y', 'z'], label: label('body axis a = M·(0,1,0)', '自转轴 a = M·(0,1,0)'), value: axis },
      { id: 'axis-length', kind: 'text', label: label('|a| (a rotation keeps lengths)', '|a|（旋转保持长度）'), value: length.toFixed(12) },
      {
        id: 'quaternion',
        kind: 'vector',
        names: ['x', 'y', 'z', 'w'],
        label: label('quaternion of M (x, y, z, w): Euler sequence Y-X-Y with (φ, θ, ψ)', 'M 的四元数 (x, y, z, w)：欧拉顺规 Y-X-Y，角为 (φ, θ, ψ)'),
        value: topQuaternion(state),
      },
      { id: 'model', kind: 'matrix', size: 4, label: label('model matrix M = Ry(φ)·Rx(θ)·Ry(ψ)', '模型矩阵 M = Ry(φ)·Rx(θ)·Ry(ψ)'), value: M },
      { id: 'precession-matrix', kind: 'matrix', size: 4, label: label('Ry(φ): precession about the world y axis', 'Ry(φ)：绕世界 y 轴进动'), value: P },
      { id: 'tilt-matrix', kind: 'matrix', size: 4, label: label('Rx(θ): tilt', 'Rx(θ)：倾斜'), value: K },
      { id: 'spin-matrix', kind: 'matrix', size: 4, label: label('Ry(ψ): spin about the top’s own axis', 'Ry(ψ)：绕自身轴自转'), value: W },
    ];
  },

  formula(state) {
    return [
      String.raw`M(t) = R_y(\varphi)\,R_x(\theta)\,R_y(\psi),\qquad \psi = \omega_s t,\;\; \varphi = \omega_p t`,
      String.raw`\mathbf a(t) = M(t)\begin{bmatrix}0\\1\\0\end{bmatrix} = R_y(\varphi)\,R_x(\theta)\begin{bmatrix}0\\1\\0\end{bmatrix} = \begin{bmatrix}\sin\theta\sin\varphi\\ \cos\theta\\ \sin\theta\cos\varphi\end{bmatrix}`,
      String.raw`\omega_s = ${state.spin}^\circ/\mathrm{s},\;\; \omega_p = ${state.precession}^\circ/\mathrm{s},\;\; \theta = ${state.tilt}^\circ`,
    ];
  },
});
