import { Cylinder } from './Cylinder.js';
import { checkFinite } from './options.js';

/**
 * @typedef {object} ConeOptions the options of a Cone (all optional); the others are
 *   Cylinder's, with the same defaults
 * @property {number} [radius=0.5] radius of the base
 * @property {number} [height=1] from the base to the apex
 * @property {number} [radialSegments=8] segments around y (integer ≥ 1)
 * @property {number} [heightSegments=1] rings of quads from apex to base (integer ≥ 1)
 * @property {boolean} [openEnded=false] true: no base cap
 * @property {number} [thetaStart=0] radians, 0 at +z
 * @property {number} [thetaLength] radians (default 2π)
 */

/**
 * A cone around the y axis, centred on the origin: apex at y = +height/2, base of the given
 * radius at y = -height/2 (as three.js's ConeGeometry). OGL has no Cone; this is a Cylinder
 * with radiusTop 0, so its vertex layout is Cylinder's: the side (whose top ring is the
 * apex, repeated), then the base cap unless openEnded.
 *
 * @example
 * const top = new Cone(gl, { radius: 0.5, height: 1, radialSegments: 24 });
 */
export class Cone extends Cylinder {
  /**
   * @param {import('../core/Geometry.js').Geometry['gl']} gl the renderer's context (`renderer.gl`)
   * @param {ConeOptions & { attributes?: Record<string, object> }} [options] the cone's options,
   *   and `attributes`: extra attributes, to which position, normal, uv and index are added
   * @throws {Error} for a non-finite number or a segment count that is not a positive integer
   */
  constructor(gl, { radius = 0.5, ...options } = {}) {
    // Checked here so that the message names the Cone's own option, not radiusBottom.
    checkFinite('Cone', 'radius', radius);
    super(gl, { ...options, radiusTop: 0, radiusBottom: radius });
  }

  /**
   * The cone's vertex data, without WebGL.
   * @param {ConeOptions} [options]
   * @returns {import('./Plane.js').PrimitiveData} new arrays
   * @throws {Error} for invalid options
   */
  static build({ radius = 0.5, ...options } = {}) {
    checkFinite('Cone', 'radius', radius);
    return Cylinder.build({ ...options, radiusTop: 0, radiusBottom: radius }, 'Cone');
  }
}
