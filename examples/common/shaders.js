// GLSL shared by the demos.

/**
 * A lit vertex shader: position and normal, OGL's matrix uniforms, and the view-space normal
 * passed on as vNormal. A shader adds its own attributes and varyings (`declarations`) and
 * the statements main() starts with (`assignments`).
 * @param {string} [declarations] GLSL declarations
 * @param {string} [assignments] GLSL statements
 * @returns {string} the vertex shader
 */
export function litVertex(declarations = '', assignments = '') {
  return /* glsl */ `
attribute vec3 position;
attribute vec3 normal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
varying vec3 vNormal;
${declarations}
void main() {
  ${assignments}
  vNormal = normalize(normalMatrix * normal);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;
}

/** Vertex shader passing the view-space normal on: for flat-coloured, lit meshes. */
export const NORMAL_VERTEX = litVertex();

/**
 * The start of a fragment shader after litVertex: the view-space normal it passes on and the
 * demos' one directional light, LIGHT, fixed in view space (from the upper right, towards the
 * viewer). A shader adds its own declarations and its main().
 */
export const LIT_INPUTS = /* glsl */ `
precision highp float;
varying vec3 vNormal;
const vec3 LIGHT = vec3(0.4, 0.8, 0.6);
`;

/**
 * The lit, textured airplane (airplane.js), also used by tests and scripts that draw it: the
 * view-space normal and the texture coordinates passed on.
 */
export const LIT_TEXTURED_VERTEX = litVertex('attribute vec2 uv;\nvarying vec2 vUv;', 'vUv = uv;');

/**
 * The start of a fragment shader after LIT_TEXTURED_VERTEX: LIT_INPUTS, the texture and the
 * texture coordinates. A shader adds its main().
 */
export const LIT_TEXTURED_INPUTS =
  LIT_INPUTS +
  /* glsl */ `
uniform sampler2D tMap;
varying vec2 vUv;
`;

/** Texture × (ambient 0.55 + diffuse 0.45 from the light). */
export const LIT_TEXTURED_FRAGMENT =
  LIT_TEXTURED_INPUTS +
  /* glsl */ `
void main() {
  float shade = 0.55 + 0.45 * max(dot(normalize(vNormal), normalize(LIGHT)), 0.0);
  vec4 tex = texture2D(tMap, vUv);
  gl_FragColor = vec4(tex.rgb * shade, 1.0);
}
`;
