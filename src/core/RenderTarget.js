// An offscreen framebuffer with colour texture(s) and a depth/stencil attachment, for
// renderer.render({target}). OGL 1.0.11-compatible API, plus restore() after a context loss.
import { checkContext } from './checkContext.js';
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
    checkContext('RenderTarget', gl);
    const r = gl.renderer;
    const g2 = /** @type {WebGL2RenderingContext} */ (/** @type {unknown} */ (gl));
    /** The context of the Renderer this target belongs to. @type {import('./Renderer.js').GLContext} */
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
    /** The depth renderbuffer, when `depth` without `stencil` or a depth texture. @type {WebGLRenderbuffer | undefined} */
    this.depthBuffer = undefined;
    /** The stencil renderbuffer, when `stencil` without `depth`. @type {WebGLRenderbuffer | undefined} */
    this.stencilBuffer = undefined;
    /** The combined depth-stencil renderbuffer, when both `depth` and `stencil`. @type {WebGLRenderbuffer | undefined} */
    this.depthStencilBuffer = undefined;
    /** The depth texture, with the `depthTexture` option (WebGL 2 or WEBGL_depth_texture). @type {Texture | undefined} */
    this.depthTexture = undefined;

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
      // The target restores its own textures: they must exist before it re-attaches them.
      r.removeResource?.(tex);
      this.textures.push(tex);
    }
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
      r.removeResource?.(this.depthTexture);
    }
    this.#generation = r.contextGeneration;
    try {
      this.attach();
    } catch (err) {
      this.remove();
      throw err;
    }
    r.addResource?.(this);
  }

  // The renderer's contextGeneration when the framebuffer was made: older ones belong to a lost context.
  #generation = 0;

  /**
   * Allocates the textures, makes the renderbuffers and attaches everything to `buffer`.
   * @private
   * @throws {Error} when the framebuffer is incomplete
   */
  attach() {
    const gl = this.gl;
    const r = gl.renderer;
    const target = this.target;
    r.bindFramebuffer(this);
    const drawBuffers = [];
    for (let i = 0; i < this.textures.length; i++) {
      const tex = this.textures[i];
      tex.update();
      gl.framebufferTexture2D(target, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, tex.texture, 0);
      drawBuffers.push(gl.COLOR_ATTACHMENT0 + i);
    }
    if (drawBuffers.length > 1) r.drawBuffers(drawBuffers);

    if (this.depthTexture) {
      this.depthTexture.update();
      gl.framebufferTexture2D(
        target,
        this.stencil ? gl.DEPTH_STENCIL_ATTACHMENT : gl.DEPTH_ATTACHMENT,
        gl.TEXTURE_2D,
        this.depthTexture.texture,
        0,
      );
    } else if (this.depth && !this.stencil) {
      this.depthBuffer = this.attachRenderbuffer(gl.DEPTH_COMPONENT16, gl.DEPTH_ATTACHMENT);
    } else if (this.stencil && !this.depth) {
      this.stencilBuffer = this.attachRenderbuffer(gl.STENCIL_INDEX8, gl.STENCIL_ATTACHMENT);
    } else if (this.depth && this.stencil) {
      this.depthStencilBuffer = this.attachRenderbuffer(gl.DEPTH_STENCIL, gl.DEPTH_STENCIL_ATTACHMENT);
    }

    const status = gl.checkFramebufferStatus(target);
    r.bindFramebuffer({ target });
    // A lost context reports every framebuffer as unsupported; restore() attaches again.
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) {
      throw new Error(
        `gyrogl RenderTarget: framebuffer incomplete (status 0x${status.toString(16)}) for ${this.width}×${this.height}`,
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
   * Makes the framebuffer, its textures and renderbuffers again, at the current size, and
   * attaches them. The renderer calls it after a context restore (the picture that was drawn
   * into the target is gone: draw it again); called by hand on a live context it deletes the
   * current GL objects first, and after {@link RenderTarget#remove} it brings the target back
   * (and into the registry).
   * @throws {Error} when the framebuffer is incomplete
   */
  restore() {
    const gl = this.gl;
    const r = gl.renderer;
    if (this.#generation === r.contextGeneration) this.deleteGLObjects();
    else if (r.state.framebuffer === this.buffer) r.state.framebuffer = null;
    this.buffer = gl.createFramebuffer();
    this.depthBuffer = this.stencilBuffer = this.depthStencilBuffer = undefined;
    for (const tex of this.textures) {
      tex.restore();
      r.removeResource?.(tex);
    }
    if (this.depthTexture) {
      this.depthTexture.restore();
      r.removeResource?.(this.depthTexture);
    }
    this.#generation = r.contextGeneration;
    this.attach();
    r.addResource?.(this);
  }

  /**
   * Deletes the framebuffer, its textures and renderbuffers and takes the target out of the
   * renderer's registry. Calling it twice is harmless.
   */
  remove() {
    const r = this.gl.renderer;
    if (this.#generation === r.contextGeneration) this.deleteGLObjects();
    for (const tex of this.textures) tex.remove();
    if (this.depthTexture) this.depthTexture.remove();
    this.buffer = null;
    this.depthBuffer = this.stencilBuffer = this.depthStencilBuffer = undefined;
    r.removeResource?.(this);
  }

  /** @private */
  deleteGLObjects() {
    const gl = this.gl;
    if (gl.renderer.state.framebuffer === this.buffer) gl.renderer.bindFramebuffer({ target: this.target });
    for (const rb of [this.depthBuffer, this.stencilBuffer, this.depthStencilBuffer])
      if (rb) gl.deleteRenderbuffer(rb);
    if (this.buffer) gl.deleteFramebuffer(this.buffer);
  }
}
