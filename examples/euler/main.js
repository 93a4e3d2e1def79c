// The lesson's first demo (docs/lesson.md#euler-angles, #euler-demo): the textured airplane turned by three Euler
// angles, for any of the 24 conventions, with the composed matrix in numbers and symbols.
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { symbolicEulerMatrix, matrixToLatex, polyToText } from '../common/symbolic.js';
import { upper3x3 } from '../common/format.js';
import { EULER_SEQUENCES, quatFromEuler, isGimbalLocked, Quat } from '../../src/index.js';

const DEG = Math.PI / 180;
const AXIS_NAME = { x: 'x', y: 'y', z: 'z' };
const GREEK = ['\\alpha', '\\beta', '\\gamma'];
const WORD = { en: ['alpha', 'beta', 'gamma'], zh: ['α', 'β', 'γ'] };

// Intrinsic YXZ first (the lesson's), then the other intrinsic ones, then the extrinsic ones.
const ORDERS = ['YXZ', ...EULER_SEQUENCES.filter((s) => s !== 'YXZ')];

const ROLE = {
  YXZ: { en: ['yaw', 'pitch', 'roll'], zh: ['偏航', '俯仰', '横滚'] },
};

function angleLabel(i) {
  return (state) => {
    const seq = state.order;
    const axis = AXIS_NAME[seq[i].toLowerCase()];
    const role = ROLE[seq];
    const enRole = role ? `${role.en[i]}, ` : '';
    const zhRole = role ? `${role.zh[i]}，` : '';
    return {
      en: `${WORD.en[i]} (${enRole}about ${axis}) °`,
      zh: `${WORD.zh[i]}（${zhRole}绕 ${axis} 轴）°`,
    };
  };
}

function describeOrder(seq) {
  const axes = [...seq.toLowerCase()];
  const intrinsic = seq === seq.toUpperCase();
  const factors = axes.map((a, i) => `R_${a}(${GREEK[i]})`);
  const product = intrinsic ? factors.join('\\,') : factors.slice().reverse().join('\\,');
  return { axes, intrinsic, product, proper: axes[0] === axes[2] };
}

const q = new Quat();
let symbolic = null;
let symbolicSeq = '';

function symbolicFor(seq) {
  if (seq !== symbolicSeq) {
    symbolic = symbolicEulerMatrix(seq);
    symbolicSeq = seq;
  }
  return symbolic;
}

