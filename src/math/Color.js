/**
 * Named colours understood by {@link Color}. OGL's nine names keep OGL's values, two of
 * which differ from CSS: 'green' is #00ff00 (CSS 'green' is #008000; #00ff00 is CSS 'lime')
 * and 'orange' is #ff8000 (CSS: #ffa500). The others follow CSS.
 * @type {Readonly<Record<string, number>>}
 */
const NAMES = Object.freeze({
  // OGL 1.0.11's list, OGL's values
  black: 0x000000,
  white: 0xffffff,
  red: 0xff0000,
  green: 0x00ff00,
  blue: 0x0000ff,
  fuchsia: 0xff00ff,
  cyan: 0x00ffff,
  yellow: 0xffff00,
  orange: 0xff8000,
  // CSS values
  aqua: 0x00ffff,
  magenta: 0xff00ff,
  lime: 0x00ff00,
  gray: 0x808080,
  grey: 0x808080,
  silver: 0xc0c0c0,
  maroon: 0x800000,
  olive: 0x808000,
  navy: 0x000080,
  purple: 0x800080,
  teal: 0x008080,
  pink: 0xffc0cb,
  brown: 0xa52a2a,
  gold: 0xffd700,
  indigo: 0x4b0082,
  violet: 0xee82ee,
  skyblue: 0x87ceeb,
  steelblue: 0x4682b4,
  tomato: 0xff6347,
  crimson: 0xdc143c,
  coral: 0xff7f50,
  salmon: 0xfa8072,
  darkgray: 0xa9a9a9,
  darkgrey: 0xa9a9a9,
  lightgray: 0xd3d3d3,
  lightgrey: 0xd3d3d3,
});

const FORMS =
  "expected '#rgb', '#rrggbb', a number 0x000000..0xffffff, three numbers r, g, b in 0..1, " +
  'an array [r, g, b], or a name: ' +
  Object.keys(NAMES).join(', ');

/**
 * Write the RGB of `color` into `out[0..2]`.
 * @param {any} out
 * @param {any} color
 * @param {string} where
 */
function parseInto(out, color, where) {
  if (color === undefined) color = 0x000000; // no colour given: black
  if (typeof color === 'number') return hexInto(out, color, where, String(color));
  if (typeof color === 'string') {
    const s = color.trim().toLowerCase();
    const hex = /^#([0-9a-f]{3}|[0-9a-f]{6})$/.exec(s);
    if (hex) {
      let h = hex[1];
      if (h.length === 3) h = h[0] + h[0] + h[1] + h[1] + h[2] + h[2];
      return hexInto(out, parseInt(h, 16), where, color);
    }
    if (Object.prototype.hasOwnProperty.call(NAMES, s)) return hexInto(out, NAMES[s], where, color);
    // Numeric strings are numbers, as in OGL ('0xff0000', '16711680'; '123456' is 123456).
    if (/^(0x[0-9a-f]{1,6}|\d+)$/.test(s)) return hexInto(out, Number(s), where, color);
    throw new Error(`${where}: cannot parse colour '${color}'; ${FORMS}`);
  }
  if (color && typeof color === 'object' && color.length >= 3) {
    out[0] = color[0];
    out[1] = color[1];
    out[2] = color[2];
    return;
  }
  throw new Error(`${where}: cannot parse colour ${String(color)} (${typeof color}); ${FORMS}`);
}

/**
 * @param {any} out
 * @param {number} n
 * @param {string} where
 * @param {string} given
 */
function hexInto(out, n, where, given) {
  if (!Number.isInteger(n) || n < 0 || n > 0xffffff) {
    throw new RangeError(`${where}: colour number ${given} is not an integer in 0x000000..0xffffff`);
  }
  out[0] = ((n >> 16) & 255) / 255;
  out[1] = ((n >> 8) & 255) / 255;
  out[2] = (n & 255) / 255;
}

/**
 * @param {number} v 0..1
 * @returns {number} 0..255
 */
function byte(v) {
  return Math.round(Math.min(1, Math.max(0, v)) * 255);
}

/**
 * An RGB colour, three float64 numbers in 0..1: `c[0..2]`, also `c.r`, `c.g`, `c.b`.
 * API-compatible with OGL 1.0.11's `Color`. Accepted forms (constructor and `set`):
 *
 *     new Color()                 // black
 *     new Color(0.2, 0.4, 1)      // r, g, b in 0..1
 *     new Color([0.2, 0.4, 1])    // an array or another Color
 *     new Color('#f00')           // '#rgb' or '#rrggbb' (case-insensitive)
 *     new Color(0xff0000)         // a 24-bit number
 *     new Color('red')            // a name (OGL's nine plus common CSS names)
 *
 * An unparseable value throws an Error naming it and listing the accepted forms. `slice` and `map` return plain Arrays.
 *
 * @extends {Array<number>}
 */
export class Color extends Array {
  /**
   * @param {string | number | ArrayLike<number>} [color] see the class description
   * @param {number} [g] green in 0..1, when `color` is the red component
   * @param {number} [b] blue in 0..1
   * @throws {Error} if the colour cannot be parsed ({RangeError} for a number out of range)
   */
  constructor(color, g, b) {
    super(0, 0, 0);
    if (arguments.length >= 3) {
      this[0] = /** @type {number} */ (color);
      this[1] = g;
      this[2] = b;
    } else {
      parseInto(this, color, 'new Color');
    }
  }

  /** Array methods that build new arrays build plain Arrays. */
  static get [Symbol.species]() {
    return Array;
  }

  /** The named colours and their 24-bit values. @type {Readonly<Record<string, number>>} */
  static get NAMES() {
    return NAMES;
  }

  /** Red, 0..1. @type {number} */
  get r() {
    return this[0];
  }
  /** @param {number} v */
  set r(v) {
    this[0] = v;
  }

  /** Green, 0..1. @type {number} */
  get g() {
    return this[1];
  }
  /** @param {number} v */
  set g(v) {
    this[1] = v;
  }

  /** Blue, 0..1. @type {number} */
  get b() {
    return this[2];
  }
  /** @param {number} v */
  set b(v) {
    this[2] = v;
  }

  /**
   * Set from any accepted form (see the class description).
   * @param {string | number | ArrayLike<number>} [color]
   * @param {number} [g]
   * @param {number} [b]
   * @returns {this}
   * @throws {Error} if the colour cannot be parsed
   */
  set(color, g, b) {
    if (arguments.length >= 3) {
      this[0] = /** @type {number} */ (color);
      this[1] = g;
      this[2] = b;
    } else {
      parseInto(this, color, 'Color.set');
    }
    return this;
  }

  /**
   * Copy r, g, b from `v`.
   * @param {ArrayLike<number>} v
   * @returns {this}
   */
  copy(v) {
    this[0] = v[0];
    this[1] = v[1];
    this[2] = v[2];
    return this;
  }

  /** @returns {number} the colour as a 24-bit integer (components clamped to 0..1, rounded) */
  getHex() {
    return (byte(this[0]) << 16) | (byte(this[1]) << 8) | byte(this[2]);
  }

  /** @returns {Color} a new copy (allocates) */
  clone() {
    return new Color(this[0], this[1], this[2]);
  }
}
