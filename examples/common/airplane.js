// The lesson's textured airplane, shared by the demos: model and texture from assets/,
// drawn with a texture × simple directional light shader.
import { Mesh, Program, loadModel, loadTexture } from '../../src/index.js';

const MODEL_URL = new URL('../../assets/airplane.json', import.meta.url).href;
const TEXTURE_URL = new URL('../../assets/airplane.png', import.meta.url).href;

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

/**
 * Loads the airplane and returns a Mesh (not yet parented).
 * @param {WebGLRenderingContext | WebGL2RenderingContext} gl
 * @param {{ signal?: AbortSignal, modelUrl?: string, textureUrl?: string }} [options]
 */
export async function loadAirplane(gl, options = {}) {
  const [geometry, texture] = await Promise.all([
    loadModel(gl, options.modelUrl ?? MODEL_URL, { signal: options.signal }),
    loadTexture(gl, options.textureUrl ?? TEXTURE_URL, { signal: options.signal }),
  ]);
  const program = new Program(gl, {
    vertex: LIT_TEXTURED_VERTEX,
    fragment: LIT_TEXTURED_FRAGMENT,
    uniforms: { tMap: { value: texture } },
  });
  return new Mesh(gl, { geometry, program });
}
