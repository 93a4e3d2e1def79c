// A drawable node: geometry + program, with the matrix uniforms filled in from the camera.
// OGL 1.0.11-compatible API.
import { checkContext } from './checkContext.js';
import { Transform } from './Transform.js';
import { Mat3 } from '../math/Mat3.js';
import { Mat4 } from '../math/Mat4.js';
import { describe } from '../math/describe.js';

let ID = 0;

/**
 * Called before / after a mesh draws.
 * @callback MeshRenderCallback
 * @param {{mesh: Mesh, camera?: import('./Camera.js').Camera}} info
 * @returns {any}
 */

/**
 * Options of {@link Mesh}.
 * @typedef {object} MeshOptions
 * @property {import('./Geometry.js').Geometry} geometry the vertex data to draw (required)
 * @property {import('./Program.js').Program} program the shader program to draw it with (required)
 * @property {number} [mode=gl.TRIANGLES] primitive type
 * @property {boolean} [frustumCulled=true] skip drawing when outside the camera's frustum
 * @property {number} [renderOrder=0] draw order within its group (opaque, transparent, UI); 0 = sort by depth
 */

/**
 * A geometry drawn with a program, placed in the scene graph.
 *
 * When drawn with a camera it sets these uniforms of its program (adding any that are
 * missing): `modelMatrix` (its world matrix), `viewMatrix`, `modelViewMatrix`,
 * `normalMatrix` (inverse transpose of modelViewMatrix's 3×3 part), `projectionMatrix` and
 * `cameraPosition` (world).
 * @example
 * const mesh = new Mesh(gl, { geometry, program });
 * mesh.setParent(scene);
 * mesh.rotation.y = Math.PI / 4;
 */
export class Mesh extends Transform {
  /**
   * @param {import('./Renderer.js').GLContext} gl the context of a {@link Renderer}
   * @param {MeshOptions} options
   * @throws {TypeError} when gl is not a Renderer's context, or geometry / program is missing
   */
  constructor(
    gl,
    {
      geometry,
      program,
      mode = gl && gl.TRIANGLES,
      frustumCulled = true,
      renderOrder = 0,
    } = /** @type {MeshOptions} */ ({}),
  ) {
    super();
    checkContext('Mesh', gl);
    if (!geometry || typeof geometry.draw !== 'function')
      throw new TypeError(`gyrogl Mesh: option 'geometry' is ${describe(geometry)}; expected a Geometry`);
    if (!program || typeof program.use !== 'function')
      throw new TypeError(`gyrogl Mesh: option 'program' is ${describe(program)}; expected a Program`);
    /** The context of the Renderer this mesh belongs to. @type {import('./Renderer.js').GLContext} */
    this.gl = gl;
    /** Unique id. */
    this.id = ID++;
    /** The vertex data drawn. @type {import('./Geometry.js').Geometry} */
    this.geometry = geometry;
    /** The shader program it is drawn with. @type {import('./Program.js').Program} */
    this.program = program;
    /** Primitive type, e.g. gl.TRIANGLES or gl.LINES. */
    this.mode = mode;
    /** Whether the renderer may skip it when it is outside the camera's frustum. */
    this.frustumCulled = frustumCulled;
    /** Draw order within its render group. */
    this.renderOrder = renderOrder;
    /** Depth used for sorting, set by the renderer. */
    this.zDepth = 0;
    /** viewMatrix · worldMatrix, updated by draw. */
    this.modelViewMatrix = new Mat4();
    /** Normal matrix of modelViewMatrix, updated by draw. */
    this.normalMatrix = new Mat3();
    /** Callbacks run before each draw, in the order added (see onBeforeRender). @type {MeshRenderCallback[]} */
    this.beforeRenderCallbacks = [];
    /** Callbacks run after each draw, in the order added (see onAfterRender). @type {MeshRenderCallback[]} */
    this.afterRenderCallbacks = [];
  }

  /**
   * Adds a callback run before each draw (after the matrix uniforms are set).
   * @param {MeshRenderCallback} f
   * @returns {this}
   */
  onBeforeRender(f) {
    this.beforeRenderCallbacks.push(f);
    return this;
  }

