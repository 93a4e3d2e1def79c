// Shaders of the spinning-top page: a striped, lit top (stripes by the angle around the
// top's own axis, in model space, so they turn with the spin) and a plain floor.
import { litVertex } from '../common/shaders.js';

export const TOP_VERTEX = litVertex('varying vec3 vLocal;', 'vLocal = position;');

export const TOP_FRAGMENT = /* glsl */ `
precision highp float;
uniform float uStripes;
varying vec3 vLocal;
varying vec3 vNormal;
const float PI = 3.141592653589793;
void main() {
  // Sector index around the axis: alternate red and cream, and one blue marker sector so
  // that single turns can be counted.
  float a = atan(vLocal.x, vLocal.z) / (2.0 * PI) + 0.5;
  float k = floor(a * uStripes);
  vec3 color = mod(k, 2.0) < 0.5 ? vec3(0.83, 0.24, 0.24) : vec3(0.97, 0.91, 0.75);
  if (k < 0.5) color = vec3(0.15, 0.38, 0.82);
  // A key light from the upper front and a weaker fill from the lower front (view space),
  // so that the downward-facing side of the top is not lost in shadow.
  vec3 n = normalize(vNormal);
  float key = max(dot(n, normalize(vec3(0.3, 0.8, 0.6))), 0.0);
  float fill = max(dot(n, normalize(vec3(-0.4, -0.3, 0.85))), 0.0);
  float shade = 0.45 + 0.4 * key + 0.3 * fill;
  gl_FragColor = vec4(color * shade, 1.0);
}
`;

export const GROUND_VERTEX = /* glsl */ `
attribute vec3 position;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
varying vec2 vXY;
void main() {
  vXY = position.xy;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

export const GROUND_FRAGMENT = /* glsl */ `
precision highp float;
varying vec2 vXY;
void main() {
  // A soft darker spot under the top, fading to the floor colour.
  float d = length(vXY);
  float spot = 1.0 - 0.12 * exp(-d * d * 1.5);
  gl_FragColor = vec4(vec3(0.92, 0.93, 0.95) * spot, 1.0);
}
`;

export const FAINT_LINE_FRAGMENT = /* glsl */ `
precision highp float;
uniform vec3 uColor;
uniform float uAlpha;
void main() {
  gl_FragColor = vec4(uColor, uAlpha);
}
`;
