/**
 * Everything: the math of {@link "gyrogl/math"} and the WebGL layer, with OGL 1.0.11's API
 * where OGL has the name. `import { Renderer, Camera, Mesh, Quat } from 'gyrogl'`.
 * @module gyrogl
 */
export * from '../../src/index.js';
