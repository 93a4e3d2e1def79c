import { Geometry } from '../core/Geometry.js';
import { checkFinite, checkSegments, withVertexData } from './options.js';

/**
 * @typedef {object} PrimitiveData
 * Plain vertex data of a primitive, usable without WebGL (in Node, in build scripts).
 * @property {Float32Array} position 3 floats per vertex.
 * @property {Float32Array} normal 3 floats per vertex, unit length.
 * @property {Float32Array} uv 2 floats per vertex, in [0, 1].
 * @property {Uint16Array|Uint32Array} index 3 vertex indices per triangle, counter-clockwise
 *   seen from the side the normals point to; Uint32Array only when there are more than 65536 vertices.
 */

/**
 * @typedef {object} PlaneOptions the options of a Plane (all optional)
 * @property {number} [width=1] size along x
 * @property {number} [height=1] size along y
 * @property {number} [widthSegments=1] columns of quads (integer ≥ 1)
 * @property {number} [heightSegments=1] rows of quads (integer ≥ 1)
 */

/**
 * A flat rectangle in the xy-plane, centred on the origin, facing +z (OGL 1.0.11's Plane).
 *
 * Vertices run row by row from the top-left corner (-width/2, +height/2) to the right and
 * down; uv (0, 1) is the top-left corner and (1, 0) the bottom-right one.
 *
 * @example
 * const plane = new Plane(gl, { width: 2, height: 1, widthSegments: 4 });
 */
export class Plane extends Geometry {
  /**
   * @param {Geometry['gl']} gl the renderer's context (`renderer.gl`)
   * @param {PlaneOptions & { attributes?: Record<string, object> }} [options] the plane's
   *   options, and `attributes`: extra attributes, to which position, normal, uv and index are added
   * @throws {Error} for a non-finite size or a segment count that is not a positive integer
   */
  constructor(gl, { attributes = {}, ...options } = {}) {
    super(gl, withVertexData(attributes, Plane.build(options)));
  }

  /**
   * The plane's vertex data, without WebGL.
   * @param {PlaneOptions} [options]
   * @returns {PrimitiveData} new arrays
   * @throws {Error} for invalid options
   */
  static build({ width = 1, height = 1, widthSegments = 1, heightSegments = 1 } = {}) {
    checkFinite('Plane', 'width', width);
    checkFinite('Plane', 'height', height);
    checkSegments('Plane', 'widthSegments', widthSegments);
    checkSegments('Plane', 'heightSegments', heightSegments);
    const count = (widthSegments + 1) * (heightSegments + 1);
    const position = new Float32Array(count * 3);
    const normal = new Float32Array(count * 3);
    const uv = new Float32Array(count * 2);
    // Uint16 indices reach 65535, so up to 65536 vertices fit.
    const index =
      count > 65536
        ? new Uint32Array(widthSegments * heightSegments * 6)
        : new Uint16Array(widthSegments * heightSegments * 6);
    Plane.buildPlane(position, normal, uv, index, width, height, 0, widthSegments, heightSegments);
    return { position, normal, uv, index };
  }

  /**
   * Writes one grid of quads into existing arrays (as OGL's `Plane.buildPlane`; Box uses it
   * for its faces). The grid spans `width` × `height` in the plane of axes `u` and `v`,
   * offset by `depth / 2` along axis `w`; its normal points along +w when `depth >= 0`, else -w.
   *
   * @param {Float32Array} position written at vertices `i` ...
   * @param {Float32Array} normal written at vertices `i` ...
   * @param {Float32Array} uv written at vertices `i` ...
   * @param {Uint16Array|Uint32Array} index written from quad `ii` (6 indices per quad) on
   * @param {number} width extent along axis u
   * @param {number} height extent along axis v
   * @param {number} depth twice the offset along axis w; its sign picks the normal's direction
   * @param {number} wSegs quads along u
   * @param {number} hSegs quads along v
   * @param {number} [u=0] component (0 = x, 1 = y, 2 = z) that the grid's columns run along
   * @param {number} [v=1] component that the grid's rows run along
   * @param {number} [w=2] component of the normal
   * @param {number} [uDir=1] +1 or -1: direction of increasing columns along axis u
   * @param {number} [vDir=-1] +1 or -1: direction of increasing rows along axis v
   * @param {number} [i=0] first vertex to write
   * @param {number} [ii=0] first quad to write
   * @returns {void}
   */
  static buildPlane(
    position,
    normal,
    uv,
    index,
    width,
    height,
    depth,
    wSegs,
    hSegs,
    u = 0,
    v = 1,
    w = 2,
    uDir = 1,
    vDir = -1,
    i = 0,
    ii = 0,
  ) {
    const first = i;
    const stride = wSegs + 1;
    const stepU = width / wSegs;
    const stepV = height / hSegs;
    const facing = depth >= 0 ? 1 : -1;
    for (let row = 0; row <= hSegs; row++) {
      const along = row * stepV - height / 2;
      for (let col = 0; col <= wSegs; col++) {
        const across = col * stepU - width / 2;
        const p = (first + row * stride + col) * 3;
        position[p + u] = across * uDir;
        position[p + v] = along * vDir;
        position[p + w] = depth / 2;
        normal[p + u] = 0;
        normal[p + v] = 0;
        normal[p + w] = facing;
        const t = (first + row * stride + col) * 2;
        uv[t] = col / wSegs;
        uv[t + 1] = 1 - row / hSegs;
      }
    }
    // Two triangles per quad, split along the diagonal from the next row's corner to the next column's.
    let k = ii * 6;
    for (let row = 0; row < hSegs; row++) {
      for (let col = 0; col < wSegs; col++) {
        const corner = first + row * stride + col;
        const below = corner + stride;
        index[k++] = corner;
        index[k++] = below;
        index[k++] = corner + 1;
        index[k++] = below;
        index[k++] = below + 1;
        index[k++] = corner + 1;
      }
    }
  }
}
