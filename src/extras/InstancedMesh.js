// Many copies of one geometry in one draw call, each placed by per-instance attributes.
// OGL 1.0.11-compatible (isInstancedMesh, frustumCulled = false, addFrustumCull and
// removeFrustumCull), plus per-instance position and quaternion attributes with setters.
import { Mesh } from '../core/Mesh.js';
import { Vec3 } from '../math/Vec3.js';
import { describe } from '../math/describe.js';

const POSITION = 'instancePosition';
const QUATERNION = 'instanceQuaternion';
const MATRIX = 'instanceMatrix';

const tempCenter = /* @__PURE__ */ new Vec3();

/**
 * GLSL (ES 1.00 and 3.00) of `vec3 rotateByQuaternion(vec3 v, vec4 q)`: v rotated by the unit
 * quaternion q = (x, y, z, w), v' = v + 2 u × (u × v + w v) with u = q.xyz (the expanded
 * sandwich product q v q*, docs/lesson.md#quaternion-matrix). Paste it into a vertex shader that reads the
 * `instancePosition` and `instanceQuaternion` attributes.
 */
const ROTATE_GLSL = /* glsl */ `
vec3 rotateByQuaternion(vec3 v, vec4 q) {
  return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v);
}
`;

/**
 * Options of {@link InstancedMesh}: those of {@link Mesh} (`frustumCulled` is ignored: an
 * instanced mesh is never culled as a whole), plus `count`.
 * @typedef {object} InstancedMeshOptions
 * @property {import('../core/Geometry.js').Geometry} geometry
 * @property {import('../core/Program.js').Program} program
 * @property {number} [mode=gl.TRIANGLES]
 * @property {number} [renderOrder=0]
 * @property {number} [count] number of instances. When given, the geometry gets an
 *   `instancePosition` (vec3, all 0) and an `instanceQuaternion` (vec4, all identity)
 *   instanced attribute if it lacks them. Without it, the geometry's own instanced
 *   attributes decide (OGL's way: e.g. an `instanceMatrix` mat4 attribute).
 */

/**
 * A mesh drawn `count` times in one draw call (gl.drawArraysInstanced / drawElementsInstanced).
 * Each instance is placed by the geometry's instanced attributes; with the `count` option
 * these are `instancePosition` (vec3) and `instanceQuaternion` (vec4, unit, [x, y, z, w]),
 * set with {@link InstancedMesh#setPositionAt} and {@link InstancedMesh#setQuaternionAt}.
 * The vertex shader applies them, e.g. with {@link InstancedMesh.ROTATE_GLSL}:
 * `vec3 p = rotateByQuaternion(position, instanceQuaternion) + instancePosition;`
 * The mesh's own transform (position, rotation, scale) applies to all instances.
 * @example
 * const mesh = new InstancedMesh(gl, { geometry, program, count: 1000 });
 * mesh.setPositionAt(0, [1, 0, 0]).setQuaternionAt(0, new Quat().fromAxisAngle([0, 1, 0], 0.5));
 */
export class InstancedMesh extends Mesh {
  /**
   * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer
   * @param {InstancedMeshOptions} options
   * @throws {Error} when `count` is not a positive integer, or an existing instance
   *   attribute has the wrong size or too few instances
   */
  constructor(gl, options = /** @type {InstancedMeshOptions} */ ({})) {
    super(gl, options);
    /** Whole-mesh frustum culling is off: instances can be anywhere. */
    this.frustumCulled = false;
    /** Always true (OGL). @type {true} */
    this.isInstancedMesh = true;
    // Source copies of the instance data while frustum culling is on (the attributes then
    // hold only the visible instances).
    /** @type {Record<string, Float32Array> | null} */
    this._source = null;
    /**
     * The before-render callback that culls the instances, while per-instance frustum culling
     * is on (OGL's name); null otherwise.
     * @type {((info: {mesh: any, camera?: any}) => void) | null}
     */
    this.frustumCullFunction = null;
    /** Instances in total (the visible ones are `geometry.instancedCount` while culling). */
    this.totalInstanceCount = 0;

    const count = options.count;
    if (count !== undefined) {
      if (!Number.isInteger(count) || count < 1) {
        const message = `gyrogl InstancedMesh: option 'count' is ${describe(count)}; expected a positive integer`;
        throw typeof count === 'number' ? new RangeError(message) : new TypeError(message);
      }
      const g = this.geometry;
      ensureAttribute(g, POSITION, 3, count, null);
      ensureAttribute(g, QUATERNION, 4, count, [0, 0, 0, 1]);
      g.setInstancedCount(count);
    }
    this.totalInstanceCount = this.geometry.instancedCount;
  }

  /** Attribute name of the per-instance position (vec3). */
  static get POSITION() {
    return POSITION;
  }

  /** Attribute name of the per-instance rotation quaternion (vec4). */
  static get QUATERNION() {
    return QUATERNION;
  }

  /** GLSL of `vec3 rotateByQuaternion(vec3 v, vec4 q)`. */
  static get ROTATE_GLSL() {
    return ROTATE_GLSL;
  }

