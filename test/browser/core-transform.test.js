// Transform, Mesh and Camera matrices in a real browser, against the lesson's closed forms
// (computed here in Node) and against OGL 1.0.11 fed the same inputs.
import { describe, it, expect, beforeAll } from 'vitest';
import { usePage } from './setup/page.js';
import { affineRows, axisAngleQuat, columnMajor, hamilton, mul4, quatMatrix, yxzMatrix } from '../oracles.js';

const handle = usePage('/test/browser/pages/core-transform.html', { waitFor: () => window.coreReady });
const call = (fn, ...args) => handle.page.evaluate((fn, args) => window.core[fn](...args), fn, args);

// --- independent oracles (docs/lesson.md#elementary-rotations, #euler-angles, #quaternion-matrix), 3x3 as rows -----------------------------

// From test/oracles.js: the YXZ matrix written out, the Hamilton product of axis quaternions.
const eulerYXZ = yxzMatrix;
const qmul = hamilton;
const qAxis = axisAngleQuat;
const quatYXZ = (a, b, g) => qmul(qmul(qAxis(1, a), qAxis(0, b)), qAxis(2, g));
// Euler angles (x = b, y = a, z = g) read off R = Ry(a)Rx(b)Rz(g): R12 = -sin b, R02/R22 = tan a, R10/R11 = tan g.
const anglesYXZ = (R) => [Math.asin(-R[1][2]), Math.atan2(R[0][2], R[2][2]), Math.atan2(R[1][0], R[1][1])];

// 4x4 column-major from a 3x3 (rows), a translation and a scale.
const affine = (R, t, s) => columnMajor(affineRows(R, t, s));
function expectClose(actual, expected, tol = 1e-12) {
  expect(actual.length).toBe(expected.length);
  const worst = Math.max(...actual.map((v, i) => Math.abs(v - expected[i])));
  expect(worst, `got ${JSON.stringify(actual)}\nexpected ${JSON.stringify(expected)}`).toBeLessThanOrEqual(
    tol,
  );
}
// q and -q are the same rotation.
function expectSameQuat(actual, expected, tol = 1e-12) {
  const s =
    Math.sign(
      actual[3] * expected[3] + actual[0] * expected[0] + actual[1] * expected[1] + actual[2] * expected[2],
    ) || 1;
  expectClose(
    actual.map((v) => v * s),
    expected,
    tol,
  );
}

// Seeded random numbers, so that a failure can be reproduced.
function rng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}
const rand = rng(20240613);
const angle = () => (rand() * 2 - 1) * Math.PI;
const randomQuat = () => {
  const q = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
  const l = Math.hypot(...q);
  return q.map((v) => v / l);
};

describe('core: Transform / Mesh world matrices', () => {
  const eulers = Array.from({ length: 40 }, () => [angle() / 2, angle(), angle()]);
  const quats = Array.from({ length: 40 }, randomQuat);

  it('mesh.rotation.x/y/z = (b, a, g) gives worldMatrix = Ry(a)·Rx(b)·Rz(g) (1e-12) and equals OGL', async () => {
    const cases = eulers.map((euler) => ({ euler }));
    const ours = await call('worldMatrices', 'gyrogl', cases);
    const theirs = await call('worldMatrices', 'ogl', cases);
    eulers.forEach(([b, a, g], i) => {
      expectClose(ours[i].world, affine(eulerYXZ(a, b, g)));
      expectClose(ours[i].world, theirs[i].world);
      // the quaternion followed the angles
      expectSameQuat(ours[i].quaternion, quatYXZ(a, b, g));
    });
  });

  it('mesh.quaternion = new Quat(...) gives worldMatrix = R(q) (1e-12), equals OGL, and rotation follows', async () => {
    const cases = quats.map((quat) => ({ quat }));
    const ours = await call('worldMatrices', 'gyrogl', cases);
    const theirs = await call('worldMatrices', 'ogl', cases);
    quats.forEach((q, i) => {
      const R = quatMatrix(q);
      expectClose(ours[i].world, affine(R));
      expectClose(ours[i].world, theirs[i].world);
      expectClose(ours[i].quaternion, q, 0);
      if (Math.abs(R[1][2]) < 0.999) expectClose(ours[i].rotation, anglesYXZ(R), 1e-10);
    });
    // OGL (Proxy-free assignment) leaves its rotation stale at (0, 0, 0): a difference by design.
    expect(theirs[0].rotation).toEqual([0, 0, 0]);
  });

  it('position, non-uniform scale and a parent compose as parent · T · R · S, like OGL', async () => {
    const cases = eulers.slice(0, 12).map((euler, i) => ({
      euler,
      position: [i - 3, 0.5 * i, -2],
      scale: [1 + i / 10, 0.5, i % 2 ? -1 : 2],
      parent: { position: [1, -2, 3], euler: [0.3, -0.2, 1.1] },
    }));
    const ours = await call('worldMatrices', 'gyrogl', cases);
    const theirs = await call('worldMatrices', 'ogl', cases);
    cases.forEach((c, i) => {
      const [pb, pa, pg] = c.parent.euler;
      const parent = affine(eulerYXZ(pa, pb, pg), c.parent.position);
      const local = affine(eulerYXZ(c.euler[1], c.euler[0], c.euler[2]), c.position, c.scale);
      expectClose(ours[i].local, local);
      expectClose(ours[i].world, mul4(parent, local));
      expectClose(ours[i].world, theirs[i].world);
    });
  });
});

