/**
 * A model file that could not be loaded or is malformed. The message always starts with
 * the URL; `field` and `index` say where in the data the problem is (null when it is not
 * about one field or one element) and `expected` says what was expected there.
 * @example
 * parseModel('{"position": [0, 0, "x"]}', { url: 'broken.json' });
 * // throws ModelError: field 'position', index 2, expected a finite number
 */
export class ModelError extends Error {
  /**
   * @param {string} message the full message (already names url, field and index)
   * @param {object} [details]
   * @param {string} [details.url] the model's URL (or the `url` given to parseModel)
   * @param {string|null} [details.field] the attribute name ('position', 'normal', 'uv', 'index'), or null
   * @param {number|null} [details.index] the first bad element's index in that array, or null
   * @param {string|null} [details.expected] what was expected, in words
   * @param {unknown} [details.cause] the underlying error (a SyntaxError, a network TypeError ...)
   */
  constructor(message, { url = '', field = null, index = null, expected = null, cause = undefined } = {}) {
    super(message, cause === undefined ? undefined : { cause });
    /** Always 'ModelError'. */
    this.name = 'ModelError';
    /** The model's URL (or the name given to parseModel). @type {string} */
    this.url = url;
    /** The attribute with the problem ('position', 'normal', 'uv', 'index'), or null. @type {string|null} */
    this.field = field;
    /** The first bad element's index in that attribute's array, or null. @type {number|null} */
    this.index = index;
    /** What was expected there, in words, or null. @type {string|null} */
    this.expected = expected;
  }
}
