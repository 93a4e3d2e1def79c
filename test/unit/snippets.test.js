// The conversions page's pure modules: the "copy as code" snippets (examples/conversions/
// snippets.js), run against the real three.js, gl-matrix and gyrogl, and the model that keeps
// the four representations consistent (examples/conversions/convert.js), checked against
// products of elementary rotations written here, Rodrigues' formula and three.js.
import { describe, it, expect, beforeEach } from 'vitest';
import * as THREE from 'three';
import * as glMatrix from 'gl-matrix';
import * as gyrogl from '../../src/index.js';
import { snippet, LIBRARIES, num, productOrder } from '../../examples/conversions/snippets.js';
import {
  GROUPS,
  sourceOf,
  derive,
  fill,
  currentQuat,
  quatFromEulerDeg,
  checkRotation,
  nearestRotation,
  roundTrip,
  allConventions,
  rotationAngleDeg,
} from '../../examples/conversions/convert.js';
import { eulerMatrix, mul, quatMatrix, rodrigues } from '../oracles.js';

const DEG = Math.PI / 180;
const SEQUENCES = [
  ...['XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX', 'YXZ', 'ZXZ', 'XYX', 'YZY', 'ZYZ', 'XZX', 'YXY'],
  ...['xyz', 'yzx', 'zxy', 'xzy', 'zyx', 'yxz', 'zxz', 'xyx', 'yzy', 'zyz', 'xzx', 'yxy'],
];
/**
 * Poses at gimbal lock, as [sequence, middle angle in degrees]: ±90° for Tait-Bryan
 * sequences, 0° or 180° for proper Euler ones; intrinsic and extrinsic.
 */
const LOCKS = [
  ['YXZ', 90],
  ['YXZ', -90],
  ['xyz', -90],
  ['xzy', 90],
  ['ZXZ', 0],
  ['zyz', 180],
];

// ---- independent oracles (test/oracles.js), angles in degrees here ----
/** R of Euler angles (degrees) as the product of elementary rotations: intrinsic R1·R2·R3, extrinsic R3·R2·R1. */
const eulerR = (deg, seq) =>
  eulerMatrix(
    deg.map((d) => d * DEG),
    seq,
  );
const quatR = quatMatrix;
/** Rodrigues' formula about unit u by thetaDeg degrees. */
const rodriguesDeg = (u, thetaDeg) => rodrigues(u, thetaDeg * DEG);
const rows9 = (m) => [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
function expectClose3(A, B, tol = 1e-12, msg = '') {
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++) expect(Math.abs(A[r][c] - B[r][c]), `${msg} [${r}][${c}]`).toBeLessThan(tol);
}
/** |q·p| = 1 up to tol: the same rotation whatever the sign. */
function expectSameRotation(q, p, tol, msg = '') {
  const n = Math.hypot(...p);
  const d = Math.abs(q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3]) / n;
  expect(1 - d, msg).toBeLessThan(tol);
  // and component-wise, after fixing the sign
  const s = q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3] < 0 ? -1 : 1;
  for (let i = 0; i < 4; i++)
    expect(Math.abs(q[i] - (s * p[i]) / n), `${msg} [${i}]`).toBeLessThan(Math.sqrt(tol) * 10);
}

// Every test starts from the same seed, so its numbers do not depend on which tests ran first.
let seed = 2024;
beforeEach(() => {
  seed = 2024;
});
const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
const randomAngles = () => [rnd() * 360 - 180, rnd() * 360 - 180, rnd() * 360 - 180];

// 1 − |q·p| allowed: doubles (angles printed to 1e-6°, so ~1e-16), gl-matrix's float32 ~1e-8.
const TOL = { gyrogl: 1e-12, three: 1e-12, 'gl-matrix': 1e-6 };

