// The pose of the demo's mesh in words, for screen readers: where the nose points (heading
// left/right and elevation up/down) and how the wings are banked. DOM-free, so it is
// testable in Node; the demo frame writes it into an aria-live region (createPoseAnnouncer).
//
// Directions in the airplane model: nose +z, up +y, wings along x, so that its left wing is
// +x (left = up × nose). The start pose (identity) reads "nose straight ahead and level,
// wings level"; a yaw α about y turns the nose to the airplane's left (Ry(α)·ẑ = (sin α, 0,
// cos α), docs/lesson.md#elementary-rotations).
import { Vec3 } from '../../src/math/index.js';

const DEG = 180 / Math.PI;
/** Angles are said in whole degrees; below half a degree a direction is "level"/"ahead". */
const round = (rad) => Math.round(rad * DEG);
/** Above this |nose·ŷ| the nose points (almost) straight up or down and has no heading. */
const VERTICAL = Math.cos(0.5 / DEG);

const nose = /* @__PURE__ */ new Vec3();
const wing = /* @__PURE__ */ new Vec3();
const level = /* @__PURE__ */ new Vec3();
const lift = /* @__PURE__ */ new Vec3();
const UP = /* @__PURE__ */ new Vec3(0, 1, 0);

/**
 * The pose's angles from a world matrix (column-major 4x4; scale and translation are ignored).
 * @param {ArrayLike<number>} m
 * @returns {{ heading: number, elevation: number, bank: number, vertical: boolean }} radians:
 *   heading > 0 is to the airplane's left, elevation > 0 up, bank > 0 left wing up; on a
 *   vertical nose `heading` is NaN and `bank` is the wings' turn about the vertical instead
 */
export function poseAngles(m) {
  nose.set(m[8], m[9], m[10]).normalize();
  wing.set(m[0], m[1], m[2]).normalize();
  const elevation = Math.asin(Math.max(-1, Math.min(1, nose.y)));
  if (Math.abs(nose.y) >= VERTICAL) {
    // No heading: say which way the left wing points, measured like a heading.
    return { heading: NaN, elevation, bank: Math.atan2(wing.x, wing.z) - Math.PI / 2, vertical: true };
  }
  const heading = Math.atan2(nose.x, nose.z);
  // The wing's angle out of the level line (up × nose) about the nose.
  level.cross(UP, nose).normalize();
  lift.cross(nose, level);
  const bank = Math.atan2(wing.dot(lift), wing.dot(level));
  return { heading, elevation, bank, vertical: false };
}

/**
 * The pose in words, in English and Chinese, e.g. "nose 30° left and 20° up, wings level".
 * @param {ArrayLike<number>} m a world matrix (column-major 4x4)
 * @returns {{ en: string, zh: string }}
 */
export function describePose(m) {
  const { heading, elevation, bank, vertical } = poseAngles(m);
  if (vertical) {
    const up = elevation > 0;
    const turn = round(wrapPi(bank));
    const en = `nose straight ${up ? 'up' : 'down'} (no heading), left wing turned ${turnWords(turn, 'en')}`;
    const zh = `机头竖直${up ? '向上' : '向下'}（航向无定义），左翼${turnWords(turn, 'zh')}`;
    return { en, zh };
  }
  const h = round(heading);
  const e = round(elevation);
  const b = round(bank);
  return {
    en: `nose ${headingWords(h, 'en')} and ${elevationWords(e, 'en')}, ${bankWords(b, 'en')}`,
    zh: `机头${headingWords(h, 'zh')}、${elevationWords(e, 'zh')}，${bankWords(b, 'zh')}`,
  };
}

const wrapPi = (a) => a - 2 * Math.PI * Math.round(a / (2 * Math.PI));

function headingWords(h, lang) {
  if (h === 0) return lang === 'en' ? 'straight ahead' : '朝正前方';
  if (Math.abs(h) === 180) return lang === 'en' ? 'turned right round (180°)' : '掉转 180°';
  if (lang === 'en') return `${Math.abs(h)}° ${h > 0 ? 'left' : 'right'}`;
  return `向${h > 0 ? '左' : '右'} ${Math.abs(h)}°`;
}

function elevationWords(e, lang) {
  if (e === 0) return lang === 'en' ? 'level' : '水平';
  if (lang === 'en') return `${Math.abs(e)}° ${e > 0 ? 'up' : 'down'}`;
  return `向${e > 0 ? '上' : '下'} ${Math.abs(e)}°`;
}

function bankWords(b, lang) {
  if (b === 0) return lang === 'en' ? 'wings level' : '机翼水平';
  if (Math.abs(b) === 180) return lang === 'en' ? 'upside down' : '机身倒置';
  if (lang === 'en') return `left wing ${Math.abs(b)}° ${b > 0 ? 'up' : 'down'}`;
  return `左翼${b > 0 ? '抬起' : '下沉'} ${Math.abs(b)}°`;
}

function turnWords(t, lang) {
  if (t === 0) return lang === 'en' ? 'as at the start' : '与起始时相同';
  if (lang === 'en') return `${Math.abs(t)}° ${t > 0 ? 'left' : 'right'}`;
  return `向${t > 0 ? '左' : '右'}转 ${Math.abs(t)}°`;
}

/**
 * Writes the pose text into an aria-live="polite" node once changes have settled: `changed()`
 * (re)starts a quiet period of `delay` ms, after which `read()` is called and its text, if
 * new, written. A running animation therefore says nothing until it stops.
 * @param {{ textContent: string | null }} node
 * @param {() => string} read the current text (in the current language)
 * @param {number} [delay=500] ms
 */
export function createPoseAnnouncer(node, read, delay = 500) {
  let timer = 0;
  const write = () => {
    timer = 0;
    const text = read();
    if (node.textContent !== text) node.textContent = text;
  };
  return {
    changed() {
      clearTimeout(timer);
      timer = setTimeout(write, delay);
    },
  };
}
