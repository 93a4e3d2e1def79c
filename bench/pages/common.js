// What every benchmark scene shares, so that the libraries draw the same picture with the
// same GPU work: the grid of airplanes, their turn rates, the camera, the GLSL.
const size = new URLSearchParams(globalThis.location ? location.search : '');
export const WIDTH = Number(size.get('w')) || 320;
export const HEIGHT = Number(size.get('h')) || 240;
export const SPACING = 3; // the airplane spans about ±1.33 in x and ±1.25 in z
export const TILT = 0.4; // fixed pitch about x (radians), so the top is seen
export const FOV = 45; // degrees

/** Turn rate of airplane i about y, radians per second. */
export function rate(i) {
  return 0.5 + (i % 11) * 0.1;
}

/** Grid layout of n airplanes in the z = 0 plane and the camera distance that shows them all. */
export function layout(n) {
  const aspect = WIDTH / HEIGHT;
  const cols = Math.ceil(Math.sqrt(n * aspect));
  const rows = Math.ceil(n / cols);
  const positions = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) {
    const c = i % cols;
    const r = Math.floor(i / cols);
    positions[i * 3] = (c - (cols - 1) / 2) * SPACING;
    positions[i * 3 + 1] = (r - (rows - 1) / 2) * SPACING;
    positions[i * 3 + 2] = 0;
  }
  const t = Math.tan(((FOV / 2) * Math.PI) / 180);
  const distance = Math.max((rows * SPACING) / 2 / t, (cols * SPACING) / 2 / (t * aspect)) + 2;
  return { positions, distance, far: distance + 10 };
}

// One shader body for all. three.js's ShaderMaterial declares the attributes and matrix
// uniforms itself, so the declarations are separate.
export const DECLARATIONS = `
attribute vec3 position;
attribute vec3 normal;
attribute vec2 uv;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
`;
export const VERTEX_BODY = `
varying vec2 vUv;
varying float vLight;
void main() {
  vUv = uv;
  vec3 n = normalize(normalMatrix * normal);
  vLight = 0.35 + 0.65 * max(dot(n, normalize(vec3(0.3, 0.5, 1.0))), 0.0);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;
export const FRAGMENT = `
precision mediump float;
uniform sampler2D tMap;
varying vec2 vUv;
varying float vLight;
void main() {
  gl_FragColor = vec4(texture2D(tMap, vUv).rgb * vLight, 1.0);
}
`;
export const VERTEX = DECLARATIONS + VERTEX_BODY;

// Instanced scenes: the per-instance transform is applied in the vertex shader.
/** gyrogl: instancePosition (vec3) and instanceQuaternion (vec4); needs ROTATE_GLSL prepended. */
export const VERTEX_INSTANCED_QUAT_BODY = `
attribute vec3 instancePosition;
attribute vec4 instanceQuaternion;
varying vec2 vUv;
varying float vLight;
void main() {
  vUv = uv;
  vec3 n = normalize(normalMatrix * rotateByQuaternion(normal, instanceQuaternion));
  vLight = 0.35 + 0.65 * max(dot(n, normalize(vec3(0.3, 0.5, 1.0))), 0.0);
  vec3 p = rotateByQuaternion(position, instanceQuaternion) + instancePosition;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(p, 1.0);
}
`;
/** OGL and three.js: an instanceMatrix (mat4) attribute (three.js declares it itself). */
export const VERTEX_INSTANCED_MATRIX_BODY = `
varying vec2 vUv;
varying float vLight;
void main() {
  vUv = uv;
  mat3 r = mat3(instanceMatrix[0].xyz, instanceMatrix[1].xyz, instanceMatrix[2].xyz);
  vec3 n = normalize(normalMatrix * (r * normal));
  vLight = 0.35 + 0.65 * max(dot(n, normalize(vec3(0.3, 0.5, 1.0))), 0.0);
  gl_Position = projectionMatrix * modelViewMatrix * instanceMatrix * vec4(position, 1.0);
}
`;
