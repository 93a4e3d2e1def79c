// Picking: a ray (origin + t · direction, direction unit length) from the camera through a
// point of the screen, tested against meshes: first their bounds, then their triangles.
// OGL 1.0.11-compatible API. Each mesh is tested in its own local coordinates, where its
// geometry and bounds are, by moving the ray there with the inverse world matrix.
import { Vec2 } from '../math/Vec2.js';
import { Vec3 } from '../math/Vec3.js';
import { Mat4 } from '../math/Mat4.js';
import { describe } from '../math/describe.js';

const inverseWorld = /* @__PURE__ */ new Mat4();
const localOrigin = /* @__PURE__ */ new Vec3();
const localDirection = /* @__PURE__ */ new Vec3();
const scaled = /* @__PURE__ */ new Vec3();
const va = /* @__PURE__ */ new Vec3();
const vb = /* @__PURE__ */ new Vec3();
const vc = /* @__PURE__ */ new Vec3();
const edge1 = /* @__PURE__ */ new Vec3();
const edge2 = /* @__PURE__ */ new Vec3();
const pvec = /* @__PURE__ */ new Vec3();
const tvec = /* @__PURE__ */ new Vec3();
const qvec = /* @__PURE__ */ new Vec3();
const faceNormal = /* @__PURE__ */ new Vec3();
const closestNormal = /* @__PURE__ */ new Vec3();
const barycoord = /* @__PURE__ */ new Vec3();
const toCenter = /* @__PURE__ */ new Vec3();
const uvA = /* @__PURE__ */ new Vec2();
const uvB = /* @__PURE__ */ new Vec2();
const uvC = /* @__PURE__ */ new Vec2();

/**
 * What a ray test stores on a mesh it hits, in `mesh.hit` (one object per mesh, reused by
 * every test). {@link Raycast#intersectBounds} sets the first three fields, at the point where
 * the ray enters the bounds; {@link Raycast#intersectMeshes} sets them at the nearest triangle,
 * and the rest.
 * @typedef {object} RaycastHit
 * @property {Vec3} localPoint the hit point in the mesh's local coordinates
 * @property {Vec3} point the hit point in world coordinates
 * @property {number} distance from the ray's origin to `point`, in world units
 * @property {Vec3} [localFaceNormal] unit normal of the triangle hit (its front side, counter-clockwise), local
 * @property {Vec3} [faceNormal] the same in world coordinates
 * @property {Vec2} [uv] the `uv` attribute interpolated at the hit point (when the geometry has one and `includeUV`)
 * @property {Vec3} [localNormal] the `normal` attribute interpolated at the hit point, local (with `includeNormal`)
 * @property {Vec3} [normal] the same in world coordinates, unit length
 */

/**
 * The parts of a mesh that a ray test reads: its geometry's `position` (and optional `index`,
 * `uv`, `normal`) attributes, `drawRange` and `bounds`, and its world matrix. A gyrogl or OGL
 * {@link Mesh} is one.
 * @typedef {object} RaycastMesh
 * @property {{attributes: Record<string, any>, drawRange?: {start: number, count: number}, bounds?: any, raycast?: string, computeBoundingSphere: () => void}} geometry
 *   `geometry.raycast = 'sphere'` tests the bounding sphere instead of the box
 * @property {ArrayLike<number>} worldMatrix
 * @property {RaycastHit} [hit] set by the tests
 */

/**
 * A ray for picking meshes with the mouse: {@link Raycast#castMouse} aims it from the camera
 * through a point of the screen, then {@link Raycast#intersectBounds} (fast: bounding boxes
 * or spheres) or {@link Raycast#intersectMeshes} (exact: every triangle) returns the meshes
 * it hits, nearest first, each with the hit in `mesh.hit` ({@link RaycastHit}).
 *
 * Meshes are read from their geometry's attribute data on the CPU (a geometry whose data is
 * only on the GPU cannot be picked); the world matrices are used as they are, so call
 * `scene.updateMatrixWorld()` (the renderer does at each render) after moving things.
 * @example
 * const raycast = new Raycast();
 * canvas.addEventListener('pointerdown', (e) => {
 *   const mouse = [(e.offsetX / canvas.clientWidth) * 2 - 1, 1 - (e.offsetY / canvas.clientHeight) * 2];
 *   raycast.castMouse(camera, mouse);
 *   const [nearest] = raycast.intersectMeshes([box, sphere]);
 *   if (nearest) console.log(nearest.hit.point, nearest.hit.uv);
 * });
 */
