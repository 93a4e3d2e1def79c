// Vertex attributes in GL buffers, one vertex array object per attribute layout, and the draw
// call. OGL 1.0.11-compatible API. The typed arrays stay on the attributes (CPU copies), so
// restore() can upload everything again after a lost context.
import { checkContext } from './checkContext.js';
import { Vec3 } from '../math/Vec3.js';
import { describe } from '../math/describe.js';

let ID = 1;
let ATTR_ID = 1;

// Byte size of what each buffer holds.
/** @type {WeakMap<WebGLBuffer, number>} */
const uploadedBytes = new WeakMap();

/**
 * One vertex attribute (or the index). Fields other than `data` are optional in the
 * constructor and are filled in with defaults.
 * @typedef {object} Attribute
 * @property {Float32Array | Uint32Array | Uint16Array | Uint8Array | Int32Array | Int16Array | Int8Array} data the values (kept on the CPU)
 * @property {number} [size=1] numbers per vertex (3 for a position)
 * @property {number | boolean} [instanced] divisor: advance once per this many instances (true = 1)
 * @property {number} [type] GL type; default from the typed array (Float32Array → gl.FLOAT ...)
 * @property {boolean} [normalized=false] map integer data to [0, 1] / [-1, 1]
 * @property {number} [stride=0] bytes between vertices (0 = tightly packed)
 * @property {number} [offset=0] bytes before the first vertex
 * @property {number} [count] vertices (or indices); default from data, size and stride
 * @property {number} [usage=gl.STATIC_DRAW]
 * @property {WebGLBuffer} [buffer] an existing buffer to use instead of uploading `data`
 * @property {boolean} [needsUpdate] set to true after changing `data`: uploaded at the next draw
 * @property {number} [target] gl.ARRAY_BUFFER, or gl.ELEMENT_ARRAY_BUFFER for 'index'
 * @property {number} [divisor] the instancing divisor (0 = per vertex)
 * @property {number} [id] unique id
 */

/**
 * Axis-aligned bounds and the bounding sphere about the box centre, in local coordinates.
 * @typedef {object} Bounds
 * @property {Vec3} min
 * @property {Vec3} max
 * @property {Vec3} center
 * @property {Vec3} scale max − min
 * @property {number} radius Infinity until {@link Geometry#computeBoundingSphere} ran
 */

/**
 * Vertex data for a {@link Mesh}.
 * @example
 * const geometry = new Geometry(gl, {
 *   position: { size: 3, data: new Float32Array([...]) },
 *   uv: { size: 2, data: new Float32Array([...]) },
 *   index: { data: new Uint16Array([...]) },
 * });
 */
export class Geometry {
  /**
   * @param {import('./Renderer.js').GLContext} gl the context of a {@link Renderer}
   * @param {Record<string, Partial<Attribute>>} [attributes] by attribute name as in the shader; 'index' is the index buffer
   * @throws {TypeError | RangeError} for an attribute without a typed array (TypeError), or whose length is not a multiple of its size (RangeError)
   */
  constructor(gl, attributes = {}) {
    checkContext('Geometry', gl);
    /** The context of the Renderer this geometry belongs to. @type {import('./Renderer.js').GLContext} */
    this.gl = gl;
    /** Attributes by name (the object passed in, completed with defaults). @type {Record<string, Attribute>} */
    this.attributes = /** @type {Record<string, Attribute>} */ (attributes);
    /** Unique id. */
    this.id = ID++;
    /** Vertex array objects by the program's attribute order. @type {Record<string, WebGLVertexArrayObject>} */
    this.VAOs = {};
    /** First vertex (or index) and how many to draw. */
    this.drawRange = { start: 0, count: 0 };
    /** Instances to draw when an attribute is instanced. */
    this.instancedCount = 0;
    /** True when an attribute is instanced. */
    this.isInstanced = false;
    /** Set by computeBoundingBox / computeBoundingSphere. @type {Bounds | undefined} */
    this.bounds = undefined;
    /** The renderer's state cache. @type {import('./GLState.js').RenderState} */
    this.glState = gl.renderer.state;

    // New element buffers must not end up in whichever vertex array object is bound.
    this.unbindVAO();

    this.#generation = gl.renderer.contextGeneration;
    try {
      for (const key in attributes) this.addAttribute(key, attributes[key]);
    } catch (err) {
      // Buffers of the attributes before the bad one would otherwise leak.
      this.remove();
      throw err;
    }
    // A stub renderer (geometry built in Node, as in OGL) may have no registry.
    gl.renderer.addResource?.(this);
  }

