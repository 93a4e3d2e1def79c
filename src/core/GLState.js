// The WebGL context and one explicit cache of its state: every setter skips a GL call that
// would change nothing. Also records the few settings programs make on the context directly
// (gl.clearColor...), so that a restored context gets them back. Used by Renderer.

/**
 * The cached GL state. Every field mirrors what was last sent to the context, so a setter
 * can skip a call that would not change anything. Initial values are the WebGL defaults of a
 * fresh context (not guesses), so the first call that changes a value is never skipped.
 * @typedef {object} RenderState
 * @property {{src: number, dst: number, srcAlpha?: number, dstAlpha?: number}} blendFunc
 * @property {{modeRGB: number, modeAlpha?: number}} blendEquation
 * @property {number} cullFace gl.BACK, gl.FRONT or gl.FRONT_AND_BACK
 * @property {number} frontFace gl.CCW or gl.CW
 * @property {boolean} depthMask
 * @property {number} depthFunc
 * @property {number} stencilMask
 * @property {number} stencilFunc
 * @property {number} stencilRef
 * @property {number} stencilFuncMask
 * @property {number} stencilFail
 * @property {number} stencilDepthFail
 * @property {number} stencilDepthPass
 * @property {boolean} premultiplyAlpha UNPACK_PREMULTIPLY_ALPHA_WEBGL
 * @property {boolean} flipY UNPACK_FLIP_Y_WEBGL
 * @property {number} unpackAlignment UNPACK_ALIGNMENT
 * @property {WebGLFramebuffer | null} framebuffer
 * @property {{x: number, y: number, width: number | null, height: number | null}} viewport
 * @property {{x: number, y: number, width: number | null, height: number | null}} scissor
 * @property {number[]} textureUnits texture id bound to each unit
 * @property {number} activeTextureUnit unit index (0-based, not gl.TEXTURE0 + i)
 * @property {WebGLBuffer | null} boundBuffer the ARRAY_BUFFER binding
 * @property {string | null} currentGeometry key of the bound vertex array object
 * @property {number | null} currentProgram id of the program in use
 * @property {Map<WebGLUniformLocation, any>} uniformLocations unused by gyrogl (uniform values are cached per Program); kept for OGL compatibility
 * @property {Record<number, boolean>} capabilities enabled/disabled capabilities, by GL enum (a
 *   copy for reading: {@link GLState#enable} and {@link GLState#disable} keep their own cache)
 */

/**
 * Context settings that programs make on the context directly, as the lesson does with
 * `gl.clearColor(1, 1, 1, 1)` right after creating the renderer, and that gyrogl's cache
 * does not cover. A lost context forgets them, and a program written that way has no
 * handler to set them again, so {@link GLState} wraps these methods of its own context
 * object to remember their last arguments (the only properties gyrogl adds to the context
 * besides OGL's `gl.renderer`), and {@link GLState#replayDirectState} sets them again on the
 * restored context. depthMask is also in the state cache: its wrapper keeps the cache in step.
 * @type {readonly string[]}
 */
export const DIRECT_SETTERS = [
  'clearColor',
  'clearDepth',
  'clearStencil',
  'colorMask',
  'depthMask',
  'blendColor',
  'lineWidth',
];

/**
 * Creates the WebGL context and keeps the explicit cache of its state ({@link GLState#state}).
 * {@link Renderer} owns one and exposes its setters; {@link Program} and {@link Texture}
 * change GL state only through them.
 */
export class GLState {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {WebGLContextAttributes} attributes passed to `getContext`
   * @param {1 | 2} webgl 2 tries WebGL 2 first and falls back to WebGL 1; 1 uses WebGL 1 only
   * @throws {Error} when neither WebGL 2 nor WebGL 1 can be created.
   */
  constructor(canvas, attributes, webgl) {
    const tried = [];
    let context = null;
    if (webgl === 2) {
      tried.push('webgl2');
      context = canvas.getContext('webgl2', attributes);
    }
    /** True when the context is WebGL 2. */
    this.isWebgl2 = !!context;
    if (!context) {
      tried.push('webgl');
      context = canvas.getContext('webgl', attributes);
    }
    if (!context) {
      throw new Error(`gyrogl Renderer: WebGL is not available in this browser (tried ${tried.join(', ')})`);
    }
    /**
     * The WebGL context.
     * @type {import('./Renderer.js').GLContext}
     */
    this.gl = /** @type {import('./Renderer.js').GLContext} */ (context);
    /** Requested extensions by name (null when unsupported); a new object after a restore. @type {Record<string, any>} */
    this.extensions = {};
    /** @type {RenderState} */
    this.state = null;
    this.resetState();
    this.initExtensions();
    this.#recordDirectSetters();
  }

