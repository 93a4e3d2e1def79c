// Three coloured line segments along the x, y and z axes, for seeing an object's frame.
import { Mesh } from '../core/Mesh.js';
import { Program } from '../core/Program.js';
import { Geometry } from '../core/Geometry.js';
import { Vec3 } from '../math/Vec3.js';

const vertex = /* glsl */ `
attribute vec3 position;
attribute vec3 color;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

varying vec3 vColor;

void main() {
    vColor = color;
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

const fragment = /* glsl */ `
precision highp float;

varying vec3 vColor;

void main() {
    gl_FragColor = vec4(vColor, 1.0);
}
`;

/**
 * The x (red), y (green) and z (blue) axes as gl.LINES, from the origin to `size` along
 * each axis (from -size when `symmetric`). OGL-compatible (OGL's extras/helpers/AxesHelper),
 * with the same default colours. It is a Mesh: add it to a scene or parent it to an object
 * to show that object's local frame.
 * @example
 * const axes = new AxesHelper(gl, { size: 1.5 });
 * axes.setParent(airplane); // the airplane's own x, y, z
 */
export class AxesHelper extends Mesh {
  /**
   * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer (OGL-style, with gl.renderer)
   * @param {object} [options] also any Mesh option (frustumCulled, renderOrder ...)
   * @param {number} [options.size=1] length of each axis, in model units
   * @param {boolean} [options.symmetric=false] draw each axis from -size to +size
   * @param {ArrayLike<number>} [options.xColor] RGB in 0..1 (default a red, 0.96 0.21 0.32)
   * @param {ArrayLike<number>} [options.yColor] RGB in 0..1 (default a green, 0.44 0.64 0.11)
   * @param {ArrayLike<number>} [options.zColor] RGB in 0..1 (default a blue, 0.18 0.52 0.89)
   */
  constructor(
    gl,
    {
      size = 1,
      symmetric = false,
      xColor = new Vec3(0.96, 0.21, 0.32),
      yColor = new Vec3(0.44, 0.64, 0.11),
      zColor = new Vec3(0.18, 0.52, 0.89),
      ...meshOptions
    } = {},
  ) {
    const from = symmetric ? -size : 0;
    const position = new Float32Array(18);
    const color = new Float32Array(18);
    const colors = [xColor, yColor, zColor];
    for (let axis = 0; axis < 3; axis++) {
      // Two vertices per axis: coordinate `axis` goes from `from` to `size`.
      position[6 * axis + axis] = from;
      position[6 * axis + 3 + axis] = size;
      for (let k = 0; k < 3; k++) {
        color[6 * axis + k] = colors[axis][k];
        color[6 * axis + 3 + k] = colors[axis][k];
      }
    }
    const geometry = new Geometry(gl, {
      position: { size: 3, data: position },
      color: { size: 3, data: color },
    });
    const program = new Program(gl, { vertex, fragment });
    super(gl, { ...meshOptions, mode: gl.LINES, geometry, program });
  }
}