  // The renderer's contextGeneration when the buffers were made: older ones belong to a lost context.
  #generation = 0;
  // The attribute order of the last draw and its vertex-array key (see draw).
  #keyOrder = /** @type {string | null} */ (null);
  #key = '';

  /**
   * Adds (or replaces) an attribute and uploads its data.
   * @param {string} key the attribute name in the shader, or 'index'
   * @param {Partial<Attribute>} attr
   * @throws {TypeError | RangeError} when `data` is missing (and no `buffer` given) or is not a typed array WebGL reads (TypeError), or its length is not a multiple of `size` (RangeError)
   */
  addAttribute(key, attr) {
    const gl = this.gl;
    if (!attr || typeof attr !== 'object')
      throw new TypeError(`gyrogl Geometry: attribute '${key}' is ${describe(attr)}; expected an object like {size, data}`);
    const old = this.attributes[key];
    if (old && old !== attr && old.buffer && old.buffer !== attr.buffer) gl.deleteBuffer(old.buffer);
    const a = /** @type {Attribute} */ (attr);
    this.attributes[key] = a;

    // No data is allowed only with a buffer of the caller's.
    if (a.data === undefined ? !a.buffer : !ArrayBuffer.isView(a.data)) {
      throw new TypeError(
        `gyrogl Geometry: attribute '${key}' data is ${describe(a.data)}; expected a typed array such as Float32Array`,
      );
    }
    a.id = ATTR_ID++;
    a.size ||= 1;
    a.type ||= a.data ? glType(gl, a.data, key) : gl.FLOAT;
    a.target = key === 'index' ? gl.ELEMENT_ARRAY_BUFFER : gl.ARRAY_BUFFER;
    a.normalized ||= false;
    a.stride ||= 0;
    a.offset ||= 0;
    if (!a.count) {
      if (!a.data)
        throw new Error(`gyrogl Geometry: attribute '${key}' has a buffer but neither data nor count`);
      if (!a.stride && a.data.length % a.size !== 0) {
        throw new RangeError(
          `gyrogl Geometry: attribute '${key}' has ${a.data.length} values; expected a multiple of its size ${a.size}`,
        );
      }
      a.count = a.stride ? a.data.byteLength / a.stride : a.data.length / a.size;
    }
    a.divisor = a.instanced === true ? 1 : Number(a.instanced) || 0;
    a.needsUpdate = false;
    a.usage ||= gl.STATIC_DRAW;

    if (!a.buffer) this.updateAttribute(a);
    // A new attribute changes every layout.
    this.deleteVAOs();

    if (a.divisor) {
      this.isInstanced = true;
      const n = a.count * a.divisor;
      if (this.instancedCount && this.instancedCount !== n) {
        console.warn(
          `gyrogl Geometry: instanced attribute '${key}' covers ${n} instances, others ${this.instancedCount}; drawing the smaller number`,
        );
        this.instancedCount = Math.min(this.instancedCount, n);
      } else {
        this.instancedCount = n;
      }
    } else if (key === 'index') {
      this.drawRange.count = a.count;
    } else if (!this.attributes.index) {
      this.drawRange.count = Math.max(this.drawRange.count, a.count);
    }
  }

  /**
   * Uploads an attribute's data: creates the buffer the first time, else replaces the contents.
   * @param {Partial<Attribute>} attr
   */
  updateAttribute(attr) {
    const gl = this.gl;
    const a = /** @type {Attribute} */ (attr);
    const isNew = !a.buffer;
    if (isNew) a.buffer = gl.createBuffer();
    if (a.target === gl.ELEMENT_ARRAY_BUFFER) {
      // The element binding is part of the bound vertex array object: touch it only with none bound.
      this.unbindVAO();
      gl.bindBuffer(a.target, a.buffer);
    } else if (this.glState.boundBuffer !== a.buffer) {
      gl.bindBuffer(a.target, a.buffer);
      this.glState.boundBuffer = a.buffer;
    }
    // A data array of another length re-allocates the buffer instead of overflowing it.
    if (isNew || uploadedBytes.get(a.buffer) !== a.data.byteLength) gl.bufferData(a.target, a.data, a.usage);
    else gl.bufferSubData(a.target, 0, a.data);
    // createBuffer gives null while the context is lost; restore() uploads again later.
    if (a.buffer) uploadedBytes.set(a.buffer, a.data.byteLength);
    a.needsUpdate = false;
  }

