// gyrogl: everything. The math alone is also available as 'gyrogl/math'.
export * from './math/index.js';

// core: thin WebGL wrappers (OGL 1.0.11-compatible API)
export { Renderer } from './core/Renderer.js';
export { Camera } from './core/Camera.js';
export { Transform } from './core/Transform.js';
export { Mesh } from './core/Mesh.js';
export { Program } from './core/Program.js';
export { Geometry } from './core/Geometry.js';
export { Texture } from './core/Texture.js';
export { RenderTarget } from './core/RenderTarget.js';

// The option and context types, for TypeScript and JSDoc users: `import type { MeshOptions } from 'gyrogl'`.
/**
 * The WebGL context of a {@link Renderer} (`renderer.gl`), which every GL object takes first:
 * a WebGL 2 or WebGL 1 context with `gl.renderer` pointing back at its Renderer.
 * @typedef {import('./core/Renderer.js').GLContext} GLContext
 */
/**
 * The options of `new Renderer(options)`: canvas, size, device pixel ratio, context attributes.
 * @typedef {import('./core/Renderer.js').RendererOptions} RendererOptions
 */
/**
 * The options of `new Mesh(gl, options)`: geometry and program (required), mode, culling, order.
 * @typedef {import('./core/Mesh.js').MeshOptions} MeshOptions
 */
/**
 * The options of `new Program(gl, options)`: the two shaders, uniforms and render state.
 * @typedef {import('./core/Program.js').ProgramOptions} ProgramOptions
 */

// extras: built on core
export { Plane } from './extras/Plane.js';
export { Box } from './extras/Box.js';
export { Sphere } from './extras/Sphere.js';
export { Cylinder } from './extras/Cylinder.js';
export { Cone } from './extras/Cone.js';
export { Torus } from './extras/Torus.js';
export { Polyline } from './extras/Polyline.js';
export { Orbit } from './extras/Orbit.js';
export { Raycast } from './extras/Raycast.js';
/**
 * What {@link Raycast} stores on a mesh it hits, in `mesh.hit`: points, distance, normals, uv.
 * @typedef {import('./extras/Raycast.js').RaycastHit} RaycastHit
 */
export { AxesHelper } from './extras/AxesHelper.js';
export { GridHelper } from './extras/GridHelper.js';
export { InstancedMesh } from './extras/InstancedMesh.js';
export {
  loadModel,
  loadTexture,
  GLTFLoader,
  parseGLTF,
  parseModel,
  ModelError,
  TextureError,
  DEFAULT_MAX_MODEL_BYTES,
} from './extras/loaders.js';
