import { notify } from './rotationInput.js';
import { describe } from './describe.js';

/**
 * A rotation drawn uniformly from SO(3) (docs/rotations.md#random-rotations), by
 * K. Shoemake's subgroup algorithm ("Uniform random rotations", Graphics Gems III, 1992):
 * with u₁, u₂, u₃ uniform in [0, 1),
 * q = (√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃).
 * Uniform on the unit 3-sphere, hence on rotations (the angle θ has density (1 − cos θ)/π).
 * Calls `random` exactly three times and uses nothing else, so a seeded generator gives a
 * reproducible sequence. Notifies if `out` is a Quat.
 * @template {{ [index: number]: number }} T
 * @param {T} out receives [x, y, z, w]
 * @param {() => number} [random=Math.random] returns numbers in [0, 1)
 * @returns {T} out
 * @throws {RangeError} if random() returns a value outside [0, 1] or not a number
 */
export function randomQuat(out, random = Math.random) {
  const u1 = random();
  const u2 = random();
  const u3 = random();
  if (!(u1 >= 0 && u1 <= 1 && u2 >= 0 && u2 <= 1 && u3 >= 0 && u3 <= 1)) badRandom(u1, u2, u3);
  const a = Math.sqrt(1 - u1);
  const b = Math.sqrt(u1);
  const t2 = 2 * Math.PI * u2;
  const t3 = 2 * Math.PI * u3;
  out[0] = a * Math.sin(t2);
  out[1] = a * Math.cos(t2);
  out[2] = b * Math.sin(t3);
  out[3] = b * Math.cos(t3);
  notify(out);
  return out;
}

/**
 * @param {number} u1
 * @param {number} u2
 * @param {number} u3
 */
function badRandom(u1, u2, u3) {
  const u = [u1, u2, u3];
  for (let i = 0; i < 3; i++) {
    if (!(u[i] >= 0 && u[i] <= 1)) {
      throw new RangeError(
        `randomQuat: random() returned ${describe(u[i])} (call ${i + 1} of 3); expected a number in [0, 1)`,
      );
    }
  }
}
