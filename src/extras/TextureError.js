/**
 * A texture that could not be loaded: HTTP failure, an undecodable image, an image larger
 * than the GPU's MAX_TEXTURE_SIZE, or a lost WebGL context. The message starts with the URL.
 * @example
 * const texture = await loadTexture(gl, url).catch((err) => {
 *   if (err instanceof TextureError && err.reason === 'http') return fallbackTexture;
 *   throw err;
 * });
 */
export class TextureError extends Error {
  /**
   * @param {string} message the full message (already names the url)
   * @param {object} [details]
   * @param {string} [details.url] the texture's URL
   * @param {'http'|'network'|'decode'|'size'|'context'} [details.reason] which check failed
   * @param {unknown} [details.cause] the underlying error
   */
  constructor(message, { url = '', reason = undefined, cause = undefined } = {}) {
    super(message, cause === undefined ? undefined : { cause });
    /** Always 'TextureError'. */
    this.name = 'TextureError';
    /** The texture's URL. @type {string} */
    this.url = url;
    /** Which check failed: 'http', 'network', 'decode', 'size' or 'context'. @type {string|undefined} */
    this.reason = reason;
  }
}