  /**
   * Adds a callback run after each draw.
   * @param {MeshRenderCallback} f
   * @returns {this}
   */
  onAfterRender(f) {
    this.afterRenderCallbacks.push(f);
    return this;
  }

  /**
   * Draws the mesh. Its world matrix must be up to date (the renderer sees to that).
   * @param {{camera?: import('./Camera.js').Camera, previous?: any}} [options] without a
   *   camera, the program's matrix uniforms are left as they are; `previous` is the node the
   *   renderer drew just before this one, in the same loop
   */
  draw(options) {
    const camera = options ? options.camera : undefined;
    const program = this.program;
    const u = program.uniforms;
    if (camera) {
      if (
        !u.modelMatrix ||
        !u.viewMatrix ||
        !u.modelViewMatrix ||
        !u.normalMatrix ||
        !u.projectionMatrix ||
        !u.cameraPosition
      ) {
        for (const name of MATRIX_UNIFORMS) if (!u[name]) u[name] = { value: null };
      }
      this.modelViewMatrix.multiply(camera.viewMatrix, this.worldMatrix);
      this.normalMatrix.getNormalMatrix(this.modelViewMatrix);
      u.modelMatrix.value = this.worldMatrix;
      u.viewMatrix.value = camera.viewMatrix;
      u.modelViewMatrix.value = this.modelViewMatrix;
      u.normalMatrix.value = this.normalMatrix;
      u.projectionMatrix.value = camera.projectionMatrix;
      u.cameraPosition.value = camera.worldPosition;
    }
    const before = this.beforeRenderCallbacks;
    for (let i = 0; i < before.length; i++) if (before[i]) before[i]({ mesh: this, camera });

    // A mirroring world matrix turns the winding around: swap the front face to keep culling right.
    const flipFaces = !!program.cullFace && this.worldMatrix.determinant() < 0;
    const previous = options ? options.previous : undefined;
    const sameProgram = !!camera && usesProgramOf(this, previous);
    // With the program of the draw just before, only the matrices of its uniforms differ.
    if (sameProgram) program.useAgain(flipFaces, this.worldMatrix, this.modelViewMatrix, this.normalMatrix);
    else program.use({ flipFaces });
    if (sameProgram && previous.geometry === this.geometry) this.geometry.drawAgain(this.mode);
    else this.geometry.draw({ mode: this.mode, program });

    const after = this.afterRenderCallbacks;
    for (let i = 0; i < after.length; i++) if (after[i]) after[i]({ mesh: this, camera });
  }

  /**
   * Detaches the mesh from its parent and deletes the GL objects of its geometry and program.
   * Pass `{geometry: false}` / `{program: false}` to keep ones shared with other meshes.
   * @param {{geometry?: boolean, program?: boolean}} [options]
   */
  remove({ geometry = true, program = true } = {}) {
    if (this.parent) this.parent.removeChild(this);
    if (geometry) this.geometry.remove();
    if (program) this.program.remove();
  }
}

const MATRIX_UNIFORMS = [
  'modelMatrix',
  'viewMatrix',
  'modelViewMatrix',
  'normalMatrix',
  'projectionMatrix',
  'cameraPosition',
];

/**
 * Whether `mesh` draws right after `previous` with the same program: `previous` was drawn
 * just before it by Mesh's own draw, and no callback of either runs in between. No code of
 * the program's user can then have changed a uniform, a texture, an attribute or the render
 * state since that draw; only the matrices Mesh.draw sets itself differ.
 * @param {Mesh} mesh
 * @param {any} previous
 * @returns {boolean}
 */
function usesProgramOf(mesh, previous) {
  return (
    !!previous &&
    previous.program === mesh.program &&
    previous.draw === Mesh.prototype.draw &&
    mesh.draw === Mesh.prototype.draw &&
    previous.afterRenderCallbacks.length === 0 &&
    mesh.beforeRenderCallbacks.length === 0
  );
}
