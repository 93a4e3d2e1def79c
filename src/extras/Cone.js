import { Cylinder } from './Cylinder.js';

function checkRadius(radius) {
  if (typeof radius !== 'number' || !Number.isFinite(radius)) {
    throw new Error(`Cone: option "radius" must be a finite number, got ${String(radius)}`);
  }
}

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
   * @param {object} [options]
   * @param {number} [options.radius=0.5] radius of the base
   * @param {number} [options.height=1] from the base to the apex
   * @param {number} [options.radialSegments=8] segments around y (integer ≥ 1)
   * @param {number} [options.heightSegments=1] rings of quads from apex to base (integer ≥ 1)
   * @param {boolean} [options.openEnded=false] true: no base cap
   * @param {number} [options.thetaStart=0] radians, 0 at +z
   * @param {number} [options.thetaLength] radians (default 2π)
   * @param {object} [options.attributes={}] extra attributes; position, normal, uv and index are added to it
   * @throws {Error} for a non-finite number or a segment count that is not a positive integer
   */
  constructor(
    gl,
    {
      radius = 0.5,
      height = 1,
      radialSegments = 8,
      heightSegments = 1,
      openEnded = false,
      thetaStart = 0,
      thetaLength = Math.PI * 2,
      attributes = {},
    } = {},
  ) {
    // Checked here so that the message names the Cone's own option, not radiusBottom.
    checkRadius(radius);
    super(gl, {
      radiusTop: 0,
      radiusBottom: radius,
      height,
      radialSegments,
      heightSegments,
      openEnded,
      thetaStart,
      thetaLength,
      attributes,
    });
  }

  /**
   * The cone's vertex data, without WebGL.
   * @param {object} [options] as the constructor's (without `attributes`)
   * @param {number} [options.radius=0.5]
   * @param {number} [options.height=1]
   * @param {number} [options.radialSegments=8]
   * @param {number} [options.heightSegments=1]
   * @param {boolean} [options.openEnded=false]
   * @param {number} [options.thetaStart=0]
   * @param {number} [options.thetaLength] (default 2π)
   * @returns {import('./Plane.js').PrimitiveData} new arrays
   * @throws {Error} for invalid options
   */
  static build({
    radius = 0.5,
    height = 1,
    radialSegments = 8,
    heightSegments = 1,
    openEnded = false,
    thetaStart = 0,
    thetaLength = Math.PI * 2,
  } = {}) {
    checkRadius(radius);
    return Cylinder.build(
      {
        radiusTop: 0,
        radiusBottom: radius,
        height,
        radialSegments,
        heightSegments,
        openEnded,
        thetaStart,
        thetaLength,
      },
      'Cone',
    );
  }
}
