// A thick line through a list of 3D points, drawn as a triangle strip whose width is set in
// screen pixels: each point becomes two vertices pushed apart, in the vertex shader, along
// the screen-space normal of the line (with a mitre at the joints).
import { Geometry } from '../core/Geometry.js';
import { Program } from '../core/Program.js';
import { Mesh } from '../core/Mesh.js';
import { Vec2 } from '../math/Vec2.js';
import { Color } from '../math/Color.js';
import { describe } from '../math/describe.js';

// Screen-space extrusion. Points are projected to clip space, divided by w and stretched by
// the aspect ratio so that directions are measured in square units; the extrusion normal is
// the perpendicular of the mean of the incoming and outgoing directions, lengthened by
// 1/cos of half the joint angle (capped at 1/0.3) when uMiter is 1. The offset is scaled by
// w so that it is uThickness CSS pixels wide after the perspective division, whatever the
// depth (`pixel` is one CSS pixel in clip units at the vertex's depth: the viewport is 2
// units tall). The arithmetic matches OGL 1.0.11's Polyline so that both draw the same pixels.
const defaultVertex = /* glsl */ `
precision highp float;

attribute vec3 position;
attribute vec3 prev;
attribute vec3 next;
attribute float side;
attribute vec2 uv;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform vec2 uResolution;
uniform float uDPR;
uniform float uThickness;
uniform float uMiter;

varying vec2 vUv;

void main() {
    vUv = uv;

    mat4 toClip = projectionMatrix * modelViewMatrix;
    vec4 here = toClip * vec4(position, 1.0);
    vec4 before = toClip * vec4(prev, 1.0);
    vec4 after = toClip * vec4(next, 1.0);

    vec2 stretch = vec2(uResolution.x / uResolution.y, 1.0);
    vec2 hereScreen = here.xy / here.w * stretch;
    vec2 beforeScreen = before.xy / before.w * stretch;
    vec2 afterScreen = after.xy / after.w * stretch;

    vec2 incoming = normalize(hereScreen - beforeScreen);
    vec2 outgoing = normalize(afterScreen - hereScreen);
    vec2 tangent = normalize(incoming + outgoing);

    vec2 offset = vec2(-tangent.y, tangent.x);
    float cosHalf = max(0.3, dot(offset, vec2(-incoming.y, incoming.x)));
    offset /= mix(1.0, cosHalf, uMiter);
    offset /= stretch;

    float pixel = here.w * (1.0 / (uResolution.y / uDPR));
    offset *= pixel * uThickness;
    here.xy -= offset * side;

    gl_Position = here;
}
`;

const defaultFragment = /* glsl */ `
precision highp float;

uniform vec3 uColor;

varying vec2 vUv;

void main() {
    gl_FragColor = vec4(uColor, 1.0);
}
`;

/**
 * @typedef {ArrayLike<number>} PointLike any [x, y, z] (a Vec3, an array, a Float32Array ...)
 */

/**
 * A polyline with a constant width in screen pixels, OGL-compatible:
 * `new Polyline(gl, {points, uniforms: {uColor: {value: new Color('#f00')}, uThickness: {value: 3}}})`,
 * then add `polyline.mesh` to the scene. After changing the points in place call
 * {@link Polyline#updateGeometry}; after the canvas is resized call {@link Polyline#resize}.
 *
 * Uniforms the default shaders use (each is created when not passed in `uniforms`, and
 * then also exposed as a property): `uResolution` (`resolution`, drawing-buffer size in
 * pixels), `uDPR` (`dpr`, the renderer's device pixel ratio), `uThickness` (`thickness`,
 * line width in CSS pixels, default 1), `uColor` (`color`, default black), `uMiter`
 * (`miter`, 1 = mitred joints, 0 = plain; default 1). Attributes given to the shaders:
 * position, prev, next (vec3), side (float, -1 or +1), uv (vec2: u across, v along the line).
 * @example
 * const points = [new Vec3(0, 0, 0), new Vec3(1, 1, 0), new Vec3(2, 0, 0)];
 * const line = new Polyline(gl, { points, uniforms: { uColor: { value: new Color('#d33') }, uThickness: { value: 3 } } });
 * line.mesh.setParent(scene);
 * points[1].y = 2; // later: move a point in place, then
 * line.updateGeometry();
 */
