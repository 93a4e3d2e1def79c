// What the library passes to its own inner-loop methods. V8 keeps an array load fast while the
// arrays it sees share a few shapes; a frozen constant array (another elements kind) passed by
// one method into another's hot path made that path polymorphic for the rest of the program
// (Mat4.fromQuaternion once called compose with frozen [0, 0, 0] and [1, 1, 1]). This test
// wraps every method of the math classes and drives the public operations, including those
// that call other methods inside; no call may receive a frozen array. It says nothing about
// speed (bench/math.js's mixed mode measures that).
import { describe, it, expect, afterAll } from 'vitest';
import { Vec2 } from '../../src/math/Vec2.js';
import { Vec3 } from '../../src/math/Vec3.js';
import { Vec4 } from '../../src/math/Vec4.js';
import { Mat3 } from '../../src/math/Mat3.js';
import { Mat4 } from '../../src/math/Mat4.js';
import { Quat } from '../../src/math/Quat.js';
import { Euler } from '../../src/math/Euler.js';
import { Color } from '../../src/math/Color.js';

const CLASSES = { Vec2, Vec3, Vec4, Mat3, Mat4, Quat, Euler, Color };
const frozenArgs = [];
const restore = [];
for (const [className, C] of Object.entries(CLASSES)) {
  for (const name of Object.getOwnPropertyNames(C.prototype)) {
    const d = Object.getOwnPropertyDescriptor(C.prototype, name);
    if (name === 'constructor' || typeof d.value !== 'function') continue;
    const original = d.value;
    C.prototype[name] = function (...args) {
      args.forEach((a, i) => {
        if (a && typeof a === 'object' && (Array.isArray(a) || ArrayBuffer.isView(a)) && Object.isFrozen(a)) {
          frozenArgs.push(`${className}#${name} argument ${i}`);
        }
      });
      return original.apply(this, args);
    };
    restore.push(() => (C.prototype[name] = original));
  }
}
afterAll(() => restore.forEach((r) => r()));

describe('the math classes pass no frozen array into their own methods', () => {
  it('for the operations that call other methods inside', () => {
    const q = new Quat().fromEuler(new Euler(0.3, -0.7, 1.1, 'YXZ'));
    const m = new Mat4().compose(q, new Vec3(1, 2, 3), new Vec3(2, 3, 4));
    const calls = [
      () => new Mat4().fromQuaternion(q),
      () => new Mat4().fromQuaternion([0, 0, 0.6, 0.8]),
      () => m.getRotation(new Quat()),
      () => m.getScaling(new Vec3()),
      () => m.getTranslation(new Vec3()),
      () => m.decompose(new Quat(), new Vec3(), new Vec3()),
      () => new Mat4().copy(m).inverse(),
      () => new Mat4().multiply(m, m),
      () => new Mat4().lookAt(new Vec3(1, 2, 3), new Vec3(0, 0, 0), new Vec3(0, 1, 0)),
      () => new Mat4().fromPerspective({ fov: 0.8, aspect: 1.5, near: 0.1, far: 100 }),
      () => new Mat4().copy(m).rotate(0.5, [0, 1, 0]),
      () => new Mat4().copy(m).translate([1, 0, 0]).scale([2, 2, 2]),
      () => new Mat3().fromQuaternion(q),
      () => new Mat3().getNormalMatrix(m),
      () => new Quat().fromMatrix3(new Mat3().fromQuaternion(q)),
      () => new Quat().fromAxisAngle([0, 1, 0], 0.5),
      () => new Quat().copy(q).slerp(new Quat(0, 0.6, 0, 0.8), 0.3),
      () => new Euler().fromRotationMatrix(m),
      () => new Euler().fromQuaternion(q, 'ZXY'),
      () => new Euler(0.1, 0.2, 0.3).reorder('XZY'),
      () => new Vec3(1, 2, 3).applyMatrix4(m).applyQuaternion(q).transformDirection(m),
      () => new Vec3(1, 2, 3).applyMatrix3(new Mat3().fromQuaternion(q)),
      () => new Vec4(1, 2, 3, 4).applyMatrix4(m),
      () => new Vec2(1, 2).applyMatrix3(new Mat3()),
      () => new Color('#336699'),
    ];
    for (const call of calls) call();
    expect(frozenArgs).toEqual([]);
  });
});
