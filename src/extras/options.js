// Option checks shared by the primitives (internal: not exported from the package).

/**
 * @param {string} owner class name for the message, e.g. 'Box'
 * @param {string} name option name
 * @param {unknown} value
 * @throws {Error} unless value is a finite number
 */
export function checkFinite(owner, name, value) {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new Error(`${owner}: option "${name}" must be a finite number, got ${String(value)}`);
  }
}

/**
 * @param {string} owner class name for the message
 * @param {string} name option name
 * @param {unknown} value
 * @throws {Error} unless value is an integer ≥ 1
 */
export function checkSegments(owner, name, value) {
  if (!Number.isInteger(value) || /** @type {number} */ (value) < 1) {
    throw new Error(`${owner}: option "${name}" must be an integer >= 1, got ${String(value)}`);
  }
}