export class Raycast {
  constructor() {
    /** Where the ray starts, in world coordinates. */
    this.origin = new Vec3();
    /** Which way it goes, in world coordinates; unit length after {@link Raycast#castMouse}. */
    this.direction = new Vec3();
  }

  /**
   * Aims the ray from the camera through a point of the screen. A perspective camera casts
   * from its position; an orthographic one from the point under the mouse in the plane of
   * the camera (z = 0 in view coordinates), along the camera's −z axis.
   * @param {import('../core/Camera.js').Camera} camera its world matrix and projection as of
   *   the last render (or `camera.updateMatrixWorld()`)
   * @param {ArrayLike<number>} [mouse=[0, 0]] the point in normalized device coordinates:
   *   x from −1 (left edge) to 1 (right), y from −1 (bottom) to 1 (top)
   * @returns {this}
   * @throws {TypeError} when `mouse` is not two finite numbers
   * @example
   * raycast.castMouse(camera, [0, 0]); // through the centre of the view
   */
  castMouse(camera, mouse = [0, 0]) {
    const mx = mouse && mouse[0];
    const my = mouse && mouse[1];
    if (!Number.isFinite(mx) || !Number.isFinite(my)) {
      throw new TypeError(
        `gyrogl Raycast.castMouse: mouse is ${describe(mouse)}; expected [x, y], two finite numbers in normalized device coordinates (−1..1)`,
      );
    }
    const m = camera.worldMatrix;
    if (camera.type === 'orthographic') {
      // The view-space point under the mouse on the plane z = 0, then into the world.
      const { left, right, bottom, top, zoom } = camera;
      const x = (left + (right - left) * (mx * 0.5 + 0.5)) / zoom;
      const y = (bottom + (top - bottom) * (my * 0.5 + 0.5)) / zoom;
      this.origin.set(x, y, 0).applyMatrix4(m);
      this.direction.set(-m[8], -m[9], -m[10]).normalize();
    } else {
      // From the eye through the unprojected point halfway into the depth range.
      m.getTranslation(this.origin);
      this.direction.set(mx, my, 0.5);
      camera.unproject(this.direction);
      this.direction.sub(this.direction, this.origin).normalize();
    }
    return this;
  }

  /**
   * The meshes whose bounds the ray meets, nearest first: the bounding box
   * (`geometry.bounds`, computed when missing), or the bounding sphere for a geometry with
   * `raycast = 'sphere'`. A ray that starts inside the bounds hits at its origin.
   * @param {RaycastMesh | RaycastMesh[]} meshes
   * @param {{maxDistance?: number, output?: RaycastMesh[]}} [options] `maxDistance` (world
   *   units; unset or 0: no limit); `output`, an array to fill instead of a new one
   * @returns {any[]} the meshes hit (`output`), each with `mesh.hit` set
   */
  intersectBounds(meshes, { maxDistance, output = [] } = {}) {
    const list = Array.isArray(meshes) ? meshes : [meshes];
    const hits = output;
    hits.length = 0;
    for (const mesh of list) {
      const geometry = mesh.geometry;
      if (!geometry.bounds || geometry.bounds.radius === Infinity) geometry.computeBoundingSphere();
      const bounds = geometry.bounds;
      if (!bounds) continue; // no position data
      const limit = this.#toLocal(mesh, maxDistance);
      if (limit < Infinity && localOrigin.distance(bounds.center) - bounds.radius > limit) continue;

      let t = 0;
      if (geometry.raycast === 'sphere') {
        if (localOrigin.distance(bounds.center) > bounds.radius) {
          t = this.intersectSphere(bounds, localOrigin, localDirection);
          if (!t) continue;
        }
      } else if (!insideBox(bounds, localOrigin)) {
        t = this.intersectBox(bounds, localOrigin, localDirection);
        if (!t) continue;
      }
      if (t > limit) continue;
      if (!mesh.hit) mesh.hit = { localPoint: new Vec3(), point: new Vec3(), distance: 0 };
      this.#setPoint(mesh, t);
      hits.push(mesh);
    }
    return hits.sort(byDistance);
  }

