// Slerp and RotationSpline (docs/rotations.md#keyframe-slerp, #rotation-spline): the
// properties that define them, checked against closed forms and finite differences built
// here; errors and notification. (The scipy comparisons are in rotation-scipy.test.js.)
import { describe, it, expect } from 'vitest';
import { Quat, Slerp, RotationSpline } from '../../src/math/index.js';
import { unit, rotDist, hamilton, axisAngleQuat, relative, angleOf, rng } from './rotation-oracles.js';

/** Random keys with consecutive steps under maxStep radians, and increasing times. */
function keyframes(seed, n, maxStep = 2) {
  const r = rng(seed);
  const times = [r() * 2 - 1];
  const quats = [unit([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5])];
  for (let i = 1; i < n; i++) {
    times.push(times[i - 1] + 0.2 + 2 * r());
    const step = axisAngleQuat(unit([r() - 0.5, r() - 0.5, r() - 0.5]), r() * maxStep);
    const q = hamilton(quats[i - 1], step);
    quats.push(i % 2 ? q.map((c) => -c) : q); // the sign of a key does not matter
  }
  return { times, quats };
}

/** Body angular velocity by central differences: log(q(t−h)⁻¹ q(t+h)) / 2h. */
function bodyRate(f, t, h) {
  const d = relative(f(t - h), f(t + h));
  const s = d[3] < 0 ? -1 : 1;
  const v = Math.hypot(d[0], d[1], d[2]);
  const k = v === 0 ? 0 : (s * angleOf(d)) / v / (2 * h);
  return [d[0] * k, d[1] * k, d[2] * k];
}

/** s.at(t, q) into a Quat q returns q and notifies it exactly once. */
function expectQuatOutNotifiedOnce(s, t) {
  const q = new Quat();
  let n = 0;
  q.onChange = () => n++;
  expect(s.at(t, q)).toBe(q);
  expect(n).toBe(1);
}

describe('Slerp (docs/rotations.md#keyframe-slerp)', () => {
  it('passes through the keys and turns at a constant rate about a fixed axis in between', () => {
    for (let seed = 1; seed <= 20; seed++) {
      const { times, quats } = keyframes(seed, 2 + (seed % 6));
      const s = new Slerp(times, quats);
      times.forEach((t, i) => expect(rotDist(s.at(t, new Quat()), quats[i])).toBeLessThan(1e-14));
      for (let i = 0; i + 1 < times.length; i++) {
        const step = relative(quats[i], quats[i + 1]);
        const theta = angleOf(step);
        const axis = unit(step.slice(0, 3).map((c) => (step[3] < 0 ? -c : c)));
        for (const f of [0.1, 0.5, 0.9]) {
          const t = times[i] + f * (times[i + 1] - times[i]);
          expect(
            rotDist(s.at(t, [0, 0, 0, 0]), hamilton(quats[i], axisAngleQuat(axis, f * theta))),
          ).toBeLessThan(1e-12);
        }
      }
    }
  });

  it('out may be a plain array or a Quat (notified once); at() keeps no state', () => {
    const { times, quats } = keyframes(3, 4);
    const s = new Slerp(times, quats);
    expectQuatOutNotifiedOnce(s, times[1] + 0.1);
    const a = s.at(times[2], [0, 0, 0, 0]);
    s.at(times[0], [0, 0, 0, 0]);
    expect(s.at(times[2], [0, 0, 0, 0])).toEqual(a);
  });

  it('bad input: RangeErrors naming the argument and the index; t outside the keys throws', () => {
    const q = [0, 0, 0, 1];
    expect(() => new Slerp([0], [q])).toThrow(/Slerp: times is of length 1; expected at least two/);
    expect(() => new Slerp([0, 1], [q])).toThrow(/Slerp: quats has 1 entries; expected 2/);
    expect(() => new Slerp([0, 1, 1], [q, q, q])).toThrow(
      /Slerp: times\[2\] = 1 is not greater than times\[1\] = 1/,
    );
    expect(() => new Slerp([0, NaN], [q, q])).toThrow(/Slerp: times\[1\] is NaN/);
    expect(() => new Slerp([0, 1], [q, [0, 0, 0, 0]])).toThrow(/Slerp: quats\[1\] is the zero quaternion/);
    expect(() => new Slerp([0, 1], [q, [0, Infinity, 0, 1]])).toThrow(/Slerp: quats\[1\]\[1\] is Infinity/);
    const s = new Slerp([0, 1], [q, [0, 1, 0, 0]]);
    expect(() => s.at(1.0000001, [])).toThrow(/Slerp\.at: t is 1\.0000001; expected a number in \[0, 1\]/);
    expect(() => s.at(-1e-9, [])).toThrow(RangeError);
    expect(() => s.at(NaN, [])).toThrow(/Slerp\.at: t is NaN/);
  });
});

