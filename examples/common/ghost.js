// A "ghost" airplane: the same model drawn see-through in one colour, to show a second
// orientation (another method's answer, a part of a rotation, a target) over the real one.
import { Mesh, Program, Color } from '../../src/index.js';
import { NORMAL_VERTEX } from './shaders.js';

const GHOST_FRAGMENT = /* glsl */ `
precision highp float;
uniform vec3 uColor;
uniform float uAlpha;
varying vec3 vNormal;
void main() {
  float shade = 0.6 + 0.4 * abs(dot(normalize(vNormal), normalize(vec3(0.4, 0.8, 0.6))));
  gl_FragColor = vec4(uColor * shade, uAlpha);
}
`;

/**
 * A see-through copy of `airplane` (sharing its geometry), not yet parented.
 * @param {any} gl
 * @param {Mesh} airplane the loaded airplane (loadAirplane)
 * @param {{ color?: string, alpha?: number }} [options] CSS hex colour, opacity 0 … 1
 * @returns {Mesh}
 */
export function ghostAirplane(gl, airplane, { color = '#2557d6', alpha = 0.35 } = {}) {
  const program = new Program(gl, {
    vertex: NORMAL_VERTEX,
    fragment: GHOST_FRAGMENT,
    uniforms: { uColor: { value: new Color(color) }, uAlpha: { value: alpha } },
    transparent: true,
    depthWrite: false,
    cullFace: false,
  });
  return new Mesh(gl, { geometry: airplane.geometry, program });
}