// ---- running a snippet ----
const MODULES = { three: THREE, 'gl-matrix': glMatrix, gyrogl };
/** Runs snippet text with its import lines bound to the real modules; returns its `q` as [x, y, z, w]. */
function runSnippet(code) {
  const lines = code.split('\n');
  const names = [];
  const values = [];
  for (const line of lines.filter((l) => l.startsWith('import '))) {
    let m = line.match(/^import \* as (\w+) from '([^']+)';$/);
    if (m) {
      names.push(m[1]);
      values.push(MODULES[m[2]]);
      continue;
    }
    m = line.match(/^import \{([^}]+)\} from '([^']+)';$/);
    if (!m) throw new Error(`unexpected import line: ${line}`);
    for (const n of m[1].split(',').map((s) => s.trim())) {
      expect(MODULES[m[2]][n], `${m[2]} exports ${n}`).toBeDefined();
      names.push(n);
      values.push(MODULES[m[2]][n]);
    }
  }
  const body = lines.filter((l) => !l.startsWith('import ')).join('\n') + '\nreturn q;';
  // eslint-disable-next-line no-new-func -- the test (never the page) runs the copied text against the real libraries
  const q = new Function(...names, body)(...values);
  return q instanceof THREE.Quaternion ? [q.x, q.y, q.z, q.w] : Array.from(q);
}

describe('snippets', () => {
  it('format numbers for code without noise', () => {
    expect(num(40)).toBe('40');
    expect(num(-0.0000001)).toBe('0');
    expect(num(12.3456789)).toBe('12.345679');
    expect(num(-90)).toBe('-90');
  });

  it('list the turns in product order (extrinsic reversed)', () => {
    expect(productOrder([1, 2, 3], 'YXZ')).toEqual([
      { axis: 'Y', angle: 1 },
      { axis: 'X', angle: 2 },
      { axis: 'Z', angle: 3 },
    ]);
    expect(productOrder([1, 2, 3], 'zxy')).toEqual([
      { axis: 'Y', angle: 3 },
      { axis: 'X', angle: 2 },
      { axis: 'Z', angle: 1 },
    ]);
  });

  it('for every library and all 24 conventions give the rotation of the Euler angles', () => {
    for (const seq of SEQUENCES) {
      for (let k = 0; k < 4; k++) {
        const angles = randomAngles();
        const R = eulerR(angles, seq);
        const q = quatFromEulerDeg(angles, seq);
        expectClose3(quatR(q), R, 1e-12, `page quaternion ${seq}`);
        for (const lib of LIBRARIES) {
          const text = snippet(lib, angles, seq);
          const got = runSnippet(text);
          // gl-matrix computes in a Float32Array; the others in doubles (angles printed to 1e-6°).
          expectSameRotation(got, q, TOL[lib], `${lib} ${seq}`);
          expectClose3(quatR(got.map((v) => v / Math.hypot(...got))), R, 2e-6, `${lib} ${seq}`);
        }
      }
    }
  });

  it('also hold at gimbal lock', () => {
    for (const [seq, mid] of LOCKS) {
      const angles = [35, mid, 0];
      const q = quatFromEulerDeg(angles, seq);
      for (const lib of LIBRARIES)
        expectSameRotation(runSnippet(snippet(lib, angles, seq)), q, TOL[lib], `${lib} ${seq}`);
    }
  });

  it('uses THREE.Euler with the angles by axis for Tait-Bryan orders, and a product for proper ones', () => {
    const yxz = snippet('three', [30, 20, 10], 'YXZ');
    expect(yxz).toMatch(/new THREE\.Euler\(20 \* deg, 30 \* deg, 10 \* deg, 'YXZ'\)/);
    const zxy = snippet('three', [30, 20, 10], 'zxy');
    expect(zxy).toMatch(/'YXZ'/);
    expect(snippet('three', [30, 20, 10], 'ZXZ')).toMatch(/setFromAxisAngle/);
    expect(() => snippet(/** @type {any} */ ('babylon'), [0, 0, 0], 'XYZ')).toThrow(/snippets\.js.*babylon/);
  });
});