describe('core: rotation <-> quaternion sync', () => {
  let s;
  const e = [0.4, -1.1, 0.7];
  const q = [0.1, 0.7, -0.3, Math.sqrt(1 - 0.59)];
  const e2 = [-0.2, 0.5, 2.0];
  const q2 = [-0.6, 0.2, 0.2, Math.sqrt(1 - 0.44)];
  beforeAll(async () => {
    s = await call('syncSteps', e, q, e2, q2);
  });

  it('setting rotation fields updates the quaternion', () => {
    expectSameQuat(s.afterEulerFields.quaternion, quatYXZ(e[1], e[0], e[2]));
    expectClose(s.afterEulerFields.world, affine(eulerYXZ(e[1], e[0], e[2])));
  });

  it('assigning a whole Quat adopts that object and updates rotation at once', () => {
    expect(s.adoptedQuat).toBe(true);
    expectClose(s.afterQuatAssign.quaternion, q, 0);
    expectClose(s.afterQuatAssign.rotation, anglesYXZ(quatMatrix(q)), 1e-12);
    expectClose(s.afterQuatAssign.world, affine(quatMatrix(q)));
  });

  it('mutating the assigned Quat later moves the mesh and its rotation', () => {
    expectClose(s.afterMutatingAssignedQuat.quaternion, q2, 0);
    expectClose(s.afterMutatingAssignedQuat.rotation, anglesYXZ(quatMatrix(q2)), 1e-12);
    expectClose(s.afterMutatingAssignedQuat.world, affine(quatMatrix(q2)));
  });

  it('assigning a whole Euler adopts it and updates the quaternion; mutating it later too', () => {
    expect(s.adoptedEuler).toBe(true);
    expectClose(s.afterEulerAssign.rotation, e2, 0);
    expectSameQuat(s.afterEulerAssign.quaternion, quatYXZ(e2[1], e2[0], e2[2]));
    expectSameQuat(s.afterMutatingAssignedEuler.quaternion, quatYXZ(e[1], e2[0], e2[2]));
    expectClose(s.afterMutatingAssignedEuler.world, affine(eulerYXZ(e[1], e2[0], e2[2])));
  });

  it('objects replaced by a later assignment no longer drive the mesh', () => {
    expectClose(s.afterSecondQuat.quaternion, q, 0);
    expect(s.afterMutatingOldQuat).toEqual(s.afterSecondQuat);
    expectClose(s.afterSecondEuler.rotation, e2, 0);
    expectSameQuat(s.afterSecondEuler.quaternion, quatYXZ(e2[1], e2[0], e2[2]));
    expect(s.afterMutatingOldEuler).toEqual(s.afterSecondEuler);
  });

  it('quaternion methods (fromAxisAngle) and rotation.set notify too', () => {
    expectClose(s.afterFromAxisAngle.rotation, [0, 0, 0.5], 1e-12);
    expectSameQuat(s.afterRotationSet.quaternion, quatYXZ(e[1], e[0], e[2]));
  });

  it('assigning a plain array is a clear TypeError', () => {
    expect(s.plainArrayError).toBe(
      'TypeError: gyrogl Transform.quaternion: the value is an array of length 4; expected a Quat (to copy numbers in, use transform.quaternion.set(x, y, z, w))',
    );
  });
});

