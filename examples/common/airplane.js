// The lesson's textured airplane, shared by the demos: model and texture from assets/,
// drawn with the texture × directional light shader of shaders.js. If the texture cannot be loaded
// (HTTP error, not an image, too large for the GPU), a checker pattern stands in for it and
// the page says why in a non-blocking note; a model that cannot be loaded is an error.
import { Mesh, Program, Texture, loadModel, loadTexture, TextureError } from '../../src/index.js';
import { showNotice } from './demo.js';
import { LIT_TEXTURED_VERTEX, LIT_TEXTURED_FRAGMENT } from './shaders.js';
import { offerOwnModel } from './own-model.js';

const MODEL_URL = new URL('../../assets/airplane.json', import.meta.url).href;
const TEXTURE_URL = new URL('../../assets/airplane.png', import.meta.url).href;

/**
 * The two colours of the fallback checker (RGBA bytes): magenta and white, the usual sign of
 * a missing texture, and unlike any colour of the airplane's own texture.
 */
export const CHECKER_COLORS = Object.freeze([
  Object.freeze([214, 51, 138, 255]),
  Object.freeze([255, 255, 255, 255]),
]);

/**
 * A generated checker texture (a typed-array image, no request): the stand-in for a texture
 * that could not be loaded. Nearest filtering, so the squares stay sharp.
 * @param {any} gl the context of a Renderer
 * @param {{ size?: number, cells?: number }} [options] texels per side (a power of two, for
 *   WebGL 1) and squares per side
 * @returns {Texture}
 */
export function checkerTexture(gl, { size = 64, cells = 8 } = {}) {
  const data = new Uint8Array(size * size * 4);
  const cell = size / cells;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const color = CHECKER_COLORS[(Math.floor(x / cell) + Math.floor(y / cell)) % 2];
      data.set(color, (y * size + x) * 4);
    }
  }
  return new Texture(gl, {
    image: data,
    width: size,
    height: size,
    generateMipmaps: false,
    minFilter: gl.NEAREST,
    magFilter: gl.NEAREST,
  });
}

/** Why a texture failed, in words, per TextureError reason. */
const REASONS = {
  http: { en: 'the server did not send it', zh: '服务器没有返回该文件' },
  network: { en: 'the network request failed', zh: '网络请求失败' },
  decode: { en: 'the file is not an image this browser can decode', zh: '该文件不是浏览器能解码的图片' },
  size: { en: 'the image is larger than this GPU can hold', zh: '图片超出了此 GPU 的纹理尺寸上限' },
};

/**
 * The note shown when the checker stands in for the texture.
 * @param {TextureError} err
 * @returns {{ en: string, zh: string }}
 */
export function textureFallbackNote(err) {
  const why = REASONS[err.reason] ?? { en: 'it could not be loaded', zh: '无法加载' };
  return {
    en: `The airplane’s texture is replaced by a checker pattern: ${why.en}. (${err.message})`,
    zh: `飞机的贴图已用棋盘格代替：${why.zh}。（${err.message}）`,
  };
}

/**
 * Loads the airplane and returns a Mesh (not yet parented). A texture that fails with a
 * TextureError is replaced by {@link checkerTexture}; the error is then kept as
 * `mesh.textureError` and a note saying why is shown through `options.notice` (default: the
 * demo frame's showNotice). A model error, or an abort, rejects as before. On a demo page, the
 * panel then offers "Use my own model" (own-model.js), which can replace the airplane.
 * @param {WebGLRenderingContext | WebGL2RenderingContext} gl
 * @param {{ signal?: AbortSignal, modelUrl?: string, textureUrl?: string,
 *   notice?: (text: { en: string, zh: string }) => void }} [options]
 * @returns {Promise<Mesh & { textureError?: TextureError }>}
 */
export async function loadAirplane(gl, options = {}) {
  /** @type {TextureError | undefined} */
  let textureError;
  const [geometry, texture] = await Promise.all([
    loadModel(gl, options.modelUrl ?? MODEL_URL, { signal: options.signal }),
    loadTexture(gl, options.textureUrl ?? TEXTURE_URL, { signal: options.signal }).catch((err) => {
      if (!(err instanceof TextureError)) throw err;
      textureError = err;
      return checkerTexture(gl);
    }),
  ]);
  const program = new Program(gl, {
    vertex: LIT_TEXTURED_VERTEX,
    fragment: LIT_TEXTURED_FRAGMENT,
    uniforms: { tMap: { value: texture } },
  });
  /** @type {Mesh & { textureError?: TextureError }} */
  const mesh = new Mesh(gl, { geometry, program });
  if (textureError) {
    mesh.textureError = textureError;
    (options.notice ?? showNotice)(textureFallbackNote(textureError));
  }
  // "Use my own model" in the page's panel (own-model.js).
  offerOwnModel(gl, mesh);
  return mesh;
}
