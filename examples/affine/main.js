// docs/lesson.md#affine-transforms: translation, scaling and rotation of a mesh as one 4×4 homogeneous model
// matrix. The page builds T, R = Ry(α)·Rx(β)·Rz(γ) and S itself, multiplies them in the
// selected order and writes the product into mesh.matrix (matrixAutoUpdate off), so the
// student sees that the order of the factors matters. A faint ghost shows T·R·S.
import { startDemo } from '../common/demo.js';
import './affine.css';
import { loadAirplane } from '../common/airplane.js';
import { Mat4, Mesh, Program, AxesHelper, GridHelper, quatFromEuler } from '../../src/index.js';
import { ORDERS, ORDER_TEXT, blockLatex, productLatex, columnsOrthogonal } from './orders.js';
import { NORMAL_VERTEX } from '../common/shaders.js';

const DEG = Math.PI / 180;

// Scratch matrices: apply() runs on every slider move, so nothing is allocated there.
const T = new Mat4();
const R = new Mat4();
const S = new Mat4();
const M = new Mat4();
const M_TRS = new Mat4();
const FACTORS = { T, R, S };
const Y_AXIS = [0, 1, 0];
const X_AXIS = [1, 0, 0];
const Z_AXIS = [0, 0, 1];
const quaternion = [0, 0, 0, 1];
const angles = [0, 0, 0];

const GHOST_VERTEX = NORMAL_VERTEX;

const GHOST_FRAGMENT = /* glsl */ `
precision highp float;
varying vec3 vNormal;
void main() {
  float shade = 0.75 + 0.25 * abs(normalize(vNormal).z);
  gl_FragColor = vec4(vec3(0.3, 0.42, 0.68) * shade, 0.34);
}
`;

/**
 * Writes the elementary matrices of the state into T, R, S and their product in the
 * given order into `out`.
 * @param {Mat4} out
 * @param {Record<string, any>} state
 * @param {string} order e.g. 'TRS'
 */
function compose(out, state, order) {
  T.identity().translate([state.tx, state.ty, state.tz]);
  // The lesson's Euler order: R = Ry(α) · Rx(β) · Rz(γ) (each rotate() multiplies on the right).
  R.identity().rotate(state.alpha * DEG, Y_AXIS).rotate(state.beta * DEG, X_AXIS).rotate(state.gamma * DEG, Z_AXIS);
  S.identity().scale([state.sx, state.sy, state.sz]);
  out.multiply(FACTORS[order[0]], FACTORS[order[1]]);
  out.multiply(out, FACTORS[order[2]]);
  return out;
}

/**
 * The rotation R as a quaternion (the lesson's intrinsic YXZ sequence).
 * @param {Record<string, any>} state
 */
function rotationQuaternion(state) {
  angles[0] = state.alpha * DEG;
  angles[1] = state.beta * DEG;
  angles[2] = state.gamma * DEG;
  return quatFromEuler(quaternion, angles, 'YXZ');
}

function sameMatrix(a, b) {
  for (let i = 0; i < 16; i++) if (Math.abs(a[i] - b[i]) > 1e-9) return false;
  return true;
}

const axisLabel = (en, zh) => ({ en, zh });

