// The phone's pose in words, for screen readers: where its screen faces and where its top
// points, in compass directions of the Earth frame (x east, y north, z up). DOM-free.
import { mat4FromEuler } from '../../src/math/index.js';
import { W3C_SEQUENCE } from './angles.js';

const DEG = Math.PI / 180;
const m = new Array(16).fill(0);
/** Within 30° of straight up or down a direction is said as up or down. */
const VERTICAL = Math.cos(30 * DEG);
const COMPASS = {
  en: ['north', 'north-east', 'east', 'south-east', 'south', 'south-west', 'west', 'north-west'],
  zh: ['北', '东北', '东', '东南', '南', '西南', '西', '西北'],
};

/**
 * A direction of the Earth frame in words.
 * @param {number} x east
 * @param {number} y north
 * @param {number} z up
 * @returns {{ en: string, zh: string }}
 */
export function directionWords(x, y, z) {
  if (z >= VERTICAL) return { en: 'up', zh: '上方' };
  if (z <= -VERTICAL) return { en: 'down', zh: '下方' };
  // Compass bearing: from north towards east.
  const bearing = Math.atan2(x, y) / DEG;
  const i = ((Math.round(bearing / 45) % 8) + 8) % 8;
  const tilt = Math.round(Math.asin(Math.max(-1, Math.min(1, z))) / DEG);
  if (Math.abs(tilt) < 10) return { en: COMPASS.en[i], zh: COMPASS.zh[i] };
  return {
    en: `${COMPASS.en[i]}, ${Math.abs(tilt)}° ${tilt > 0 ? 'up' : 'down'}`,
    zh: `${COMPASS.zh[i]}，向${tilt > 0 ? '上' : '下'} ${Math.abs(tilt)}°`,
  };
}

/**
 * The phone's pose in words, from the event's angles (degrees).
 * @param {number} alpha
 * @param {number} beta
 * @param {number} gamma
 * @returns {{ en: string, zh: string }}
 */
export function describePhone(alpha, beta, gamma) {
  mat4FromEuler(m, [alpha * DEG, beta * DEG, gamma * DEG], W3C_SEQUENCE);
  // Columns of R: the phone's y (its top) and z (out of the screen) in Earth coordinates.
  const top = directionWords(m[4], m[5], m[6]);
  const face = directionWords(m[8], m[9], m[10]);
  return {
    en: `screen facing ${face.en}, top of the phone pointing ${top.en}`,
    zh: `屏幕朝${face.zh}，手机顶端指向${top.zh}`,
  };
}
