/**
 * The math alone, without DOM or WebGL (it runs in Node too): vectors, matrices, quaternions,
 * Euler angles in all 24 conventions and the rotation toolkit, all in float64.
 * `import { Quat, Euler } from 'gyrogl/math'`.
 * @module gyrogl/math
 */
export * from '../../src/math/index.js';
