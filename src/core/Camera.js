// A perspective or orthographic camera: a Transform whose inverse world matrix is the view
// matrix, plus a projection matrix and the frustum planes for culling. OGL 1.0.11-compatible.
import { Transform } from './Transform.js';
import { Mat4 } from '../math/Mat4.js';
import { Vec3 } from '../math/Vec3.js';

const tempMat4 = /* @__PURE__ */ new Mat4();
const tempVec3 = /* @__PURE__ */ new Vec3();
// The frustum planes (−x, +x, +y, −y, far, near) as row 3 ± another row of projectionViewMatrix.
const PLANE_ROW = [0, 0, 1, 1, 2, 2];
const PLANE_SIGN = [-1, 1, 1, -1, -1, 1];

/**
 * Options of {@link Camera}. Giving `left` or `right` makes an orthographic camera.
 * @typedef {object} CameraOptions
 * @property {number} [near=0.1] distance to the near plane (> 0 for perspective)
 * @property {number} [far=100] distance to the far plane
 * @property {number} [fov=45] vertical field of view in DEGREES (as in OGL and three.js)
 * @property {number} [aspect=1] width / height
 * @property {number} [left] orthographic: left edge, in view units
 * @property {number} [right]
 * @property {number} [bottom]
 * @property {number} [top]
 * @property {number} [zoom=1] orthographic: the edges are divided by zoom
 */

/**
 * A frustum plane: unit normal (the Vec3 itself, pointing inwards) and `constant`, so that a
 * point p is inside when normal · p + constant ≥ 0.
 * @typedef {Vec3 & {constant: number}} FrustumPlane
 */

/**
 * A camera. It looks down its local −z axis; `viewMatrix` is the inverse of its world matrix.
 * @example
 * const camera = new Camera(gl, { fov: 35 }); // degrees
 * camera.position.set(0, 0, 10);
 * camera.lookAt([0, 0, 0]);
 * camera.perspective({ aspect: gl.canvas.width / gl.canvas.height });
 */
export class Camera extends Transform {
  /**
   * @param {import('./Renderer.js').GLContext} [_gl] unused; accepted for OGL compatibility
   * @param {CameraOptions} [options]
   */
  constructor(_gl, { near = 0.1, far = 100, fov = 45, aspect = 1, left, right, bottom, top, zoom = 1 } = {}) {
    super();
    /** Near plane distance. */
    this.near = near;
    /** Far plane distance. */
    this.far = far;
    /** Vertical field of view in degrees. */
    this.fov = fov;
    /** Aspect ratio width / height. */
    this.aspect = aspect;
    /** Orthographic left edge. @type {number | undefined} */
    this.left = left;
    /** Orthographic right edge. @type {number | undefined} */
    this.right = right;
    /** Orthographic bottom edge. @type {number | undefined} */
    this.bottom = bottom;
    /** Orthographic top edge. @type {number | undefined} */
    this.top = top;
    /** Orthographic zoom. */
    this.zoom = zoom;
    /** Clip coordinates from view coordinates. */
    this.projectionMatrix = new Mat4();
    /** View coordinates from world coordinates (the inverse of worldMatrix). */
    this.viewMatrix = new Mat4();
    /** projectionMatrix · viewMatrix. */
    this.projectionViewMatrix = new Mat4();
    /** The camera's position in world coordinates (updated by updateMatrixWorld). */
    this.worldPosition = new Vec3();
    /** The six frustum planes (−x, +x, +y, −y, far, near), set by updateFrustum. @type {FrustumPlane[] | undefined} */
    this.frustum = undefined;
    /** 'perspective' or 'orthographic', set by perspective() / orthographic(). @type {'perspective' | 'orthographic'} */
    this.type = left || right ? 'orthographic' : 'perspective';
    if (this.type === 'orthographic') this.orthographic();
    else this.perspective();
  }

  /**
   * Makes this a perspective camera. Unset options keep their current values.
   * @param {{near?: number, far?: number, fov?: number, aspect?: number}} [options] fov in degrees
   * @returns {this}
   * @example
   * camera.perspective({ fov: 50, aspect: canvas.width / canvas.height }); // 50° vertically
   */
  perspective({ near = this.near, far = this.far, fov = this.fov, aspect = this.aspect } = {}) {
    this.near = near;
    this.far = far;
    this.fov = fov;
    this.aspect = aspect;
    this.projectionMatrix.fromPerspective({ fov: fov * (Math.PI / 180), aspect, near, far });
    this.type = 'perspective';
    return this;
  }

