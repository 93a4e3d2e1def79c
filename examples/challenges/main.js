// Challenges (docs/lesson.md#challenges): a see-through ghost airplane shows a target
// orientation, and the student turns the real airplane onto it. Level 1 gives one slider,
// level 2 the three y-x-z Euler angles, level 3 an axis and an angle, level 4 a typed
// quaternion (or a 3×3 matrix). The distance is the angle of the rotation between the two,
// Quat.angleTo (docs/rotations.md#angle-between); within TOLERANCE_DEG the target counts as
// solved, and the solved targets are remembered in localStorage. A teacher's link may carry
// its own targets in the hash (targets.js checks them).
import { startDemo } from '../common/demo.js';
import { loadAirplane } from '../common/airplane.js';
import { ghostAirplane } from '../common/ghost.js';
import { describePose } from '../common/pose.js';
import { fmt } from '../common/format.js';
import { notesLinks } from '../common/notes.js';
import { notesLink } from '../common/readouts.js';
import { Quat, Euler } from '../../src/index.js';
import { LEVELS, MAX_TARGETS, defaultSet, parseTargetSet, singleSlider, targetId } from './targets.js';
import { createProgress } from './progress.js';
import { buildTargetPicker, buildMatrixForm, buildClassLink } from './widgets.js';
import './challenges.css';

const DEG = Math.PI / 180;
/** Within this angle (degrees, by Quat.angleTo) the airplane matches the target. */
const TOLERANCE_DEG = 3;
const COLORS = { ghost: '#2557d6', solved: '#1a7f37' };

/** The controls of each level (level 1: the one slider its target needs). */
const LEVEL_KEYS = { 2: ['alpha', 'beta', 'gamma'], 3: ['axisX', 'axisY', 'axisZ', 'angle'], 4: ['qx', 'qy', 'qz', 'qw'] };
const ALL_KEYS = ['alpha', 'beta', 'gamma', ...LEVEL_KEYS[3], ...LEVEL_KEYS[4]];
const LEVEL_NAMES = {
  1: { en: 'one slider', zh: '一个滑块' },
  2: { en: 'three y-x-z angles', zh: '三个 y-x-z 角' },
  3: { en: 'axis and angle', zh: '轴与角' },
  4: { en: 'type a quaternion or a matrix', zh: '输入四元数或矩阵' },
};
/** How each control is named in the feedback. */
const CONTROL_NAMES = {
  alpha: { en: 'α (yaw)', zh: 'α（偏航）' },
  beta: { en: 'β (pitch)', zh: 'β（俯仰）' },
  gamma: { en: 'γ (roll)', zh: 'γ（横滚）' },
  axisX: { en: 'axis x', zh: '轴 x' },
  axisY: { en: 'axis y', zh: '轴 y' },
  axisZ: { en: 'axis z', zh: '轴 z' },
  angle: { en: 'angle θ', zh: '角 θ' },
  qx: { en: 'x', zh: 'x' },
  qy: { en: 'y', zh: 'y' },
  qz: { en: 'z', zh: 'z' },
  qw: { en: 'w', zh: 'w' },
};

const angleParam = (axis, role) => ({
  type: 'number',
  min: -180,
  max: 180,
  step: 1,
  default: 0,
  label: { en: `${role.en} about ${axis} °`, zh: `绕 ${axis} 轴${role.zh} °` },
});
const unitParam = (name, def, step, label) => ({ type: 'number', min: -1, max: 1, step, default: def, label: label ?? { en: name, zh: name } });

