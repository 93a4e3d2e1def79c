// A linked vertex + fragment shader pair, its uniforms and its render state (depth, culling,
// blending). OGL 1.0.11-compatible API; compile and link failures throw instead of logging.

import { checkContext } from './checkContext.js';
import { describe } from '../math/describe.js';

let ID = 1;

// The uniform*v method that uploads each uniform type, by GL enum (WebGL 1 and 2 share the
// numbers); the non-square matrices exist in WebGL 2 only. Every type not listed is a sampler,
// set with uniform1iv to texture units.
/** @type {Record<number, string>} */
const SETTERS = {
  0x1406: 'uniform1fv', // FLOAT
  0x8b50: 'uniform2fv',
  0x8b51: 'uniform3fv',
  0x8b52: 'uniform4fv',
  0x1404: 'uniform1iv', // INT
  0x8b53: 'uniform2iv',
  0x8b54: 'uniform3iv',
  0x8b55: 'uniform4iv',
  0x8b56: 'uniform1iv', // BOOL
  0x8b57: 'uniform2iv',
  0x8b58: 'uniform3iv',
  0x8b59: 'uniform4iv',
  0x1405: 'uniform1uiv', // UNSIGNED_INT
  0x8dc6: 'uniform2uiv',
  0x8dc7: 'uniform3uiv',
  0x8dc8: 'uniform4uiv',
  0x8b5a: 'uniformMatrix2fv', // FLOAT_MAT2
  0x8b5b: 'uniformMatrix3fv',
  0x8b5c: 'uniformMatrix4fv',
  0x8b65: 'uniformMatrix2x3fv', // FLOAT_MAT2x3
  0x8b66: 'uniformMatrix2x4fv',
  0x8b67: 'uniformMatrix3x2fv',
  0x8b68: 'uniformMatrix3x4fv',
  0x8b69: 'uniformMatrix4x2fv',
  0x8b6a: 'uniformMatrix4x3fv',
};

/**
 * A uniform value as a Program accepts it: a number or boolean, an array-like of numbers
 * (Vec3, Mat4, Color, typed array...), an array of array-likes (flattened), a
 * {@link Texture}, or an array of Textures.
 * @typedef {number | boolean | ArrayLike<number> | ArrayLike<ArrayLike<number>> | import('./Texture.js').Texture | import('./Texture.js').Texture[]} UniformValue
 */

/**
 * What the program keeps about one active uniform.
 * @typedef {object} ActiveUniform
 * @property {WebGLActiveInfo} info name, type and array size as GL reports them
 * @property {string} name the full GL name, e.g. 'lights[0].color' or 'uArray[0]'
 * @property {string} uniformName the first name component, the key into `program.uniforms`
 * @property {string[]} nameComponents the other components, e.g. ['0', 'color']
 * @property {WebGLUniformLocation} location
 * @property {'f' | 'i' | 'u' | 's'} kind float, int/bool, unsigned or sampler
 * @property {string} setter name of the context's uniform*v method for the type
 * @property {boolean} matrix whether the setter takes the transpose argument
 * @property {Float32Array | Int32Array | Uint32Array | null} data the values last sent, as a typed
 *   array (null before the first upload): a value equal to them is not sent again
 * @property {Float32Array | Int32Array | Uint32Array | null} scratch reused buffer for flattened arrays of vectors
 */

/**
 * Options of {@link Program}.
 * @typedef {object} ProgramOptions
 * @property {string} vertex GLSL source of the vertex shader
 * @property {string} fragment GLSL source of the fragment shader
 * @property {Record<string, {value: UniformValue} | any>} [uniforms={}] `{name: {value}}`; arrays of structs as `{name: [{field: {value}}, ...]}`
 * @property {boolean} [transparent=false] draw after opaque meshes, with blending
 * @property {number | false | null} [cullFace=gl.BACK] face to cull, or false for none
 * @property {number} [frontFace=gl.CCW] winding of front faces, gl.CCW or gl.CW
 * @property {boolean} [depthTest=true] test depth while drawing
 * @property {boolean} [depthWrite=true] write depth while drawing
 * @property {number} [depthFunc=gl.LEQUAL] depth comparison
 */