  /**
   * Makes this an orthographic camera. Unset options keep their current values (edges default
   * to ±1); the edges are divided by `zoom`.
   * @param {{near?: number, far?: number, left?: number, right?: number, bottom?: number, top?: number, zoom?: number}} [options]
   * @returns {this}
   */
  orthographic({
    near = this.near,
    far = this.far,
    left = this.left || -1,
    right = this.right || 1,
    bottom = this.bottom || -1,
    top = this.top || 1,
    zoom = this.zoom,
  } = {}) {
    this.near = near;
    this.far = far;
    this.left = left;
    this.right = right;
    this.bottom = bottom;
    this.top = top;
    this.zoom = zoom;
    this.projectionMatrix.fromOrthogonal({
      left: left / zoom,
      right: right / zoom,
      bottom: bottom / zoom,
      top: top / zoom,
      near,
      far,
    });
    this.type = 'orthographic';
    return this;
  }

  /**
   * Updates the world matrix, then viewMatrix, worldPosition and projectionViewMatrix.
   * @returns {this}
   */
  updateMatrixWorld() {
    super.updateMatrixWorld();
    this.viewMatrix.inverse(this.worldMatrix);
    this.worldMatrix.getTranslation(this.worldPosition);
    this.projectionViewMatrix.multiply(this.projectionMatrix, this.viewMatrix);
    return this;
  }

  /**
   * Rebuilds the projection matrix from the current fields (after changing fov, aspect ...).
   * @returns {this}
   */
  updateProjectionMatrix() {
    return this.type === 'perspective' ? this.perspective() : this.orthographic();
  }

  /**
   * Turns the camera so that it looks at `target` (its −z axis towards it).
   * @param {ArrayLike<number>} target
   * @returns {this}
   */
  lookAt(target) {
    super.lookAt(target, true);
    return this;
  }

  /**
   * Projects a world point to normalized device coordinates, in place. Uses the matrices
   * of the last updateMatrixWorld.
   * @param {Vec3} v mutated
   * @returns {this}
   */
  project(v) {
    v.applyMatrix4(this.viewMatrix);
    v.applyMatrix4(this.projectionMatrix);
    return this;
  }

  /**
   * Unprojects normalized device coordinates to a world point, in place.
   * @param {Vec3} v mutated
   * @returns {this}
   */
  unproject(v) {
    v.applyMatrix4(tempMat4.inverse(this.projectionMatrix));
    v.applyMatrix4(this.worldMatrix);
    return this;
  }

  /**
   * Computes the six frustum planes from projectionViewMatrix (Gribb & Hartmann, "Fast
   * extraction of viewing frustum planes from the world-view-projection matrix", 2001).
   */
  updateFrustum() {
    if (!this.frustum) {
      this.frustum = [];
      for (let i = 0; i < 6; i++) this.frustum.push(Object.assign(new Vec3(), { constant: 0 }));
    }
    const m = this.projectionViewMatrix;
    // Column-major m: row i of the matrix is (m[i], m[4 + i], m[8 + i], m[12 + i]).
    // Plane p = row 3 + PLANE_SIGN[p] · row PLANE_ROW[p].
    for (let p = 0; p < 6; p++) {
      const k = PLANE_ROW[p];
      const sign = PLANE_SIGN[p];
      const plane = this.frustum[p];
      const x = m[3] + sign * m[k];
      const y = m[7] + sign * m[4 + k];
      const z = m[11] + sign * m[8 + k];
      const w = m[15] + sign * m[12 + k];
      const inv = 1 / Math.sqrt(x * x + y * y + z * z);
      plane.set(x * inv, y * inv, z * inv);
      plane.constant = w * inv;
    }
  }

  /**
   * Whether a mesh's bounding sphere touches the frustum (call updateFrustum first). Meshes
   * without position data count as visible.
   * @param {import('./Mesh.js').Mesh} node
   * @param {Mat4} [worldMatrix=node.worldMatrix]
   * @returns {boolean}
   */
  frustumIntersectsMesh(node, worldMatrix = node.worldMatrix) {
    const geometry = node.geometry;
    if (!geometry) return true;
    const position = geometry.attributes.position;
    if (!position || !position.data) return true;
    let bounds = geometry.bounds;
    if (!bounds || bounds.radius === Infinity) {
      geometry.computeBoundingSphere();
      bounds = geometry.bounds;
      if (!bounds) return true;
    }
    const center = tempVec3.copy(bounds.center).applyMatrix4(worldMatrix);
    return this.frustumIntersectsSphere(center, bounds.radius * worldMatrix.getMaxScaleOnAxis());
  }

  /**
   * Whether a sphere touches the frustum (call updateFrustum first).
   * @param {ArrayLike<number>} center world coordinates
   * @param {number} radius
   * @returns {boolean}
   */
  frustumIntersectsSphere(center, radius) {
    const frustum = this.frustum;
    const x = center[0];
    const y = center[1];
    const z = center[2];
    for (let i = 0; i < 6; i++) {
      const p = frustum[i];
      if (p[0] * x + p[1] * y + p[2] * z + p.constant < -radius) return false;
    }
    return true;
  }
}
