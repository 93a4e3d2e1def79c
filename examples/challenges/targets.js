// The challenges' targets: the default set, and a teacher's set read from the URL hash
// ("#set=[{"q":[x,y,z,w],"level":2}, ...]"), checked entry by entry so that no link, however
// it was made, can do more than fall back to the default set with a note. DOM-free.
import { Quat, Euler } from '../../src/math/index.js';

const DEG = Math.PI / 180;
/** The levels: which controls the student has. */
export const LEVELS = ['1', '2', '3', '4'];
/** A teacher's set: at most this many targets, and this many characters of JSON. */
export const MAX_TARGETS = 24;
export const MAX_SET_LENGTH = 4000;
/** |q| must be 1 within this (a typed-in quaternion with four decimals is). */
const UNIT_TOLERANCE = 1e-3;
/** A level-1 target turns about one axis: the other two y-x-z angles within this (radians). */
const ONE_AXIS = 1e-3;
const ENTRY_KEYS = ['q', 'level'];

const fromYXZ = (alpha, beta, gamma) => new Quat().fromEuler(new Euler(beta * DEG, alpha * DEG, gamma * DEG, 'YXZ'));
const fromAxisAngle = (axis, deg) => new Quat().fromAxisAngle(axis, deg * DEG);

/**
 * The default set: level 1 one slider, level 2 the three y-x-z sliders (two of them at the
 * gimbal lock, β = ±90°), level 3 axis-angle, level 4 a typed quaternion or matrix.
 * @returns {Array<{ q: Quat, level: string }>}
 */
function defaultTargets() {
  return [
    { level: '1', q: fromYXZ(90, 0, 0) },
    { level: '1', q: fromYXZ(0, -45, 0) },
    { level: '1', q: fromYXZ(0, 0, 120) },
    { level: '2', q: fromYXZ(45, 30, 0) },
    { level: '2', q: fromYXZ(-60, 20, 45) },
    { level: '2', q: fromYXZ(30, 90, 0) },
    { level: '2', q: fromYXZ(0, -90, 60) },
    { level: '2', q: fromYXZ(150, -35, -100) },
    { level: '3', q: fromAxisAngle([1, 1, 0], 90) },
    { level: '3', q: fromAxisAngle([1, 1, 1], 120) },
    { level: '3', q: fromAxisAngle([1, 0, 1], 180) },
    { level: '4', q: fromYXZ(90, 0, 0) },
    { level: '4', q: fromYXZ(0, 90, 45) },
    { level: '4', q: fromYXZ(-30, 45, 60) },
  ];
}

/**
 * A target's identity in the stored progress: its level and its rotation to 4 decimals, with
 * the sign of q chosen so that q and −q (the same rotation) give one id.
 * @param {{ q: ArrayLike<number>, level: string }} target
 */
export function targetId({ q, level }) {
  const first = [3, 0, 1, 2].map((i) => q[i]).find((v) => Math.abs(v) > 1e-6) ?? 1;
  const s = first < 0 ? -1 : 1;
  const parts = Array.from(q, (v) => {
    const r = (s * v).toFixed(4);
    return r === '-0.0000' ? '0.0000' : r;
  });
  return `L${level}:${parts.join(',')}`;
}

/** For a level-1 target: the one slider that reaches it ('alpha', 'beta' or 'gamma'), or null. */
export function singleSlider(q) {
  const e = new Euler().fromQuaternion(q, 'YXZ');
  const angles = { alpha: e.y, beta: e.x, gamma: e.z };
  const moving = Object.keys(angles).filter((k) => Math.abs(angles[k]) > ONE_AXIS);
  return moving.length === 1 ? moving[0] : moving.length === 0 ? 'alpha' : null;
}

const describe = (v) => (typeof v === 'string' ? `a string` : Array.isArray(v) ? `an array` : v === null ? 'null' : typeof v === 'number' ? String(v) : `a ${typeof v}`);