  /**
   * The meshes whose triangles the ray meets, nearest first, with the nearest triangle of
   * each in `mesh.hit`: point, distance, face normal and, on request, the interpolated `uv`
   * and `normal` attributes. Only meshes whose bounds the ray meets are tested
   * ({@link Raycast#intersectBounds}); the triangles are those of `geometry.drawRange`, read
   * as a triangle list (`index` or consecutive vertices).
   * @param {RaycastMesh | RaycastMesh[]} meshes
   * @param {{cullFace?: boolean, maxDistance?: number, includeUV?: boolean, includeNormal?: boolean, output?: RaycastMesh[]}} [options]
   *   `cullFace` (default true): ignore triangles seen from the back (clockwise); `maxDistance`
   *   as for intersectBounds; `includeUV`, `includeNormal` (default true): interpolate those
   *   attributes; `output`: an array to fill instead of a new one
   * @returns {any[]} the meshes hit (`output`), each with `mesh.hit` set
   * @example
   * const [nearest] = raycast.intersectMeshes(scene.children, { cullFace: false });
   */
  intersectMeshes(
    meshes,
    { cullFace = true, maxDistance, includeUV = true, includeNormal = true, output = [] } = {},
  ) {
    const hits = this.intersectBounds(meshes, { maxDistance, output });
    for (let i = hits.length - 1; i >= 0; i--) {
      const mesh = hits[i];
      const limit = this.#toLocal(mesh, maxDistance);
      const { attributes, drawRange } = mesh.geometry;
      const { index, position } = attributes;
      const count = index
        ? (index.count ?? index.data.length)
        : (position.count ?? position.data.length / position.size);
      const start = Math.max(0, drawRange ? drawRange.start : 0);
      const end = Math.min(count, drawRange && drawRange.count ? start + drawRange.count : count);

      let nearest = Infinity;
      let ia = 0;
      let ib = 0;
      let ic = 0;
      for (let j = start; j + 2 < end; j += 3) {
        const a = index ? index.data[j] : j;
        const b = index ? index.data[j + 1] : j + 1;
        const c = index ? index.data[j + 2] : j + 2;
        readVec3(position, a, va);
        readVec3(position, b, vb);
        readVec3(position, c, vc);
        const t = this.intersectTriangle(va, vb, vc, cullFace, localOrigin, localDirection, faceNormal);
        if (t && t < nearest && t <= limit) {
          nearest = t;
          [ia, ib, ic] = [a, b, c];
          closestNormal.copy(faceNormal);
        }
      }
      if (nearest === Infinity) {
        hits.splice(i, 1);
        continue;
      }

      const hit = mesh.hit;
      this.#setPoint(mesh, nearest);
      if (!hit.faceNormal) {
        hit.localFaceNormal = new Vec3();
        hit.faceNormal = new Vec3();
        hit.uv = new Vec2();
        hit.localNormal = new Vec3();
        hit.normal = new Vec3();
      }
      hit.localFaceNormal.copy(closestNormal).normalize();
      hit.faceNormal.copy(closestNormal).transformDirection(mesh.worldMatrix);

      if (includeUV || includeNormal) {
        readVec3(position, ia, va);
        readVec3(position, ib, vb);
        readVec3(position, ic, vc);
        this.getBarycoord(hit.localPoint, va, vb, vc, barycoord);
      }
      const [wa, wb, wc] = barycoord;
      if (includeUV && attributes.uv) {
        readVec2(attributes.uv, ia, uvA);
        readVec2(attributes.uv, ib, uvB);
        readVec2(attributes.uv, ic, uvC);
        hit.uv.set(wa * uvA.x + wb * uvB.x + wc * uvC.x, wa * uvA.y + wb * uvB.y + wc * uvC.y);
      }
      if (includeNormal && attributes.normal) {
        readVec3(attributes.normal, ia, va);
        readVec3(attributes.normal, ib, vb);
        readVec3(attributes.normal, ic, vc);
        hit.localNormal.set(
          wa * va.x + wb * vb.x + wc * vc.x,
          wa * va.y + wb * vb.y + wc * vc.y,
          wa * va.z + wb * vb.z + wc * vc.z,
        );
        hit.normal.copy(hit.localNormal).transformDirection(mesh.worldMatrix);
      }
    }
    return hits.sort(byDistance);
  }

