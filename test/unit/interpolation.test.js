// The interpolation page's math (examples/interpolation/interpolate.js) against closed forms
// derived here: the lesson's Euler matrix, the relative-rotation angle of two quaternions,
// and the angle and speed of nlerp worked out in the plane of q1 and q2.
import { describe, it, expect, beforeEach } from 'vitest';
import * as THREE from 'three';
import {
  METHODS,
  makeKeys,
  orientationAt,
  turnedAngle,
  rotationDistance,
  angularSpeed,
  speedCurves,
  nosePoint,
  fillNosePath,
} from '../../examples/interpolation/interpolate.js';
import { Quat } from '../../src/index.js';

const DEG = Math.PI / 180;

// docs/lesson.md#yxz-matrix: R = Ry(a)·Rx(b)·Rz(g), rows.
function lessonR(a, b, g) {
  const [c1, s1, c2, s2, c3, s3] = [Math.cos(a), Math.sin(a), Math.cos(b), Math.sin(b), Math.cos(g), Math.sin(g)];
  return [
    [c1 * c3 + s1 * s2 * s3, c3 * s1 * s2 - c1 * s3, c2 * s1],
    [c2 * s3, c2 * c3, -s2],
    [c1 * s2 * s3 - s1 * c3, s1 * s3 + c1 * c3 * s2, c1 * c2],
  ];
}
// docs/lesson.md#quaternion-matrix: the matrix of a unit quaternion, rows.
function quatR([x, y, z, w]) {
  return [
    [1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w],
    [2 * x * y + 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w],
    [2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w, 1 - 2 * x * x - 2 * y * y],
  ];
}
function expectMatrixClose(A, B, tol = 1e-12) {
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(Math.abs(A[r][c] - B[r][c])).toBeLessThan(tol);
}
// Angle turned along the path from a to b: b = a·r, r = conj(a)·b = (v, w), angle 2·atan2(|v|, w)
// (in [0, 2π]: it tells q from −q).
function relAngle(a, b) {
  const [ax, ay, az, aw] = [-a[0], -a[1], -a[2], a[3]];
  const [bx, by, bz, bw] = b;
  const x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx;
  const z = aw * bz + ax * by - ay * bx + az * bw;
  const w = aw * bw - ax * bx - ay * by - az * bz;
  return 2 * Math.atan2(Math.hypot(x, y, z), w);
}
const dot4 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];

// Every test starts from the same seed, so its numbers do not depend on which tests ran first.
let seed = 12345;
beforeEach(() => {
  seed = 12345;
});
const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
const randomKey = () => [rnd() * 360 - 180, rnd() * 180 - 90, rnd() * 360 - 180];

function randomKeyPairs(n, shortest) {
  const out = [];
  while (out.length < n) {
    const k = makeKeys(randomKey(), randomKey(), shortest);
    // Keep clear of Ω = 0 and Ω = π, where the closed forms below divide by sin Ω.
    if (Math.abs(Math.abs(dot4(k.q1, k.target)) - 1) > 1e-3) out.push(k);
  }
  return out;
}

describe('keys', () => {
  it('are the lesson matrices of the Euler angles, and θ is their rotation angle', () => {
    for (let i = 0; i < 50; i++) {
      const e1 = randomKey();
      const e2 = randomKey();
      const k = makeKeys(e1, e2);
      expectMatrixClose(quatR(k.q1), lessonR(e1[0] * DEG, e1[1] * DEG, e1[2] * DEG));
      expectMatrixClose(quatR(k.q2), lessonR(e2[0] * DEG, e2[1] * DEG, e2[2] * DEG));
      // θ from the trace of R1ᵀR2: tr = 1 + 2 cos θ.
      const A = lessonR(e1[0] * DEG, e1[1] * DEG, e1[2] * DEG);
      const B = lessonR(e2[0] * DEG, e2[1] * DEG, e2[2] * DEG);
      let tr = 0;
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) tr += A[r][c] * B[r][c];
      const theta = Math.acos(Math.min(1, Math.max(-1, (tr - 1) / 2)));
      expect(Math.abs(k.theta - theta)).toBeLessThan(1e-6);
      expect(k.travel).toBeCloseTo(k.theta, 15);
      expect(dot4(k.q1, k.target)).toBeGreaterThanOrEqual(0);
    }
  });

  it('without shortest, head for the other sign and travel 2π − θ', () => {
    for (let i = 0; i < 50; i++) {
      const k = makeKeys(randomKey(), randomKey(), false);
      expect(dot4(k.q1, k.target)).toBeLessThanOrEqual(0);
      expect(Math.abs(k.travel - (2 * Math.PI - k.theta))).toBeLessThan(1e-15);
      expectMatrixClose(quatR(k.target), quatR(k.q2));
    }
  });
});