const PARAMS = {
  level: {
    type: 'select',
    options: LEVELS,
    default: '1',
    label: (state) => ({ en: `level (${LEVEL_NAMES[state.level].en})`, zh: `级别（${LEVEL_NAMES[state.level].zh}）` }),
  },
  // The target within its level, 1-based; chosen with the buttons under the controls.
  target: { type: 'number', min: 1, max: MAX_TARGETS, step: 1, default: 1, gui: false, label: { en: 'target', zh: '目标' } },
  alpha: angleParam('y', { en: 'yaw α', zh: '偏航 α' }),
  beta: angleParam('x', { en: 'pitch β', zh: '俯仰 β' }),
  gamma: angleParam('z', { en: 'roll γ', zh: '横滚 γ' }),
  axisX: unitParam('axisX', 0, 0.01, { en: 'axis x', zh: '转轴 x' }),
  axisY: unitParam('axisY', 1, 0.01, { en: 'axis y', zh: '转轴 y' }),
  axisZ: unitParam('axisZ', 0, 0.01, { en: 'axis z', zh: '转轴 z' }),
  angle: { ...angleParam('the axis', { en: 'angle θ', zh: '转角 θ' }), label: { en: 'angle θ about the axis °', zh: '绕转轴的转角 θ °' } },
  qx: unitParam('qx', 0, 0.001, { en: 'quaternion x', zh: '四元数 x' }),
  qy: unitParam('qy', 0, 0.001, { en: 'quaternion y', zh: '四元数 y' }),
  qz: unitParam('qz', 0, 0.001, { en: 'quaternion z', zh: '四元数 z' }),
  qw: unitParam('qw', 1, 0.001, { en: 'quaternion w', zh: '四元数 w' }),
  // A teacher's targets, JSON (targets.js); '' is the default set.
  set: { type: 'text', default: '', gui: false, label: { en: 'target set', zh: '目标集' } },
};

// ---- page state that is not a parameter ----
const DEFAULT_SET = defaultSet();
let cachedSet = { text: '', targets: DEFAULT_SET };
/** The set, level and target last drawn: a change of one of them starts the airplane afresh. */
let applied = null;
let pendingNotice = null;
let setNoticeBox = null;
let page = null; // { ctx, progress, ghost, ghostSolved, picker, matrixForm, writeNotes }
const airplane = new Quat();
const scratch = new Quat();
const euler = new Euler();
let solved = false;
let angleOff = Math.PI;
let advice = [];

/** The targets of a set text (cached: the same text is checked once). */
function targetsOf(text) {
  if (text === cachedSet.text) return cachedSet.targets;
  const parsed = text === '' ? { targets: DEFAULT_SET } : parseTargetSet(text);
  const targets = 'error' in parsed ? DEFAULT_SET : parsed.targets;
  cachedSet = { text, targets };
  return targets;
}

const groupOf = (targets, level) => targets.filter((t) => t.level === level);

function currentTarget(state) {
  const group = groupOf(targetsOf(state.set), state.level);
  return group[Math.min(group.length, Math.max(1, Math.round(state.target))) - 1];
}

/** The controls the student has for this target. */
const activeKeys = (level, target) => (level === '1' ? [target.slider ?? 'alpha'] : LEVEL_KEYS[level]);

/**
 * The airplane's rotation from the level's controls (the other parameters are ignored).
 * Writes `out`; returns a problem with the input, if any ({ en, zh }), else null.
 */
function rotationOf(state, level, target, out) {
  if (level === '1' || level === '2') {
    const keep = level === '1' ? target.slider ?? 'alpha' : null;
    const use = (k) => (keep === null || keep === k ? state[k] : 0);
    // Euler(x, y, z, 'YXZ') is R = Ry(y)·Rx(x)·Rz(z): x = β, y = α, z = γ.
    out.fromEuler(euler.set(use('beta') * DEG, use('alpha') * DEG, use('gamma') * DEG));
    return null;
  }
  if (level === '3') {
    if (state.axisX === 0 && state.axisY === 0 && state.axisZ === 0) {
      out.identity();
      return { en: 'the axis (0, 0, 0) has no direction: the airplane stays at the start', zh: '转轴 (0, 0, 0) 没有方向：飞机停在起始姿态' };
    }
    out.fromAxisAngle([state.axisX, state.axisY, state.axisZ], state.angle * DEG);
    return null;
  }
  out.set(state.qx, state.qy, state.qz, state.qw).normalize();
  if (state.qx === 0 && state.qy === 0 && state.qz === 0 && state.qw === 0) {
    return { en: 'q = (0, 0, 0, 0) has no direction: the airplane stays at the start', zh: 'q = (0, 0, 0, 0) 没有方向：飞机停在起始姿态' };
  }
  return null;
}