  /** Number of instances (all of them, also while frustum culling hides some). */
  get count() {
    return this.totalInstanceCount;
  }

  /**
   * Sets the position of instance `i`. Inner-loop operation: only the index is checked.
   * @param {number} i instance index, 0 ≤ i < count
   * @param {ArrayLike<number>} v (x, y, z) in the mesh's local coordinates
   * @returns {this}
   * @throws {RangeError} when i is out of range or the geometry has no instancePosition
   */
  setPositionAt(i, v) {
    return this._setAt(POSITION, 3, i, v, 'setPositionAt');
  }

  /**
   * Sets the rotation of instance `i`. The quaternion should be unit length (it is not normalised).
   * @param {number} i instance index, 0 ≤ i < count
   * @param {ArrayLike<number>} q [x, y, z, w]
   * @returns {this}
   * @throws {RangeError} when i is out of range or the geometry has no instanceQuaternion
   */
  setQuaternionAt(i, q) {
    return this._setAt(QUATERNION, 4, i, q, 'setQuaternionAt');
  }

  /**
   * Reads the position of instance `i` into `out`.
   * @template {{ [index: number]: number }} T
   * @param {number} i
   * @param {T} out
   * @returns {T} out
   */
  getPositionAt(i, out) {
    return this._getAt(POSITION, 3, i, out, 'getPositionAt');
  }

  /**
   * Reads the quaternion of instance `i` into `out`.
   * @template {{ [index: number]: number }} T
   * @param {number} i
   * @param {T} out
   * @returns {T} out
   */
  getQuaternionAt(i, out) {
    return this._getAt(QUATERNION, 4, i, out, 'getQuaternionAt');
  }

  /**
   * Turns on per-instance frustum culling: before each draw, only the instances whose
   * bounding sphere (the geometry's, moved by the instance) touches the camera's frustum are
   * drawn. Works with instancePosition / instanceQuaternion, or with an `instanceMatrix`
   * (mat4) attribute as in OGL. Costs a pass over all instances per frame.
   * @returns {this}
   * @throws {Error} when the geometry has neither instancePosition nor instanceMatrix
   */
  addFrustumCull() {
    if (this._source) return this;
    const attrs = this.geometry.attributes;
    if (!attrs[POSITION] && !attrs[MATRIX]) {
      throw new Error(`gyrogl InstancedMesh: addFrustumCull needs an '${POSITION}' or '${MATRIX}' instanced attribute on the geometry`);
    }
    /** @type {Record<string, Float32Array>} */
    const source = {};
    for (const key in attrs) {
      const a = attrs[key];
      if (a.divisor && a.data) source[key] = /** @type {Float32Array} */ (a.data.slice());
    }
    this._source = source;
    this.frustumCullFunction = ({ camera }) => this._cull(camera);
    this.onBeforeRender(this.frustumCullFunction);
    return this;
  }

  /**
   * Turns per-instance frustum culling off and draws every instance again.
   * @returns {this}
   */
  removeFrustumCull() {
    if (!this._source) return this;
    const i = this.beforeRenderCallbacks.indexOf(this.frustumCullFunction);
    if (i !== -1) this.beforeRenderCallbacks.splice(i, 1);
    const attrs = this.geometry.attributes;
    for (const key in this._source) {
      attrs[key].data.set(this._source[key]);
      attrs[key].needsUpdate = true;
    }
    this._source = null;
    this.frustumCullFunction = null;
    this.geometry.setInstancedCount(this.totalInstanceCount);
    return this;
  }

  /**
   * Writes the `size` components of instance `i` of attribute `key` from `values` and marks the
   * attribute for upload.
   * @private
   * @param {string} key
   * @param {number} size
   * @param {number} i
   * @param {ArrayLike<number>} values
   * @param {string} fn the public method, for the error message
   * @returns {this}
   */
  _setAt(key, size, i, values, fn) {
    const data = this._data(key, i, fn);
    for (let k = 0; k < size; k++) data[i * size + k] = values[k];
    this.geometry.attributes[key].needsUpdate = true;
    return this;
  }

  /**
   * Reads the `size` components of instance `i` of attribute `key` into `out`.
   * @private
   * @template {{ [index: number]: number }} T
   * @param {string} key
   * @param {number} size
   * @param {number} i
   * @param {T} out
   * @param {string} fn the public method, for the error message
   * @returns {T} out
   */
  _getAt(key, size, i, out, fn) {
    const data = this._data(key, i, fn);
    for (let k = 0; k < size; k++) out[k] = data[i * size + k];
    return out;
  }

  /**
   * The array the setters write: the attribute data, or the source copy while culling.
   * @private
   * @param {string} key
   * @param {number} i
   * @param {string} fn
   * @returns {Float32Array}
   */
  _data(key, i, fn) {
    const a = this.geometry.attributes[key];
    if (!a) throw new RangeError(`gyrogl InstancedMesh.${fn}: the geometry has no '${key}' attribute (pass the 'count' option to create it)`);
    if (!(i >= 0 && i < this.totalInstanceCount) || i !== Math.floor(i)) {
      throw new RangeError(`gyrogl InstancedMesh.${fn}: index ${i} is not an integer in [0, ${this.totalInstanceCount - 1}]`);
    }
    return this._source ? this._source[key] : /** @type {Float32Array} */ (a.data);
  }