  /**
   * Sets the index buffer.
   * @param {Partial<Attribute>} value `{data: Uint16Array | Uint32Array}`
   */
  setIndex(value) {
    this.addAttribute('index', value);
  }

  /**
   * Draws only part of the geometry.
   * @param {number} start first vertex, or first index when indexed
   * @param {number} count how many vertices / indices
   */
  setDrawRange(start, count) {
    this.drawRange.start = start;
    this.drawRange.count = count;
  }

  /**
   * Sets the number of instances drawn.
   * @param {number} value
   */
  setInstancedCount(value) {
    this.instancedCount = value;
  }

  /**
   * Creates and binds the vertex array object for a program's attribute layout.
   * @param {import('./Program.js').Program} program
   */
  createVAO(program) {
    const r = this.gl.renderer;
    const vao = r.createVertexArray();
    this.VAOs[program.attributeOrder] = vao;
    r.bindVertexArray(vao);
    this.glState.currentGeometry = vaoKey(this.id, program.attributeOrder);
    this.bindAttributes(program);
  }

  /**
   * Points each of the program's active attributes at its buffer (gl.vertexAttribPointer)
   * and binds the index buffer. A matrix attribute takes one location per column.
   * @param {import('./Program.js').Program} program
   */
  bindAttributes(program) {
    const gl = this.gl;
    const r = gl.renderer;
    program.attributeLocations.forEach((location, { name, type }) => {
      const attr = this.attributes[name];
      if (!attr) {
        warnOnce(
          `gyrogl Geometry: the program's active attribute '${name}' is not supplied by geometry ${this.id}`,
        );
        return;
      }
      gl.bindBuffer(attr.target, attr.buffer);
      this.glState.boundBuffer = attr.buffer;

      const columns =
        type === gl.FLOAT_MAT2 ? 2 : type === gl.FLOAT_MAT3 ? 3 : type === gl.FLOAT_MAT4 ? 4 : 1;
      const size = attr.size / columns;
      // Matrix columns of float data interleave in the buffer.
      const stride = columns === 1 ? 0 : columns * columns * 4;
      const offset = columns === 1 ? 0 : columns * 4;
      for (let i = 0; i < columns; i++) {
        gl.vertexAttribPointer(
          location + i,
          size,
          attr.type,
          attr.normalized,
          attr.stride + stride,
          attr.offset + i * offset,
        );
        gl.enableVertexAttribArray(location + i);
        // Set even when 0: a divisor left over from an instanced draw would break this one.
        if (r.vertexAttribDivisor) r.vertexAttribDivisor(location + i, attr.divisor);
      }
    });
    if (this.attributes.index) gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.attributes.index.buffer);
  }

  /**
   * Draws with the program (which must be in use: {@link Program#use}).
   * @param {{program: import('./Program.js').Program, mode?: number}} options mode defaults to gl.TRIANGLES
   */
  draw({ program, mode = this.gl.TRIANGLES }) {
    const gl = this.gl;
    const r = gl.renderer;

    // Uploads first: an index upload unbinds the vertex array object.
    const names = program.attributeNames;
    for (let i = 0; i < names.length; i++) {
      const attr = this.attributes[names[i]];
      if (attr && attr.needsUpdate) this.updateAttribute(attr);
    }
    const index = this.attributes.index;
    if (index && index.needsUpdate) this.updateAttribute(index);

    if (r.createVertexArray) {
      // The state key of this geometry's vertex array object for the program's layout, made
      // once per layout rather than per draw.
      if (this.#keyOrder !== program.attributeOrder) {
        this.#keyOrder = program.attributeOrder;
        this.#key = vaoKey(this.id, program.attributeOrder);
      }
      if (this.glState.currentGeometry !== this.#key) {
        if (!this.VAOs[program.attributeOrder]) this.createVAO(program);
        else r.bindVertexArray(this.VAOs[program.attributeOrder]);
        this.glState.currentGeometry = this.#key;
      }
    } else {
      // No vertex array objects (WebGL 1 without OES_vertex_array_object): bind every time.
      this.bindAttributes(program);
    }

    this.drawAgain(mode);
  }

  /**
   * The draw call alone, with the uploads and the vertex array of the draw just before: for
   * the next mesh of a run that shares this geometry and its program ({@link Mesh#draw}).
   * @param {number} mode
   */
  drawAgain(mode) {
    const gl = this.gl;
    const r = gl.renderer;
    const index = this.attributes.index;
    const g2 = /** @type {WebGL2RenderingContext} */ (/** @type {unknown} */ (gl));
    if (this.isInstanced) {
      if (index) {
        r.drawElementsInstanced(
          mode,
          this.drawRange.count,
          index.type,
          index.offset + this.drawRange.start * bytesPerIndex(gl, index),
          this.instancedCount,
        );
      } else {
        r.drawArraysInstanced(mode, this.drawRange.start, this.drawRange.count, this.instancedCount);
      }
    } else if (index) {
      g2.drawElements(
        mode,
        this.drawRange.count,
        index.type,
        index.offset + this.drawRange.start * bytesPerIndex(gl, index),
      );
    } else {
      g2.drawArrays(mode, this.drawRange.start, this.drawRange.count);
    }
  }

  /**
   * The position attribute, used for bounds.
   * @returns {Attribute | undefined}
   */
  getPosition() {
    const attr = this.attributes.position;
    if (attr && attr.data) return attr;
    warnOnce(`gyrogl Geometry: geometry ${this.id} has no position data to compute bounds from`);
    return undefined;
  }

  /**
   * Computes {@link Geometry#bounds} min, max, center and scale from the position data.
   * @param {Partial<Attribute>} [attr=this.attributes.position]
   */
  computeBoundingBox(attr) {
    attr = attr || this.getPosition();
    if (!attr) return;
    const data = attr.data;
    const step = attr.size || 3;
    if (!this.bounds) {
      this.bounds = {
        min: new Vec3(),
        max: new Vec3(),
        center: new Vec3(),
        scale: new Vec3(),
        radius: Infinity,
      };
    }
    let minX = Infinity;
    let minY = Infinity;
    let minZ = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    let maxZ = -Infinity;
    for (let i = 0; i < data.length; i += step) {
      const x = data[i];
      const y = step > 1 ? data[i + 1] : 0;
      const z = step > 2 ? data[i + 2] : 0;
      if (x < minX) minX = x;
      if (y < minY) minY = y;
      if (z < minZ) minZ = z;
      if (x > maxX) maxX = x;
      if (y > maxY) maxY = y;
      if (z > maxZ) maxZ = z;
    }
    const b = this.bounds;
    b.min.set(minX, minY, minZ);
    b.max.set(maxX, maxY, maxZ);
    b.scale.set(maxX - minX, maxY - minY, maxZ - minZ);
    b.center.set((minX + maxX) / 2, (minY + maxY) / 2, (minZ + maxZ) / 2);
  }

  /**
   * Computes {@link Geometry#bounds} radius: the sphere about the box centre that holds every vertex.
   * @param {Partial<Attribute>} [attr=this.attributes.position]
   */
  computeBoundingSphere(attr) {
    attr = attr || this.getPosition();
    if (!attr) return;
    if (!this.bounds) this.computeBoundingBox(attr);
    const data = attr.data;
    const step = attr.size || 3;
    const c = this.bounds.center;
    let maxSq = 0;
    for (let i = 0; i < data.length; i += step) {
      const dx = data[i] - c[0];
      const dy = (step > 1 ? data[i + 1] : 0) - c[1];
      const dz = (step > 2 ? data[i + 2] : 0) - c[2];
      const d = dx * dx + dy * dy + dz * dz;
      if (d > maxSq) maxSq = d;
    }
    this.bounds.radius = Math.sqrt(maxSq);
  }

  /**
   * Re-creates every buffer from the kept typed arrays and drops the vertex array objects
   * (they are made again at the next draw). The renderer calls it after a context restore;
   * called by hand on a live context it first deletes the current buffers, and after
   * {@link Geometry#remove} it brings the geometry back (and into the registry). Attributes
   * that came with an external `buffer` and no data cannot be restored and are left alone.
   */
  restore() {
    const r = this.gl.renderer;
    if (this.#generation === r.contextGeneration) {
      // Objects of the current context: delete them rather than leak them.
      this.deleteVAOs();
      this.unbindVAO();
      for (const key in this.attributes) {
        const a = this.attributes[key];
        if (a.data && a.buffer) this.forgetBuffer(a);
      }
    } else {
      // Objects of a lost context cannot be deleted (nor need to be).
      this.VAOs = {};
      this.glState.currentGeometry = null;
      this.glState.boundBuffer = null;
      for (const key in this.attributes) if (this.attributes[key].data) this.attributes[key].buffer = null;
    }
    this.#generation = r.contextGeneration;
    this.unbindVAO();
    for (const key in this.attributes) {
      const a = this.attributes[key];
      if (a.data) this.updateAttribute(a);
    }
    r.addResource?.(this);
  }

  /**
   * Deletes the GL buffers and vertex array objects and takes the geometry out of the
   * renderer's registry. The attributes and their data are kept (so {@link Geometry#restore}
   * can upload them again). Calling it twice is harmless.
   */
  remove() {
    const r = this.gl.renderer;
    if (this.#generation === r.contextGeneration) {
      this.deleteVAOs();
      this.unbindVAO();
      for (const key in this.attributes)
        if (this.attributes[key].buffer) this.forgetBuffer(this.attributes[key]);
    } else {
      this.VAOs = {};
      for (const key in this.attributes) this.attributes[key].buffer = null;
    }
    r.removeResource?.(this);
  }

  /**
   * @private
   * @param {Attribute} a
   */
  forgetBuffer(a) {
    this.gl.deleteBuffer(a.buffer);
    if (this.glState.boundBuffer === a.buffer) this.glState.boundBuffer = null;
    a.buffer = null;
  }

  /** @private */
  deleteVAOs() {
    const r = this.gl.renderer;
    for (const key in this.VAOs) {
      if (this.glState.currentGeometry === vaoKey(this.id, key)) this.unbindVAO();
      if (r.deleteVertexArray) r.deleteVertexArray(this.VAOs[key]);
      delete this.VAOs[key];
    }
  }

  /** @private */
  unbindVAO() {
    const r = this.gl.renderer;
    if (r.bindVertexArray && this.glState.currentGeometry !== null) r.bindVertexArray(null);
    this.glState.currentGeometry = null;
  }
}