  /**
   * Where the ray meets a plane: origin + t · direction with (point − plane.origin) · normal = 0.
   * Unlike OGL's, it leaves `origin` and `direction` as they are and writes into `out`.
   * @param {{origin: ArrayLike<number>, normal: ArrayLike<number>}} plane a point of the plane and its normal
   * @param {Vec3} [origin=this.origin]
   * @param {Vec3} [direction=this.direction]
   * @param {Vec3} [out=new Vec3()] receives the point (allocated when not given)
   * @returns {Vec3 | 0} `out`, or 0 when the ray is parallel to the plane or points away from it
   * @example
   * const onGround = raycast.intersectPlane({ origin: [0, 0, 0], normal: [0, 1, 0] });
   */
  intersectPlane(plane, origin = this.origin, direction = this.direction, out = new Vec3()) {
    const n = plane.normal;
    const p = plane.origin;
    const along = direction.dot(n);
    if (along === 0) return 0;
    const t = ((p[0] - origin[0]) * n[0] + (p[1] - origin[1]) * n[1] + (p[2] - origin[2]) * n[2]) / along;
    if (!(t > 0)) return 0;
    return out.copy(direction).scale(t).add(origin);
  }

  /**
   * The distance along the ray to a sphere: where it enters, or where it leaves when the
   * origin is inside. `direction` must be unit length.
   * @param {{center: ArrayLike<number>, radius: number}} sphere
   * @param {Vec3} [origin=this.origin]
   * @param {Vec3} [direction=this.direction]
   * @returns {number} the distance, or 0 when the ray misses (or the sphere is behind it)
   */
  intersectSphere(sphere, origin = this.origin, direction = this.direction) {
    // |o + t·d − c|² = r²: with m = c − o and the closest approach tc = m · d,
    // t = tc ∓ √(r² − (|m|² − tc²)).
    toCenter.sub(/** @type {any} */ (sphere.center), origin);
    const tc = toCenter.dot(direction);
    const miss2 = toCenter.dot(toCenter) - tc * tc;
    const r2 = sphere.radius * sphere.radius;
    if (miss2 > r2) return 0;
    const half = Math.sqrt(r2 - miss2);
    const near = tc - half;
    const far = tc + half;
    if (far < 0) return 0;
    return near < 0 ? far : near;
  }

  /**
   * The distance along the ray to an axis-aligned box (the slab method: the ray is inside the
   * box where it is inside all three pairs of planes): where it enters, or where it leaves when
   * the origin is inside.
   * @param {{min: ArrayLike<number>, max: ArrayLike<number>}} box
   * @param {Vec3} [origin=this.origin]
   * @param {Vec3} [direction=this.direction]
   * @returns {number} the distance, or 0 when the ray misses (or the box is behind it)
   */
  intersectBox(box, origin = this.origin, direction = this.direction) {
    let enter = -Infinity;
    let leave = Infinity;
    for (let k = 0; k < 3; k++) {
      const o = origin[k];
      const d = direction[k];
      const lo = box.min[k];
      const hi = box.max[k];
      if (d === 0) {
        if (o < lo || o > hi) return 0; // parallel to this slab and outside it
        continue;
      }
      const t1 = (lo - o) / d;
      const t2 = (hi - o) / d;
      enter = Math.max(enter, Math.min(t1, t2));
      leave = Math.min(leave, Math.max(t1, t2));
      if (enter > leave) return 0;
    }
    if (leave < 0) return 0;
    return enter >= 0 ? enter : leave;
  }

  /**
   * The distance along the ray to the triangle a, b, c (Möller and Trumbore, "Fast,
   * minimum storage ray/triangle intersection", 1997: solve o + t·d = a + u·(b − a) + v·(c − a)
   * by Cramer's rule). The front side is the one from which a, b, c run counter-clockwise.
   * @param {Vec3} a
   * @param {Vec3} b
   * @param {Vec3} c
   * @param {boolean} [backfaceCulling=true] miss a triangle seen from its back
   * @param {Vec3} [origin=this.origin]
   * @param {Vec3} [direction=this.direction]
   * @param {Vec3} [normal] receives (b − a) × (c − a), the front normal (not normalised)
   * @returns {number} the distance in units of |direction|, or 0 when the ray misses
   */
  intersectTriangle(
    a,
    b,
    c,
    backfaceCulling = true,
    origin = this.origin,
    direction = this.direction,
    normal = faceNormal,
  ) {
    edge1.sub(b, a);
    edge2.sub(c, a);
    normal.cross(edge1, edge2);
    pvec.cross(direction, edge2);
    // det = edge1 · (d × edge2) = −d · normal: positive when the ray meets the front side.
    const det = edge1.dot(pvec);
    if (det === 0 || (backfaceCulling && det < 0)) return 0;
    tvec.sub(origin, a);
    const u = tvec.dot(pvec) / det;
    if (u < 0 || u > 1) return 0;
    qvec.cross(tvec, edge1);
    const v = direction.dot(qvec) / det;
    if (v < 0 || u + v > 1) return 0;
    const t = edge2.dot(qvec) / det;
    return t > 0 ? t : 0;
  }

