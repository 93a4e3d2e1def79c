// A square grid of lines in the xz plane (y = 0), centred on the origin.
import { Mesh } from '../core/Mesh.js';
import { Program } from '../core/Program.js';
import { Geometry } from '../core/Geometry.js';
import { Vec3 } from '../math/Vec3.js';
import { describe } from '../math/describe.js';

const vertex = /* glsl */ `
attribute vec3 position;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

void main() {
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

const fragment = /* glsl */ `
precision highp float;

uniform vec3 color;

void main() {
    gl_FragColor = vec4(color, 1.0);
}
`;

/**
 * A grid of `divisions` × `divisions` squares covering `size` × `size` in the xz plane,
 * centred on the origin, drawn as gl.LINES in one colour (uniform `color`).
 * OGL-compatible (OGL's extras/helpers/GridHelper); the vertex count follows `divisions`
 * (docs/differences-from-ogl.md).
 * @example
 * const grid = new GridHelper(gl, { size: 10, divisions: 20 }); // squares of 0.5
 * grid.setParent(scene);
 */
export class GridHelper extends Mesh {
  /**
   * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer (OGL-style, with gl.renderer)
   * @param {object} [options] also any Mesh option
   * @param {number} [options.size=10] side length of the grid, in model units
   * @param {number} [options.divisions=10] number of squares along each side (a positive integer)
   * @param {ArrayLike<number>} [options.color] RGB in 0..1 (default grey 0.75)
   * @throws {TypeError | RangeError} when divisions is not a positive integer or size is not a positive finite number
   *   (TypeError when it is no number)
   */
  constructor(gl, { size = 10, divisions = 10, color = new Vec3(0.75, 0.75, 0.75), ...meshOptions } = {}) {
    if (!Number.isInteger(divisions) || divisions < 1) {
      const message = `GridHelper: options.divisions is ${describe(divisions)}; expected a positive integer`;
      throw typeof divisions === 'number' ? new RangeError(message) : new TypeError(message);
    }
    if (!(size > 0 && Number.isFinite(size))) {
      const message = `GridHelper: options.size is ${describe(size)}; expected a positive finite number`;
      throw typeof size === 'number' ? new RangeError(message) : new TypeError(message);
    }
    const half = size / 2;
    // Per division line: one segment parallel to z (at x = o) and one parallel to x (at z = o).
    const position = new Float32Array((divisions + 1) * 12);
    for (let i = 0; i <= divisions; i++) {
      const o = (i / divisions) * size - half;
      position.set([o, 0, -half, o, 0, half, -half, 0, o, half, 0, o], 12 * i);
    }
    const geometry = new Geometry(gl, { position: { size: 3, data: position } });
    const program = new Program(gl, { vertex, fragment, uniforms: { color: { value: color } } });
    super(gl, { ...meshOptions, mode: gl.LINES, geometry, program });
  }
}
