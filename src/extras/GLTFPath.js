// Where a value sits in a glTF document, for error messages: the file, the top-level field,
// the element's index and the path below it.
import { ModelError } from './ModelError.js';

/**
 * Where a value sits in a glTF document: the file, the top-level field, the element's index
 * in it (null for a field that is not an array, such as `asset`) and the path below it.
 */
export class GLTFPath {
  /**
   * @param {string} url the file's name, first in every message
   * @param {string} field top-level property, e.g. 'accessors'
   * @param {number | null} [index] element of that property
   * @param {string} [rest] the path below the element, e.g. '.count' or '.children[2]'
   */
  constructor(url, field, index = null, rest = '') {
    this.url = url;
    this.field = field;
    this.index = index;
    this.rest = rest;
  }

  /** The path as written in messages: `accessors[3].count`. */
  toString() {
    return `${this.field}${this.index === null ? '' : `[${this.index}]`}${this.rest}`;
  }

  /**
   * A path one step further down.
   * @param {string | number} key a property name, or an array index
   * @returns {GLTFPath}
   */
  at(key) {
    const step = typeof key === 'number' ? `[${key}]` : `.${key}`;
    return new GLTFPath(this.url, this.field, this.index, this.rest + step);
  }

  /**
   * Throws the ModelError for this place.
   * @param {string} problem what is wrong, e.g. 'expected an integer ≥ 1, got -2'
   * @param {string} expected what was expected, in words (ModelError's `expected`)
   * @param {unknown} [cause]
   * @returns {never}
   */
  fail(problem, expected, cause) {
    throw new ModelError(`${this.url}: ${this}: ${problem}`, {
      url: this.url,
      field: this.field,
      index: this.index,
      expected,
      cause,
    });
  }
}