  /**
   * The barycentric coordinates of `point` in the triangle a, b, c: the weights (wa, wb, wc),
   * summing to 1, with point = wa·a + wb·b + wc·c for a point of the triangle's plane.
   * @param {Vec3} point
   * @param {Vec3} a
   * @param {Vec3} b
   * @param {Vec3} c
   * @param {Vec3} [target=new Vec3()] receives the weights
   * @returns {Vec3} `target`; (−2, −1, −1) for a triangle without area (as OGL)
   */
  getBarycoord(point, a, b, c, target = new Vec3()) {
    // point − a = wb·(b − a) + wc·(c − a), projected on both edges: a 2×2 system (Gram matrix).
    edge1.sub(b, a);
    edge2.sub(c, a);
    tvec.sub(point, a);
    const d11 = edge1.dot(edge1);
    const d12 = edge1.dot(edge2);
    const d22 = edge2.dot(edge2);
    const p1 = tvec.dot(edge1);
    const p2 = tvec.dot(edge2);
    const det = d11 * d22 - d12 * d12;
    if (det === 0) return target.set(-2, -1, -1);
    const wb = (d22 * p1 - d12 * p2) / det;
    const wc = (d11 * p2 - d12 * p1) / det;
    return target.set(1 - wb - wc, wb, wc);
  }

  /**
   * Moves the ray into the mesh's local coordinates (localOrigin, localDirection unit) and
   * returns maxDistance in local units (Infinity for none).
   * @param {RaycastMesh} mesh
   * @param {number | undefined} maxDistance
   */
  #toLocal(mesh, maxDistance) {
    inverseWorld.inverse(/** @type {any} */ (mesh.worldMatrix));
    localOrigin.copy(this.origin).applyMatrix4(inverseWorld);
    localDirection.copy(this.direction).transformDirection(inverseWorld);
    if (!maxDistance) return Infinity;
    return maxDistance * scaled.copy(this.direction).scaleRotateMatrix4(inverseWorld).len();
  }

  /**
   * Sets mesh.hit's points and world distance for the local distance t along the local ray.
   * @param {RaycastMesh} mesh
   * @param {number} t
   */
  #setPoint(mesh, t) {
    const hit = mesh.hit;
    hit.localPoint.copy(localDirection).scale(t).add(localOrigin);
    hit.point.copy(hit.localPoint).applyMatrix4(mesh.worldMatrix);
    hit.distance = hit.point.distance(this.origin);
  }
}

/** @param {{min: ArrayLike<number>, max: ArrayLike<number>}} box @param {Vec3} p */
function insideBox(box, p) {
  for (let k = 0; k < 3; k++) if (p[k] < box.min[k] || p[k] > box.max[k]) return false;
  return true;
}

/** @param {RaycastMesh} m @param {RaycastMesh} n */
function byDistance(m, n) {
  return m.hit.distance - n.hit.distance;
}

/**
 * Element `i` of an attribute (its size, stride and offset honoured) into a Vec3.
 * @param {{data: ArrayLike<number> & {BYTES_PER_ELEMENT?: number}, size?: number, stride?: number, offset?: number}} attr
 * @param {number} i
 * @param {Vec3} out
 */
function readVec3(attr, i, out) {
  const k = first(attr, i);
  const size = attr.size || 3;
  return out.set(attr.data[k], size > 1 ? attr.data[k + 1] : 0, size > 2 ? attr.data[k + 2] : 0);
}

/** @param {Parameters<typeof readVec3>[0]} attr @param {number} i @param {Vec2} out */
function readVec2(attr, i, out) {
  const k = first(attr, i);
  return out.set(attr.data[k], attr.data[k + 1]);
}

/** Index into attr.data of element i's first component. @param {Parameters<typeof readVec3>[0]} attr @param {number} i */
function first(attr, i) {
  const bytes = attr.data.BYTES_PER_ELEMENT || 4;
  const step = attr.stride ? attr.stride / bytes : attr.size || 3;
  return (attr.offset ? attr.offset / bytes : 0) + i * step;
}
