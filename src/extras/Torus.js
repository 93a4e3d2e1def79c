import { Geometry } from '../core/Geometry.js';
import { checkFinite, checkSegments, withVertexData } from './options.js';

/**
 * @typedef {object} TorusOptions the options of a Torus (all optional)
 * @property {number} [radius=0.5] of the centre line
 * @property {number} [tube=0.2] radius of the tube
 * @property {number} [radialSegments=8] segments around the tube (integer ≥ 1)
 * @property {number} [tubularSegments=6] segments along the centre line (integer ≥ 1)
 * @property {number} [arc] radians (default 2π) of the centre line that are built
 */

/**
 * A torus around the z axis, centred on the origin (OGL 1.0.11's Torus): a tube of radius
 * `tube` whose centre line is the circle of radius `radius` in the xy-plane.
 *
 * With u the angle along the centre line (0 at +x, towards +y, up to `arc`) and v the angle
 * around the tube (0 on the outside, towards +z), a vertex is
 * ((radius + tube cos v) cos u, (radius + tube cos v) sin u, tube sin v) with
 * uv = (u fraction, v fraction). Vertices run v-ring by v-ring, u varying fastest.
 *
 * @example
 * const ring = new Torus(gl, { radius: 1, tube: 0.1, radialSegments: 12, tubularSegments: 48 });
 */
export class Torus extends Geometry {
  /**
   * @param {Geometry['gl']} gl the renderer's context (`renderer.gl`)
   * @param {TorusOptions & { attributes?: Record<string, object> }} [options] the torus's
   *   options, and `attributes`: extra attributes, to which position, normal, uv and index are added
   * @throws {Error} for a non-finite number or a segment count that is not a positive integer
   */
  constructor(gl, { attributes = {}, ...options } = {}) {
    super(gl, withVertexData(attributes, Torus.build(options)));
  }

  /**
   * The torus's vertex data, without WebGL.
   * @param {TorusOptions} [options]
   * @returns {import('./Plane.js').PrimitiveData} new arrays
   * @throws {Error} for invalid options
   */
  static build({
    radius = 0.5,
    tube = 0.2,
    radialSegments = 8,
    tubularSegments = 6,
    arc = Math.PI * 2,
  } = {}) {
    checkFinite('Torus', 'radius', radius);
    checkFinite('Torus', 'tube', tube);
    checkSegments('Torus', 'radialSegments', radialSegments);
    checkSegments('Torus', 'tubularSegments', tubularSegments);
    checkFinite('Torus', 'arc', arc);
    const rings = radialSegments;
    const steps = tubularSegments;
    const stride = steps + 1;
    const count = stride * (rings + 1);
    const position = new Float32Array(count * 3);
    const normal = new Float32Array(count * 3);
    const uv = new Float32Array(count * 2);
    const index = count > 65536 ? new Uint32Array(rings * steps * 6) : new Uint16Array(rings * steps * 6);

    let k = 0;
    for (let ring = 0; ring <= rings; ring++) {
      const v = (ring / rings) * Math.PI * 2;
      const cv = Math.cos(v);
      const sv = Math.sin(v);
      for (let step = 0; step <= steps; step++, k++) {
        const u = (step / steps) * arc;
        const cu = Math.cos(u);
        const su = Math.sin(u);
        const x = (radius + tube * cv) * cu;
        const y = (radius + tube * cv) * su;
        const z = tube * sv;
        position[k * 3] = x;
        position[k * 3 + 1] = y;
        position[k * 3 + 2] = z;
        // Normal: from the nearest point of the centre line to the vertex, normalised.
        const dx = x - radius * cu;
        const dy = y - radius * su;
        const length = Math.hypot(dx, dy, z);
        const scale = length > 0 ? 1 / length : 0;
        normal[k * 3] = dx * scale;
        normal[k * 3 + 1] = dy * scale;
        normal[k * 3 + 2] = z * scale;
        uv[k * 2] = step / steps;
        uv[k * 2 + 1] = ring / rings;
      }
    }

    let t = 0;
    for (let ring = 1; ring <= rings; ring++) {
      for (let step = 1; step <= steps; step++) {
        const a = ring * stride + step - 1;
        const b = (ring - 1) * stride + step - 1;
        const c = (ring - 1) * stride + step;
        const d = ring * stride + step;
        index[t++] = a;
        index[t++] = b;
        index[t++] = d;
        index[t++] = b;
        index[t++] = c;
        index[t++] = d;
      }
    }
    return { position, normal, uv, index };
  }
}