describe('interpolation', () => {
  it('starts at key 1 and ends at key 2, for every method, both ways round', () => {
    const q = new Quat();
    for (const shortest of [true, false]) {
      for (const k of randomKeyPairs(30, shortest)) {
        for (const m of METHODS) {
          orientationAt(q, m, k, 0);
          expectMatrixClose(quatR(q), quatR(k.q1), 1e-12);
          orientationAt(q, m, k, 1);
          expectMatrixClose(quatR(q), quatR(k.q2), 1e-12);
          expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-14);
        }
      }
    }
  });

  it('slerp turns linearly in t: angle from key 1 = t·θ (t·(2π − θ) the long way)', () => {
    const q = new Quat();
    for (const shortest of [true, false]) {
      for (const k of randomKeyPairs(30, shortest)) {
        for (let i = 0; i <= 20; i++) {
          const t = i / 20;
          orientationAt(q, 'slerp', k, t);
          expect(Math.abs(relAngle(k.q1, q) - t * k.travel)).toBeLessThan(1e-9);
          expect(Math.abs(turnedAngle(k.q1, q) - t * k.travel)).toBeLessThan(1e-9);
        }
      }
    }
  });

  it('nlerp turns by 2·atan2(t sin Ω, 1 − t + t cos Ω), where cos Ω = q1·q2', () => {
    // With q2 = cos Ω q1 + sin Ω p (p ⟂ q1 unit): (1 − t) q1 + t q2 = (1 − t + t cos Ω) q1 + t sin Ω p,
    // whose angle from q1 on the 4-sphere is atan2(t sin Ω, 1 − t + t cos Ω); rotations double it.
    const q = new Quat();
    for (const shortest of [true, false]) {
      for (const k of randomKeyPairs(30, shortest)) {
        const omega = Math.acos(dot4(k.q1, k.target));
        for (let i = 0; i <= 20; i++) {
          const t = i / 20;
          orientationAt(q, 'nlerp', k, t);
          const predicted = 2 * Math.atan2(t * Math.sin(omega), 1 - t + t * Math.cos(omega));
          expect(Math.abs(relAngle(k.q1, q) - predicted)).toBeLessThan(1e-9);
        }
        // Same path as slerp (the same great circle), so at t = ½ they agree exactly.
        const s = new Quat();
        orientationAt(q, 'nlerp', k, 0.5);
        orientationAt(s, 'slerp', k, 0.5);
        expect(rotationDistance(q, s)).toBeLessThan(1e-9);
      }
    }
  });

  it('nlerp turns at 2 sin Ω / ((1 − t + t cos Ω)² + t² sin² Ω), fastest at t = ½; slerp at a constant θ', () => {
    // d/dt of 2·atan2(y, x) with y = t sin Ω, x = 1 − t + t cos Ω is 2(x y' − y x') / (x² + y²)
    // = 2 sin Ω (1 − t + t cos Ω − t cos Ω + t) / (x² + y²) = 2 sin Ω / (x² + y²).
    for (const k of randomKeyPairs(10, true)) {
      const omega = Math.acos(dot4(k.q1, k.target));
      for (const t of [0.1, 0.3, 0.5, 0.7, 0.9]) {
        const x = 1 - t + t * Math.cos(omega);
        const y = t * Math.sin(omega);
        const speed = (2 * Math.sin(omega)) / (x * x + y * y);
        expect(Math.abs(angularSpeed('nlerp', k, t) - speed) / speed).toBeLessThan(1e-5);
        expect(Math.abs(angularSpeed('slerp', k, t) - k.travel) / k.travel).toBeLessThan(1e-5);
      }
      const c = speedCurves(k, 40);
      const mid = c.nlerp[20];
      expect(mid).toBeGreaterThan(c.nlerp[0]);
      expect(mid).toBeGreaterThan(c.nlerp[40]);
      for (const v of c.slerp) expect(Math.abs(v - k.travel / DEG) / (k.travel / DEG)).toBeLessThan(1e-4);
    }
  });

  it('Euler lerp is the lesson matrix of the interpolated angles, and can take the long way', () => {
    const q = new Quat();
    for (let i = 0; i < 20; i++) {
      const e1 = randomKey();
      const e2 = randomKey();
      const k = makeKeys(e1, e2);
      for (const t of [0, 0.25, 0.5, 0.75, 1]) {
        orientationAt(q, 'euler', k, t);
        const [a, b, g] = [0, 1, 2].map((j) => ((1 - t) * e1[j] + t * e2[j]) * DEG);
        expectMatrixClose(quatR(q), lessonR(a, b, g), 1e-12);
      }
    }
    // α from −170° to 170°: 20° apart, but the angles go through 0, a 340° turn about y.
    const k = makeKeys([-170, 0, 0], [170, 0, 0]);
    expect(k.theta / DEG).toBeCloseTo(20, 10);
    for (const t of [0.25, 0.5, 0.75]) {
      orientationAt(q, 'euler', k, t);
      expect(relAngle(k.q1, q) / DEG).toBeCloseTo(340 * t, 9);
      orientationAt(q, 'slerp', k, t);
      expect(relAngle(k.q1, q) / DEG).toBeCloseTo(20 * t, 9);
    }
  });

  it('Euler lerp leaves the slerp path when two angles change at once', () => {
    const k = makeKeys([-30, -20, 0], [120, 50, 90]);
    const a = new Quat();
    const b = new Quat();
    let worst = 0;
    for (let i = 0; i <= 50; i++) {
      orientationAt(a, 'euler', k, i / 50);
      orientationAt(b, 'slerp', k, i / 50);
      worst = Math.max(worst, rotationDistance(a, b));
    }
    expect(worst / DEG).toBeGreaterThan(10);
  });

  it('rejects an unknown method, naming the file', () => {
    const k = makeKeys([0, 0, 0], [10, 0, 0]);
    expect(() => orientationAt(new Quat(), /** @type {any} */ ('lerp'), k, 0.5)).toThrow(/interpolate\.js.*lerp/);
  });
});

