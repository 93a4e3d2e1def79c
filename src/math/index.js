// gyrogl/math: pure math, no DOM and no WebGL; works in Node and in the browser.
export { Vec2 } from './Vec2.js';
export { Vec3 } from './Vec3.js';
export { Vec4 } from './Vec4.js';
export { Mat3 } from './Mat3.js';
export { Mat4 } from './Mat4.js';
export { Quat } from './Quat.js';
export { Euler } from './Euler.js';
export { Color } from './Color.js';
export {
  quatFromEuler,
  eulerFromQuat,
  mat4FromEuler,
  eulerFromMat4,
  isGimbalLocked,
  parseSequence,
  EULER_SEQUENCES,
} from './conventions.js';
export { swingTwist } from './swingTwist.js';
export { quatMean } from './quatMean.js';
export { alignVectors } from './alignVectors.js';
export { randomQuat } from './randomQuat.js';
export { Slerp } from './Slerp.js';
export { RotationSpline } from './RotationSpline.js';
