// Loading an image file from a URL into a Texture.
import { Texture } from '../core/Texture.js';
import { TextureError } from './TextureError.js';
import { abortable, abortReason, fetchChecked } from './fetchLimited.js';

/** The first bytes of a blob as a short printable string, for error messages. */
async function sniff(blob) {
  try {
    const bytes = new Uint8Array(await blob.slice(0, 12).arrayBuffer());
    let s = '';
    for (const b of bytes) s += b >= 32 && b < 127 ? String.fromCharCode(b) : '.';
    return s;
  } catch {
    return '';
  }
}

/** Decodes a blob into an HTMLImageElement (or, without a DOM, an ImageBitmap). */
export async function decodeImage(blob, flipY, premultiplyAlpha) {
  if (typeof Image === 'function' && typeof URL.createObjectURL === 'function') {
    const src = URL.createObjectURL(blob);
    try {
      const img = new Image();
      img.src = src;
      await img.decode();
      return img;
    } finally {
      // The decoded image keeps its pixels; the blob URL is no longer needed.
      URL.revokeObjectURL(src);
    }
  }
  // Workers: WebGL ignores UNPACK_FLIP_Y / PREMULTIPLY for ImageBitmaps, so decode
  // them the way the Texture's pixelStorei settings would have produced.
  return createImageBitmap(blob, {
    imageOrientation: flipY ? 'flipY' : 'from-image',
    premultiplyAlpha: premultiplyAlpha ? 'premultiply' : 'none',
  });
}

/**
 * Loads an image file into a Texture (`new Texture(gl, {...options, image})`), decoded
 * through an HTMLImageElement from a blob URL, so the result is the same as OGL's
 * `texture.image = img` path (flipY and the other Texture options apply as usual).
 *
 * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer (OGL-style, with gl.renderer)
 * @param {string|URL} url
 * @param {object} [options] Texture options (wrapS, minFilter, flipY, generateMipmaps ...), plus:
 * @param {AbortSignal} [options.signal] aborts the request and the decoding; the promise
 *   then rejects with the signal's reason
 * @param {typeof fetch} [options.fetch=globalThis.fetch] the fetch implementation (for tests)
 * @returns {Promise<Texture>}
 * @throws {TextureError} on HTTP or network failure, an image that cannot be decoded, an
 *   image wider or taller than gl.MAX_TEXTURE_SIZE, or a WebGL context that is lost
 * @example
 * const texture = await loadTexture(gl, 'airplane.png', { wrapS: gl.REPEAT, wrapT: gl.REPEAT });
 * const program = new Program(gl, { vertex, fragment, uniforms: { tMap: { value: texture } } });
 */
export async function loadTexture(gl, url, options = {}) {
  const { signal, fetch: fetchImpl = globalThis.fetch, ...rest } = options;
  /** @type {Record<string, any>} */
  const textureOptions = rest;
  const name = String(url);
  if (typeof fetchImpl !== 'function') {
    throw new TextureError(`${name}: no fetch() available (pass options.fetch)`, { url: name });
  }
  const response = await fetchChecked(fetchImpl, name, signal, TextureError);
  let blob;
  try {
    blob = await abortable(response.blob(), signal);
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    const reason = err instanceof Error ? err.message : String(err);
    throw new TextureError(`${name}: reading the response failed: ${reason}`, { url: name, cause: err });
  }
  signal?.throwIfAborted();

  let image;
  try {
    const decoding = decodeImage(
      blob,
      textureOptions.flipY ?? true,
      textureOptions.premultiplyAlpha ?? false,
    );
    image = await abortable(decoding, signal);
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    const start = await sniff(blob);
    const type = blob.type || 'no Content-Type';
    throw new TextureError(
      `${name}: could not decode the image (expected PNG/JPEG/WebP/GIF; got ${blob.size} bytes of ${type}` +
        `${start ? `, starting with ${JSON.stringify(start)}` : ''})`,
      { url: name, reason: 'decode', cause: err },
    );
  }
  signal?.throwIfAborted();

  const width = 'naturalWidth' in image ? image.naturalWidth : image.width;
  const height = 'naturalHeight' in image ? image.naturalHeight : image.height;
  if (!(width > 0 && height > 0)) {
    throw new TextureError(
      `${name}: could not decode the image (expected PNG/JPEG/WebP/GIF; it has no size)`,
      {
        url: name,
        reason: 'decode',
      },
    );
  }
  // A lost context answers getParameter with null: say what is wrong instead of comparing to it.
  // (Optional call: a stub context, as in Node tests, may not have the method.)
  if (gl.isContextLost?.()) {
    throw new TextureError(
      `${name}: the WebGL context is lost, so no texture can be made (load it again after 'webglcontextrestored')`,
      { url: name, reason: 'context' },
    );
  }
  const limit = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  if (width > limit || height > limit) {
    throw new TextureError(
      `${name}: the image is ${width}×${height} pixels, larger than this GPU's MAX_TEXTURE_SIZE of ${limit}`,
      { url: name, reason: 'size' },
    );
  }
  return new Texture(gl, { ...textureOptions, image });
}
