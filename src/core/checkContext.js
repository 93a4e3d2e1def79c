// The check that every GPU object's constructor makes of its first argument.
import { describe } from '../math/describe.js';

/**
 * Checks that `gl` is the WebGL context of a Renderer (`renderer.gl`: a context that knows its
 * canvas and its renderer), which Geometry, Program, Mesh, Texture and RenderTarget take first.
 * @param {string} owner the class whose constructor was called, for the message
 * @param {unknown} gl
 * @throws {TypeError} when it is not
 */
export function checkContext(owner, gl) {
  const g = /** @type {{ canvas?: unknown, renderer?: unknown } | null | undefined} */ (gl);
  if (!g || !g.canvas || !g.renderer) {
    throw new TypeError(`gyrogl ${owner}: gl is ${describe(gl)}; expected the WebGL context of a Renderer (renderer.gl)`);
  }
}
