// The renderer: creates the context with its state cache (GLState.js), keeps the registry of
// live GL resources that are rebuilt after a context loss (ResourceRegistry.js), and draws a
// scene: update matrices, collect, cull and sort the meshes (RenderList.js), draw them.
// OGL 1.0.11-compatible API.
import { GLState } from './GLState.js';
import { ResourceRegistry } from './ResourceRegistry.js';
import { RenderList } from './RenderList.js';
import { describe } from '../math/describe.js';

/**
 * The WebGL context as gyrogl uses it: a WebGL 2 or WebGL 1 context with a back-reference
 * to its {@link Renderer} (as OGL has). Besides adding `renderer`, gyrogl wraps seven of this
 * context's methods (gl.clearColor, clearDepth, clearStencil, colorMask, depthMask, blendColor
 * and lineWidth) to remember their values and set them again after a context loss.
 * @typedef {(WebGL2RenderingContext | WebGLRenderingContext) & {renderer: Renderer, canvas: HTMLCanvasElement}} GLContext
 */

/** @typedef {import('./GLState.js').RenderState} RenderState */
/** @typedef {import('./ResourceRegistry.js').Restorable} Restorable */

/**
 * Options of {@link Renderer}. The context attributes are passed to `getContext`.
 * @typedef {object} RendererOptions
 * @property {HTMLCanvasElement} [canvas] default: a new canvas element (in a browser; elsewhere, such as
 *   in Node, there is no document to make one, so pass a canvas)
 * @property {number} [width=300] CSS pixels
 * @property {number} [height=150] CSS pixels
 * @property {number} [dpr=1] device pixel ratio: the drawing buffer is width·dpr × height·dpr
 * @property {boolean} [alpha=false] the canvas has an alpha channel
 * @property {boolean} [depth=true] a depth buffer
 * @property {boolean} [stencil=false] a stencil buffer
 * @property {boolean} [antialias=false] multisampled drawing buffer
 * @property {boolean} [premultipliedAlpha=false] the canvas is composited as premultiplied alpha
 * @property {boolean} [preserveDrawingBuffer=false] keep the picture after it is shown (for readPixels and toDataURL)
 * @property {WebGLPowerPreference} [powerPreference='default'] which GPU the browser should pick
 * @property {boolean} [autoClear=true] clear colour/depth/stencil at the start of every render
 * @property {1 | 2} [webgl=2] 2 tries WebGL 2 first and falls back to WebGL 1; 1 uses WebGL 1 only
 */

let ID = 1;

/** A new canvas element, or an Error saying why there can be none. */
function newCanvas() {
  if (typeof document === 'undefined' || typeof document.createElement !== 'function') {
    throw new Error(
      'gyrogl Renderer: needs a canvas or a WebGL context, and there is no document here to create a canvas in ' +
        '(not a browser page?); pass options.canvas, a canvas element or an OffscreenCanvas',
    );
  }
  return document.createElement('canvas');
}
// render() binds the canvas with these.
const CANVAS = { buffer: null };

/**
 * Creates the WebGL context and draws scenes into it.
 *
 * Keeps one explicit state cache, {@link Renderer#state}; {@link Program} and {@link Texture}
 * change GL state only through the methods here, which skip calls that change nothing.
 * After a context loss it rebuilds every buffer, texture, program and render target, and sets
 * again what the program set on the context directly (gl.clearColor, clearDepth, clearStencil,
 * colorMask, depthMask, blendColor and lineWidth), so a program needs no handler of its own.
 * @example
 * const renderer = new Renderer({ canvas, width: 600, height: 400 });
 * const gl = renderer.gl;
 * gl.clearColor(1, 1, 1, 1);
 * renderer.render({ scene, camera });
 */
