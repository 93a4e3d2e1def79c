// Loading a model file from a URL into a Geometry.
import { Geometry } from '../core/Geometry.js';
import { ModelError } from './ModelError.js';
import { parseModel } from './parseModel.js';
import { fetchChecked, readTextLimited } from './fetchLimited.js';

/** Default value of the `maxBytes` option of {@link loadModel}: 64 MiB. */
export const DEFAULT_MAX_MODEL_BYTES = 64 * 1024 * 1024;

/**
 * Loads a model file (the JSON format of the lesson and of OGL's samples, see
 * {@link parseModel}) and returns a Geometry with its attributes.
 *
 * The body is read as a stream: the size limit is checked against Content-Length first and
 * again while reading, so an oversized file is abandoned early.
 *
 * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer (OGL-style, with gl.renderer)
 * @param {string|URL} url
 * @param {object} [options]
 * @param {number} [options.maxBytes=DEFAULT_MAX_MODEL_BYTES] largest accepted file size in bytes (64 MiB)
 * @param {AbortSignal} [options.signal] aborts the request and the parsing; the promise then
 *   rejects with the signal's reason (a DOMException named AbortError unless you gave another)
 * @param {typeof fetch} [options.fetch=globalThis.fetch] the fetch implementation (for tests)
 * @returns {Promise<Geometry>}
 * @throws {ModelError} for HTTP, network, size, encoding, syntax and data errors (see parseModel)
 * @example
 * try {
 *   const geometry = await loadModel(gl, 'airplane.json');
 *   new Mesh(gl, { geometry, program }).setParent(scene);
 * } catch (err) {
 *   if (err instanceof ModelError) console.error(err.message, err.field, err.index);
 *   else throw err;
 * }
 */
export async function loadModel(gl, url, options = {}) {
  const { maxBytes = DEFAULT_MAX_MODEL_BYTES, signal, fetch: fetchImpl = globalThis.fetch } = options;
  const name = String(url);
  if (typeof fetchImpl !== 'function') {
    throw new ModelError(`${name}: no fetch() available (pass options.fetch)`, { url: name });
  }
  const response = await fetchChecked(fetchImpl, name, signal, ModelError);
  const text = await readTextLimited(response, name, maxBytes, signal, ModelError);
  signal?.throwIfAborted();
  const attributes = parseModel(text, { url: name });
  signal?.throwIfAborted();
  return new Geometry(gl, attributes);
}