describe('RotationSpline (docs/rotations.md#rotation-spline)', () => {
  it('passes through the keys; two keys give the slerp', () => {
    for (let seed = 1; seed <= 10; seed++) {
      const { times, quats } = keyframes(seed, 2 + (seed % 8));
      const s = new RotationSpline(times, quats);
      times.forEach((t, i) => expect(rotDist(s.at(t, [0, 0, 0, 0]), quats[i])).toBeLessThan(1e-12));
    }
    const { times, quats } = keyframes(4, 2);
    const spline = new RotationSpline(times, quats);
    const slerp = new Slerp(times, quats);
    for (const f of [0.1, 0.37, 0.8]) {
      const t = times[0] + f * (times[1] - times[0]);
      expect(rotDist(spline.at(t, [0, 0, 0, 0]), slerp.at(t, [0, 0, 0, 0]))).toBeLessThan(1e-14);
    }
  });

  it('angularVelocity is the body rate of at() (central differences), continuous at the keys', () => {
    for (let seed = 1; seed <= 8; seed++) {
      const { times, quats } = keyframes(seed, 3 + (seed % 6));
      const s = new RotationSpline(times, quats);
      const f = (t) => s.at(t, [0, 0, 0, 0]);
      const r = rng(seed + 100);
      for (let k = 0; k < 20; k++) {
        const i = Math.floor(r() * (times.length - 1));
        const t = times[i] + (0.05 + 0.9 * r()) * (times[i + 1] - times[i]);
        const w = s.angularVelocity(t, [0, 0, 0]);
        const fd = bodyRate(f, t, 1e-5);
        for (let j = 0; j < 3; j++) expect(Math.abs(w[j] - fd[j])).toBeLessThan(1e-6 * (1 + Math.abs(w[j])));
      }
      // continuity of ω and of its derivative across interior keys
      const h = 1e-7;
      for (let i = 1; i + 1 < times.length; i++) {
        const before = s.angularVelocity(times[i] - h, [0, 0, 0]);
        const after = s.angularVelocity(times[i] + h, [0, 0, 0]);
        const at = s.angularVelocity(times[i], [0, 0, 0]);
        for (let j = 0; j < 3; j++) {
          expect(Math.abs(before[j] - after[j])).toBeLessThan(1e-5);
          // one-sided accelerations agree (continuous ω′), to the solver's tolerance
          const accBefore = (at[j] - s.angularVelocity(times[i] - 1e-4, [0, 0, 0])[j]) / 1e-4;
          const accAfter = (s.angularVelocity(times[i] + 1e-4, [0, 0, 0])[j] - at[j]) / 1e-4;
          expect(Math.abs(accBefore - accAfter)).toBeLessThan(1e-2 * (1 + Math.abs(accAfter)));
        }
      }
      // the end keys: the rate of the first and last step
      const first = relative(quats[0], quats[1]);
      const w0 = s.angularVelocity(times[0], [0, 0, 0]);
      const k0 =
        ((first[3] < 0 ? -1 : 1) * angleOf(first)) /
        Math.hypot(first[0], first[1], first[2]) /
        (times[1] - times[0]);
      for (let j = 0; j < 3; j++) expect(Math.abs(w0[j] - first[j] * k0)).toBeLessThan(1e-12);
    }
  });

  it('out may be a Quat (notified once); errors as Slerp; t outside the keys throws', () => {
    const { times, quats } = keyframes(2, 5);
    const s = new RotationSpline(times, quats);
    expectQuatOutNotifiedOnce(s, times[1] + 0.01);
    const v = [0, 0, 0];
    expect(s.angularVelocity(times[2], v)).toBe(v);
    expect(() => s.at(times[4] + 1e-9, [])).toThrow(/RotationSpline\.at: t is .*expected a number in \[/);
    expect(() => s.angularVelocity(Infinity, [])).toThrow(/RotationSpline\.angularVelocity: t is Infinity/);
    expect(() => new RotationSpline([1], [[0, 0, 0, 1]])).toThrow(/RotationSpline: times is of length 1/);
    expect(() => new RotationSpline([0, 2, 1], [quats[0], quats[1], quats[2]])).toThrow(
      /RotationSpline: times\[2\] = 1 is not greater/,
    );
  });
});
