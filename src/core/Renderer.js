// The WebGL context, one explicit cache of the GL state, the draw loop (update matrices, cull,
// sort, draw), and the registry of live GL resources that rebuilds them after a context loss.
// OGL 1.0.11-compatible API.

/**
 * The WebGL context as gyrogl uses it: a WebGL 2 or WebGL 1 context with a back-reference
 * to its {@link Renderer} (the only property gyrogl adds to the context, as OGL does).
 * @typedef {(WebGL2RenderingContext | WebGLRenderingContext) & {renderer: Renderer, canvas: HTMLCanvasElement}} GLContext
 */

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
 *   copy for reading: {@link Renderer#enable} and {@link Renderer#disable} keep their own cache)
 */

/**
 * Options of {@link Renderer}. The context attributes are passed to `getContext`.
 * @typedef {object} RendererOptions
 * @property {HTMLCanvasElement} [canvas] default: a new canvas element
 * @property {number} [width=300] CSS pixels
 * @property {number} [height=150] CSS pixels
 * @property {number} [dpr=1] device pixel ratio: the drawing buffer is width·dpr × height·dpr
 * @property {boolean} [alpha=false]
 * @property {boolean} [depth=true]
 * @property {boolean} [stencil=false]
 * @property {boolean} [antialias=false]
 * @property {boolean} [premultipliedAlpha=false]
 * @property {boolean} [preserveDrawingBuffer=false]
 * @property {WebGLPowerPreference} [powerPreference='default']
 * @property {boolean} [autoClear=true] clear colour/depth/stencil at the start of every render
 * @property {1 | 2} [webgl=2] 2 tries WebGL 2 first and falls back to WebGL 1; 1 uses WebGL 1 only
 */

/**
 * An object that owns GL objects and can make them again from CPU copies: {@link Geometry},
 * {@link Program}, {@link Texture}, {@link RenderTarget}. They add themselves to their
 * renderer's registry when created and leave it in `remove()`.
 * @typedef {object} Restorable
 * @property {() => void} restore re-creates the GL objects (after a context restore)
 */

let ID = 1;
// render() binds the canvas with these.
const CANVAS = { buffer: null };

/**
 * Creates the WebGL context and draws scenes into it.
 *
 * Keeps one explicit state cache, {@link Renderer#state}; {@link Program} and {@link Texture}
 * change GL state only through the methods here, which skip calls that change nothing.
 * @example
 * const renderer = new Renderer({ canvas, width: 600, height: 400 });
 * const gl = renderer.gl;
 * gl.clearColor(1, 1, 1, 1);
 * renderer.render({ scene, camera });
 */
export class Renderer {
  /**
   * @param {RendererOptions} [options]
   * @throws {Error} when neither WebGL 2 nor WebGL 1 can be created.
   */
  constructor({
    canvas = document.createElement('canvas'),
    width = 300,
    height = 150,
    dpr = 1,
    alpha = false,
    depth = true,
    stencil = false,
    antialias = false,
    premultipliedAlpha = false,
    preserveDrawingBuffer = false,
    powerPreference = 'default',
    autoClear = true,
    webgl = 2,
  } = {}) {
    /** @type {WebGLContextAttributes} */
    const attributes = {
      alpha,
      depth,
      stencil,
      antialias,
      premultipliedAlpha,
      preserveDrawingBuffer,
      powerPreference,
    };
    /** Device pixel ratio. */
    this.dpr = dpr;
    /** Whether the context has an alpha channel. */
    this.alpha = alpha;
    /** Whether render() clears the colour buffer. */
    this.color = true;
    /** Whether the context has (and render() clears) a depth buffer. */
    this.depth = depth;
    /** Whether the context has (and render() clears) a stencil buffer. */
    this.stencil = stencil;
    /** Whether the canvas is composited as premultiplied alpha (also picks the default blend function of transparent programs). */
    this.premultipliedAlpha = premultipliedAlpha;
    /** Whether render() clears before drawing unless told otherwise. */
    this.autoClear = autoClear;
    /** Unique id. */
    this.id = ID++;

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
     * The WebGL context, with `gl.renderer` pointing back here.
     * @type {GLContext}
     */
    this.gl = /** @type {GLContext} */ (context);
    this.gl.renderer = this;

    /** Requested extensions by name (null when unsupported). @type {Record<string, any>} */
    this.extensions = {};

    /** @type {RenderState} */
    this.state = null;
    this.resetState();
    this.initExtensions();

    const aniso = this.getExtension('EXT_texture_filter_anisotropic');
    /** Device limits. */
    this.parameters = {
      /** @type {number} */
      maxTextureUnits: this.gl.getParameter(this.gl.MAX_COMBINED_TEXTURE_IMAGE_UNITS),
      /** @type {number} */
      maxAnisotropy: aniso ? this.gl.getParameter(aniso.MAX_TEXTURE_MAX_ANISOTROPY_EXT) : 0,
    };

    /** Width in CSS pixels. @type {number} */
    this.width = width;
    /** Height in CSS pixels. @type {number} */
    this.height = height;
    this.setSize(width, height);

    /** True from 'webglcontextlost' until the context is restored; render() does nothing meanwhile. */
    this.isContextLost = false;
    /** How many times the context has been restored. GL objects made before the latest restore are dead. */
    this.contextGeneration = 0;
    /**
     * Called on 'webglcontextlost', after rendering has stopped. @type {((event: Event) => void) | null}
     */
    this.onContextLost = null;
    /**
     * Called on 'webglcontextrestored', after every registered resource was re-created. GL state
     * set on the context directly (gl.clearColor, gl.colorMask, gl.lineWidth...) is not in the
     * state cache and is back at its defaults: set it again here. @type {(() => void) | null}
     */
    this.onContextRestored = null;
    if (typeof canvas.addEventListener === 'function') {
      canvas.addEventListener('webglcontextlost', this.#onLost);
      canvas.addEventListener('webglcontextrestored', this.#onRestored);
    }
  }

  // The enable/disable cache. GL enums are sparse integer keys, which put a plain object into
  // V8's dictionary mode (about 17 ns a lookup, and every draw makes four); a Map takes ~2 ns.
  /** @type {Map<number, boolean>} */
  #capabilities = new Map();

  // Live resources. Weak references, so that an object dropped without remove() can still be
  // garbage-collected (with its GL objects), as it could without the registry.
  /** @type {Set<WeakRef<Restorable>>} */
  #resources = new Set();
  /** @type {WeakMap<Restorable, WeakRef<Restorable>>} */
  #refs = new WeakMap();
  #finalizer = new FinalizationRegistry((/** @type {WeakRef<Restorable>} */ ref) =>
    this.#resources.delete(ref),
  );

  /** @param {Event} event */
  #onLost = (event) => {
    // Without preventDefault the browser never restores the context.
    event.preventDefault();
    this.isContextLost = true;
    console.info('gyrogl Renderer: the WebGL context was lost; rendering pauses until it is restored');
    if (this.onContextLost) this.onContextLost(event);
  };

  #onRestored = () => {
    this.restore();
    if (this.onContextRestored) this.onContextRestored();
  };

  /** @private */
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
   * Adds a resource to the registry that {@link Renderer#restore} walks. Geometry, Program,
   * Texture and RenderTarget call this themselves; adding twice has no effect.
   * @param {Restorable} resource
   */
  addResource(resource) {
    if (this.#refs.has(resource)) return;
    const ref = new WeakRef(resource);
    this.#refs.set(resource, ref);
    this.#resources.add(ref);
    this.#finalizer.register(resource, ref, ref);
  }

  /**
   * Takes a resource out of the registry (their remove() methods call this).
   * @param {Restorable} resource
   */
  removeResource(resource) {
    const ref = this.#refs.get(resource);
    if (!ref) return;
    this.#refs.delete(resource);
    this.#resources.delete(ref);
    this.#finalizer.unregister(ref);
  }

  /**
   * How many resources are registered: created and not removed (nor garbage-collected).
   * @type {number}
   */
  get resourceCount() {
    return this.#resources.size;
  }

  /**
   * The registered resources, in the order they were added. Allocates a new array.
   * @returns {Restorable[]}
   */
  getResources() {
    const list = [];
    for (const ref of this.#resources) {
      const resource = ref.deref();
      if (resource) list.push(resource);
    }
    return list;
  }

  /**
   * Rebuilds everything after the context was restored: resets the state cache, enables the
   * extensions again and calls `restore()` on every registered resource, so that buffers,
   * textures, programs and framebuffers are made again from their CPU copies. Runs by itself on
   * 'webglcontextrestored'; call it only if you handle that event yourself. Contents that exist
   * only on the GPU (what was drawn into a RenderTarget) are not kept: draw them again.
   * A resource that fails to restore is reported with console.error; the others still restore.
   * Does nothing while the context is still lost.
   */
  restore() {
    // Nothing can be made while the context is still gone; the restored event comes later.
    if (this.gl.isContextLost()) return;
    this.contextGeneration++;
    this.isContextLost = false;
    this.resetState();
    const requested = Object.keys(this.extensions);
    this.extensions = {};
    this.initExtensions();
    // Extensions the program asked for later (anisotropic filtering...) must be enabled again too.
    for (const name of requested) this.getExtension(name);
    for (const resource of this.getResources()) {
      try {
        resource.restore();
      } catch (err) {
        console.error('gyrogl Renderer: a resource could not be restored after the context loss:', err);
      }
    }
  }

  /**
   * Forgets every cached value and sets the cache to the defaults of a fresh context (the
   * `state` object keeps its identity). Call it after touching the context behind gyrogl's
   * back; {@link Renderer#restore} calls it after a context restore.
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
   * Sets the size in CSS pixels; the drawing buffer becomes width·dpr × height·dpr.
   * @param {number} width
   * @param {number} height
   */
  setSize(width, height) {
    this.width = width;
    this.height = height;
    const canvas = this.gl.canvas;
    canvas.width = Math.round(width * this.dpr);
    canvas.height = Math.round(height * this.dpr);
    // OffscreenCanvas has no style.
    if (canvas.style) {
      canvas.style.width = width + 'px';
      canvas.style.height = height + 'px';
    }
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
   * gl.cullFace, skipped when unchanged.
   * @param {number} value gl.BACK, gl.FRONT or gl.FRONT_AND_BACK
   */
  setCullFace(value) {
    if (this.state.cullFace === value) return;
    this.state.cullFace = value;
    this.gl.cullFace(value);
  }

  /**
   * gl.frontFace, skipped when unchanged.
   * @param {number} value gl.CCW or gl.CW
   */
  setFrontFace(value) {
    if (this.state.frontFace === value) return;
    this.state.frontFace = value;
    this.gl.frontFace(value);
  }

  /**
   * gl.depthMask, skipped when unchanged.
   * @param {boolean} value
   */
  setDepthMask(value) {
    if (this.state.depthMask === value) return;
    this.state.depthMask = value;
    this.gl.depthMask(value);
  }

  /**
   * gl.depthFunc, skipped when unchanged.
   * @param {number} value such as gl.LEQUAL
   */
  setDepthFunc(value) {
    if (this.state.depthFunc === value) return;
    this.state.depthFunc = value;
    this.gl.depthFunc(value);
  }

  /**
   * gl.stencilMask, skipped when unchanged.
   * @param {number} value
   */
  setStencilMask(value) {
    if (this.state.stencilMask === value) return;
    this.state.stencilMask = value;
    this.gl.stencilMask(value);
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
    if (this.state.activeTextureUnit === value) return;
    this.state.activeTextureUnit = value;
    this.gl.activeTexture(this.gl.TEXTURE0 + value);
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

  /**
   * Sort order of opaque meshes: renderOrder, then program (fewer switches), then front to back.
   * @param {any} a
   * @param {any} b
   * @returns {number}
   */
  sortOpaque(a, b) {
    if (a.renderOrder !== b.renderOrder) return a.renderOrder - b.renderOrder;
    if (a.program.id !== b.program.id) return a.program.id - b.program.id;
    if (a.zDepth !== b.zDepth) return a.zDepth - b.zDepth;
    return b.id - a.id;
  }

  /**
   * Sort order of transparent, depth-tested meshes: renderOrder, then back to front.
   * @param {any} a
   * @param {any} b
   * @returns {number}
   */
  sortTransparent(a, b) {
    if (a.renderOrder !== b.renderOrder) return a.renderOrder - b.renderOrder;
    if (a.zDepth !== b.zDepth) return b.zDepth - a.zDepth;
    return b.id - a.id;
  }

  /**
   * Sort order of transparent meshes without depth test ("UI"): renderOrder, then program.
   * @param {any} a
   * @param {any} b
   * @returns {number}
   */
  sortUI(a, b) {
    if (a.renderOrder !== b.renderOrder) return a.renderOrder - b.renderOrder;
    if (a.program.id !== b.program.id) return a.program.id - b.program.id;
    return b.id - a.id;
  }

  /**
   * The meshes render() draws, in order: visible (a hidden node hides its subtree), drawable,
   * not frustum-culled, then sorted into opaque, transparent and UI groups.
   * @param {{scene: import('./Transform.js').Transform, camera?: import('./Camera.js').Camera, frustumCull: boolean, sort: boolean}} options
   * @returns {any[]} the meshes, in a new array
   */
  getRenderList({ scene, camera, frustumCull, sort }) {
    return this.#collect(scene, camera, frustumCull, sort, false);
  }

  // The list render() fills, reused so that a frame makes no array (a render started from
  // inside a draw, e.g. into a RenderTarget from onBeforeRender, makes its own).
  /** @type {any[]} */
  #list = [];
  #rendering = false;

  // Opaque, then transparent, then UI meshes, each group in the order of its sort method.
  /** @type {(a: any, b: any) => number} */
  #compare = (a, b) => {
    const group = renderGroup(a);
    const other = renderGroup(b);
    if (group !== other) return group - other;
    if (group === 0) return this.sortOpaque(a, b);
    return group === 1 ? this.sortTransparent(a, b) : this.sortUI(a, b);
  };

  /**
   * getRenderList into the reused list, or a new one.
   * @param {import('./Transform.js').Transform} scene
   * @param {import('./Camera.js').Camera | undefined} camera
   * @param {boolean} frustumCull
   * @param {boolean} sort
   * @param {boolean} reuse
   * @returns {any[]}
   */
  #collect(scene, camera, frustumCull, sort, reuse) {
    const cull = !!(camera && frustumCull);
    if (cull) camera.updateFrustum();
    const list = reuse ? this.#list : [];
    const count = collectVisible(scene, cull ? camera : null, list, 0);
    // Shorter only: setting the length of an array V8 then trims its storage.
    if (list.length !== count) list.length = count;
    if (!sort) return list;
    const pv = camera ? camera.projectionViewMatrix : null;
    for (let i = 0; i < count; i++) {
      const node = list[i];
      node.zDepth = 0;
      // Depth only matters when nothing else decides the order.
      if (node.renderOrder !== 0 || !node.program.depthTest || !pv) continue;
      // Clip-space z / w of the world-space origin of the mesh.
      const m = node.worldMatrix;
      const x = m[12];
      const y = m[13];
      const z = m[14];
      const w = pv[3] * x + pv[7] * y + pv[11] * z + pv[15] || 1;
      node.zDepth = (pv[2] * x + pv[6] * y + pv[10] * z + pv[14]) / w;
    }
    // A frame's order is mostly the last frame's, and Array#sort copies the array even then.
    for (let i = 1; i < count; i++) {
      if (this.#compare(list[i - 1], list[i]) > 0) {
        list.sort(this.#compare);
        break;
      }
    }
    return list;
  }

  /**
   * Draws a scene: binds the canvas (or `target`), clears, updates the scene graph's matrices
   * and the camera's, then draws every visible mesh.
   * @param {object} options
   * @param {import('./Transform.js').Transform} options.scene root of the scene graph
   * @param {import('./Camera.js').Camera} [options.camera] without it, meshes draw with the uniforms they have
   * @param {import('./RenderTarget.js').RenderTarget | null} [options.target=null] draw into this instead of the canvas
   * @param {boolean} [options.update=true] update the scene's world matrices
   * @param {boolean} [options.sort=true] sort opaque / transparent / UI
   * @param {boolean} [options.frustumCull=true] skip meshes outside the camera's frustum
   * @param {boolean} [options.clear] clear first; default: {@link Renderer#autoClear}
   * While the context is lost, render() returns at once and draws nothing.
   */
  render({ scene, camera, target = null, update = true, sort = true, frustumCull = true, clear }) {
    const gl = this.gl;
    // The loss event may still be on its way when the context is already gone.
    if (this.isContextLost || gl.isContextLost()) return;
    if (target === null) {
      this.bindFramebuffer(CANVAS);
      this.setViewport(this.gl.canvas.width, this.gl.canvas.height);
    } else {
      this.bindFramebuffer(target);
      this.setViewport(target.width, target.height);
    }

    if (clear || (this.autoClear && clear !== false)) {
      const clearDepth = this.depth && (!target || target.depth);
      const clearStencil = this.stencil && (!target || target.stencil);
      // gl.clear obeys the write masks, so make sure they let the clear through.
      if (clearDepth) this.setDepthMask(true);
      if (clearStencil) this.setStencilMask(0xff);
      gl.clear(
        (this.color ? gl.COLOR_BUFFER_BIT : 0) |
          (clearDepth ? gl.DEPTH_BUFFER_BIT : 0) |
          (clearStencil ? gl.STENCIL_BUFFER_BIT : 0),
      );
    }

    if (update) scene.updateMatrixWorld();
    // The camera need not be part of the scene graph.
    if (camera) camera.updateMatrixWorld();

    const reuse = !this.#rendering;
    const list = this.#collect(scene, camera, frustumCull, sort, reuse);
    // One options object per frame, not per mesh.
    const options = { camera };
    this.#rendering = true;
    try {
      for (let i = 0; i < list.length; i++) list[i].draw(options);
    } finally {
      if (reuse) {
        this.#rendering = false;
        // The reused list must not keep removed meshes alive until the next render.
        list.fill(null);
      }
    }
  }
}

/**
 * Appends the drawable, visible, not culled meshes of a subtree to `list` from index `count`.
 * @param {any} node
 * @param {import('./Camera.js').Camera | null} camera frustum-culls when given
 * @param {any[]} list
 * @param {number} count
 * @returns {number} the new count
 */
function collectVisible(node, camera, list, count) {
  if (!node.visible) return count;
  if (
    typeof node.draw === 'function' &&
    !(camera && node.frustumCulled && !camera.frustumIntersectsMesh(node))
  ) {
    list[count++] = node;
  }
  const children = node.children;
  for (let i = 0; i < children.length; i++) count = collectVisible(children[i], camera, list, count);
  return count;
}

/**
 * 0 for opaque meshes, 1 for transparent depth-tested ones, 2 for transparent ones without
 * depth test ("UI").
 * @param {any} node
 * @returns {number}
 */
function renderGroup(node) {
  const program = node.program;
  return !program.transparent ? 0 : program.depthTest ? 1 : 2;
}