describe('nose path', () => {
  it('is the model nose (+z) turned by the quaternion, as three.js turns it', () => {
    for (let i = 0; i < 20; i++) {
      const k = makeKeys(randomKey(), randomKey());
      const p = nosePoint([0, 0, 0], k.q1, 1.7);
      const v = new THREE.Vector3(0, 0, 1.7).applyQuaternion(new THREE.Quaternion(...k.q1));
      expect(Math.abs(p[0] - v.x) + Math.abs(p[1] - v.y) + Math.abs(p[2] - v.z)).toBeLessThan(1e-12);
    }
  });

  it('of slerp lies in one plane (a turn about one axis); of Euler lerp usually does not', () => {
    const k = makeKeys([-30, -20, 0], [120, 50, 90]);
    const planeError = (pts) => {
      // Normal from three well-spread points, then the largest distance of any point.
      const [a, b, c] = [pts[0], pts[Math.floor(pts.length / 2)], pts[pts.length - 1]];
      const u = new THREE.Vector3(...b).sub(new THREE.Vector3(...a));
      const v = new THREE.Vector3(...c).sub(new THREE.Vector3(...a));
      const n = u.cross(v).normalize();
      return Math.max(...pts.map((p) => Math.abs(new THREE.Vector3(...p).sub(new THREE.Vector3(...a)).dot(n))));
    };
    const make = () => Array.from({ length: 41 }, () => [0, 0, 0]);
    expect(planeError(fillNosePath(make(), 'slerp', k, 1.7))).toBeLessThan(1e-12);
    expect(planeError(fillNosePath(make(), 'nlerp', k, 1.7))).toBeLessThan(1e-12);
    expect(planeError(fillNosePath(make(), 'euler', k, 1.7))).toBeGreaterThan(0.05);
  });
});
