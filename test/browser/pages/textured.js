// The simplest textured shader, the one the lesson's programs draw the airplane with: the
// model's texture colour at each fragment, no light. Shared by the test pages that draw a
// textured mesh with OGL's uniforms (the lesson's programs, the loaders, lifetime, context loss);
// the fragment shader also draws the render target's texture on its quad.

export const TEXTURED_VERTEX = /* glsl */ `
precision highp float;
attribute vec3 position;
attribute vec3 normal;
attribute vec2 uv;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
varying vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;

export const TEXTURED_FRAGMENT = /* glsl */ `
precision highp float;
uniform sampler2D tMap;
varying vec2 vUv;
void main() {
  gl_FragColor = texture2D(tMap, vUv);
}`;
