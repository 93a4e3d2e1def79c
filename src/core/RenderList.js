// The list of meshes a frame draws: visible, drawable, not frustum-culled, then sorted into
// opaque, transparent and UI groups. Used by Renderer.

/**
 * The sort methods a {@link RenderList} orders by: the renderer's, so that a program that
 * replaces `renderer.sortOpaque` (as OGL allows) changes the order.
 * @typedef {object} SortMethods
 * @property {(a: any, b: any) => number} sortOpaque
 * @property {(a: any, b: any) => number} sortTransparent
 * @property {(a: any, b: any) => number} sortUI
 */

/**
 * Collects, culls and sorts the meshes of a scene graph, into one reused array (so that a
 * frame makes no array) or a new one.
 */
export class RenderList {
  /**
   * @param {SortMethods} sorter whose sort methods decide the order within each group
   */
  constructor(sorter) {
    this.#sorter = sorter;
  }

  /** @type {SortMethods} */
  #sorter;

  /** @type {any[]} */
  #list = [];

  // Opaque, then transparent, then UI meshes, each group in the order of its sort method.
  /** @type {(a: any, b: any) => number} */
  #compare = (a, b) => {
    const group = renderGroup(a);
    const other = renderGroup(b);
    if (group !== other) return group - other;
    if (group === 0) return this.#sorter.sortOpaque(a, b);
    return group === 1 ? this.#sorter.sortTransparent(a, b) : this.#sorter.sortUI(a, b);
  };

  /**
   * The meshes to draw, in order.
   * @param {import('./Transform.js').Transform} scene
   * @param {import('./Camera.js').Camera | undefined} camera
   * @param {boolean} frustumCull skip meshes outside the camera's frustum (needs the camera)
   * @param {boolean} sort
   * @param {boolean} reuse fill the reused array (cleared by {@link RenderList#release})
   *   instead of a new one
   * @returns {any[]}
   */
  collect(scene, camera, frustumCull, sort, reuse) {
    const cull = !!(camera && frustumCull);
    if (cull) camera.updateFrustum();
    const list = reuse ? this.#list : [];
    const count = collectVisible(scene, cull ? camera : null, list, 0);
    list.length = count;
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
    // Array#sort copies the array even when it has nothing to do. Its first step finds a run
    // (each item compares >= 0 with the one before, or each < 0, and then it reverses it); when
    // that run is the whole list, so is the result, without the copy. Meshes that tie on all
    // but their id give the reversed run: the scene has them oldest first, OGL draws them newest
    // first.
    const compare = this.#compare;
    let ascending = true;
    let descending = true;
    for (let i = 1; i < count && (ascending || descending); i++) {
      if (compare(list[i], list[i - 1]) < 0) ascending = false;
      else descending = false;
    }
    if (count > 1 && descending) list.reverse();
    else if (!ascending) list.sort(compare);
    return list;
  }

  /** Empties the reused array, so that it keeps no removed mesh alive until the next frame. */
  release() {
    this.#list.fill(null);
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
