// gyrogl/math: pure math, no DOM and no WebGL; works in Node and in the browser.
//
// Where each idea lives (a class file is the API; the computations sit in function modules):
// - Vectors, matrices, colours: Vec2.js, Vec3.js, Vec4.js, Mat3.js, Mat4.js (its inverse and
//   determinant in mat4Inverse.js, T·R·S and back in mat4Compose.js), Color.js.
// - Quaternions: Quat.js; the Hamilton product in quatProduct.js; slerp, angleTo and
//   rotateTowards in quatInterpolation.js; the shortest arc in shortestArc.js; exp and log
//   (rotation vectors) in rotationVector.js; matrix → quaternion (Shepperd) in shepperd.js.
// - Euler angles: Euler.js; the six Tait-Bryan orders as closed forms, Euler → quaternion in
//   eulerQuat.js and Euler ↔ matrix in eulerMatrix.js; all 24 sequences in conventions.js.
// - Rotation toolkit: swingTwist.js, quatMean.js, alignVectors.js (with symmetricEigen4.js),
//   randomQuat.js, Slerp.js and RotationSpline.js (keyframes.js reads their input).
// - Huge, tiny and non-finite input: every fallback in rangeSafe.js; the checks and their
//   error messages in rotationInput.js, describe.js.
export { Vec2 } from './Vec2.js';
export { Vec3 } from './Vec3.js';
export { Vec4 } from './Vec4.js';
export { Mat3 } from './Mat3.js';
export { Mat4 } from './Mat4.js';
export { Quat } from './Quat.js';
export { Euler } from './Euler.js';
export { Color } from './Color.js';
// prettier-ignore
export { quatFromEuler, eulerFromQuat, mat4FromEuler, eulerFromMat4, isGimbalLocked, parseSequence, EULER_SEQUENCES } from './conventions.js';
export { swingTwist } from './swingTwist.js';
export { quatMean } from './quatMean.js';
export { alignVectors } from './alignVectors.js';
export { randomQuat } from './randomQuat.js';
export { Slerp } from './Slerp.js';
export { RotationSpline } from './RotationSpline.js';

/** @typedef {import('./conventions.js').EulerSequence} EulerSequence */
