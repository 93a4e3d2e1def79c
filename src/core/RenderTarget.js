// An offscreen framebuffer with colour texture(s) and a depth/stencil attachment, for
// renderer.render({target}). OGL 1.0.11-compatible API.
import { Texture } from './Texture.js';

/**
 * Options of {@link RenderTarget}.
 * @typedef {object} RenderTargetOptions
 * @property {number} [width=gl.canvas.width] pixels
 * @property {number} [height=gl.canvas.height] pixels
 * @property {number} [target=gl.FRAMEBUFFER]
 * @property {number} [color=1] number of colour attachments
 * @property {boolean} [depth=true]
 * @property {boolean} [stencil=false]
 * @property {boolean} [depthTexture=false] attach depth as a texture (WebGL 2 or WEBGL_depth_texture)
 * @property {number} [wrapS=gl.CLAMP_TO_EDGE]
 * @property {number} [wrapT=gl.CLAMP_TO_EDGE]
 * @property {number} [wrapR=gl.CLAMP_TO_EDGE]
 * @property {number} [minFilter=gl.LINEAR]
 * @property {number} [magFilter=minFilter]
 * @property {number} [type=gl.UNSIGNED_BYTE]
 * @property {number} [format=gl.RGBA]
 * @property {number} [internalFormat=format]
 * @property {number} [unpackAlignment]
 * @property {boolean} [premultiplyAlpha]
 */

/**
 * A framebuffer to render into; `texture` holds the picture.
 * @example
 * const target = new RenderTarget(gl, { width: 512, height: 512 });
 * renderer.render({ scene, camera, target });
 * program.uniforms.tMap.value = target.texture;
 */
export class RenderTarget {
  /**
   * @param {import('./Renderer.js').GLContext} gl the context of a {@link Renderer}
   * @param {RenderTargetOptions} [options]
   * @throws {Error} when the framebuffer is incomplete
   */
  constructor(
    gl,
    {
      width = gl && gl.canvas.width,
      height = gl && gl.canvas.height,
      target = gl && gl.FRAMEBUFFER,
      color = 1,
      depth = true,
      stencil = false,
      depthTexture = false,
      wrapS = gl && gl.CLAMP_TO_EDGE,
      wrapT = gl && gl.CLAMP_TO_EDGE,
      wrapR = gl && gl.CLAMP_TO_EDGE,
      minFilter = gl && gl.LINEAR,
      magFilter = minFilter,
      type = gl && gl.UNSIGNED_BYTE,
      format = gl && gl.RGBA,
      internalFormat = format,
      unpackAlignment,
      premultiplyAlpha,
    } = {},
  ) {
    if (!gl || !gl.canvas || !gl.renderer) {
      throw new Error(
        'gyrogl RenderTarget: the first argument must be the WebGL context of a Renderer (renderer.gl)',
      );
    }
    const r = gl.renderer;
    const g2 = /** @type {WebGL2RenderingContext} */ (/** @type {unknown} */ (gl));
    /** @type {import('./Renderer.js').GLContext} */
    this.gl = gl;
    /** Width in pixels. */
    this.width = width;
    /** Height in pixels. */
    this.height = height;
    /** Whether it has a depth attachment. */
    this.depth = depth;
    /** Whether it has a stencil attachment. */
    this.stencil = stencil;
    /** The framebuffer. @type {WebGLFramebuffer} */
    this.buffer = gl.createFramebuffer();
    /** gl.FRAMEBUFFER (or READ_/DRAW_FRAMEBUFFER in WebGL 2). */
    this.target = target;
    /** The colour textures. @type {Texture[]} */
    this.textures = [];
    /** @type {WebGLRenderbuffer | undefined} */
    this.depthBuffer = undefined;
    /** @type {WebGLRenderbuffer | undefined} */
    this.stencilBuffer = undefined;
    /** @type {WebGLRenderbuffer | undefined} */
    this.depthStencilBuffer = undefined;
    /** @type {Texture | undefined} */
    this.depthTexture = undefined;

    r.bindFramebuffer(this);
    const drawBuffers = [];
    for (let i = 0; i < color; i++) {
      const tex = new Texture(gl, {
        width,
        height,
        wrapS,
        wrapT,
        wrapR,
        minFilter,
        magFilter,
        type,
        format,
        internalFormat,
        unpackAlignment,
        premultiplyAlpha,
        flipY: false,
        generateMipmaps: false,
      });
      tex.update();
      gl.framebufferTexture2D(target, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, tex.texture, 0);
      this.textures.push(tex);
      drawBuffers.push(gl.COLOR_ATTACHMENT0 + i);
    }
    if (drawBuffers.length > 1) r.drawBuffers(drawBuffers);
    /** The first colour texture. */
    this.texture = this.textures[0];

    // A depth texture excludes a stencil renderbuffer; depth-stencil textures cover both.
    if (depthTexture && (r.isWebgl2 || r.getExtension('WEBGL_depth_texture'))) {
      this.depthTexture = new Texture(gl, {
        width,
        height,
        minFilter: gl.NEAREST,
        magFilter: gl.NEAREST,
        format: stencil ? gl.DEPTH_STENCIL : gl.DEPTH_COMPONENT,
        internalFormat: r.isWebgl2
          ? stencil
            ? g2.DEPTH24_STENCIL8
            : gl.DEPTH_COMPONENT16
          : gl.DEPTH_COMPONENT,
        type: stencil ? g2.UNSIGNED_INT_24_8 : gl.UNSIGNED_INT,
        flipY: false,
        generateMipmaps: false,
      });
      this.depthTexture.update();
      gl.framebufferTexture2D(
        target,
        stencil ? gl.DEPTH_STENCIL_ATTACHMENT : gl.DEPTH_ATTACHMENT,
        gl.TEXTURE_2D,
        this.depthTexture.texture,
        0,
      );
    } else if (depth && !stencil) {
      this.depthBuffer = this.attachRenderbuffer(gl.DEPTH_COMPONENT16, gl.DEPTH_ATTACHMENT);
    } else if (stencil && !depth) {
      this.stencilBuffer = this.attachRenderbuffer(gl.STENCIL_INDEX8, gl.STENCIL_ATTACHMENT);
    } else if (depth && stencil) {
      this.depthStencilBuffer = this.attachRenderbuffer(gl.DEPTH_STENCIL, gl.DEPTH_STENCIL_ATTACHMENT);
    }

    const status = gl.checkFramebufferStatus(target);
    r.bindFramebuffer({ target });
    if (status !== gl.FRAMEBUFFER_COMPLETE) {
      throw new Error(
        `gyrogl RenderTarget: framebuffer incomplete (status 0x${status.toString(16)}) for ${width}×${height}`,
      );
    }
  }

