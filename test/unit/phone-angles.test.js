// The phone page's angle helpers (examples/phone/angles.js, words.js) against the W3C
// DeviceOrientation rotation R = Rz(α)·Rx(β)·Ry(γ), built here from elementary matrices.
import { describe, it, expect } from 'vitest';
import { w3cRanges, deviceQuaternion, screenQuaternion, lockSign } from '../../examples/phone/angles.js';
import { describePhone } from '../../examples/phone/words.js';
import { Rx, Ry, Rz, mul, quatMatrix, maxDiff } from '../oracles.js';
import { rng } from '../rng.js';

const DEG = Math.PI / 180;
const w3c = (a, b, g) => mul(Rz(a * DEG), Rx(b * DEG), Ry(g * DEG));
const SEED = 0x2807;

describe('w3cRanges', () => {
  it('keeps the rotation and lands in [0, 360) × [-180, 180) × [-90, 90), slider ends included', () => {
    const rand = rng(SEED);
    const poses = [[360, 180, 90], [0, -180, -90], [360, 0, 0], [0, 180, 0], [0, 0, 90], [123, 90, 90], [5, -90, 90], [0, 0, 0]];
    for (let i = 0; i < 500; i++) poses.push([rand() * 360, rand() * 360 - 180, rand() * 180 - 90]);
    for (const [a, b, g] of poses) {
      const [a2, b2, g2] = w3cRanges(a, b, g);
      const pose = `${a}, ${b}, ${g} -> ${a2}, ${b2}, ${g2} (seed ${SEED})`;
      expect(a2 >= 0 && a2 < 360 && b2 >= -180 && b2 < 180 && g2 >= -90 && g2 < 90, pose).toBe(true);
      expect(maxDiff(w3c(a2, b2, g2), w3c(a, b, g)), pose).toBeLessThan(1e-12);
    }
  });

  it('leaves angles inside the ranges as they are', () => {
    expect(w3cRanges(359.9, 179.9, 89.9)).toEqual([359.9, 179.9, 89.9]);
    expect(w3cRanges(0, -180, -90)).toEqual([0, -180, -90]);
  });
});

describe('deviceQuaternion and screenQuaternion', () => {
  it('q is the W3C rotation; q_screen = q · Rz(−angle) for every screen angle', () => {
    const rand = rng(SEED + 1);
    for (let i = 0; i < 200; i++) {
      const [a, b, g] = [rand() * 360, rand() * 360 - 180, rand() * 180 - 90];
      const q = deviceQuaternion([0, 0, 0, 0], a, b, g);
      expect(maxDiff(quatMatrix(q), w3c(a, b, g))).toBeLessThan(1e-12);
      for (const angle of [0, 90, 180, 270]) {
        const s = screenQuaternion([0, 0, 0, 0], q, angle);
        expect(maxDiff(quatMatrix(s), mul(w3c(a, b, g), Rz(-angle * DEG))), `${angle}`).toBeLessThan(1e-12);
      }
      // out may be q itself
      const copy = [...q];
      expect(screenQuaternion(q, q, 90)).toBe(q);
      expect(q).toEqual(screenQuaternion([0, 0, 0, 0], copy, 90));
    }
  });
});

describe('lockSign and the words', () => {
  it('finds β = ±90° within the tolerance, whatever turn β is given as', () => {
    expect([90, 89.5, -90, 270, 45, 0, -180, 91.5].map((b) => lockSign(b))).toEqual([1, 1, -1, -1, 0, 0, 0, 0]);
  });

  it('at the lock only α + γ (β = 90°) or α − γ (β = −90°) matters', () => {
    expect(maxDiff(w3c(120, 90, 30), w3c(150, 90, 0))).toBeLessThan(1e-12);
    expect(maxDiff(w3c(200, -90, 40), w3c(160, -90, 0))).toBeLessThan(1e-12);
  });

  it('says where the screen faces and the top points', () => {
    expect(describePhone(0, 0, 0).en).toBe('screen facing up, top of the phone pointing north');
    expect(describePhone(0, 90, 0).en).toBe('screen facing south, top of the phone pointing up');
    expect(describePhone(90, 0, 0).en).toBe('screen facing up, top of the phone pointing west');
    expect(describePhone(0, 0, 0).zh).toBe('屏幕朝上方，手机顶端指向北');
  });
});
