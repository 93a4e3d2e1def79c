// A "ghost" airplane: the same model drawn see-through in one colour, to show a second
// orientation (another method's answer, a part of a rotation, a target) over the real one.
import { Mesh, Color } from '../../src/index.js';
import { solidProgram } from './solid.js';

/**
 * A see-through copy of `airplane` (sharing its geometry), not yet parented.
 * @param {any} gl
 * @param {Mesh} airplane the loaded airplane (loadAirplane)
 * @param {{ color?: string, alpha?: number }} [options] CSS hex colour, opacity 0 … 1
 * @returns {Mesh}
 */
export function ghostAirplane(gl, airplane, { color = '#2557d6', alpha = 0.35 } = {}) {
  const program = solidProgram(gl, {
    color: new Color(color),
    alpha,
    twoSided: true,
    transparent: true,
    depthWrite: false,
    cullFace: false,
  });
  return new Mesh(gl, { geometry: airplane.geometry, program });
}