  /**
   * @private
   * @param {number} storage
   * @param {number} attachment
   * @returns {WebGLRenderbuffer}
   */
  attachRenderbuffer(storage, attachment) {
    const gl = this.gl;
    const rb = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
    gl.renderbufferStorage(gl.RENDERBUFFER, storage, this.width, this.height);
    gl.framebufferRenderbuffer(this.target, attachment, gl.RENDERBUFFER, rb);
    return rb;
  }

  /**
   * Resizes every attachment.
   * @param {number} width
   * @param {number} height
   */
  setSize(width, height) {
    if (this.width === width && this.height === height) return;
    const gl = this.gl;
    this.width = width;
    this.height = height;
    gl.renderer.bindFramebuffer(this);
    for (let i = 0; i < this.textures.length; i++) {
      const tex = this.textures[i];
      tex.width = width;
      tex.height = height;
      tex.needsUpdate = true;
      tex.update();
      gl.framebufferTexture2D(this.target, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, tex.texture, 0);
    }
    if (this.depthTexture) {
      this.depthTexture.width = width;
      this.depthTexture.height = height;
      this.depthTexture.needsUpdate = true;
      this.depthTexture.update();
      gl.framebufferTexture2D(
        this.target,
        this.stencil ? gl.DEPTH_STENCIL_ATTACHMENT : gl.DEPTH_ATTACHMENT,
        gl.TEXTURE_2D,
        this.depthTexture.texture,
        0,
      );
    }
    for (const [rb, storage] of /** @type {[WebGLRenderbuffer | undefined, number][]} */ ([
      [this.depthBuffer, gl.DEPTH_COMPONENT16],
      [this.stencilBuffer, gl.STENCIL_INDEX8],
      [this.depthStencilBuffer, gl.DEPTH_STENCIL],
    ])) {
      if (!rb) continue;
      gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, storage, width, height);
    }
    gl.renderer.bindFramebuffer({ target: this.target });
  }

  /**
   * Deletes the framebuffer, its textures and renderbuffers.
   */
  remove() {
    const gl = this.gl;
    if (gl.renderer.state.framebuffer === this.buffer) gl.renderer.bindFramebuffer({ target: this.target });
    for (const tex of this.textures) tex.remove();
    if (this.depthTexture) this.depthTexture.remove();
    for (const rb of [this.depthBuffer, this.stencilBuffer, this.depthStencilBuffer])
      if (rb) gl.deleteRenderbuffer(rb);
    gl.deleteFramebuffer(this.buffer);
  }
}
