// A node of the scene graph: position, rotation (kept as a quaternion and as Euler angles, in
// sync both ways) and scale, its local and world matrices, parent and children.
// OGL 1.0.11-compatible API, without OGL's Proxy: `quaternion` and `rotation` are accessors.
import { Vec3 } from '../math/Vec3.js';
import { Quat } from '../math/Quat.js';
import { quatFromHalfAngles } from '../math/eulerQuat.js';
import { Mat4 } from '../math/Mat4.js';
import { Euler } from '../math/Euler.js';
import { describe } from '../math/describe.js';

const NOOP = () => {};

/**
 * A node with a transform. The local matrix is T · R · S (translate by `position`, rotate by
 * `quaternion`, scale by `scale`); the world matrix is the parent's world matrix times it.
 *
 * `rotation` (Euler angles, radians, order 'YXZ' by default: R = Ry(y) · Rx(x) · Rz(z)) and
 * `quaternion` always describe the same rotation: changing one updates the other. Assigning a
 * whole new object (`mesh.quaternion = q`) adopts that object — later changes to `q` move the
 * mesh — and syncs the other representation at once. An object drives one Transform at a
 * time: assigning it to a second Transform moves its change callback there.
 * @example
 * const node = new Transform();
 * node.position.set(0, 1, 0);
 * node.rotation.y = Math.PI / 2; // quaternion follows
 * node.quaternion = new Quat().fromAxisAngle([0, 0, 1], 0.5); // rotation follows
 */
export class Transform {
  /** @type {Quat} */
  #quaternion;
  /** @type {Euler} */
  #rotation;
  // Change callbacks installed on the current quaternion / rotation objects.
  #onQuaternionChange = () => this.#rotation.fromQuaternion(this.#quaternion, undefined, true);
  #onRotationChange = () => this.#syncQuaternion();
  // The angles of the rotation as last synced, with the sines and cosines of their halves,
  // so that a slider that moves one angle recomputes one pair, not three. A fast path that
  // earned its place on the render frame (docs/performance.md#half-angle-cache); the textbook
  // form is Quat#fromEuler, and test/unit/core-fastpaths.test.js checks that the two agree
  // bit for bit.
  #synced = { x: NaN, y: NaN, z: NaN };
  /** @type {import('../math/eulerQuat.js').HalfAngles} */
  #half = { sx: 0, cx: 1, sy: 0, cy: 1, sz: 0, cz: 1 };

  /** A root node at the origin, with identity rotation and unit scale. */
  constructor() {
    /** The parent node, or null for a root. @type {Transform | null} */
    this.parent = null;
    /** The child nodes. @type {Transform[]} */
    this.children = [];
    /** A hidden node is not drawn, nor are its descendants. */
    this.visible = true;
    /** Local matrix (T · R · S), rebuilt by {@link Transform#updateMatrix}. */
    this.matrix = new Mat4();
    /** World matrix (parent's world matrix · local matrix), rebuilt by {@link Transform#updateMatrixWorld}. */
    this.worldMatrix = new Mat4();
    /** Whether updateMatrixWorld rebuilds the local matrix from position/quaternion/scale. */
    this.matrixAutoUpdate = true;
    /** Set when the world matrix must be recomputed at the next updateMatrixWorld. */
    this.worldMatrixNeedsUpdate = false;
    /** Local position. */
    this.position = new Vec3();
    /** Local scale. */
    this.scale = new Vec3(1, 1, 1);
    /** The up direction used by {@link Transform#lookAt}. */
    this.up = new Vec3(0, 1, 0);

    this.#quaternion = new Quat();
    this.#rotation = new Euler();
    this.#quaternion.onChange = this.#onQuaternionChange;
    this.#rotation.onChange = this.#onRotationChange;
  }

