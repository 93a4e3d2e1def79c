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
/** @typedef {import('./core/Renderer.js').GLContext} GLContext */
/** @typedef {import('./core/Renderer.js').RendererOptions} RendererOptions */
/** @typedef {import('./core/Mesh.js').MeshOptions} MeshOptions */
/** @typedef {import('./core/Program.js').ProgramOptions} ProgramOptions */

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
export { AxesHelper } from './extras/AxesHelper.js';
export { GridHelper } from './extras/GridHelper.js';
export { InstancedMesh } from './extras/InstancedMesh.js';
export {
  loadModel,
  loadTexture,
  parseModel,
  ModelError,
  TextureError,
  DEFAULT_MAX_MODEL_BYTES,
} from './extras/loaders.js';
