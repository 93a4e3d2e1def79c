// What the test pages read back from a context for their tests, as values that survive
// page.evaluate: the queued error codes and the drawing buffer's pixels as base64.

/**
 * The error codes the context has queued (WebGL may hold several), at most `max` of them.
 * @param {WebGLRenderingContext} gl
 * @param {number} [max]
 */
export function glErrors(gl, max = 10) {
  const list = [];
  for (let e = gl.getError(); e !== gl.NO_ERROR && list.length < max; e = gl.getError()) list.push(e);
  return list;
}

/**
 * Bytes as base64 (in 32 KiB pieces: String.fromCharCode takes only so many arguments).
 * @param {Uint8Array} bytes
 */
export function toBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000)
    s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

/**
 * RGBA bytes of the whole drawing buffer (bottom row first) as base64, with its size.
 * @param {WebGLRenderingContext} gl
 */
export function readBase64(gl) {
  const { drawingBufferWidth: w, drawingBufferHeight: h } = gl;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return { width: w, height: h, base64: toBase64(px) };
}
