import { Geometry } from '../core/Geometry.js';
import { checkFinite, checkSegments, withVertexData } from './options.js';

/**
 * @typedef {object} SphereOptions the options of a Sphere (all optional)
 * @property {number} [radius=0.5]
 * @property {number} [widthSegments=16] segments around y (integer ≥ 1)
 * @property {number} [heightSegments] (default ceil(widthSegments / 2)) segments from top to bottom (integer ≥ 1)
 * @property {number} [phiStart=0] radians
 * @property {number} [phiLength] radians (default 2π)
 * @property {number} [thetaStart=0] radians, from +y
 * @property {number} [thetaLength] radians (default π)
 */

/**
 * A UV sphere centred on the origin (OGL 1.0.11's Sphere), or a part of one.
 *
 * theta is the polar angle from +y (0 at the top, π at the bottom); phi the azimuth, with
 * phi = 0 at -x and phi = π/2 at +z. A vertex at (theta, phi) sits at
 * radius · (-cos phi · sin theta, cos theta, sin phi · sin theta), with
 * uv = (phi fraction, 1 - theta fraction). Rows run from thetaStart downwards.
 *
 * The index array holds only the real triangles (docs/differences-from-ogl.md).
 *
 * @example
 * const ball = new Sphere(gl, { radius: 1, widthSegments: 32 });
 */
export class Sphere extends Geometry {
  /**
   * @param {Geometry['gl']} gl the renderer's context (`renderer.gl`)
   * @param {SphereOptions & { attributes?: Record<string, object> }} [options] the sphere's
   *   options, and `attributes`: extra attributes, to which position, normal, uv and index are added
   * @throws {Error} for a non-finite number or a segment count that is not a positive integer
   */
  constructor(gl, { attributes = {}, ...options } = {}) {
    super(gl, withVertexData(attributes, Sphere.build(options)));
  }

  /**
   * The sphere's vertex data, without WebGL.
   * @param {SphereOptions} [options]
   * @returns {import('./Plane.js').PrimitiveData} new arrays
   * @throws {Error} for invalid options
   */
  static build({
    radius = 0.5,
    widthSegments = 16,
    heightSegments = Math.ceil(widthSegments * 0.5),
    phiStart = 0,
    phiLength = Math.PI * 2,
    thetaStart = 0,
    thetaLength = Math.PI,
  } = {}) {
    checkFinite('Sphere', 'radius', radius);
    checkSegments('Sphere', 'widthSegments', widthSegments);
    checkSegments('Sphere', 'heightSegments', heightSegments);
    checkFinite('Sphere', 'phiStart', phiStart);
    checkFinite('Sphere', 'phiLength', phiLength);
    checkFinite('Sphere', 'thetaStart', thetaStart);
    checkFinite('Sphere', 'thetaLength', thetaLength);
    const cols = widthSegments;
    const rows = heightSegments;
    const stride = cols + 1;
    const count = stride * (rows + 1);
    const position = new Float32Array(count * 3);
    const normal = new Float32Array(count * 3);
    const uv = new Float32Array(count * 2);

    let k = 0;
    for (let row = 0; row <= rows; row++) {
      const fv = row / rows;
      const theta = thetaStart + fv * thetaLength;
      const sinT = Math.sin(theta);
      const cosT = Math.cos(theta);
      for (let col = 0; col <= cols; col++, k++) {
        const fu = col / cols;
        const phi = phiStart + fu * phiLength;
        const x = -radius * Math.cos(phi) * sinT;
        const y = radius * cosT;
        const z = radius * Math.sin(phi) * sinT;
        position[k * 3] = x;
        position[k * 3 + 1] = y;
        position[k * 3 + 2] = z;
        // The normal is the direction from the centre (zero for a zero radius).
        const length = Math.hypot(x, y, z);
        const scale = length > 0 ? 1 / length : 0;
        normal[k * 3] = x * scale;
        normal[k * 3 + 1] = y * scale;
        normal[k * 3 + 2] = z * scale;
        uv[k * 2] = fu;
        uv[k * 2 + 1] = 1 - fv;
      }
    }

    // At a pole one triangle of each quad collapses to a line; it is left out.
    const topPole = thetaStart <= 0;
    const bottomPole = thetaStart + thetaLength >= Math.PI;
    const triangles = rows * cols * 2 - (topPole ? cols : 0) - (bottomPole ? cols : 0);
    const index =
      count > 65536
        ? new Uint32Array(Math.max(triangles, 0) * 3)
        : new Uint16Array(Math.max(triangles, 0) * 3);
    let t = 0;
    for (let row = 0; row < rows; row++) {
      for (let col = 0; col < cols; col++) {
        const upperLeft = row * stride + col;
        const upperRight = upperLeft + 1;
        const lowerLeft = upperLeft + stride;
        const lowerRight = lowerLeft + 1;
        if (row !== 0 || !topPole) {
          index[t++] = upperRight;
          index[t++] = upperLeft;
          index[t++] = lowerRight;
        }
        if (row !== rows - 1 || !bottomPole) {
          index[t++] = upperLeft;
          index[t++] = lowerLeft;
          index[t++] = lowerRight;
        }
      }
    }
    return { position, normal, uv, index };
  }
}
