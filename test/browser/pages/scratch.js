// A renderer on a canvas of its own, for one check of a test page, and its disposal: every
// check starts from a fresh context cleared to black, with an empty scene.
import { Renderer } from '/src/core/Renderer.js';
import { Transform } from '/src/core/Transform.js';

/**
 * @param {{ webgl?: 1 | 2, size?: number }} [options] the WebGL version and the canvas side in pixels
 */
export function setup({ webgl = 2, size = 64 } = {}) {
  const canvas = document.createElement('canvas');
  document.body.appendChild(canvas);
  const renderer = new Renderer({ canvas, width: size, height: size, webgl });
  const gl = renderer.gl;
  gl.clearColor(0, 0, 0, 1);
  return { canvas, renderer, gl, scene: new Transform() };
}

/** Frees the context (Chrome keeps only 16 alive) and removes the canvas. */
export function dispose({ canvas, gl }) {
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  canvas.remove();
}
