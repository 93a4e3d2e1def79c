import { Geometry } from '../core/Geometry.js';
import { checkFinite, checkSegments, withVertexData } from './options.js';

/**
 * @typedef {object} CylinderOptions the options of a Cylinder (all optional)
 * @property {number} [radiusTop=0.5] radius at y = +height/2
 * @property {number} [radiusBottom=0.5] radius at y = -height/2
 * @property {number} [height=1]
 * @property {number} [radialSegments=8] segments around y (integer ≥ 1)
 * @property {number} [heightSegments=1] rings of quads from top to bottom (integer ≥ 1)
 * @property {boolean} [openEnded=false] true: no caps
 * @property {number} [thetaStart=0] radians, 0 at +z
 * @property {number} [thetaLength] radians (default 2π)
 */

/**
 * A cylinder or truncated cone around the y axis, centred on the origin (OGL 1.0.11's
 * Cylinder): the top ring at y = +height/2 has radiusTop, the bottom ring radiusBottom.
 *
 * Vertex order: the side, ring by ring from the top (theta = thetaStart at +z, increasing
 * towards +x; uv = (theta fraction, 1 at the top .. 0 at the bottom)), then the top cap
 * (if radiusTop ≠ 0), then the bottom cap (if radiusBottom ≠ 0); each cap is a centre
 * vertex and a ring, with uv = (0.5 + cos theta / 2, 0.5 ± sin theta / 2).
 * Side normals lean by the slope of the side, so a cone is lit as a cone.
 *
 * @example
 * const strut = new Cylinder(gl, { radiusTop: 0.02, radiusBottom: 0.02, height: 0.5, radialSegments: 6 });
 */
export class Cylinder extends Geometry {
  /**
   * @param {Geometry['gl']} gl the renderer's context (`renderer.gl`)
   * @param {CylinderOptions & { attributes?: Record<string, object> }} [options] the cylinder's
   *   options, and `attributes`: extra attributes, to which position, normal, uv and index are added
   * @throws {Error} for a non-finite number or a segment count that is not a positive integer
   */
  constructor(gl, { attributes = {}, ...options } = {}) {
    // Errors name the subclass (Cone) when there is one.
    super(gl, withVertexData(attributes, Cylinder.build(options, new.target.name)));
  }

  /**
   * The cylinder's vertex data, without WebGL.
   * @param {CylinderOptions} [options]
   * @param {string} [owner='Cylinder'] class name used in error messages
   * @returns {import('./Plane.js').PrimitiveData} new arrays
   * @throws {Error} for invalid options
   */
  static build(
    {
      radiusTop = 0.5,
      radiusBottom = 0.5,
      height = 1,
      radialSegments = 8,
      heightSegments = 1,
      openEnded = false,
      thetaStart = 0,
      thetaLength = Math.PI * 2,
    } = {},
    owner = 'Cylinder',
  ) {
    checkFinite(owner, 'radiusTop', radiusTop);
    checkFinite(owner, 'radiusBottom', radiusBottom);
    checkFinite(owner, 'height', height);
    checkSegments(owner, 'radialSegments', radialSegments);
    checkSegments(owner, 'heightSegments', heightSegments);
    checkFinite(owner, 'thetaStart', thetaStart);
    checkFinite(owner, 'thetaLength', thetaLength);
    const cols = radialSegments;
    const rows = heightSegments;
    const stride = cols + 1;
    const hasTop = !openEnded && radiusTop !== 0;
    const hasBottom = !openEnded && radiusBottom !== 0;
    const caps = (hasTop ? 1 : 0) + (hasBottom ? 1 : 0);
    const count = stride * (rows + 1) + caps * (stride + 1);
    const position = new Float32Array(count * 3);
    const normal = new Float32Array(count * 3);
    const uv = new Float32Array(count * 2);
    const triangles = cols * rows * 2 + caps * cols;
    const index = count > 65536 ? new Uint32Array(triangles * 3) : new Uint16Array(triangles * 3);

    let k = 0; // next vertex
    let t = 0; // next index entry
    const put = (x, y, z, nx, ny, nz, u, v) => {
      position[k * 3] = x;
      position[k * 3 + 1] = y;
      position[k * 3 + 2] = z;
      normal[k * 3] = nx;
      normal[k * 3 + 1] = ny;
      normal[k * 3 + 2] = nz;
      uv[k * 2] = u;
      uv[k * 2 + 1] = v;
      k++;
    };

    // Side. The outward normal of a line from (radiusTop, h/2) to (radiusBottom, -h/2) in the
    // (r, y) half-plane is proportional to (1, (radiusBottom - radiusTop) / height).
    const slope = (radiusBottom - radiusTop) / height;
    const nr = 1 / Math.hypot(1, slope);
    for (let row = 0; row <= rows; row++) {
      const fv = row / rows;
      const r = radiusTop + fv * (radiusBottom - radiusTop);
      const y = (0.5 - fv) * height;
      for (let col = 0; col <= cols; col++) {
        const fu = col / cols;
        const theta = thetaStart + fu * thetaLength;
        const s = Math.sin(theta);
        const c = Math.cos(theta);
        put(r * s, y, r * c, s * nr, slope * nr, c * nr, fu, 1 - fv);
      }
    }
    for (let col = 0; col < cols; col++) {
      for (let row = 0; row < rows; row++) {
        const upper = row * stride + col;
        const lower = upper + stride;
        index[t++] = upper;
        index[t++] = lower;
        index[t++] = upper + 1;
        index[t++] = lower;
        index[t++] = lower + 1;
        index[t++] = upper + 1;
      }
    }

    // Caps: a fan around a centre vertex, wound so that it faces away from the cylinder.
    const cap = (sign, r) => {
      const centre = k;
      const y = sign * height * 0.5;
      put(0, y, 0, 0, sign, 0, 0.5, 0.5);
      for (let col = 0; col <= cols; col++) {
        const theta = thetaStart + (col / cols) * thetaLength;
        const s = Math.sin(theta);
        const c = Math.cos(theta);
        put(r * s, y, r * c, 0, sign, 0, 0.5 + c * 0.5, 0.5 + sign * s * 0.5);
      }
      for (let col = 0; col < cols; col++) {
        const a = centre + 1 + col;
        if (sign > 0) {
          index[t++] = a;
          index[t++] = a + 1;
        } else {
          index[t++] = a + 1;
          index[t++] = a;
        }
        index[t++] = centre;
      }
    };
    if (hasTop) cap(1, radiusTop);
    if (hasBottom) cap(-1, radiusBottom);
    return { position, normal, uv, index };
  }
}