  /**
   * Copies the visible instances to the front of the attributes and sets instancedCount.
   * @private
   * @param {import('../core/Camera.js').Camera} [camera]
   */
  _cull(camera) {
    const g = this.geometry;
    const src = this._source;
    if (!camera || !src) return;
    if (!camera.frustum) camera.updateFrustum();
    if (!g.bounds || g.bounds.radius === Infinity) g.computeBoundingSphere();
    const b = g.bounds;
    const m = this.worldMatrix;
    const radius = b.radius * m.getMaxScaleOnAxis();
    const cx = b.center[0];
    const cy = b.center[1];
    const cz = b.center[2];
    const pos = src[POSITION];
    const quat = src[QUATERNION];
    const mat = src[MATRIX];
    const attrs = g.attributes;
    let visible = 0;
    for (let i = 0; i < this.totalInstanceCount; i++) {
      // Bounding-sphere centre of instance i in the mesh's local coordinates.
      let x;
      let y;
      let z;
      if (pos) {
        x = cx;
        y = cy;
        z = cz;
        if (quat) {
          // v + 2 u × (u × v + w v), as in ROTATE_GLSL
          const qx = quat[i * 4];
          const qy = quat[i * 4 + 1];
          const qz = quat[i * 4 + 2];
          const qw = quat[i * 4 + 3];
          const tx = qy * z - qz * y + qw * x;
          const ty = qz * x - qx * z + qw * y;
          const tz = qx * y - qy * x + qw * z;
          x += 2 * (qy * tz - qz * ty);
          y += 2 * (qz * tx - qx * tz);
          z += 2 * (qx * ty - qy * tx);
        }
        x += pos[i * 3];
        y += pos[i * 3 + 1];
        z += pos[i * 3 + 2];
      } else {
        const o = i * 16;
        x = mat[o] * cx + mat[o + 4] * cy + mat[o + 8] * cz + mat[o + 12];
        y = mat[o + 1] * cx + mat[o + 5] * cy + mat[o + 9] * cz + mat[o + 13];
        z = mat[o + 2] * cx + mat[o + 6] * cy + mat[o + 10] * cz + mat[o + 14];
      }
      tempCenter.set(x, y, z).applyMatrix4(m);
      // An instance matrix may scale too: its largest column length widens the sphere.
      const r = mat && !pos ? radius * maxColumn(mat, i * 16) : radius;
      if (!camera.frustumIntersectsSphere(tempCenter, r)) continue;
      // Copy instance i's values to slot `visible` (element by element: no subarray views).
      for (const key in src) {
        const size = attrs[key].size;
        const to = attrs[key].data;
        const from = src[key];
        for (let k = 0; k < size; k++) to[visible * size + k] = from[i * size + k];
      }
      visible++;
    }
    for (const key in src) attrs[key].needsUpdate = true;
    g.setInstancedCount(visible);
  }
}

/**
 * @param {ArrayLike<number>} m
 * @param {number} o
 * @returns {number} the largest length of the three basis columns of the mat4 at offset o
 */
function maxColumn(m, o) {
  const a = m[o] * m[o] + m[o + 1] * m[o + 1] + m[o + 2] * m[o + 2];
  const b = m[o + 4] * m[o + 4] + m[o + 5] * m[o + 5] + m[o + 6] * m[o + 6];
  const c = m[o + 8] * m[o + 8] + m[o + 9] * m[o + 9] + m[o + 10] * m[o + 10];
  return Math.sqrt(Math.max(a, b, c));
}

/**
 * Adds an instanced attribute of `size` floats per instance if missing; checks it if present.
 * @param {import('../core/Geometry.js').Geometry} g
 * @param {string} key
 * @param {number} size
 * @param {number} count
 * @param {number[] | null} fill the value of every instance, or null for zeros
 */
function ensureAttribute(g, key, size, count, fill) {
  const a = g.attributes[key];
  if (a) {
    if (a.size !== size || !a.divisor) {
      throw new RangeError(`gyrogl InstancedMesh: geometry attribute '${key}' has size ${a.size} and divisor ${a.divisor || 0}; expected an instanced attribute (divisor ≥ 1) of size ${size}`);
    }
    if (a.count * a.divisor < count) {
      throw new Error(`gyrogl InstancedMesh: geometry attribute '${key}' holds ${a.count * a.divisor} instances, fewer than count ${count}`);
    }
    return;
  }
  const data = new Float32Array(count * size);
  if (fill) for (let i = 0; i < count; i++) data.set(fill, i * size);
  g.addAttribute(key, { instanced: 1, size, data, usage: g.gl.DYNAMIC_DRAW });
}