/**
 * Reads a teacher's set. Any problem rejects the whole set (a half-used set would confuse a
 * class); the reason is said in both languages and never echoes the link's text.
 * @param {string} text the `set` parameter of the hash (JSON)
 * @returns {{ targets: Array<{ q: Quat, level: string, slider: string | null }> } | { error: { en: string, zh: string } }}
 */
export function parseTargetSet(text) {
  const bad = (en, zh) => ({ error: { en, zh } });
  if (typeof text !== 'string') return bad('it is not text', '它不是文本');
  if (text.length > MAX_SET_LENGTH) return bad(`it is longer than ${MAX_SET_LENGTH} characters`, `它超过了 ${MAX_SET_LENGTH} 个字符`);
  let list;
  try {
    list = JSON.parse(text);
  } catch {
    return bad('it is not valid JSON', '它不是有效的 JSON');
  }
  if (!Array.isArray(list)) return bad(`expected a list of targets, got ${describe(list)}`, `应为目标列表，实际为 ${describe(list)}`);
  if (list.length === 0 || list.length > MAX_TARGETS) return bad(`expected 1 to ${MAX_TARGETS} targets, got ${list.length}`, `应有 1 到 ${MAX_TARGETS} 个目标，实际为 ${list.length} 个`);
  const targets = [];
  for (const [i, entry] of list.entries()) {
    const where = { en: `target ${i + 1}`, zh: `第 ${i + 1} 个目标` };
    const checked = checkEntry(entry);
    if ('error' in checked) return bad(`${where.en}: ${checked.error.en}`, `${where.zh}：${checked.error.zh}`);
    targets.push(checked);
  }
  return { targets };
}

function checkEntry(entry) {
  const bad = (en, zh) => ({ error: { en, zh } });
  if (typeof entry !== 'object' || entry === null || Array.isArray(entry)) return bad(`expected an object { "q": [x, y, z, w] }, got ${describe(entry)}`, `应为对象 { "q": [x, y, z, w] }，实际为 ${describe(entry)}`);
  // Own keys only, from a short list: "__proto__", "constructor" and the like are refused.
  const extra = Object.keys(entry).filter((k) => !ENTRY_KEYS.includes(k));
  if (extra.length) return bad(`unknown field (only "q" and "level" are read)`, `未知字段（只读取 "q" 和 "level"）`);
  const q = entry.q;
  if (!Array.isArray(q) || q.length !== 4) return bad('"q" must be a list of 4 numbers [x, y, z, w]', '"q" 必须是 4 个数的列表 [x, y, z, w]');
  for (const [k, v] of q.entries()) {
    if (typeof v !== 'number' || !Number.isFinite(v)) return bad(`q[${k}] is ${describe(v)}, not a finite number`, `q[${k}] 为 ${describe(v)}，不是有限数`);
  }
  const length = Math.hypot(q[0], q[1], q[2], q[3]);
  if (Math.abs(length - 1) > UNIT_TOLERANCE) return bad(`|q| = ${length.toFixed(4)}, but a rotation quaternion has length 1`, `|q| = ${length.toFixed(4)}，而旋转四元数的长度应为 1`);
  const level = entry.level === undefined ? '2' : String(entry.level);
  if (!(typeof entry.level === 'number' || entry.level === undefined || typeof entry.level === 'string') || !LEVELS.includes(level)) {
    return bad('"level" must be 1, 2, 3 or 4', '"level" 必须是 1、2、3 或 4');
  }
  const unit = new Quat(q[0], q[1], q[2], q[3]).normalize();
  const slider = singleSlider(unit);
  if (level === '1' && !slider) return bad('level 1 needs a turn about one axis (y, x or z)', '第 1 级只能是绕一根轴（y、x 或 z）的转动');
  return { q: unit, level, slider };
}

/** The default set, with each level-1 target's slider. */
export function defaultSet() {
  return defaultTargets().map((t) => ({ ...t, slider: singleSlider(t.q) }));
}