/**
 * For each control: does one step up or one step down (one arrow key) bring the airplane
 * closer to the target? direction +1 up, −1 down, 0 neither.
 */
function adviseControls(state, target) {
  const base = rotationAngle(state, target);
  return activeKeys(state.level, target).map((key) => {
    const spec = PARAMS[key];
    const at = (v) => rotationAngle({ ...state, [key]: Math.min(spec.max, Math.max(spec.min, v)) }, target);
    const up = at(state[key] + spec.step);
    const down = at(state[key] - spec.step);
    const better = 1e-12;
    const direction = up < base - better && up <= down ? 1 : down < base - better ? -1 : 0;
    return { key, direction, up: up / DEG, down: down / DEG, gain: (base - Math.min(up, down)) / DEG };
  });
}

function rotationAngle(state, target) {
  rotationOf(state, state.level, target, scratch);
  return scratch.angleTo(target.q);
}

function showNotice(ctx, text) {
  if (setNoticeBox?.isConnected) return; // one note about the link is enough
  setNoticeBox = ctx.notice(text);
}

startDemo({
  name: 'challenges',
  text: {
    en: {
      title: 'Challenges',
      lead: `The blue ghost shows a target orientation: turn the airplane onto it. Level 1 gives you one slider, level 2 the three y-x-z Euler angles, level 3 an axis and an angle, level 4 only the numbers of a quaternion (or a matrix) to type. Within ${TOLERANCE_DEG}° counts as matched, and the ghost turns green.`,
      try: [
        'Start at level 1: one slider, one axis. Watch the “closer” hint: it says which way one arrow-key step helps.',
        'Level 2, targets 3 and 4 sit at the gimbal lock (β = ±90°): there α and γ turn the airplane about the same axis, so the hint says both help, and many (α, γ) pairs match.',
        'Level 3: point the axis first (the airplane turns about it), then find the angle. A target with a half turn (180°) is reached from θ = 180° or θ = −180°.',
        'Level 4: work out the quaternion from the y-x-z angles of the ghost with the half-angle formula, or write the rotation matrix row by row, and type it in.',
        'For teachers: turn the airplane to a pose at any level and press “add my pose to a class link”; repeat, then copy the link that appears and give it to your class.',
      ],
      see: [
        'The “off by” angle is the angle of the one rotation that takes your airplane onto the ghost: 2·arccos|q·q_target|. It is the same for q and −q, which are the same rotation.',
        'Your solved targets stay ticked after a reload. A teacher can share a set of targets in the link: #set=[{"q":[x,y,z,w],"level":2}, …] (up to 24, each q of length 1).',
      ],
      canvasLabel: 'The airplane and a see-through ghost of the target orientation over it',
    },
    zh: {
      title: '挑战',
      lead: `蓝色虚影给出一个目标朝向：把飞机转到它上面。第 1 级只有一个滑块，第 2 级是三个 y-x-z 欧拉角，第 3 级是一根轴和一个角，第 4 级只能输入四元数（或矩阵）的数值。相差 ${TOLERANCE_DEG}° 以内就算对准，虚影会变成绿色。`,
      try: [
        '从第 1 级开始：一个滑块，一根轴。留意“更近”提示：它告诉你按一下方向键往哪边调更近。',
        '第 2 级的第 3、4 个目标处于万向节死锁（β = ±90°）：此时 α 和 γ 绕同一根轴转动飞机，所以提示说两个都有用，而且许多 (α, γ) 组合都能对准。',
        '第 3 级：先对准转轴（飞机绕它转动），再找转角。转半圈（180°）的目标用 θ = 180° 或 θ = −180° 都能达到。',
        '第 4 级：根据虚影的 y-x-z 角用半角公式算出四元数，或者逐行写出旋转矩阵，然后输入。',
        '给老师：在任意级别把飞机转到一个姿态，按“把我的姿态加入给学生的链接”；重复几次，然后复制出现的链接发给学生。',
      ],
      see: [
        '“相差”的角度是把你的飞机转到虚影上的那个旋转的转角：2·arccos|q·q_target|。q 与 −q 表示同一个旋转，得到的角度相同。',
        '已完成的目标在重新加载后仍会打勾。老师可以在链接里分享一组目标：#set=[{"q":[x,y,z,w],"level":2}, …]（最多 24 个，每个 q 的长度为 1）。',
      ],
      canvasLabel: '飞机，以及叠在它上面的目标朝向的半透明虚影',
    },
  },
  params: PARAMS,
  view: { position: [3.2, 2.6, 7.6], target: [0, 0, 0], fov: 40, axesSize: 2.4 },

  beforeSet(partial, state) {
    const checked = 'set' in partial && partial.set !== '' ? parseTargetSet(partial.set) : null;
    if (checked && 'error' in checked) {
      const { error } = checked;
      const text = {
        en: `The targets in this link were not used (${error.en}); here is the default set.`,
        zh: `此链接中的目标未被采用（${error.zh}）；现在显示默认目标集。`,
      };
      partial.set = '';
      if (page) showNotice(page.ctx, text);
      else pendingNotice = text;
    }
    const set = partial.set ?? state.set;
    const targets = targetsOf(set);
    let level = partial.level ?? state.level;
    if (groupOf(targets, level).length === 0) level = targets[0].level;
    if ('level' in partial || level !== state.level) partial.level = level;
    const group = groupOf(targets, level);
    const target = Math.min(group.length, Math.max(1, Math.round(partial.target ?? state.target)));
    if ('target' in partial || target !== state.target) partial.target = target;
    // Another target: the airplane starts from the start pose (unless the change says otherwise).
    const moved = applied !== null && (applied.set !== set || applied.level !== level || applied.target !== target);
    if (moved) for (const k of ALL_KEYS) if (!(k in partial)) partial[k] = PARAMS[k].default;
  },

  async init(ctx) {
    const { gl, scene } = ctx;
    const plane = await loadAirplane(gl);
    plane.setParent(scene);
    const ghost = ghostAirplane(gl, plane, { color: COLORS.ghost, alpha: 0.4 });
    const ghostSolved = ghostAirplane(gl, plane, { color: COLORS.solved, alpha: 0.45 });
    ghost.setParent(scene);
    ghostSolved.setParent(scene);
    const writeNotes = notesLinks([
      { anchor: 'challenges', label: { en: 'this page', zh: '本页' } },
      { anchor: 'angle-between', label: { en: 'the angle between two rotations', zh: '两个旋转之间的角' } },
      { anchor: 'gimbal-lock', label: { en: 'gimbal lock', zh: '万向节死锁' } },
      { anchor: 'quaternions', label: { en: 'quaternions', zh: '四元数' } },
    ]);
    const progress = createProgress(() =>
      ctx.notice({
        en: 'Your progress cannot be saved in this browser (storage is off or full); it lasts while this page is open.',
        zh: '此浏览器无法保存你的进度（存储被关闭或已满）；进度只在本页打开期间保留。',
      }),
    );
    const panel = document.querySelector('.panel .actions');
    const picker = buildTargetPicker(panel, ctx, (i) => ctx.set({ target: i }));
    const classLink = buildClassLink(picker.box, ctx, MAX_TARGETS);
    const matrixForm = buildMatrixForm(picker.box, ctx, (q) => ctx.set({ qx: q[0], qy: q[1], qz: q[2], qw: q[3] }));
    page = { ctx, progress, ghost, ghostSolved, picker, matrixForm, classLink, writeNotes };
    if (pendingNotice) showNotice(ctx, pendingNotice);
    pendingNotice = null;

    const demo = ctx.demo;
    Object.defineProperty(demo, 'target', { get: () => Array.from(currentTarget(ctx.state).q), enumerable: true });
    Object.defineProperty(demo, 'solved', { get: () => solved, enumerable: true });
    Object.defineProperty(demo, 'angle', { get: () => angleOff / DEG, enumerable: true });
    Object.defineProperty(demo, 'rotation', { get: () => Array.from(airplane), enumerable: true });
    Object.defineProperty(demo, 'advice', { get: () => advice.map((a) => ({ ...a })), enumerable: true });
    Object.defineProperty(demo, 'activeControls', { get: () => activeKeys(ctx.state.level, currentTarget(ctx.state)), enumerable: true });
    Object.defineProperty(demo, 'targets', {
      get: () => targetsOf(ctx.state.set).map((t) => ({ q: Array.from(t.q), level: t.level, id: targetId(t), solved: progress.has(targetId(t)) })),
      enumerable: true,
    });
    Object.defineProperty(demo, 'targetSet', { get: () => (ctx.state.set === '' ? 'default' : 'link'), enumerable: true });
    Object.defineProperty(demo, 'progress', { get: () => progress.ids(), enumerable: true });
    Object.defineProperty(demo, 'classLink', { get: () => classLink.link(), enumerable: true });
    demo.tolerance = TOLERANCE_DEG;
    demo.ghost = ghost;
    return { mesh: plane };
  },

  apply(state, ctx) {
    const target = currentTarget(state);
    const problem = rotationOf(state, state.level, target, airplane);
    ctx.mesh.quaternion.copy(airplane);
    page.ghost.quaternion.copy(target.q);
    page.ghostSolved.quaternion.copy(target.q);
    angleOff = airplane.angleTo(target.q);
    solved = angleOff <= TOLERANCE_DEG * DEG;
    if (solved) page.progress.add(targetId(target));
    page.ghost.visible = !solved;
    page.ghostSolved.visible = solved;
    advice = adviseControls(state, target);
    applied = { set: state.set, level: state.level, target: state.target };
    page.problem = problem;
    showControls(activeKeys(state.level, target));
    const group = groupOf(targetsOf(state.set), state.level);
    page.picker.update(group.map((t) => page.progress.has(targetId(t))), state.target);
    page.matrixForm.show(state.level === '4');
  },

  actions: [
    {
      // For teachers: the pose on screen becomes a target of a link for the class.
      id: 'add-target',
      label: { en: 'add my pose to a class link (for teachers)', zh: '把我的姿态加入给学生的链接（供老师用）' },
      run: (ctx) => page.classLink.add(airplane, ctx.state.level === '1' && !singleSlider(airplane) ? '2' : ctx.state.level),
    },
    {
      id: 'next',
      label: () => (solved ? { en: 'next target ▶', zh: '下一个目标 ▶' } : { en: 'skip to the next target ▶', zh: '跳到下一个目标 ▶' }),
      run: (ctx) => ctx.set(nextTarget(ctx.state)),
    },
  ],

  poseText(state, ctx) {
    if (!page) return '';
    ctx.mesh.updateMatrixWorld(true);
    page.ghost.updateMatrixWorld(true);
    const mine = describePose(ctx.mesh.worldMatrix);
    const goal = describePose(page.ghost.worldMatrix);
    const off = fmt(angleOff / DEG, 1);
    return {
      en: `Your airplane: ${mine.en}. The target: ${goal.en}. ${solved ? `Matched, ${off}° off.` : `${off}° off.`}`,
      zh: `你的飞机：${mine.zh}。目标：${goal.zh}。${solved ? `已对准，相差 ${off}°。` : `相差 ${off}°。`}`,
    };
  },

  readouts(state, ctx) {
    page.writeNotes(ctx.t);
    page.picker.relabel(ctx.t);
    page.matrixForm.relabel(ctx.t);
    page.classLink.relabel();
    const target = currentTarget(state);
    const targets = targetsOf(state.set);
    const group = groupOf(targets, state.level);
    const solvedAll = targets.filter((t) => page.progress.has(targetId(t))).length;
    const solvedHere = group.filter((t) => page.progress.has(targetId(t))).length;
    const off = fmt(angleOff / DEG, 1);
    const list = [
      {
        id: 'challenge',
        kind: 'text',
        wide: true,
        label: { en: 'challenge', zh: '挑战' },
        value: {
          en: `level ${state.level} (${LEVEL_NAMES[state.level].en}), target ${state.target} of ${group.length}${state.set ? ', from the link' : ''}`,
          zh: `第 ${state.level} 级（${LEVEL_NAMES[state.level].zh}），第 ${state.target} 个目标，共 ${group.length} 个${state.set ? '，来自链接' : ''}`,
        },
      },
      {
        id: 'off',
        kind: 'text',
        wide: true,
        className: solved ? 'value ok' : 'value warn',
        notes: notesLink('angle-between'),
        label: { en: `off by (matched within ${TOLERANCE_DEG}°)`, zh: `相差（${TOLERANCE_DEG}° 以内算对准）` },
        value: solved ? { en: `matched: ${off}° off`, zh: `已对准：相差 ${off}°` } : { en: `${off}° still off`, zh: `还差 ${off}°` },
      },
      { id: 'hint', kind: 'text', wide: true, label: { en: 'closer', zh: '更近' }, value: hintText(advice, solved) },
      { id: 'directions', kind: 'text', wide: true, label: { en: 'one step of each control', zh: '每个控件调一步' }, value: directionsText(advice) },
    ];
    if (page.problem) list.push({ id: 'problem', kind: 'text', wide: true, className: 'value warn', label: { en: 'input', zh: '输入' }, value: page.problem });
    const lock = gimbalLock(target);
    if (lock !== 0 && (state.level === '2' || state.level === '4')) {
      list.push({
        id: 'lock',
        kind: 'text',
        wide: true,
        notes: notesLink('gimbal-lock'),
        label: { en: 'gimbal lock', zh: '万向节死锁' },
        value:
          lock > 0
            ? { en: 'the target has β = 90°: α and γ turn about the same axis, only α − γ matters', zh: '目标的 β = 90°：α 与 γ 绕同一根轴转动，只有 α − γ 起作用' }
            : { en: 'the target has β = −90°: α and γ turn about the same axis, only α + γ matters', zh: '目标的 β = −90°：α 与 γ 绕同一根轴转动，只有 α + γ 起作用' },
      });
    }
    if (state.level === '4') {
      euler.fromQuaternion(target.q, 'YXZ');
      const [a, b, g] = [euler.y, euler.x, euler.z].map((v) => fmt(v / DEG, 1));
      list.push({
        id: 'clue',
        kind: 'text',
        wide: true,
        notes: notesLink('quaternions'),
        label: { en: 'clue: the y-x-z angles of the ghost', zh: '提示：虚影的 y-x-z 角' },
        value: { en: `α = ${a}°, β = ${b}°, γ = ${g}°: type its quaternion or its matrix`, zh: `α = ${a}°，β = ${b}°，γ = ${g}°：输入它的四元数或矩阵` },
      });
    }
    list.push(
      { id: 'q', kind: 'vector', wide: true, names: ['x', 'y', 'z', 'w'], digits: 4, label: { en: 'the quaternion q of your airplane', zh: '你的飞机的四元数 q' }, value: airplane },
      {
        id: 'progress',
        kind: 'text',
        wide: true,
        label: { en: 'progress (kept in this browser)', zh: '进度（保存在此浏览器中）' },
        value: { en: `${solvedAll} of ${targets.length} targets solved; this level ${solvedHere} of ${group.length}`, zh: `已完成 ${solvedAll} / ${targets.length} 个目标；本级 ${solvedHere} / ${group.length}` },
      },
    );
    return list;
  },

  formula(state) {
    const measure = `\\delta = 2\\arccos\\left|\\, q \\cdot q_{\\text{target}} \\right| = ${fmt(angleOff / DEG, 1)}^\\circ \\;${solved ? '\\le' : '>'}\\; ${TOLERANCE_DEG}^\\circ`;
    if (state.level === '3') return [measure, 'q = \\left(\\hat{\\mathbf u}\\,\\sin\\tfrac{\\theta}{2},\\; \\cos\\tfrac{\\theta}{2}\\right),\\qquad \\hat{\\mathbf u} = \\frac{(u_x, u_y, u_z)}{\\lVert (u_x, u_y, u_z) \\rVert}'];
    if (state.level === '4')
      return [
        measure,
        'q = \\frac{(x, y, z, w)}{\\lVert (x, y, z, w) \\rVert},\\qquad q_y(\\alpha)\\,q_x(\\beta)\\,q_z(\\gamma),\\; q_a(\\varphi) = \\left(\\hat{\\mathbf a}\\sin\\tfrac{\\varphi}{2},\\, \\cos\\tfrac{\\varphi}{2}\\right)',
      ];
    return [measure, 'q = q_y(\\alpha)\\; q_x(\\beta)\\; q_z(\\gamma),\\qquad R = R_y(\\alpha)\\,R_x(\\beta)\\,R_z(\\gamma)'];
  },
});

