// The program GLTFLoader gives each primitive: the material's base colour (factor × texture ×
// vertex colour), lit by one directional light fixed in view space.
import { Program } from '../core/Program.js';

const VERTEX = /* glsl */ `
attribute vec3 position;
#ifdef HAS_NORMAL
attribute vec3 normal;
varying vec3 vNormal;
uniform mat3 normalMatrix;
#endif
#ifdef HAS_UV
attribute vec2 uv;
varying vec2 vUv;
#endif
#ifdef HAS_COLOR
attribute vec4 color;
varying vec4 vColor;
#endif
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
void main() {
#ifdef HAS_NORMAL
  vNormal = normalize(normalMatrix * normal);
#endif
#ifdef HAS_UV
  vUv = uv;
#endif
#ifdef HAS_COLOR
  vColor = color;
#endif
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

// The light comes from over the viewer's right shoulder, so a face turned to the camera gets
// 0.35 + 0.65 · cos(30.3°) = 0.91 of its colour and a face turned away still 0.35.
const FRAGMENT = /* glsl */ `
precision highp float;
uniform vec4 uBaseColor;
uniform sampler2D tMap;
uniform float uAlphaCutoff;
#ifdef HAS_NORMAL
varying vec3 vNormal;
#endif
#ifdef HAS_UV
varying vec2 vUv;
#endif
#ifdef HAS_COLOR
varying vec4 vColor;
#endif
const vec3 LIGHT = vec3(0.3, 0.5, 1.0);
void main() {
  vec4 color = uBaseColor;
#ifdef HAS_UV
  color *= texture2D(tMap, vUv);
#endif
#ifdef HAS_COLOR
  color *= vColor;
#endif
  if (color.a < uAlphaCutoff) discard;
  float shade = 1.0;
#ifdef HAS_NORMAL
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  shade = 0.35 + 0.65 * max(dot(n, normalize(LIGHT)), 0.0);
#endif
  gl_FragColor = vec4(color.rgb * shade, color.a);
}
`;

/**
 * A lit program for one glTF primitive: colour = baseColorFactor × base colour texture (when
 * the primitive has TEXCOORD_0 and the material a texture) × COLOR_0 (when present), times
 * 0.35 + 0.65 · max(n · l, 0) for a light l fixed in view space, over the viewer's right
 * shoulder (without normals, the colour unlit). Double-sided materials are drawn from both
 * sides, lit on either; BLEND materials are drawn transparent, MASK materials discard
 * fragments below alphaCutoff. The textures' colours are used as stored (no sRGB decoding).
 *
 * @param {import('../core/Renderer.js').GLContext} gl
 * @param {object} options
 * @param {Record<string, unknown>} options.attributes the primitive's attributes (position, normal, uv, color ...)
 * @param {{ baseColorFactor: number[], baseColorTexture?: { texture: import('../core/Texture.js').Texture },
 *   alphaMode: string, alphaCutoff: number, doubleSided: boolean } | null} options.material
 *   the loader's material, or null for glTF's default material (white, opaque, one-sided)
 * @param {import('../core/Texture.js').Texture} options.white a 1×1 white texture, for materials without one
 * @returns {Program & { gltfMaterial: any }}
 */
export function createGLTFProgram(gl, { attributes, material, white }) {
  const has = (name) => attributes[name] !== undefined;
  const defines = [
    has('normal') && '#define HAS_NORMAL',
    has('uv') && '#define HAS_UV',
    has('color') && '#define HAS_COLOR',
  ].filter(Boolean).join('\n');
  const alphaMode = material?.alphaMode ?? 'OPAQUE';
  const program = /** @type {Program & { gltfMaterial: any }} */ (
    new Program(gl, {
      vertex: `${defines}\n${VERTEX}`,
      fragment: `${defines}\n${FRAGMENT}`,
      uniforms: {
        uBaseColor: { value: [...(material?.baseColorFactor ?? [1, 1, 1, 1])] },
        tMap: { value: material?.baseColorTexture?.texture ?? white },
        uAlphaCutoff: { value: alphaMode === 'MASK' ? material?.alphaCutoff ?? 0.5 : -1 },
      },
      transparent: alphaMode === 'BLEND',
      cullFace: material?.doubleSided ? false : gl.BACK,
    })
  );
  program.gltfMaterial = material;
  return program;
}
