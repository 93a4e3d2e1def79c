import { Geometry } from '../core/Geometry.js';
import { checkFinite, checkSegments, withVertexData } from './options.js';
import { Plane } from './Plane.js';

/**
 * @typedef {object} BoxOptions the options of a Box (all optional)
 * @property {number} [width=1] size along x
 * @property {number} [height=1] size along y
 * @property {number} [depth=1] size along z
 * @property {number} [widthSegments=1] integer ≥ 1
 * @property {number} [heightSegments=1] integer ≥ 1
 * @property {number} [depthSegments=1] integer ≥ 1
 */

/**
 * An axis-aligned box centred on the origin (OGL 1.0.11's Box): six separate faces, each
 * with its own vertices, flat normals and a full 0..1 uv square.
 *
 * Faces in vertex order: +x, -x, +y, -y, -z, +z.
 * As in OGL 1.0.11, the ±y faces are split into `depthSegments` columns across x and
 * `widthSegments` rows along z (the two counts swapped); this is kept so that a Box matches
 * OGL's vertex for vertex.
 *
 * @example
 * const box = new Box(gl, { width: 2, height: 0.1, depth: 0.5 });
 */
export class Box extends Geometry {
  /**
   * @param {Geometry['gl']} gl the renderer's context (`renderer.gl`)
   * @param {BoxOptions & { attributes?: Record<string, object> }} [options] the box's
   *   options, and `attributes`: extra attributes, to which position, normal, uv and index are added
   * @throws {Error} for a non-finite size or a segment count that is not a positive integer
   */
  constructor(gl, { attributes = {}, ...options } = {}) {
    super(gl, withVertexData(attributes, Box.build(options)));
  }

  /**
   * The box's vertex data, without WebGL.
   * @param {BoxOptions} [options]
   * @returns {import('./Plane.js').PrimitiveData} new arrays
   * @throws {Error} for invalid options
   */
  static build({
    width = 1,
    height = 1,
    depth = 1,
    widthSegments = 1,
    heightSegments = 1,
    depthSegments = 1,
  } = {}) {
    checkFinite('Box', 'width', width);
    checkFinite('Box', 'height', height);
    checkFinite('Box', 'depth', depth);
    checkSegments('Box', 'widthSegments', widthSegments);
    checkSegments('Box', 'heightSegments', heightSegments);
    checkSegments('Box', 'depthSegments', depthSegments);
    const ws = widthSegments;
    const hs = heightSegments;
    const ds = depthSegments;

    // [grid width, grid height, offset, columns, rows, u axis, v axis, w axis, uDir, vDir]
    /** @type {Array<[number, number, number, number, number, number, number, number, number, number]>} */
    const faces = [
      [depth, height, width, ds, hs, 2, 1, 0, -1, -1], // +x
      [depth, height, -width, ds, hs, 2, 1, 0, 1, -1], // -x
      [width, depth, height, ds, ws, 0, 2, 1, 1, 1], // +y (segment counts swapped, as OGL)
      [width, depth, -height, ds, ws, 0, 2, 1, 1, -1], // -y
      [width, height, -depth, ws, hs, 0, 1, 2, -1, -1], // -z
      [width, height, depth, ws, hs, 0, 1, 2, 1, -1], // +z
    ];
    let vertices = 0;
    let quads = 0;
    for (const f of faces) {
      vertices += (f[3] + 1) * (f[4] + 1);
      quads += f[3] * f[4];
    }
    const position = new Float32Array(vertices * 3);
    const normal = new Float32Array(vertices * 3);
    const uv = new Float32Array(vertices * 2);
    const index = vertices > 65536 ? new Uint32Array(quads * 6) : new Uint16Array(quads * 6);

    let i = 0;
    let ii = 0;
    for (const [gw, gh, offset, cols, rows, u, v, w, uDir, vDir] of faces) {
      Plane.buildPlane(position, normal, uv, index, gw, gh, offset, cols, rows, u, v, w, uDir, vDir, i, ii);
      i += (cols + 1) * (rows + 1);
      ii += cols * rows;
    }
    return { position, normal, uv, index };
  }
}