/** +1 or −1 when the target's y-x-z β is ±90° (within half a degree), else 0. */
function gimbalLock(target) {
  euler.fromQuaternion(target.q, 'YXZ');
  return Math.abs(Math.abs(euler.x) - Math.PI / 2) < 0.5 * DEG ? Math.sign(euler.x) : 0;
}

function nextTarget(state) {
  const targets = targetsOf(state.set);
  const group = groupOf(targets, state.level);
  if (state.target < group.length) return { target: state.target + 1 };
  // The first target of the next level that has targets (after level 4, level 1 again).
  const start = LEVELS.indexOf(state.level);
  for (let k = 1; k <= LEVELS.length; k++) {
    const level = LEVELS[(start + k) % LEVELS.length];
    if (groupOf(targets, level).length) return { level, target: 1 };
  }
  return { target: 1 };
}

const UP = { en: 'up ↑', zh: '调大 ↑' };
const DOWN = { en: 'down ↓', zh: '调小 ↓' };

function hintText(list, isSolved) {
  const best = list.filter((a) => a.direction !== 0).sort((a, b) => b.gain - a.gain)[0];
  if (!best) {
    return isSolved
      ? { en: 'matched: no single step brings it closer', zh: '已对准：任何一步都不会更近' }
      : { en: 'no single step helps: try a bigger move on one control', zh: '调一步都不会更近：试着把某个控件调得多一些' };
  }
  const name = CONTROL_NAMES[best.key];
  const dir = best.direction > 0 ? UP : DOWN;
  const to = fmt(best.direction > 0 ? best.up : best.down, 1);
  return { en: `turn ${name.en} ${dir.en} (one step: ${to}° off)`, zh: `把 ${name.zh} ${dir.zh}（调一步后相差 ${to}°）` };
}