startDemo({
  name: 'affine',
  text: {
    en: {
      title: 'Affine transforms',
      lead:
        'One 4×4 matrix moves the airplane: translation T, rotation R = Ry(α)·Rx(β)·Rz(γ) and scaling S, multiplied together. A point p goes to M·p; the rightmost factor acts first.',
      try: [
        'Move tx: only the last column of M changes; the 3×3 block stays the same.',
        'Set sx = 2, sy = 0.5: the scale sits on the diagonal of S, and the airplane stretches along its own wings.',
        'Set α = 90° and tx = 3, then choose R·T·S: the airplane no longer turns in place, it swings around the world origin (the ghost shows T·R·S).',
        'Keep sx = 2, sy = 0.5, set γ = 45° and choose T·S·R: scaling after rotating stretches along the world axes and shears the airplane.',
        'With α = β = γ = 0 and sx = sy = sz, T·R·S, T·S·R and R·T·S are the same matrix, but S·T·R is not: the scale also scales the offset.',
      ],
      see: [
        'The coloured lines on the airplane are its own axes: the first three columns of M. When they stop being perpendicular, the object is sheared.',
        'The last column of M is where the model’s origin ends up. With T·R·S it is exactly t.',
        'The Euler order is the lesson’s y-x-z; the composition order T·R·S is the one mesh.position / rotation / scale use.',
      ],
      canvasLabel: 'The airplane moved by the model matrix M, with a faint ghost at T·R·S',
    },
    zh: {
      title: '仿射变换',
      lead:
        '一个 4×4 矩阵就能移动飞机：平移 T、旋转 R = Ry(α)·Rx(β)·Rz(γ) 与缩放 S 相乘。点 p 变为 M·p，最右边的因子最先作用。',
      try: [
        '拖动 tx：只有 M 的最后一列变化，左上角的 3×3 块保持不变。',
        '设 sx = 2、sy = 0.5：缩放量位于 S 的对角线上，飞机沿自身机翼方向被拉长。',
        '设 α = 90°、tx = 3，再选择 R·T·S：飞机不再原地转动，而是绕世界原点摆动（半透明的影子是 T·R·S 的结果）。',
        '保持 sx = 2、sy = 0.5，设 γ = 45° 并选择 T·S·R：先旋转后缩放会沿世界坐标轴拉伸，飞机发生切变。',
        '当 α = β = γ = 0 且 sx = sy = sz 时，T·R·S、T·S·R 与 R·T·S 是同一个矩阵，而 S·T·R 不是：缩放连平移量也一起缩放了。',
      ],
      see: [
        '飞机上的彩色线段是它自身的坐标轴，也就是 M 的前三列。当它们不再互相垂直时，物体就被切变了。',
        'M 的最后一列是模型原点最终所在的位置。对 T·R·S 来说它恰好是 t。',
        '欧拉角顺规是本课的 y-x-z；组合顺序 T·R·S 正是 mesh.position / rotation / scale 所用的顺序。',
      ],
      canvasLabel: '由模型矩阵 M 移动的飞机，以及位于 T·R·S 处的半透明影子',
    },
  },
  params: {
    tx: { type: 'number', min: -5, max: 5, step: 0.1, default: 0, label: axisLabel('tx (translate x)', 'tx（沿 x 平移）') },
    ty: { type: 'number', min: -5, max: 5, step: 0.1, default: 0, label: axisLabel('ty (translate y)', 'ty（沿 y 平移）') },
    tz: { type: 'number', min: -5, max: 5, step: 0.1, default: 0, label: axisLabel('tz (translate z)', 'tz（沿 z 平移）') },
    sx: { type: 'number', min: 0.1, max: 3, step: 0.1, default: 1, label: axisLabel('sx (scale x)', 'sx（x 方向缩放）') },
    sy: { type: 'number', min: 0.1, max: 3, step: 0.1, default: 1, label: axisLabel('sy (scale y)', 'sy（y 方向缩放）') },
    sz: { type: 'number', min: 0.1, max: 3, step: 0.1, default: 1, label: axisLabel('sz (scale z)', 'sz（z 方向缩放）') },
    alpha: { type: 'number', min: -180, max: 180, step: 1, default: 0, label: axisLabel('α (yaw, about y) °', 'α（偏航，绕 y 轴）°') },
    beta: { type: 'number', min: -180, max: 180, step: 1, default: 0, label: axisLabel('β (pitch, about x) °', 'β（俯仰，绕 x 轴）°') },
    gamma: { type: 'number', min: -180, max: 180, step: 1, default: 0, label: axisLabel('γ (roll, about z) °', 'γ（横滚，绕 z 轴）°') },
    composition: { type: 'select', options: ORDERS, default: 'TRS', label: axisLabel('composition M =', '组合顺序 M =') },
  },
  view: { position: [6.5, 5.5, 13], target: [0, 0, 0], fov: 40, axesSize: 4 },

  async init(ctx) {
    const { gl, scene } = ctx;
    const grid = new GridHelper(gl, { size: 10, divisions: 10 });
    grid.setParent(scene);

    const mesh = await loadAirplane(gl);
    mesh.matrixAutoUpdate = false; // the page writes mesh.matrix itself
    mesh.setParent(scene);

    // The model's own axes: drawn in model space, so on screen they are the columns of M.
    const own = new AxesHelper(gl, { size: 2.2 });
    own.setParent(mesh);

    const ghost = new Mesh(gl, {
      geometry: mesh.geometry,
      program: new Program(gl, { vertex: GHOST_VERTEX, fragment: GHOST_FRAGMENT, transparent: true, depthWrite: false }),
    });
    ghost.matrixAutoUpdate = false;
    ghost.setParent(scene);

    Object.assign(ctx, { ghost, own });
    return { mesh };
  },

  apply(state, ctx) {
    const { mesh, ghost, own } = ctx;
    compose(M_TRS, state, 'TRS');
    compose(M, state, state.composition);
    mesh.matrix.copy(M);
    mesh.worldMatrixNeedsUpdate = true;
    ghost.matrix.copy(M_TRS);
    ghost.worldMatrixNeedsUpdate = true;
    // No ghost where it would only cover the airplane: other order, same matrix.
    ghost.visible = state.composition !== 'TRS' && !sameMatrix(M, M_TRS);
    own.visible = !!state.axes;
    ctx.scene.updateMatrixWorld(true);
    ctx.demo.factors = { T: Array.from(T), R: Array.from(R), S: Array.from(S), M: Array.from(M) };
    ctx.demo.ghost = ghost;
  },

  readouts(state) {
    const order = state.composition;
    const text = ORDER_TEXT[order];
    const same = order !== 'TRS' && sameMatrix(M, M_TRS);
    const orthogonal = columnsOrthogonal(M);
    const dot = (o) => o.split('').join('·');
    const factorLabel = {
      T: { en: 'T: translation by t = (tx, ty, tz)', zh: 'T：平移 t = (tx, ty, tz)' },
      R: { en: 'R = Ry(α)·Rx(β)·Rz(γ): rotation', zh: 'R = Ry(α)·Rx(β)·Rz(γ)：旋转' },
      S: { en: 'S = diag(sx, sy, sz, 1): scaling', zh: 'S = diag(sx, sy, sz, 1)：缩放' },
    };
    return [
      {
        id: 'model',
        kind: 'matrix',
        size: 4,
        label: { en: `model matrix M = ${dot(order)} (3 decimals)`, zh: `模型矩阵 M = ${dot(order)}（保留 3 位小数）` },
        value: M,
      },
      {
        id: 'order',
        kind: 'text',
        className: 'value readout-words',
        label: { en: `what ${dot(order)} does (read right to left)`, zh: `${dot(order)} 做了什么（从右往左读）` },
        value: same
          ? { en: `${text.en} It still equals T·R·S, because ${text.sameEn}`, zh: `${text.zh}它仍等于 T·R·S，因为${text.sameZh}` }
          : text,
      },
      {
        id: 'shear',
        kind: 'text',
        className: orthogonal ? 'value ok' : 'value warn',
        label: { en: 'columns of the 3×3 block', zh: '3×3 块的各列' },
        value: orthogonal
          ? { en: 'perpendicular: rotated and scaled, no shear', zh: '互相垂直：只有旋转和缩放，没有切变' }
          : { en: 'not perpendicular: the object is sheared', zh: '不互相垂直：物体被切变了' },
      },
      {
        id: 'origin',
        kind: 'vector',
        names: ['x', 'y', 'z'],
        label: { en: 'model origin goes to M·(0,0,0,1)', zh: '模型原点变到 M·(0,0,0,1)' },
        value: [M[12], M[13], M[14]],
      },
      {
        id: 'quaternion',
        kind: 'vector',
        names: ['x', 'y', 'z', 'w'],
        label: { en: 'quaternion of R (x, y, z, w)', zh: 'R 的四元数 (x, y, z, w)' },
        value: rotationQuaternion(state),
      },
      ...order.split('').map((f) => ({ id: `factor-${f}`, kind: 'matrix', size: 4, digits: 3, label: factorLabel[f], value: FACTORS[f] })),
    ];
  },

  formula(state) {
    return [
      `M = ${productLatex(state.composition)} = ${blockLatex(state.composition)}`,
      String.raw`T = \begin{bmatrix} I & \mathbf t \\ \mathbf 0^{\mathsf T} & 1 \end{bmatrix},\quad R = \begin{bmatrix} R_3 & \mathbf 0 \\ \mathbf 0^{\mathsf T} & 1 \end{bmatrix},\quad S = \begin{bmatrix} S_3 & \mathbf 0 \\ \mathbf 0^{\mathsf T} & 1 \end{bmatrix}`,
      String.raw`R_3 = R_y(\alpha)\,R_x(\beta)\,R_z(\gamma),\quad S_3 = \operatorname{diag}(s_x, s_y, s_z)`,
      String.raw`\mathbf t = (t_x, t_y, t_z)^{\mathsf T},\quad \begin{bmatrix}\mathbf p' \\ 1\end{bmatrix} = M \begin{bmatrix}\mathbf p \\ 1\end{bmatrix}`,
    ];
  },
});