export class Polyline {
  /**
   * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer (OGL-style, with gl.renderer)
   * @param {object} options
   * @param {PointLike[]} options.points at least two points; the array is kept (not copied)
   * @param {string} [options.vertex] vertex shader source (default: the screen-space extrusion above)
   * @param {string} [options.fragment] fragment shader source (default: flat `uColor`)
   * @param {Record<string, {value: any}>} [options.uniforms] extra or overriding uniforms;
   *   the missing default uniforms are added to this object
   * @param {Record<string, object>} [options.attributes] extra attributes for the Geometry
   * @throws {TypeError | RangeError} when points is not an array (TypeError) or has fewer than two points (RangeError)
   */
  constructor(
    gl,
    {
      points,
      vertex = defaultVertex,
      fragment = defaultFragment,
      uniforms = {},
      attributes = {},
    } = /** @type {any} */ ({}),
  ) {
    if (!Array.isArray(points) || points.length < 2) {
      const got = Array.isArray(points) ? `an array of ${points.length} point(s)` : describe(points);
      const message = `Polyline: options.points is ${got}; expected an array of at least 2 points`;
      throw Array.isArray(points) ? new RangeError(message) : new TypeError(message);
    }
    /** The context of the Renderer this line belongs to. @type {import('../core/Renderer.js').GLContext} */
    this.gl = gl;
    /** The points the line goes through (the caller's array). @type {PointLike[]} */
    this.points = points;
    /** Number of points, fixed at construction. @type {number} */
    this.count = points.length;

    const vertices = this.count * 2;
    /** Two copies of each point (one per side). @type {Float32Array} */
    this.position = new Float32Array(vertices * 3);
    /** The previous point of each vertex (extrapolated at the start). @type {Float32Array} */
    this.prev = new Float32Array(vertices * 3);
    /** The next point of each vertex (extrapolated at the end). @type {Float32Array} */
    this.next = new Float32Array(vertices * 3);

    const side = new Float32Array(vertices);
    const uv = new Float32Array(vertices * 2);
    const segments = this.count - 1;
    const index = vertices > 65536 ? new Uint32Array(segments * 6) : new Uint16Array(segments * 6);
    for (let i = 0; i < this.count; i++) {
      const v = i / segments;
      side[2 * i] = -1;
      side[2 * i + 1] = 1;
      uv[4 * i] = 0;
      uv[4 * i + 1] = v;
      uv[4 * i + 2] = 1;
      uv[4 * i + 3] = v;
    }
    // Segment i joins vertices 2i, 2i+1 (point i) to 2i+2, 2i+3 (point i+1); both triangles
    // are counter-clockwise on screen whatever the line's direction.
    for (let i = 0; i < segments; i++) {
      const a = 2 * i;
      index.set([a, a + 1, a + 2, a + 2, a + 1, a + 3], 6 * i);
    }

    /** The line's vertex data (two vertices per point). @type {Geometry} */
    this.geometry = new Geometry(gl, {
      ...attributes,
      position: { size: 3, data: this.position },
      prev: { size: 3, data: this.prev },
      next: { size: 3, data: this.next },
      side: { size: 1, data: side },
      uv: { size: 2, data: uv },
      index: { size: 1, data: index },
    });
    this.updateGeometry();

    /** Set when the uniform was created here. @type {{value: Vec2}|undefined} */
    this.resolution = undefined;
    /** The `uDPR` uniform, when this Polyline created it. @type {{value: number}|undefined} */
    this.dpr = undefined;
    /** The `uThickness` uniform (CSS pixels), when this Polyline created it. @type {{value: number}|undefined} */
    this.thickness = undefined;
    /** The `uColor` uniform, when this Polyline created it. @type {{value: Color}|undefined} */
    this.color = undefined;
    /** The `uMiter` uniform (1 mitred, 0 plain), when this Polyline created it. @type {{value: number}|undefined} */
    this.miter = undefined;
    if (!uniforms.uResolution) this.resolution = uniforms.uResolution = { value: new Vec2() };
    if (!uniforms.uDPR) this.dpr = uniforms.uDPR = { value: 1 };
    if (!uniforms.uThickness) this.thickness = uniforms.uThickness = { value: 1 };
    if (!uniforms.uColor) this.color = uniforms.uColor = { value: new Color('#000') };
    if (!uniforms.uMiter) this.miter = uniforms.uMiter = { value: 1 };
    this.resize();

    /** The line's shader program. @type {Program} */
    this.program = new Program(gl, { vertex, fragment, uniforms });
    /** Add this to the scene. @type {Mesh} */
    this.mesh = new Mesh(gl, { geometry: this.geometry, program: this.program });
  }

  /**
   * Copies the current coordinates of `points` into the position/prev/next buffers and
   * marks them for upload. Call it after moving points in place. The number of points
   * cannot change (make a new Polyline for that).
   * @returns {void}
   * @throws {Error} when points.length differs from the count at construction
   */
  updateGeometry() {
    const { points, count, position, prev, next } = this;
    if (points.length !== count) {
      throw new Error(
        `Polyline.updateGeometry: points.length is ${points.length} but the line was built with ${count} points; ` +
          'create a new Polyline to change the number of points',
      );
    }
    for (let i = 0; i < count; i++) {
      const p = points[i];
      // Neighbours; past either end the line is extended by mirroring the other neighbour.
      const b = i > 0 ? points[i - 1] : null;
      const a = i < count - 1 ? points[i + 1] : null;
      for (let k = 0; k < 3; k++) {
        const pk = p[k];
        const bk = b ? b[k] : pk - a[k] + pk;
        const ak = a ? a[k] : pk - b[k] + pk;
        const o = 6 * i + k;
        position[o] = position[o + 3] = pk;
        prev[o] = prev[o + 3] = bk;
        next[o] = next[o + 3] = ak;
      }
    }
    const attrs = this.geometry.attributes;
    attrs.position.needsUpdate = true;
    attrs.prev.needsUpdate = true;
    attrs.next.needsUpdate = true;
  }

  /**
   * Refreshes the uniforms created by this Polyline from the canvas: `uResolution` from
   * gl.canvas.width/height (drawing-buffer pixels) and `uDPR` from the renderer's dpr.
   * Uniforms passed in by the caller are left alone. Call it after the renderer's setSize.
   * @returns {void}
   */
  resize() {
    if (this.resolution) this.resolution.value.set(this.gl.canvas.width, this.gl.canvas.height);
    if (this.dpr) {
      const renderer = this.gl.renderer;
      this.dpr.value = renderer && renderer.dpr ? renderer.dpr : 1;
    }
  }
}
