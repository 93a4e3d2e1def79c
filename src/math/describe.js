// The one description of a bad value in error messages, shared by math, core and extras
// (internal: not exported from gyrogl/math). It lives in src/math because math imports
// nothing from core or extras, and they may import from math.

/** Strings longer than this are cut, so that a wrong 10 MB string does not fill a message. */
const MAX_STRING = 24;

/**
 * A short, printable description of a value that an error message rejects: numbers, null
 * and undefined as written in JavaScript (`NaN`, `-Infinity`, `null`), strings quoted
 * (`'XyZ'`, cut after 24 characters), arrays with their length (`an array of length 2`,
 * `a Float32Array of length 9`), other values by kind (`an object`, `a Vec3`, `a boolean`,
 * `a function`).
 * @param {unknown} value
 * @param {boolean} [fromJson=false] the value was read from JSON text, so it is described
 *   in JSON's terms: strings quoted as JSON quotes them (`the string "NaN"`), `an array`,
 *   `an object`, and ±Infinity, which JSON can only spell as a literal too large for
 *   float64, says so
 * @returns {string}
 */
export function describe(value, fromJson = false) {
  if (value === null || value === undefined) return String(value);
  switch (typeof value) {
    case 'number':
      if (fromJson && (value === Infinity || value === -Infinity)) {
        return `${value} (a number too large for float64, like 1e999)`;
      }
      return String(value);
    case 'string': {
      const s = value.length > MAX_STRING ? value.slice(0, MAX_STRING) + '…' : value;
      return fromJson ? `the string ${JSON.stringify(s)}` : `'${s}'`;
    }
    case 'object': {
      if (fromJson) return Array.isArray(value) ? 'an array' : 'an object';
      const name = typeof value.constructor === 'function' ? value.constructor.name : '';
      const kind = name === '' || name === 'Object' || name === 'Array' ? '' : name;
      if (Array.isArray(value) || ArrayBuffer.isView(value)) {
        const length = /** @type {{ length?: unknown }} */ (value).length;
        const what = kind === '' ? 'an array' : withArticle(kind);
        return typeof length === 'number' ? `${what} of length ${length}` : what;
      }
      return kind === '' ? 'an object' : withArticle(kind);
    }
    default:
      return withArticle(typeof value);
  }
}

/**
 * @param {string} noun
 * @returns {string} the noun with 'a' or 'an' before it
 */
function withArticle(noun) {
  return /^[aeiou]/i.test(noun) ? `an ${noun}` : `a ${noun}`;
}