/**
 * A shader program with its uniforms and render state.
 *
 * The matrix uniforms `modelMatrix`, `viewMatrix`, `modelViewMatrix`, `normalMatrix`,
 * `projectionMatrix` and `cameraPosition` are filled in by {@link Mesh#draw} from the camera.
 * Values are sent only when they differ from the last values sent to the same location.
 * @example
 * const program = new Program(gl, { vertex, fragment, uniforms: { tMap: { value: texture } } });
 */
export class Program {
  /**
   * @param {import('./Renderer.js').GLContext} gl the context of a {@link Renderer}
   * @param {ProgramOptions} options
   * @throws {Error} when a shader does not compile or the program does not link: the error has
   *   `stage` ('vertex', 'fragment' or 'link'), `log` (the info log) and `source` (the numbered
   *   lines around the first failing line), and the GL objects are already deleted.
   */
  constructor(
    gl,
    {
      vertex,
      fragment,
      uniforms = {},
      transparent = false,
      cullFace = gl && gl.BACK,
      frontFace = gl && gl.CCW,
      depthTest = true,
      depthWrite = true,
      depthFunc = gl && gl.LEQUAL,
    } = /** @type {ProgramOptions} */ ({}),
  ) {
    checkContext('Program', gl);
    /** The context of the Renderer this program belongs to. @type {import('./Renderer.js').GLContext} */
    this.gl = gl;
    /** Uniform values by name: `{name: {value}}`. The object is used as given (not copied). */
    this.uniforms = uniforms;
    /** Unique id. */
    this.id = ID++;

    /** Whether it is drawn after opaque meshes and blended. */
    this.transparent = transparent;
    /** Face to cull (gl.BACK, gl.FRONT, gl.FRONT_AND_BACK) or false/null for none. */
    this.cullFace = cullFace;
    /** Winding of front faces, gl.CCW or gl.CW. */
    this.frontFace = frontFace;
    /** Whether the depth test is on. */
    this.depthTest = depthTest;
    /** Whether depth is written. */
    this.depthWrite = depthWrite;
    /** Depth comparison. */
    this.depthFunc = depthFunc;
    /** Blend factors; `src` unset means no blending. @type {{src?: number, dst?: number, srcAlpha?: number, dstAlpha?: number}} */
    this.blendFunc = {};
    /** Blend equation; unset means gl.FUNC_ADD. @type {{modeRGB?: number, modeAlpha?: number}} */
    this.blendEquation = {};
    /** Stencil function; `func` unset means no stencil test. @type {{func?: number, ref?: number, mask?: number}} */
    this.stencilFunc = {};
    /** Stencil operations. @type {{stencilFail?: number, depthFail?: number, depthPass?: number}} */
    this.stencilOp = {};

    if (this.transparent) {
      if (gl.renderer.premultipliedAlpha) this.setBlendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      else this.setBlendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    }

    /** The compiled vertex shader (null once removed). @type {WebGLShader | null} */
    this.vertexShader = null;
    /** The compiled fragment shader (null once removed). @type {WebGLShader | null} */
    this.fragmentShader = null;
    /** The linked GL program (null once removed). @type {WebGLProgram | null} */
    this.program = null;
    /** Locations of the active uniforms, keyed by their info (OGL's shape). @type {Map<WebGLActiveInfo, WebGLUniformLocation>} */
    this.uniformLocations = new Map();
    /** Locations of the active attributes, keyed by their info. @type {Map<WebGLActiveInfo, number>} */
    this.attributeLocations = new Map();
    /** Attribute names by location, joined: programs with equal orders can share a vertex array object. */
    this.attributeOrder = '';
    /** Names of the active attributes (those with a location), for the draw loop. @type {string[]} */
    this.attributeNames = [];
    /** What is known of each active uniform, in the order GL lists them. @type {ActiveUniform[]} */
    this.activeUniforms = [];
    /** GLSL sources, kept so that {@link Program#restore} can rebuild the program. */
    this.sources = { vertex, fragment };

    // Names already warned about, so that a missing uniform warns once, not every frame.
    /** @type {Set<string>} */
    this._warned = new Set();

    this.setShaders({ vertex, fragment });
    gl.renderer.addResource?.(this);
  }

