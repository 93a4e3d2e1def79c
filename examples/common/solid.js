// One colour, lit by the demos' light: markers, dots, walls, see-through shells and ghosts.
import { Program } from '../../src/index.js';
import { NORMAL_VERTEX, LIT_INPUTS } from './shaders.js';

/**
 * colour × (ambient + (1 − ambient) × diffuse), the diffuse term from the demos' light in view
 * space (upper right, towards the viewer). One-sided: max(n·l, 0), the back of a surface as
 * dark as its shadowed side; two-sided: |n·l|, both faces lit alike (shells, ghosts).
 */
const SOLID_FRAGMENT =
  LIT_INPUTS +
  /* glsl */ `
uniform vec3 uColor;
uniform float uAlpha;
uniform vec2 uShade;
uniform bool uTwoSided;
void main() {
  float d = dot(normalize(vNormal), normalize(LIGHT));
  float shade = uShade.x + uShade.y * (uTwoSided ? abs(d) : max(d, 0.0));
  gl_FragColor = vec4(uColor * shade, uAlpha);
}
`;

/**
 * A program that draws a mesh in one lit colour.
 * @param {any} gl
 * @param {object} [options]  and any other Program option (transparent, depthWrite, cullFace)
 * @param {ArrayLike<number>} [options.color=[1, 1, 1]]  linear RGB 0 … 1 (a Color, or three numbers)
 * @param {number} [options.alpha=1]  opacity written to the framebuffer, 0 … 1
 * @param {number} [options.ambient=0.6]  the light every side gets, 0 … 1; the rest is diffuse
 * @param {boolean} [options.twoSided=false]  light both faces alike (|n·l| instead of max(n·l, 0))
 * @returns {Program}
 */
export function solidProgram(gl, { color = [1, 1, 1], alpha = 1, ambient = 0.6, twoSided = false, ...options } = {}) {
  return new Program(gl, {
    ...options,
    vertex: NORMAL_VERTEX,
    fragment: SOLID_FRAGMENT,
    uniforms: {
      uColor: { value: Array.from(color) },
      uAlpha: { value: alpha },
      uShade: { value: [ambient, 1 - ambient] },
      uTwoSided: { value: twoSided },
    },
  });
}