export class Renderer {
  /**
   * @param {RendererOptions} [options]
   * @throws {Error} when no canvas is given and there is no document to create one in (outside a
   *   browser), or when neither WebGL 2 nor WebGL 1 can be created.
   * @throws {TypeError} when `options.canvas` has no `getContext` method.
   */
  constructor({
    canvas = newCanvas(),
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
    if (!canvas || typeof canvas.getContext !== 'function') {
      throw new TypeError(
        `gyrogl Renderer: options.canvas is ${describe(canvas)}; expected a canvas element or an OffscreenCanvas (with getContext)`,
      );
    }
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

    /** The context and its state cache; the setters below forward to it. */
    this.glState = new GLState(
      canvas,
      { alpha, depth, stencil, antialias, premultipliedAlpha, preserveDrawingBuffer, powerPreference },
      webgl,
    );
    /** True when the context is WebGL 2. */
    this.isWebgl2 = this.glState.isWebgl2;
    /**
     * The WebGL context, with `gl.renderer` pointing back here.
     * @type {GLContext}
     */
    this.gl = this.glState.gl;
    this.gl.renderer = this;
    /**
     * The state cache (the same object for the renderer's whole life).
     * @type {RenderState}
     */
    this.state = this.glState.state;
    this.#adoptExtensions();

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
     * Called on 'webglcontextrestored', after every registered resource was re-created and the
     * direct settings (gl.clearColor and the like) were set again. GL state set on the context in
     * other ways (gl.enable called directly, say) is back at its defaults: set it again here.
     * @type {(() => void) | null}
     */
    this.onContextRestored = null;
    if (typeof canvas.addEventListener === 'function') {
      canvas.addEventListener('webglcontextlost', this.#onLost);
      canvas.addEventListener('webglcontextrestored', this.#onRestored);
    }
  }

  #resources = new ResourceRegistry();
  #renderList = new RenderList(this);
  // True while render() draws: a render started from inside a draw (into a RenderTarget
  // from onBeforeRender, say) collects into a list of its own.
  #rendering = false;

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

  // The extension objects and functions GLState fetched, as plain properties (OGL's, which
  // programs may read or replace); fetched again after a restore.
  #adoptExtensions() {
    const g = this.glState;
    /** Requested extensions by name (null when unsupported). @type {Record<string, any>} */
    this.extensions = g.extensions;
    /** Native (WebGL 2) or ANGLE_instanced_arrays version, or null. @type {Function | null} */
    this.vertexAttribDivisor = g.vertexAttribDivisor;
    /** gl.drawArraysInstanced (WebGL 2) or ANGLE_instanced_arrays' version, or null. @type {Function | null} */
    this.drawArraysInstanced = g.drawArraysInstanced;
    /** gl.drawElementsInstanced (WebGL 2) or ANGLE_instanced_arrays' version, or null. @type {Function | null} */
    this.drawElementsInstanced = g.drawElementsInstanced;
    /** Native (WebGL 2) or OES_vertex_array_object version, or null (then attributes are bound on every draw). @type {Function | null} */
    this.createVertexArray = g.createVertexArray;
    /** gl.bindVertexArray (WebGL 2) or OES_vertex_array_object's version, or null. @type {Function | null} */
    this.bindVertexArray = g.bindVertexArray;
    /** gl.deleteVertexArray (WebGL 2) or OES_vertex_array_object's version, or null. @type {Function | null} */
    this.deleteVertexArray = g.deleteVertexArray;
    /** gl.drawBuffers (WebGL 2) or WEBGL_draw_buffers' version, or null. @type {Function | null} */
    this.drawBuffers = g.drawBuffers;
  }

  /**
   * Adds a resource to the registry that {@link Renderer#restore} walks. Geometry, Program,
   * Texture and RenderTarget call this themselves; adding twice has no effect.
   * @param {Restorable} resource
   */
  addResource(resource) {
    this.#resources.add(resource);
  }

  /**
   * Takes a resource out of the registry (their remove() methods call this).
   * @param {Restorable} resource
   */
  removeResource(resource) {
    this.#resources.remove(resource);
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
    return this.#resources.list();
  }

  /**
   * Rebuilds everything after the context was restored: resets the state cache, enables the
   * extensions again, sets the direct settings again (gl.clearColor, clearDepth, clearStencil,
   * colorMask, depthMask, blendColor and lineWidth) and calls `restore()` on every registered
   * resource, so that buffers, textures, programs and framebuffers are made again from their
   * CPU copies. Runs by itself on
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
    this.glState.restoreContext();
    this.#adoptExtensions();
    this.#resources.restoreAll();
  }

  /**
   * Forgets every cached value and sets the cache to the defaults of a fresh context (the
   * `state` object keeps its identity). Call it after touching the context behind gyrogl's
   * back; {@link Renderer#restore} calls it after a context restore.
   * @returns {this}
   */
  resetState() {
    this.glState.resetState();
    return this;
  }

  /**
   * Sets the size in CSS pixels; the drawing buffer becomes width·dpr × height·dpr.
   * @param {number} width
   * @param {number} height
   * @example
   * addEventListener('resize', () => {
   *   renderer.setSize(innerWidth, innerHeight);
   *   camera.perspective({ aspect: innerWidth / innerHeight });
   * });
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
  setViewport(width, height, x, y) {
    this.glState.setViewport(width, height, x, y);
  }

  /**
   * Sets the scissor box (in drawing-buffer pixels). Enable gl.SCISSOR_TEST with {@link Renderer#enable}.
   * @param {number} width
   * @param {number} height
   * @param {number} [x=0]
   * @param {number} [y=0]
   */
  setScissor(width, height, x, y) {
    this.glState.setScissor(width, height, x, y);
  }

  /**
   * gl.enable, skipped when the capability is already enabled.
   * @param {number} id a capability such as gl.DEPTH_TEST
   */
  enable(id) {
    this.glState.enable(id);
  }

  /**
   * gl.disable, skipped when the capability is already disabled.
   * @param {number} id a capability such as gl.BLEND
   */
  disable(id) {
    this.glState.disable(id);
  }

  /**
   * gl.blendFunc, or gl.blendFuncSeparate when the alpha factors are given; skipped when unchanged.
   * @param {number} src
   * @param {number} dst
   * @param {number} [srcAlpha]
   * @param {number} [dstAlpha]
   */
  setBlendFunc(src, dst, srcAlpha, dstAlpha) {
    this.glState.setBlendFunc(src, dst, srcAlpha, dstAlpha);
  }

  /**
   * gl.blendEquation, or gl.blendEquationSeparate when modeAlpha is given; skipped when unchanged.
   * @param {number} [modeRGB=gl.FUNC_ADD]
   * @param {number} [modeAlpha]
   */
  setBlendEquation(modeRGB, modeAlpha) {
    this.glState.setBlendEquation(modeRGB, modeAlpha);
  }

  /**
   * gl.cullFace, skipped when unchanged.
   * @param {number} value gl.BACK, gl.FRONT or gl.FRONT_AND_BACK
   */
  setCullFace(value) {
    this.glState.setCullFace(value);
  }

  /**
   * gl.frontFace, skipped when unchanged.
   * @param {number} value gl.CCW or gl.CW
   */
  setFrontFace(value) {
    this.glState.setFrontFace(value);
  }

  /**
   * gl.depthMask, skipped when unchanged.
   * @param {boolean} value
   */
  setDepthMask(value) {
    this.glState.setDepthMask(value);
  }

  /**
   * gl.depthFunc, skipped when unchanged.
   * @param {number} value such as gl.LEQUAL
   */
  setDepthFunc(value) {
    this.glState.setDepthFunc(value);
  }

  /**
   * gl.stencilMask, skipped when unchanged.
   * @param {number} value
   */
  setStencilMask(value) {
    this.glState.setStencilMask(value);
  }

  /**
   * gl.stencilFunc, skipped when unchanged.
   * @param {number} [func=gl.ALWAYS]
   * @param {number} [ref=0]
   * @param {number} [mask=0xffffffff]
   */
  setStencilFunc(func, ref, mask) {
    this.glState.setStencilFunc(func, ref, mask);
  }

  /**
   * gl.stencilOp, skipped when unchanged.
   * @param {number} [stencilFail=gl.KEEP]
   * @param {number} [depthFail=gl.KEEP]
   * @param {number} [depthPass=gl.KEEP]
   */
  setStencilOp(stencilFail, depthFail, depthPass) {
    this.glState.setStencilOp(stencilFail, depthFail, depthPass);
  }

  /**
   * gl.activeTexture(gl.TEXTURE0 + value), skipped when unchanged.
   * @param {number} value texture unit index, 0-based
   */
  activeTexture(value) {
    this.glState.activeTexture(value);
  }

  /**
   * gl.bindFramebuffer, skipped when unchanged. Pass a {@link RenderTarget} (or anything with
   * `target` and `buffer`), or nothing to bind the canvas.
   * @param {{target?: number, buffer?: WebGLFramebuffer | null}} [options]
   */
  bindFramebuffer(options) {
    this.glState.bindFramebuffer(options);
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
    return this.glState.getExtension(extension, webgl2Func, extFunc);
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
    return this.#renderList.collect(scene, camera, frustumCull, sort, false);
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
   * @example
   * requestAnimationFrame(function frame(t) {
   *   mesh.rotation.y = t / 1000;
   *   renderer.render({ scene, camera });
   *   requestAnimationFrame(frame);
   * });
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
    const list = this.#renderList.collect(scene, camera, frustumCull, sort, reuse);
    // One options object per frame, not per mesh.
    /** @type {{camera: any, previous: any}} */
    const options = { camera, previous: null };
    this.#rendering = true;
    try {
      for (let i = 0; i < list.length; i++) {
        options.previous = i > 0 ? list[i - 1] : null;
        list[i].draw(options);
      }
    } finally {
      if (reuse) {
        this.#rendering = false;
        this.#renderList.release();
      }
    }
  }
}
