// GLSL shared by the demos.

/** Vertex shader passing the view-space normal on: for flat-coloured, lit meshes. */
export const NORMAL_VERTEX = /* glsl */ `
attribute vec3 position;
attribute vec3 normal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
varying vec3 vNormal;
void main() {
  vNormal = normalize(normalMatrix * normal);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

/**
 * The lit, textured airplane (airplane.js), also used by tests and scripts that draw it: the
 * view-space normal and the texture coordinates passed on.
 */
export const LIT_TEXTURED_VERTEX = /* glsl */ `
attribute vec3 position;
attribute vec3 normal;
attribute vec2 uv;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
varying vec2 vUv;
varying vec3 vNormal;
void main() {
  vUv = uv;
  vNormal = normalize(normalMatrix * normal);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

/** Texture × (ambient 0.55 + diffuse 0.45 from one directional light fixed in view space). */
export const LIT_TEXTURED_FRAGMENT = /* glsl */ `
precision highp float;
uniform sampler2D tMap;
varying vec2 vUv;
varying vec3 vNormal;
void main() {
  vec3 light = normalize(vec3(0.4, 0.8, 0.6));
  float shade = 0.55 + 0.45 * max(dot(normalize(vNormal), light), 0.0);
  vec4 tex = texture2D(tMap, vUv);
  gl_FragColor = vec4(tex.rgb * shade, 1.0);
}
`;