  /**
   * quaternion = the rotation of `rotation`, as {@link Quat#fromEuler} makes it, with the
   * half-angle sines and cosines of the angles that did not change taken from the last sync.
   */
  #syncQuaternion() {
    const e = this.#rotation;
    const x = e[0];
    const y = e[1];
    const z = e[2];
    // fromEuler throws its RangeError for an angle that is not finite.
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
      this.#quaternion.fromEuler(e, true);
      return;
    }
    // Object.is: a -0 after a 0 is a change, for sin(-0) is -0.
    const a = this.#synced;
    const h = this.#half;
    if (!Object.is(a.x, x)) {
      a.x = x;
      h.sx = Math.sin(x / 2);
      h.cx = Math.cos(x / 2);
    }
    if (!Object.is(a.y, y)) {
      a.y = y;
      h.sy = Math.sin(y / 2);
      h.cy = Math.cos(y / 2);
    }
    if (!Object.is(a.z, z)) {
      a.z = z;
      h.sz = Math.sin(z / 2);
      h.cz = Math.cos(z / 2);
    }
    const order = e.order === undefined ? 'YXZ' : e.order;
    quatFromHalfAngles(this.#quaternion, order, h);
  }

  /**
   * The local rotation as a unit quaternion. Assigning adopts the object (see the class docs).
   * @type {Quat}
   */
  get quaternion() {
    return this.#quaternion;
  }

  set quaternion(q) {
    if (!q || q.length !== 4 || typeof q.fromEuler !== 'function') {
      throw new TypeError(
        `gyrogl Transform.quaternion: the value is ${describe(q)}; expected a Quat (to copy numbers in, use transform.quaternion.set(x, y, z, w))`,
      );
    }
    if (q === this.#quaternion) return;
    if (this.#quaternion.onChange === this.#onQuaternionChange) this.#quaternion.onChange = NOOP;
    this.#quaternion = q;
    q.onChange = this.#onQuaternionChange;
    this.#onQuaternionChange();
  }

  /**
   * The local rotation as Euler angles in radians (x, y, z by axis; `order` says which turn
   * comes first). Assigning adopts the object (see the class docs).
   * @type {Euler}
   */
  get rotation() {
    return this.#rotation;
  }

  set rotation(e) {
    if (!e || e.length !== 3 || typeof e.fromQuaternion !== 'function') {
      throw new TypeError(
        `gyrogl Transform.rotation: the value is ${describe(e)}; expected an Euler (to copy angles in, use transform.rotation.set(x, y, z))`,
      );
    }
    if (e === this.#rotation) return;
    if (this.#rotation.onChange === this.#onRotationChange) this.#rotation.onChange = NOOP;
    this.#rotation = e;
    e.onChange = this.#onRotationChange;
    this.#onRotationChange();
  }

  /**
   * Moves this node under `parent` (or detaches it with null).
   * @param {Transform | null} parent
   * @param {boolean} [notifyParent=true] also add this to the parent's children
   * @throws {Error} when `parent` is this node or one of its descendants (that would make a cycle)
   */
  setParent(parent, notifyParent = true) {
    for (let p = parent; p; p = p.parent) {
      if (p === this) throw new Error('gyrogl Transform: setParent would make a node its own ancestor');
    }
    if (this.parent && parent !== this.parent) this.parent.removeChild(this, false);
    this.parent = parent;
    if (notifyParent && parent) parent.addChild(this, false);
  }

  /**
   * Adds a child (once).
   * @param {Transform} child
   * @param {boolean} [notifyChild=true] also set the child's parent to this
   */
  addChild(child, notifyChild = true) {
    if (!this.children.includes(child)) this.children.push(child);
    if (notifyChild) child.setParent(this, false);
  }

  /**
   * Removes a child.
   * @param {Transform} child
   * @param {boolean} [notifyChild=true] also set the child's parent to null
   */
  removeChild(child, notifyChild = true) {
    const i = this.children.indexOf(child);
    if (i !== -1) this.children.splice(i, 1);
    if (notifyChild) child.setParent(null, false);
  }

  /**
   * Updates the local matrix (if matrixAutoUpdate) and the world matrices of this subtree.
   * @param {boolean} [force] recompute the world matrix even if nothing was flagged
   * @param {boolean} [parentIsIdentity] whether the parent's world matrix is the identity, as
   *   the parent passes it to its children (tested here when not given)
   */
  updateMatrixWorld(force, parentIsIdentity) {
    if (this.matrixAutoUpdate) this.updateMatrix();
    if (this.worldMatrixNeedsUpdate || force) {
      const parent = this.parent;
      // I · M is M exactly; a scene root is usually the identity, and its children many.
      if (parent === null || (parentIsIdentity ?? isIdentity(parent.worldMatrix)))
        this.worldMatrix.copy(this.matrix);
      else this.worldMatrix.multiply(parent.worldMatrix, this.matrix);
      this.worldMatrixNeedsUpdate = false;
      // Children must follow a moved parent.
      force = true;
    }
    const children = this.children;
    if (children.length === 0) return;
    // Tested once here rather than by each child.
    const identity = isIdentity(this.worldMatrix);
    for (let i = 0; i < children.length; i++) children[i].updateMatrixWorld(force, identity);
  }

  /**
   * Rebuilds the local matrix from position, quaternion and scale.
   */
  updateMatrix() {
    this.matrix.compose(this.#quaternion, this.position, this.scale);
    this.worldMatrixNeedsUpdate = true;
  }

  /**
   * Calls `callback` on this node and then its descendants, depth first. A callback that
   * returns true skips that node's children.
   * @param {(node: Transform) => boolean | void} callback
   */
  traverse(callback) {
    if (callback(this)) return;
    for (let i = 0; i < this.children.length; i++) this.children[i].traverse(callback);
  }

  /**
   * Sets position, quaternion (and rotation) and scale from the local matrix.
   */
  decompose() {
    this.matrix.decompose(this.#quaternion, this.position, this.scale);
    this.#onQuaternionChange();
  }

  /**
   * Turns the node so that its +z axis points at `target` (or, with `invert`, its −z axis, as
   * a camera looks), with `up` as the up direction. Position is unchanged.
   * @param {ArrayLike<number>} target a point in the parent's coordinates
   * @param {boolean} [invert=false]
   * @example
   * airplane.lookAt([0, 0, -10]); // the nose (+z) towards the point
   */
  lookAt(target, invert = false) {
    if (invert) this.matrix.lookAt(this.position, target, this.up);
    else this.matrix.lookAt(target, this.position, this.up);
    this.matrix.getRotation(this.#quaternion);
    this.#onQuaternionChange();
  }
}

/**
 * Whether m is exactly the identity matrix (-0 counts as 0). Stops at the first difference.
 * @param {ArrayLike<number>} m
 * @returns {boolean}
 */
function isIdentity(m) {
  return (
    m[0] === 1 && m[1] === 0 && m[2] === 0 && m[3] === 0 &&
    m[4] === 0 && m[5] === 1 && m[6] === 0 && m[7] === 0 &&
    m[8] === 0 && m[9] === 0 && m[10] === 1 && m[11] === 0 &&
    m[12] === 0 && m[13] === 0 && m[14] === 0 && m[15] === 1
  ); // prettier-ignore
}