function directionsText(list) {
  const part = (a, lang) => {
    const name = CONTROL_NAMES[a.key][lang];
    if (a.direction > 0) return `${name} ${UP[lang]}`;
    if (a.direction < 0) return `${name} ${DOWN[lang]}`;
    return lang === 'en' ? `${name}: either way is farther` : `${name}：两个方向都更远`;
  };
  return { en: list.map((a) => part(a, 'en')).join(' · '), zh: list.map((a) => part(a, 'zh')).join(' · ') };
}

/** Shows the lil-gui controllers of `keys` (and the level, the axes); hides the others. */
function showControls(keys) {
  const shown = ['level', ...keys, 'axes'];
  const order = [...Object.keys(PARAMS).filter((k) => PARAMS[k].gui !== false), 'axes'];
  const rows = document.querySelectorAll('.controls .lil-controller');
  order.forEach((key, i) => {
    const row = /** @type {HTMLElement | undefined} */ (rows[i]);
    if (!row) return;
    row.dataset.param = key;
    const off = !shown.includes(key);
    row.classList.toggle('ch-off', off);
    // lil-gui's own mark for a control that does not take input.
    row.classList.toggle('lil-disabled', off);
    for (const input of row.querySelectorAll('input, select')) /** @type {HTMLInputElement} */ (input).disabled = off;
  });
}
