// Option checks and the attribute wrapper shared by the primitives (internal: not exported
// from the package).
import { describe } from '../math/describe.js';

/**
 * @param {string} owner class name for the message, e.g. 'Box'
 * @param {string} name option name
 * @param {unknown} value
 * @throws {TypeError | RangeError} unless value is a finite number (TypeError when it is no number)
 */
export function checkFinite(owner, name, value) {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    const message = `${owner}: option "${name}" is ${describe(value)}; expected a finite number`;
    throw typeof value === 'number' ? new RangeError(message) : new TypeError(message);
  }
}

/**
 * @param {string} owner class name for the message
 * @param {string} name option name
 * @param {unknown} value
 * @throws {TypeError | RangeError} unless value is an integer ≥ 1 (TypeError when it is no number)
 */
export function checkSegments(owner, name, value) {
  if (!Number.isInteger(value) || /** @type {number} */ (value) < 1) {
    const message = `${owner}: option "${name}" is ${describe(value)}; expected an integer >= 1`;
    throw typeof value === 'number' ? new RangeError(message) : new TypeError(message);
  }
}

/**
 * Adds a primitive's vertex data to the user's extra attributes, in the shape
 * `new Geometry(gl, attributes)` takes.
 * @param {Record<string, object>} attributes the user's extra attributes; modified and returned
 * @param {import('./Plane.js').PrimitiveData} data
 * @returns {Record<string, any>} `attributes`, with position, normal, uv and index set
 */
export function withVertexData(attributes, data) {
  return Object.assign(attributes, {
    position: { size: 3, data: data.position },
    normal: { size: 3, data: data.normal },
    uv: { size: 2, data: data.uv },
    index: { data: data.index },
  });
}