  // The enable/disable cache, keyed by GL enum. A Map rather than a plain object, because
  // sparse integer keys make object lookups slow (measured: docs/performance.md#glstate-map).
  /** @type {Map<number, boolean>} */
  #capabilities = new Map();

  // Last arguments of each DIRECT_SETTERS method called, by name.
  /** @type {Map<string, any[]>} */
  #direct = new Map();

  #recordDirectSetters() {
    const gl = /** @type {any} */ (this.gl);
    for (const name of DIRECT_SETTERS) {
      const native = gl[name];
      const last = [];
      // Four parameters, not a rest array, so a call allocates nothing; WebIDL ignores the
      // arguments a method does not take.
      gl[name] = (a, b, c, d) => {
        last[0] = a;
        last[1] = b;
        last[2] = c;
        last[3] = d;
        this.#direct.set(name, last);
        if (name === 'depthMask') this.state.depthMask = a;
        native.call(gl, a, b, c, d);
      };
    }
  }

  /**
   * Brings the cache and the extensions back on a restored context: the cache to a fresh
   * context's defaults, every extension fetched again (also those the program asked for
   * later, such as anisotropic filtering), then the direct settings replayed.
   */
  restoreContext() {
    this.resetState();
    const requested = Object.keys(this.extensions);
    this.extensions = {};
    this.initExtensions();
    for (const name of requested) this.getExtension(name);
    this.replayDirectState();
  }

  /**
   * Sets the direct settings ({@link DIRECT_SETTERS}: gl.clearColor, clearDepth, clearStencil,
   * colorMask, depthMask, blendColor, lineWidth) to their last values again. Renderer#restore
   * calls it on a restored context, after {@link GLState#resetState}.
   */
  replayDirectState() {
    const gl = /** @type {any} */ (this.gl);
    for (const [name, last] of this.#direct) gl[name](last[0], last[1], last[2], last[3]);
  }

  /**
   * Enables the extensions gyrogl uses up front and fetches the instancing, vertex-array and
   * draw-buffers functions (again after a restore).
   */
  initExtensions() {
    // The same extensions OGL enables up front, so that float and compressed formats work alike.
    if (this.isWebgl2) {
      this.getExtension('EXT_color_buffer_float');
      this.getExtension('OES_texture_float_linear');
    } else {
      for (const name of [
        'OES_texture_float',
        'OES_texture_float_linear',
        'OES_texture_half_float',
        'OES_texture_half_float_linear',
        'OES_element_index_uint',
        'OES_standard_derivatives',
        'EXT_sRGB',
        'WEBGL_depth_texture',
        'WEBGL_draw_buffers',
      ]) {
        this.getExtension(name);
      }
    }
    for (const name of [
      'WEBGL_compressed_texture_astc',
      'EXT_texture_compression_bptc',
      'WEBGL_compressed_texture_s3tc',
      'WEBGL_compressed_texture_etc1',
      'WEBGL_compressed_texture_pvrtc',
      'WEBKIT_WEBGL_compressed_texture_pvrtc',
    ]) {
      this.getExtension(name);
    }

    /** Native (WebGL 2) or ANGLE_instanced_arrays version, or null. @type {Function | null} */
    this.vertexAttribDivisor = this.getExtension(
      'ANGLE_instanced_arrays',
      'vertexAttribDivisor',
      'vertexAttribDivisorANGLE',
    );
    /** @type {Function | null} */
    this.drawArraysInstanced = this.getExtension(
      'ANGLE_instanced_arrays',
      'drawArraysInstanced',
      'drawArraysInstancedANGLE',
    );
    /** @type {Function | null} */
    this.drawElementsInstanced = this.getExtension(
      'ANGLE_instanced_arrays',
      'drawElementsInstanced',
      'drawElementsInstancedANGLE',
    );
    /** Native (WebGL 2) or OES_vertex_array_object version, or null (then attributes are bound on every draw). @type {Function | null} */
    this.createVertexArray = this.getExtension(
      'OES_vertex_array_object',
      'createVertexArray',
      'createVertexArrayOES',
    );
    /** @type {Function | null} */
    this.bindVertexArray = this.getExtension(
      'OES_vertex_array_object',
      'bindVertexArray',
      'bindVertexArrayOES',
    );
    /** @type {Function | null} */
    this.deleteVertexArray = this.getExtension(
      'OES_vertex_array_object',
      'deleteVertexArray',
      'deleteVertexArrayOES',
    );
    /** @type {Function | null} */
    this.drawBuffers = this.getExtension('WEBGL_draw_buffers', 'drawBuffers', 'drawBuffersWEBGL');
  }

  /**
   * Forgets every cached value and sets the cache to the defaults of a fresh context (the
   * `state` object keeps its identity).
   * @returns {this}
   */
  resetState() {
    const gl = this.gl;
    // Geometry and Texture hold on to the state object: refill it rather than replace it.
    const fresh = {
      blendFunc: { src: gl.ONE, dst: gl.ZERO, srcAlpha: undefined, dstAlpha: undefined },
      blendEquation: { modeRGB: gl.FUNC_ADD, modeAlpha: undefined },
      cullFace: gl.BACK,
      frontFace: gl.CCW,
      depthMask: true,
      depthFunc: gl.LESS,
      stencilMask: 0xffffffff,
      stencilFunc: gl.ALWAYS,
      stencilRef: 0,
      stencilFuncMask: 0xffffffff,
      stencilFail: gl.KEEP,
      stencilDepthFail: gl.KEEP,
      stencilDepthPass: gl.KEEP,
      premultiplyAlpha: false,
      flipY: false,
      unpackAlignment: 4,
      framebuffer: null,
      viewport: { x: 0, y: 0, width: null, height: null },
      scissor: { x: 0, y: 0, width: null, height: null },
      textureUnits: [],
      activeTextureUnit: 0,
      boundBuffer: null,
      currentGeometry: null,
      currentProgram: null,
      uniformLocations: new Map(),
      // DITHER is the only capability a fresh context has enabled.
      capabilities: { [gl.DITHER]: true },
    };
    this.state = Object.assign(this.state || /** @type {RenderState} */ ({}), fresh);
    this.#capabilities.clear();
    this.#capabilities.set(gl.DITHER, true);
    return this;
  }

  /**
   * Sets the viewport (in drawing-buffer pixels), skipping the call if nothing changed.
   * @param {number} width
   * @param {number} height
   * @param {number} [x=0]
   * @param {number} [y=0]
   */
  setViewport(width, height, x = 0, y = 0) {
    const v = this.state.viewport;
    if (v.width === width && v.height === height && v.x === x && v.y === y) return;
    v.width = width;
    v.height = height;
    v.x = x;
    v.y = y;
    this.gl.viewport(x, y, width, height);
  }

  /**
   * Sets the scissor box (in drawing-buffer pixels). Enable gl.SCISSOR_TEST with {@link Renderer#enable}.
   * @param {number} width
   * @param {number} height
   * @param {number} [x=0]
   * @param {number} [y=0]
   */
  setScissor(width, height, x = 0, y = 0) {
    const s = this.state.scissor;
    if (s.width === width && s.height === height && s.x === x && s.y === y) return;
    s.width = width;
    s.height = height;
    s.x = x;
    s.y = y;
    this.gl.scissor(x, y, width, height);
  }

  /**
   * gl.enable, skipped when the capability is already enabled.
   * @param {number} id a capability such as gl.DEPTH_TEST
   */
  enable(id) {
    if (this.#capabilities.get(id) === true) return;
    this.gl.enable(id);
    this.#capabilities.set(id, true);
    this.state.capabilities[id] = true;
  }

  /**
   * gl.disable, skipped when the capability is already disabled.
   * @param {number} id a capability such as gl.BLEND
   */
  disable(id) {
    if (this.#capabilities.get(id) === false) return;
    this.gl.disable(id);
    this.#capabilities.set(id, false);
    this.state.capabilities[id] = false;
  }

  /**
   * gl.blendFunc, or gl.blendFuncSeparate when the alpha factors are given; skipped when unchanged.
   * @param {number} src
   * @param {number} dst
   * @param {number} [srcAlpha]
   * @param {number} [dstAlpha]
   */
  setBlendFunc(src, dst, srcAlpha, dstAlpha) {
    const b = this.state.blendFunc;
    if (b.src === src && b.dst === dst && b.srcAlpha === srcAlpha && b.dstAlpha === dstAlpha) return;
    b.src = src;
    b.dst = dst;
    b.srcAlpha = srcAlpha;
    b.dstAlpha = dstAlpha;
    if (srcAlpha !== undefined) this.gl.blendFuncSeparate(src, dst, srcAlpha, dstAlpha);
    else this.gl.blendFunc(src, dst);
  }

  /**
   * gl.blendEquation, or gl.blendEquationSeparate when modeAlpha is given; skipped when unchanged.
   * @param {number} [modeRGB=gl.FUNC_ADD]
   * @param {number} [modeAlpha]
   */
  setBlendEquation(modeRGB, modeAlpha) {
    modeRGB = modeRGB || this.gl.FUNC_ADD;
    const e = this.state.blendEquation;
    if (e.modeRGB === modeRGB && e.modeAlpha === modeAlpha) return;
    e.modeRGB = modeRGB;
    e.modeAlpha = modeAlpha;
    if (modeAlpha !== undefined) this.gl.blendEquationSeparate(modeRGB, modeAlpha);
    else this.gl.blendEquation(modeRGB);
  }

  /**
   * Records `value` under `key` of the cached state; false when the state already held it, so
   * that the GL call it stands for can be skipped.
   * @param {'cullFace' | 'frontFace' | 'depthMask' | 'depthFunc' | 'stencilMask' | 'activeTextureUnit'} key
   * @param {number | boolean} value
   * @returns {boolean}
   */
  _changes(key, value) {
    if (this.state[key] === value) return false;
    /** @type {any} */ (this.state)[key] = value;
    return true;
  }

  /**
   * gl.cullFace, skipped when unchanged.
   * @param {number} value gl.BACK, gl.FRONT or gl.FRONT_AND_BACK
   */
  setCullFace(value) {
    if (this._changes('cullFace', value)) this.gl.cullFace(value);
  }

  /**
   * gl.frontFace, skipped when unchanged.
   * @param {number} value gl.CCW or gl.CW
   */
  setFrontFace(value) {
    if (this._changes('frontFace', value)) this.gl.frontFace(value);
  }

  /**
   * gl.depthMask, skipped when unchanged.
   * @param {boolean} value
   */
  setDepthMask(value) {
    if (this._changes('depthMask', value)) this.gl.depthMask(value);
  }

  /**
   * gl.depthFunc, skipped when unchanged.
   * @param {number} value such as gl.LEQUAL
   */
  setDepthFunc(value) {
    if (this._changes('depthFunc', value)) this.gl.depthFunc(value);
  }

  /**
   * gl.stencilMask, skipped when unchanged.
   * @param {number} value
   */
  setStencilMask(value) {
    if (this._changes('stencilMask', value)) this.gl.stencilMask(value);
  }

  /**
   * gl.stencilFunc, skipped when unchanged.
   * @param {number} [func=gl.ALWAYS]
   * @param {number} [ref=0]
   * @param {number} [mask=0xffffffff]
   */
  setStencilFunc(func, ref, mask) {
    func = func || this.gl.ALWAYS;
    ref = ref || 0;
    mask = mask === undefined ? 0xffffffff : mask;
    const s = this.state;
    if (s.stencilFunc === func && s.stencilRef === ref && s.stencilFuncMask === mask) return;
    s.stencilFunc = func;
    s.stencilRef = ref;
    s.stencilFuncMask = mask;
    this.gl.stencilFunc(func, ref, mask);
  }

  /**
   * gl.stencilOp, skipped when unchanged.
   * @param {number} [stencilFail=gl.KEEP]
   * @param {number} [depthFail=gl.KEEP]
   * @param {number} [depthPass=gl.KEEP]
   */
  setStencilOp(stencilFail, depthFail, depthPass) {
    const gl = this.gl;
    stencilFail = stencilFail || gl.KEEP;
    depthFail = depthFail || gl.KEEP;
    depthPass = depthPass || gl.KEEP;
    const s = this.state;
    if (s.stencilFail === stencilFail && s.stencilDepthFail === depthFail && s.stencilDepthPass === depthPass)
      return;
    s.stencilFail = stencilFail;
    s.stencilDepthFail = depthFail;
    s.stencilDepthPass = depthPass;
    gl.stencilOp(stencilFail, depthFail, depthPass);
  }

  /**
   * gl.activeTexture(gl.TEXTURE0 + value), skipped when unchanged.
   * @param {number} value texture unit index, 0-based
   */
  activeTexture(value) {
    if (this._changes('activeTextureUnit', value)) this.gl.activeTexture(this.gl.TEXTURE0 + value);
  }

  /**
   * gl.bindFramebuffer, skipped when unchanged. Pass a {@link RenderTarget} (or anything with
   * `target` and `buffer`), or nothing to bind the canvas.
   * @param {{target?: number, buffer?: WebGLFramebuffer | null}} [options]
   */
  bindFramebuffer({ target = this.gl.FRAMEBUFFER, buffer = null } = {}) {
    if (this.state.framebuffer === buffer) return;
    this.state.framebuffer = buffer;
    this.gl.bindFramebuffer(target, buffer);
  }

  /**
   * Fetches an extension once and caches it. With `webgl2Func`, returns the native WebGL 2
   * method bound to the context when it exists, else the extension's `extFunc` bound to the
   * extension, else null.
   * @param {string} extension e.g. 'OES_vertex_array_object'
   * @param {string} [webgl2Func] e.g. 'createVertexArray'
   * @param {string} [extFunc] e.g. 'createVertexArrayOES'
   * @returns {any} the extension object, a bound function, or null when unsupported
   */
  getExtension(extension, webgl2Func, extFunc) {
    const gl = /** @type {any} */ (this.gl);
    if (webgl2Func && typeof gl[webgl2Func] === 'function') return gl[webgl2Func].bind(gl);
    if (!(extension in this.extensions)) this.extensions[extension] = gl.getExtension(extension);
    const ext = this.extensions[extension];
    if (!webgl2Func) return ext;
    if (!ext) return null;
    return ext[extFunc].bind(ext);
  }
}