  // The renderer's contextGeneration when the GL program was made: older ones belong to a lost context.
  #generation = 0;

  // The active uniforms Mesh.draw sets per mesh (null where the shader has none), for
  // useAgain, and the list they were found in.
  /** @type {ActiveUniform | null} */
  #modelMatrix = null;
  /** @type {ActiveUniform | null} */
  #modelViewMatrix = null;
  /** @type {ActiveUniform | null} */
  #normalMatrix = null;
  /** @type {ActiveUniform[] | null} */
  #perMeshOf = null;

  // Whether the last use() or useAgain() drew with the front face swapped.
  #flipped = false;

  /**
   * Compiles and links new shader sources. On success the old GL objects are deleted and the
   * new ones take their place; on failure the new ones are deleted, the old program (if any)
   * stays in use, and an Error is thrown (see the constructor). While the context is lost
   * nothing can be compiled: the sources are kept and compiled when the context is restored.
   * @param {{vertex: string, fragment: string}} sources
   * @throws {Error}
   */
  setShaders({ vertex, fragment }) {
    const gl = this.gl;
    for (const [field, src] of /** @type {const} */ ([
      ['vertex', vertex],
      ['fragment', fragment],
    ])) {
      if (typeof src !== 'string' || src.trim() === '') {
        const message = `gyrogl Program: option '${field}' is ${describe(src)}; expected a non-empty GLSL source string`;
        throw typeof src === 'string' ? new RangeError(message) : new TypeError(message);
      }
    }

    if (gl.isContextLost()) {
      // A lost context reports every compile as failed; restore() compiles these sources.
      if (this.#generation === gl.renderer.contextGeneration) this.deleteGLObjects();
      else this.dropGLObjects();
      this.sources = { vertex, fragment };
      return;
    }

    const vs = compileShader(gl, gl.VERTEX_SHADER, vertex, 'vertex');
    let fs;
    try {
      fs = compileShader(gl, gl.FRAGMENT_SHADER, fragment, 'fragment');
    } catch (err) {
      gl.deleteShader(vs);
      throw err;
    }

    const program = gl.createProgram();
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const log = (gl.getProgramInfoLog(program) || '').trim();
      gl.deleteProgram(program);
      gl.deleteShader(vs);
      gl.deleteShader(fs);
      const err = new Error(`gyrogl Program: link failed: ${log || '(no info log)'}`);
      Object.assign(err, { stage: 'link', log, source: '' });
      throw err;
    }

    this.deleteGLObjects();
    this.vertexShader = vs;
    this.fragmentShader = fs;
    this.program = program;
    this.#generation = gl.renderer.contextGeneration;
    this.sources = { vertex, fragment };
    this.introspect();
  }

  /**
   * Reads the active uniforms and attributes of the linked program.
   * @private
   */
  introspect() {
    const gl = this.gl;
    const program = this.program;
    this.uniformLocations = new Map();
    this.activeUniforms = [];
    const numUniforms = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < numUniforms; i++) {
      const info = gl.getActiveUniform(program, i);
      const location = gl.getUniformLocation(program, info.name);
      // Uniforms in uniform blocks have no location.
      if (location === null) continue;
      this.uniformLocations.set(info, location);
      const parts = info.name.match(/\w+/g);
      const setter = SETTERS[info.type] || 'uniform1iv';
      /** @type {ActiveUniform} */
      const uniform = {
        info,
        name: info.name,
        uniformName: parts[0],
        nameComponents: parts.slice(1),
        location,
        kind: !SETTERS[info.type] ? 's' : setter.endsWith('fv') ? 'f' : setter.endsWith('uiv') ? 'u' : 'i',
        setter,
        matrix: setter.startsWith('uniformM'),
        data: null,
        scratch: null,
      };
      // OGL compatibility: its UniformInfo carries the name parts too.
      Object.assign(info, { uniformName: uniform.uniformName, nameComponents: uniform.nameComponents });
      this.activeUniforms.push(uniform);
    }