describe('convert.js: one orientation, four representations', () => {
  const start = fill(quatFromEulerDeg([40, 25, 15], 'YXZ'), 'YXZ');

  function expectConsistent(values, order, tol = 1e-9) {
    const q = GROUPS.quaternion.map((k) => values[k]);
    const n = Math.hypot(...q);
    const R = quatR(q.map((v) => v / n));
    expectClose3(eulerR([values.alpha, values.beta, values.gamma], order), R, tol, 'euler');
    expectClose3(rows9(GROUPS.matrix.map((k) => values[k])), R, tol, 'matrix');
    const u = [values.ux, values.uy, values.uz];
    const l = Math.hypot(...u);
    expectClose3(
      rodriguesDeg(
        u.map((v) => v / l),
        values.angle,
      ),
      R,
      tol,
      'axis-angle',
    );
  }

  it('editing the Euler angles re-derives the rest, in every convention', () => {
    for (const seq of SEQUENCES) {
      for (let k = 0; k < 5; k++) {
        const e = randomAngles();
        const d = derive('euler', { alpha: e[0], beta: e[1], gamma: e[2] }, seq, start);
        expect(d.rejected).toBe(false);
        expect([d.values.alpha, d.values.beta, d.values.gamma]).toEqual(e); // kept as typed
        expectClose3(quatR(d.q), eulerR(e, seq), 1e-12);
        expectConsistent(d.values, seq);
        expect(d.values.qw).toBeGreaterThanOrEqual(0);
      }
    }
    // three.js agrees for the lesson's convention (angles by axis: x = beta, y = alpha, z = gamma).
    const d = derive('euler', { alpha: 40, beta: 25, gamma: 15 }, 'YXZ', start);
    const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(25 * DEG, 40 * DEG, 15 * DEG, 'YXZ'));
    expectSameRotation(d.q, [t.x, t.y, t.z, t.w], 1e-14);
  });

  it('editing the quaternion normalises it on use and says so', () => {
    for (let k = 0; k < 20; k++) {
      const raw = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5, rnd() - 0.5];
      const d = derive('quaternion', { qx: raw[0], qy: raw[1], qz: raw[2], qw: raw[3] }, 'zxz', start);
      expect(d.note.kind).toBe('normalised');
      expect(GROUPS.quaternion.map((key) => d.values[key])).toEqual(raw);
      const n = Math.hypot(...raw);
      expectClose3(quatR(d.q), quatR(raw.map((v) => v / n)), 1e-12);
      expectConsistent(d.values, 'zxz');
    }
    const zero = derive('quaternion', { qx: 0, qy: 0, qz: 0, qw: 0 }, 'YXZ', start);
    expect(zero.rejected).toBe(true);
    expect(zero.values).toEqual(start);
    expect(zero.note.text.en).toMatch(/no rotation/);
  });

  it('editing the axis-angle gives q = (u sin θ/2, cos θ/2), as three.js does', () => {
    for (let k = 0; k < 20; k++) {
      const u = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
      const angle = rnd() * 360 - 180;
      const d = derive('axis', { ux: u[0], uy: u[1], uz: u[2], angle }, 'XYZ', start);
      const l = Math.hypot(...u);
      const t = new THREE.Quaternion().setFromAxisAngle(
        new THREE.Vector3(u[0] / l, u[1] / l, u[2] / l),
        angle * DEG,
      );
      expectSameRotation(d.q, [t.x, t.y, t.z, t.w], 1e-14);
      expectClose3(
        quatR(d.q),
        rodriguesDeg(
          u.map((v) => v / l),
          angle,
        ),
        1e-12,
      );
      expectConsistent(d.values, 'XYZ');
    }
    expect(derive('axis', { ux: 0, uy: 0, uz: 0, angle: 30 }, 'XYZ', start).rejected).toBe(true);
  });

  it('editing the matrix: a rotation is used as is, a scaled one is fixed, a mirror or a flat one refused', () => {
    for (let k = 0; k < 20; k++) {
      const tq = new THREE.Quaternion(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5, rnd() - 0.5).normalize();
      const m4 = new THREE.Matrix4().makeRotationFromQuaternion(tq).elements; // column-major
      const m = [m4[0], m4[4], m4[8], m4[1], m4[5], m4[9], m4[2], m4[6], m4[10]];
      const values = Object.fromEntries(GROUPS.matrix.map((key, i) => [key, m[i]]));
      const d = derive('matrix', values, 'yxy', start);
      expect(d.rejected).toBe(false);
      expectSameRotation(d.q, [tq.x, tq.y, tq.z, tq.w], 1e-13);
      expectConsistent(d.values, 'yxy');
      // 2·R and R with a small error: the nearest rotation is R.
      const scaled = derive(
        'matrix',
        Object.fromEntries(GROUPS.matrix.map((key, i) => [key, 2 * m[i]])),
        'yxy',
        start,
      );
      expect(scaled.note.kind).toBe('fixed');
      expectSameRotation(scaled.q, [tq.x, tq.y, tq.z, tq.w], 1e-13);
      expectConsistent(scaled.values, 'yxy');
      const mirror = derive(
        'matrix',
        Object.fromEntries(GROUPS.matrix.map((key, i) => [key, i < 3 ? -m[i] : m[i]])),
        'yxy',
        start,
      );
      expect(mirror.rejected).toBe(true);
      expect(mirror.note.text.en).toMatch(/det = -1\.0000 < 0/);
    }
    const flat = checkRotation([1, 0, 0, 0, 1, 0, 0, 0, 0]);
    expect(flat.kind).toBe('singular');
    // The nearest rotation of R·S (S symmetric positive) is R: polar decomposition.
    const R = eulerR([20, 30, 40], 'XYZ').flat();
    const S = [
      [2, 0.3, 0],
      [0.3, 1, 0.1],
      [0, 0.1, 0.5],
    ];
    const RS = mul(rows9(R), S).flat();
    const near = nearestRotation(RS);
    for (let i = 0; i < 9; i++) expect(Math.abs(near[i] - R[i])).toBeLessThan(1e-12);
  });

  it('stays consistent at gimbal lock, where the angles come back different for the same rotation', () => {
    for (const [seq, mid] of LOCKS) {
      const d = derive('euler', { alpha: 50, beta: mid, gamma: 20 }, seq, start);
      expectConsistent(d.values, seq);
      const rt = roundTrip(d.q, [50, mid, 20], seq);
      expect(rt.same).toBe(false); // the third angle comes back 0, the first carries the turn
      expect(rt.eulerBack[2]).toBeCloseTo(0, 9);
      expectClose3(eulerR(rt.eulerBack, seq), eulerR([50, mid, 20], seq), 1e-9);
      expect(rt.quatError).toBeLessThan(1e-8);
      const row = allConventions(d.q).find((r) => r.seq === seq);
      expect(row.locked).toBe(true);
      // Re-deriving from the quaternion gives the canonical (third = 0) angles, still consistent.
      const again = derive(
        'quaternion',
        { qx: d.values.qx, qy: d.values.qy, qz: d.values.qz, qw: d.values.qw },
        seq,
        d.values,
      );
      expectConsistent(again.values, seq);
      expect(again.values.gamma).toBeCloseTo(0, 9);
    }
  });

  it('round trips are exact to rounding, and the 24-convention table describes one rotation', () => {
    for (let k = 0; k < 20; k++) {
      const q = quatFromEulerDeg(randomAngles(), 'YXZ');
      for (const seq of SEQUENCES) {
        const e = fill(q, seq);
        const rt = roundTrip(q, [e.alpha, e.beta, e.gamma], seq);
        expect(rt.quatError).toBeLessThan(1e-10);
        expect(rt.matrixError).toBeLessThan(1e-12);
        expect(rt.same).toBe(true);
      }
      const rows = allConventions(q);
      expect(rows.map((r) => r.seq)).toEqual(SEQUENCES);
      for (const r of rows) expectClose3(eulerR(r.angles, r.seq), quatR(q), 1e-9, r.seq);
    }
  });

  it('picks the edited group, and keeps the current one for a whole link', () => {
    expect(sourceOf({ alpha: 1 }, 'matrix')).toBe('euler');
    expect(sourceOf({ qx: 1, qw: 0 }, 'euler')).toBe('quaternion');
    expect(sourceOf({ m12: 0.5 }, 'euler')).toBe('matrix');
    expect(sourceOf({ angle: 3 }, 'euler')).toBe('axis');
    expect(sourceOf({ alpha: 1, qx: 0, angle: 2 }, 'axis')).toBe('axis');
    expect(sourceOf({ alpha: 1, qx: 0 }, 'matrix')).toBe('euler');
    expect(sourceOf({ order: 'XYZ' }, 'euler')).toBe(null);
    expect(sourceOf({ alpha: 1, source: 'matrix' }, 'euler')).toBe('matrix');
  });

  it('measures rotation angles accurately near zero and treats q and -q alike', () => {
    const q = quatFromEulerDeg([10, 20, 30], 'XYZ');
    expect(
      rotationAngleDeg(
        q,
        q.map((v) => -v),
      ),
    ).toBe(0);
    const p = quatFromEulerDeg([10, 20, 30 + 1e-9], 'XYZ');
    expect(Math.abs(rotationAngleDeg(q, p) - 1e-9)).toBeLessThan(1e-14);
    expect(currentQuat({ qx: 0, qy: 0, qz: 0, qw: -2 })).toEqual([0, 0, 0, 1]);
    expect(() => derive('polar', {}, 'XYZ', start)).toThrow(/convert\.js.*polar/);
  });
});