describe('core: Camera and lookAt', () => {
  const spheres = [
    [0, 0, 0, 0.1],
    [0, 0, 20, 0.5],
    [50, 0, 0, 1],
    [2, 1, -3, 0.5],
  ];
  it.each([
    [{ fov: 35 }, [0, 0, 10], [0, 0, 0]],
    [{ fov: 60, aspect: 1.5, near: 0.5, far: 50 }, [3, 4, 5], [0, 1, 0]],
    [{ fov: 20, aspect: 0.75 }, [-6, 2, -3], [1, -1, 2]],
  ])(
    'perspective %j at %j looking at %j: closed-form projection, view = world⁻¹, equals OGL',
    async (camera, position, target) => {
      const opts = { camera, position, target, point: [0.3, -0.2, 0.5], spheres };
      const ours = await call('cameras', 'gyrogl', opts);
      const theirs = await call('cameras', 'ogl', opts);
      const fov = ((camera.fov ?? 45) * Math.PI) / 180;
      const [aspect, near, far] = [camera.aspect ?? 1, camera.near ?? 0.1, camera.far ?? 100];
      const f = 1 / Math.tan(fov / 2);
      const P = [
        f / aspect,
        0,
        0,
        0,
        0,
        f,
        0,
        0,
        0,
        0,
        (far + near) / (near - far),
        -1,
        0,
        0,
        (2 * far * near) / (near - far),
        0,
      ];
      expectClose(ours.projection, P);
      expectClose(mul4(ours.view, ours.world), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
      expectClose(ours.worldPosition, position, 1e-12);
      // the target lies on the view axis, in front: view · target = (0, 0, -distance)
      const t = mul4(ours.view, [...target, 1, ...new Array(12).fill(0)]).slice(0, 3);
      const dist = Math.hypot(...position.map((p, i) => p - target[i]));
      expectClose(t, [0, 0, -dist], 1e-12);
      expectClose(ours.view, theirs.view, 1e-12);
      expectClose(ours.projection, theirs.projection, 1e-12);
      expectClose(ours.projected, theirs.projected, 1e-12);
      expectClose(ours.back, [0.3, -0.2, 0.5], 1e-9);
      expect(ours.inside).toEqual(theirs.inside);
      expectClose(ours.frustum.flat(), theirs.frustum.flat(), 1e-12);
    },
  );

  it('orthographic camera: closed-form projection (edges / zoom), equals OGL', async () => {
    const camera = { left: -3, right: 3, bottom: -2, top: 2, zoom: 2, near: 1, far: 20 };
    const opts = { camera, position: [0, 0, 5], target: [0, 0, 0], point: [1, 0.5, 0], spheres };
    const ours = await call('cameras', 'gyrogl', opts);
    const theirs = await call('cameras', 'ogl', opts);
    const [l, r, b, t, n, fa] = [-1.5, 1.5, -1, 1, 1, 20];
    const P = [
      2 / (r - l),
      0,
      0,
      0,
      0,
      2 / (t - b),
      0,
      0,
      0,
      0,
      -2 / (fa - n),
      0,
      -(r + l) / (r - l),
      -(t + b) / (t - b),
      -(fa + n) / (fa - n),
      1,
    ];
    expectClose(ours.projection, P);
    expectClose(ours.projection, theirs.projection);
    expectClose(ours.projected, [1 / 1.5, 0.5, theirs.projected[2]], 1e-12);
  });

  it('Transform.lookAt points +z at the target; decompose recovers position and matrix; like OGL', async () => {
    const target = [2, -1, 4];
    const position = [-1, 2, 0.5];
    const ours = await call('lookAtAndDecompose', 'gyrogl', target, position);
    const theirs = await call('lookAtAndDecompose', 'ogl', target, position);
    const dir = target.map((v, i) => v - position[i]);
    const l = Math.hypot(...dir);
    expectClose(
      [ours.looked[8], ours.looked[9], ours.looked[10]],
      dir.map((v) => v / l),
      1e-12,
    );
    expectClose(ours.looked, theirs.looked, 1e-12);
    expectClose(ours.decomposedPosition, position, 1e-12);
    expectClose(ours.decomposedMatrix, ours.looked, 1e-12);
    const R = [0, 1, 2].map((r) => [0, 1, 2].map((c) => ours.looked[c * 4 + r]));
    expectClose(ours.rotationFromQuat, anglesYXZ(R), 1e-10);
  });
});

describe('core: scene graph', () => {
  it('setParent/addChild/removeChild/traverse keep both sides consistent; cycles throw', async () => {
    const g = await call('graph');
    expect(g.visited).toEqual(['a', 'b', 'c']);
    expect(g.cycle).toMatch(/own ancestor/);
    expect(g.afterRemove).toEqual({ bChildren: 0, cParent: null });
    expect(g.aChildren).toBe(1);
    expect(g.bChildren).toBe(1);
    expect(g.cParentIsB).toBe(true);
  });

  it('logged no page errors or warnings', () => {
    expect(handle.problems).toEqual([]);
  });
});