    this.attributeLocations = new Map();
    this.attributeNames = [];
    const order = [];
    const numAttribs = gl.getProgramParameter(program, gl.ACTIVE_ATTRIBUTES);
    for (let i = 0; i < numAttribs; i++) {
      const info = gl.getActiveAttrib(program, i);
      const location = gl.getAttribLocation(program, info.name);
      // Built-ins such as gl_VertexID have no location.
      if (location === -1) continue;
      order[location] = info.name;
      this.attributeLocations.set(info, location);
      this.attributeNames.push(info.name);
    }
    this.attributeOrder = order.join('');
  }

  /**
   * Turns blending on with these factors (and marks the program transparent).
   * @param {number} src
   * @param {number} dst
   * @param {number} [srcAlpha]
   * @param {number} [dstAlpha]
   */
  setBlendFunc(src, dst, srcAlpha, dstAlpha) {
    this.blendFunc.src = src;
    this.blendFunc.dst = dst;
    this.blendFunc.srcAlpha = srcAlpha;
    this.blendFunc.dstAlpha = dstAlpha;
    if (src) this.transparent = true;
  }

  /**
   * Sets the blend equation used while blending.
   * @param {number} modeRGB
   * @param {number} [modeAlpha]
   */
  setBlendEquation(modeRGB, modeAlpha) {
    this.blendEquation.modeRGB = modeRGB;
    this.blendEquation.modeAlpha = modeAlpha;
  }

  /**
   * Turns the stencil test on with this function.
   * @param {number} func
   * @param {number} ref
   * @param {number} mask
   */
  setStencilFunc(func, ref, mask) {
    this.stencilFunc.func = func;
    this.stencilFunc.ref = ref;
    this.stencilFunc.mask = mask;
  }

  /**
   * Sets the stencil operations (and turns the stencil test on).
   * @param {number} stencilFail
   * @param {number} depthFail
   * @param {number} depthPass
   */
  setStencilOp(stencilFail, depthFail, depthPass) {
    this.stencilOp.stencilFail = stencilFail;
    this.stencilOp.depthFail = depthFail;
    this.stencilOp.depthPass = depthPass;
  }

  /**
   * Sends this program's render state through the renderer's state cache.
   */
  applyState() {
    const gl = this.gl;
    const r = gl.renderer;
    if (this.depthTest) r.enable(gl.DEPTH_TEST);
    else r.disable(gl.DEPTH_TEST);
    if (this.cullFace) r.enable(gl.CULL_FACE);
    else r.disable(gl.CULL_FACE);
    if (this.blendFunc.src) r.enable(gl.BLEND);
    else r.disable(gl.BLEND);

    if (this.cullFace) r.setCullFace(this.cullFace);
    r.setFrontFace(this.frontFace);
    r.setDepthMask(this.depthWrite);
    r.setDepthFunc(this.depthFunc);
    if (this.blendFunc.src) {
      r.setBlendFunc(
        this.blendFunc.src,
        this.blendFunc.dst,
        this.blendFunc.srcAlpha,
        this.blendFunc.dstAlpha,
      );
      r.setBlendEquation(this.blendEquation.modeRGB, this.blendEquation.modeAlpha);
    }

    if (this.stencilFunc.func || this.stencilOp.stencilFail) {
      r.enable(gl.STENCIL_TEST);
      r.setStencilFunc(this.stencilFunc.func, this.stencilFunc.ref, this.stencilFunc.mask);
      r.setStencilOp(this.stencilOp.stencilFail, this.stencilOp.depthFail, this.stencilOp.depthPass);
    } else {
      r.disable(gl.STENCIL_TEST);
    }
  }

  /**
   * Makes this the current program, uploads the uniforms that changed (binding textures to
   * units 0, 1, ... in the order of the active uniforms) and applies the render state.
   * An active uniform without a value is skipped with a console warning (once per name).
   * @param {{flipFaces?: boolean}} [options] flipFaces swaps the front face (for meshes with a negative determinant)
   */
  use(options) {
    const flipFaces = !!(options && options.flipFaces);
    const gl = this.gl;
    const state = gl.renderer.state;
    if (!this.program) {
      // Made while the context was lost: it is compiled on restore, nothing can draw before.
      if (gl.isContextLost()) return;
      throw new Error(`gyrogl Program: program ${this.id} was removed and cannot be used`);
    }
    if (state.currentProgram !== this.id) {
      gl.useProgram(this.program);
      state.currentProgram = this.id;
    }

    const uniforms = this.uniforms;
    const actives = this.activeUniforms;
    let textureUnit = -1;
    for (let i = 0; i < actives.length; i++) {
      const active = actives[i];
      // Most uniforms are plain names: one lookup, no walk through array indices and fields.
      const uniform =
        active.nameComponents.length === 0 ? uniforms[active.uniformName] : this.findUniform(active);
      if (!uniform) {
        this.warnOnce(active.name, 'has not been supplied');
        continue;
      }
      const value = uniform.value;
      if (value === undefined || value === null) {
        this.warnOnce(active.name, 'has no value');
        continue;
      }
      if (typeof value === 'number' || typeof value === 'boolean') {
        this.uploadScalar(active, +value);
        continue;
      }
      if (value.texture) {
        textureUnit++;
        value.update(textureUnit);
        this.uploadScalar(active, textureUnit);
        continue;
      }
      if (active.kind === 's' && value.length && value[0] && value[0].texture) {
        // An array of samplers takes consecutive units.
        const units =
          active.scratch && active.scratch.length === value.length
            ? active.scratch
            : new Int32Array(value.length);
        for (let t = 0; t < value.length; t++) {
          textureUnit++;
          value[t].update(textureUnit);
          units[t] = textureUnit;
        }
        active.scratch = units;
        this.uploadArray(active, units);
        continue;
      }
      const first = value[0];
      // Arrays of vectors are flattened first; flat values go as they are.
      if (first === undefined || typeof first === 'number' || typeof first === 'boolean')
        this.uploadArray(active, value);
      else this.uploadArray(active, flatten(active, value));
    }

    this.applyState();
    if (flipFaces) gl.renderer.setFrontFace(this.frontFaceFor(true));
    this.#flipped = flipFaces;
  }

  /**
   * The second half of {@link Program#use} for the next mesh of a run that shares this program
   * ({@link Mesh#draw}): the program, its textures, its other uniforms and its render state are
   * those of the draw just before, so only the matrices a mesh sets per draw go up, and the
   * front face if it changed. The matrices are the values Mesh.draw has just given the
   * uniforms of these names.
   * @param {boolean} flipFaces as {@link Program#use}'s option
   * @param {ArrayLike<number>} modelMatrix
   * @param {ArrayLike<number>} modelViewMatrix
   * @param {ArrayLike<number>} normalMatrix
   */
  useAgain(flipFaces, modelMatrix, modelViewMatrix, normalMatrix) {
    const actives = this.activeUniforms;
    if (this.#perMeshOf !== actives) {
      this.#perMeshOf = actives;
      const find = (name) =>
        actives.find((a) => a.uniformName === name && a.nameComponents.length === 0) || null;
      this.#modelMatrix = find('modelMatrix');
      this.#modelViewMatrix = find('modelViewMatrix');
      this.#normalMatrix = find('normalMatrix');
    }
    if (this.#modelMatrix !== null) this.uploadArray(this.#modelMatrix, modelMatrix);
    if (this.#modelViewMatrix !== null) this.uploadArray(this.#modelViewMatrix, modelViewMatrix);
    if (this.#normalMatrix !== null) this.uploadArray(this.#normalMatrix, normalMatrix);
    // The draw before used this program too, so the front face is already right unless the
    // winding changed.
    if (flipFaces !== this.#flipped) {
      this.#flipped = flipFaces;
      this.gl.renderer.setFrontFace(this.frontFaceFor(flipFaces));
    }
  }

  /**
   * @private
   * @param {boolean} flipFaces
   * @returns {number} the front face to draw with: this program's, or the other winding
   */
  frontFaceFor(flipFaces) {
    const gl = this.gl;
    if (!flipFaces) return this.frontFace;
    return this.frontFace === gl.CCW ? gl.CW : gl.CCW;
  }

  /**
   * Finds the `{value}` object for an active uniform, following array indices and struct
   * fields: 'lights[1].color' is `uniforms.lights[1].color`; 'uArray[0]' is `uniforms.uArray`.
   * @private
   * @param {ActiveUniform} active
   * @returns {{value: any} | undefined}
   */
  findUniform(active) {
    let node = this.uniforms[active.uniformName];
    const parts = active.nameComponents;
    for (let i = 0; i < parts.length; i++) {
      const part = parts[i];
      if (!node) return undefined;
      if (part in node) node = node[part];
      else if (Array.isArray(node.value) || ArrayBuffer.isView(node.value)) break;
      else return undefined;
    }
    return node;
  }

  /**
   * Warns about an active uniform, once per name.
   * @private
   * @param {string} name
   * @param {string} problem
   */
  warnOnce(name, problem) {
    if (this._warned.has(name)) return;
    this._warned.add(name);
    console.warn(`gyrogl Program: active uniform '${name}' ${problem}`);
  }

  /**
   * @private
   * @param {ActiveUniform} active
   * @param {number} value
   */
  uploadScalar(active, value) {
    const float = active.kind === 'f';
    let data = active.data;
    // Skip a value equal to the last upload: what was sent is in data, floats in float32.
    if (data !== null && data.length === 1 && data[0] === (float ? Math.fround(value) : value)) return;
    if (data === null || data.length !== 1) data = active.data = typedArray(active.kind, 1);
    data[0] = value;
    const gl = /** @type {WebGL2RenderingContext} */ (this.gl);
    if (float) gl.uniform1f(active.location, value);
    else if (active.kind === 'u') gl.uniform1ui(active.location, value);
    else gl.uniform1i(active.location, value);
  }

  /**
   * @private
   * @param {ActiveUniform} active
   * @param {ArrayLike<number>} value
   */
  uploadArray(active, value) {
    const n = value.length;
    let data = /** @type {any} */ (active.data);
    // Skip the values that equal the last upload, which data holds as it was sent (floats in
    // float32); a matrix that moved usually differs at once.
    let i = 0;
    if (data !== null && data.length === n) {
      if (active.kind === 'f') while (i < n && data[i] === Math.fround(value[i])) i++;
      else while (i < n && data[i] === value[i]) i++;
      if (i === n) return;
    } else {
      data = active.data = typedArray(active.kind, n);
    }
    // From the first difference on, data takes the new values (before it they agree).
    for (; i < n; i++) data[i] = value[i];

    // Looked up at each call, so that wrappers installed on the context later (tools, tests) see
    // it.
    const gl = /** @type {any} */ (this.gl);
    const setter = active.setter;
    if (active.matrix) gl[setter](active.location, false, data);
    else gl[setter](active.location, data);
  }

  /**
   * Compiles and links the kept sources again, looks up the uniform and attribute locations
   * anew and clears the uniform value cache, so that every value is sent again. The renderer
   * calls it after a context restore; called by hand on a live context it replaces (and
   * deletes) the current GL objects, and after {@link Program#remove} it brings the program
   * back (and into the registry).
   * @throws {Error} as the constructor, should the sources no longer compile
   */
  restore() {
    // GL objects of a lost context cannot be deleted: forget them.
    if (this.#generation !== this.gl.renderer.contextGeneration) this.dropGLObjects();
    if (this.gl.renderer.state.currentProgram === this.id) this.gl.renderer.state.currentProgram = null;
    this.setShaders(this.sources);
    this.gl.renderer.addResource?.(this);
  }

  /**
   * Deletes the GL program and shaders and takes the program out of the renderer's registry.
   * The Program cannot be used afterwards (until {@link Program#restore}). Calling it twice is
   * harmless.
   */
  remove() {
    if (this.#generation !== this.gl.renderer.contextGeneration) this.dropGLObjects();
    this.deleteGLObjects();
    this.uniformLocations = new Map();
    this.attributeLocations = new Map();
    this.attributeNames = [];
    this.activeUniforms = [];
    this.gl.renderer.removeResource?.(this);
  }

  /** @private */
  dropGLObjects() {
    this.program = null;
    this.vertexShader = null;
    this.fragmentShader = null;
  }

  /** @private */
  deleteGLObjects() {
    const gl = this.gl;
    // GL keeps a program in use alive after deleteProgram: stop using it first.
    if (this.program && gl.renderer.state.currentProgram === this.id) {
      gl.useProgram(null);
      gl.renderer.state.currentProgram = null;
    }
    if (this.program) gl.deleteProgram(this.program);
    if (this.vertexShader) gl.deleteShader(this.vertexShader);
    if (this.fragmentShader) gl.deleteShader(this.fragmentShader);
    this.program = null;
    this.vertexShader = null;
    this.fragmentShader = null;
  }
}

/**
 * Compiles one shader; on failure deletes it and throws the Error the constructor documents.
 * @param {WebGLRenderingContext | WebGL2RenderingContext} gl
 * @param {number} type
 * @param {string} source
 * @param {'vertex' | 'fragment'} stage
 * @returns {WebGLShader}
 */
function compileShader(gl, type, source, stage) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return shader;
  const log = (gl.getShaderInfoLog(shader) || '').trim();
  gl.deleteShader(shader);
  const line = failingLine(log);
  const excerpt = numberedSource(source, line);
  const where = line ? ` at line ${line}` : '';
  const err = new Error(
    `gyrogl Program: ${stage} shader failed to compile${where}:\n${log || '(no info log)'}\n${excerpt}`,
  );
  Object.assign(err, { stage, log, source: excerpt, line });
  throw err;
}

/**
 * The first line number in a shader info log. ANGLE, Mesa and most drivers write
 * "ERROR: <source string>:<line>: ...", some "<source string>(<line>) : ...".
 * @param {string} log
 * @returns {number} 1-based line, or 0 when the log names none
 */
function failingLine(log) {
  const m = /ERROR:\s*\d+:(\d+)/.exec(log) || /^\s*\d+\((\d+)\)/m.exec(log);
  return m ? Number(m[1]) : 0;
}

/**
 * Numbered source lines around `line` (±3), the failing one marked with '>'; the whole
 * source, numbered, when the line is unknown.
 * @param {string} source
 * @param {number} line 1-based, 0 for unknown
 * @returns {string}
 */
function numberedSource(source, line) {
  const lines = source.split('\n');
  const from = line ? Math.max(1, line - 3) : 1;
  const to = line ? Math.min(lines.length, line + 3) : lines.length;
  const width = String(to).length;
  const out = [];
  for (let n = from; n <= to; n++) {
    out.push(`${n === line ? '>' : ' '} ${String(n).padStart(width)}: ${lines[n - 1]}`);
  }
  return out.join('\n');
}

/**
 * A uniform value as a flat list of numbers (arrays of vectors are copied into a reused
 * typed array of the uniform's kind; flat values are passed through).
 * @param {ActiveUniform} active
 * @param {any} value
 * @returns {ArrayLike<number>}
 */
function flatten(active, value) {
  const first = value[0];
  if (first === undefined || typeof first === 'number' || typeof first === 'boolean') return value;
  const per = first.length;
  const n = value.length * per;
  let out = active.scratch;
  if (!out || out.length !== n) out = active.scratch = typedArray(active.kind, n);
  for (let i = 0; i < value.length; i++) {
    const item = value[i];
    for (let j = 0; j < per; j++) out[i * per + j] = item[j];
  }
  return out;
}

/**
 * A zeroed typed array of the kind WebGL uploads for a uniform kind.
 * @param {'f' | 'i' | 'u' | 's'} kind
 * @param {number} n
 * @returns {any} Float32Array, Uint32Array or Int32Array
 */
function typedArray(kind, n) {
  return kind === 'f' ? new Float32Array(n) : kind === 'u' ? new Uint32Array(n) : new Int32Array(n);
}