/**
 * @param {WebGLRenderingContext} gl
 * @param {ArrayBufferView} data
 * @param {string} key
 * @returns {number}
 */
function glType(gl, data, key) {
  if (data instanceof Float32Array) return gl.FLOAT;
  if (data instanceof Uint16Array) return gl.UNSIGNED_SHORT;
  if (data instanceof Uint32Array) return gl.UNSIGNED_INT;
  if (data instanceof Uint8Array || data instanceof Uint8ClampedArray) return gl.UNSIGNED_BYTE;
  if (data instanceof Int16Array) return gl.SHORT;
  if (data instanceof Int8Array) return gl.BYTE;
  if (data instanceof Int32Array) return gl.INT;
  throw new TypeError(
    `gyrogl Geometry: attribute '${key}' data is ${describe(data)}; expected a typed array WebGL can read (Float32Array, Uint16Array, Uint32Array, ...)`,
  );
}

/**
 * The state-cache key of a geometry's vertex array object for one attribute order.
 * @param {number} id geometry id
 * @param {string} order {@link Program#attributeOrder}
 * @returns {string}
 */
function vaoKey(id, order) {
  return id + '_' + order;
}

/**
 * @param {WebGLRenderingContext} gl
 * @param {Attribute} index
 * @returns {number}
 */
function bytesPerIndex(gl, index) {
  return index.type === gl.UNSIGNED_INT ? 4 : index.type === gl.UNSIGNED_BYTE ? 1 : 2;
}

// Geometry warnings are about program/geometry mismatches and repeat every frame: warn once each.
const warned = new Set();
/** @param {string} message */
function warnOnce(message) {
  if (warned.has(message)) return;
  warned.add(message);
  console.warn(message);
}