startDemo({
  name: 'euler',
  text: {
    en: {
      title: 'Euler angles',
      lead:
        'Any orientation is three turns about coordinate axes, one after another. The lesson turns the airplane by yaw α about y, then pitch β about x, then roll γ about z: R = Ry(α)·Rx(β)·Rz(γ).',
      try: [
        'Move one slider at a time and watch which way the nose goes: α turns it left/right, β up/down, γ rolls the wings.',
        'Set β to 90°: now α and γ turn the airplane about the same axis (gimbal lock). Compare with β = 45°.',
        'Change the convention: the same three numbers give a different orientation, and the matrix below changes.',
        'Uppercase orders turn about the moving (body) axes, lowercase about the fixed (world) axes; YXZ equals zxy with the angles reversed.',
      ],
      see: [
        'The matrix in numbers is R for the current angles; the matrix in symbols is the same product written with c₁ = cos α, s₁ = sin α, and so on.',
        'Proper sequences (first axis = last, e.g. ZXZ) lock at β = 0° or 180°; Tait-Bryan ones (three different axes) at β = ±90°.',
      ],
      canvasLabel: 'The airplane, rotated by the three Euler angles',
    },
    zh: {
      title: '欧拉角',
      lead: '任何朝向都可以看成依次绕坐标轴的三次旋转。本课先绕 y 轴偏航 α，再绕 x 轴俯仰 β，最后绕 z 轴横滚 γ：R = Ry(α)·Rx(β)·Rz(γ)。',
      try: [
        '每次只拖动一个滑块，看机头怎么动：α 左右转，β 上下抬，γ 让机翼横滚。',
        '把 β 设为 90°：此时 α 和 γ 绕同一根轴转动飞机（万向节死锁）。再与 β = 45° 对比。',
        '换一种顺规：同样的三个数得到不同的朝向，下面的矩阵也随之改变。',
        '大写顺规绕随物体转动的轴（内旋），小写绕固定的世界轴（外旋）；YXZ 等于角度倒序的 zxy。',
      ],
      see: [
        '数值矩阵是当前角度下的 R；符号矩阵是同一个乘积，其中 c₁ = cos α，s₁ = sin α，依此类推。',
        '经典欧拉角（首尾同轴，如 ZXZ）在 β = 0° 或 180° 处死锁；泰特-布莱恩角（三轴各不相同）在 β = ±90° 处死锁。',
      ],
      canvasLabel: '按三个欧拉角旋转的飞机',
    },
  },
  params: {
    alpha: { type: 'number', min: -180, max: 180, step: 1, default: 0, label: angleLabel(0) },
    beta: { type: 'number', min: -180, max: 180, step: 1, default: 0, label: angleLabel(1) },
    gamma: { type: 'number', min: -180, max: 180, step: 1, default: 0, label: angleLabel(2) },
    order: { type: 'select', options: ORDERS, default: 'YXZ', label: { en: 'convention', zh: '顺规' } },
  },
  // The lesson's camera looks straight down -z from (0, 0, 10); a little above and to the
  // side shows all three turns at once. Drag to orbit back to the lesson's view.
  view: { position: [2.5, 1.9, 6.6], fov: 35 },

  async init(ctx) {
    const mesh = await loadAirplane(ctx.gl);
    mesh.setParent(ctx.scene);
    return { mesh };
  },

  apply(state, ctx) {
    const { mesh } = ctx;
    if (state.order === 'YXZ') {
      // The lesson's own code path: angles by axis on mesh.rotation (order YXZ).
      mesh.rotation.x = state.beta * DEG;
      mesh.rotation.y = state.alpha * DEG;
      mesh.rotation.z = state.gamma * DEG;
    } else {
      quatFromEuler(q, [state.alpha * DEG, state.beta * DEG, state.gamma * DEG], state.order);
      mesh.quaternion.set(q[0], q[1], q[2], q[3]);
    }
    mesh.updateMatrixWorld(true);
    const M = symbolicFor(state.order);
    ctx.demo.symbolic = M.map((row) => row.map(polyToText));
  },

  readouts(state, ctx) {
    const { mesh } = ctx;
    const locked = isGimbalLocked([state.alpha * DEG, state.beta * DEG, state.gamma * DEG], state.order, 1 * DEG);
    const { intrinsic, proper } = describeOrder(state.order);
    return [
      { id: 'matrix', kind: 'matrix', size: 3, label: { en: 'rotation matrix R (3 decimals)', zh: '旋转矩阵 R（保留 3 位小数）' }, value: upper3x3(mesh.worldMatrix) },
      { id: 'quaternion', kind: 'vector', names: ['x', 'y', 'z', 'w'], wide: true, label: { en: 'quaternion (x, y, z, w)', zh: '四元数 (x, y, z, w)' }, value: mesh.quaternion },
      {
        id: 'kind',
        kind: 'text',
        label: { en: 'convention', zh: '顺规类型' },
        value: {
          en: `${state.order}: ${intrinsic ? 'intrinsic (moving axes)' : 'extrinsic (fixed axes)'}, ${proper ? 'proper Euler' : 'Tait-Bryan'}`,
          zh: `${state.order}：${intrinsic ? '内旋（动轴）' : '外旋（定轴）'}，${proper ? '经典欧拉角' : '泰特-布莱恩角'}`,
        },
      },
      {
        id: 'lock',
        kind: 'text',
        className: locked ? 'value warn' : 'value ok',
        label: { en: 'gimbal lock', zh: '万向节死锁' },
        value: locked
          ? { en: `locked: β is at its singular value (${proper ? '0° or 180°' : '±90°'}); α and γ now do the same thing`, zh: `已锁定：β 处于奇异值（${proper ? '0° 或 180°' : '±90°'}），α 与 γ 效果相同` }
          : { en: 'free: three independent turns', zh: '未锁定：三个转动彼此独立' },
      },
    ];
  },

  formula(state) {
    const { product } = describeOrder(state.order);
    return [
      `R = ${product}`,
      `R = ${matrixToLatex(symbolicFor(state.order))}`,
      `c_i = \\cos\\theta_i,\\; s_i = \\sin\\theta_i,\\quad (\\theta_1, \\theta_2, \\theta_3) = (\\alpha, \\beta, \\gamma)`,
    ];
  },
});
