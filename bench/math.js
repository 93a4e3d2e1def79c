// Math benchmark, in Node: gyrogl against gl-matrix, OGL and three.js.
//
// Each operation of each library is a loop of LOOP operations over pre-built inputs (one gc()
// after they are built moves them out of the young generation, as long-lived data is), compiled
// with `new Function` so that every (library, operation) pair has call sites of its own (a
// shared harness loop would turn polymorphic and slow every library down alike). A sample is
// one run of that loop; a round takes the median of its samples for every library, the
// libraries in a rotated order each round; the reported time is the median over rounds.
//
// Allocation: after warm-up, gc() and then ALLOC_OPS operations; the growth of the used heap
// per operation is reported (the child runs with a 64 MB young generation, so no scavenge
// hides the growth). Run directly with `node --expose-gc bench/math.js [--quick] [--json]
// [--mixed]`; bench/run.js spawns it with the right flags, once per mode.
//
// Modes. "fresh": each operation is timed in a process where only the operations timed
// before it have run, each on the inputs it is timed on. "mixed", as in a real program:
// before anything is timed, every operation of every library runs once (one loop) on its
// library's objects and once on plain arrays, in a shuffled order, so that the engine's type
// feedback inside the libraries has seen both kinds of input (and every internal call, such
// as a fromQuaternion that calls compose). three.js's methods take its own objects only, so
// it runs on those alone.
import { fileURLToPath } from 'node:url';
import v8 from 'node:v8';
import * as gy from '../src/math/index.js';
import { Transform } from '../src/core/Transform.js';
import * as glm from 'gl-matrix';
import * as ogl from 'ogl';
import * as THREE from 'three';
// The tests' seeded generator (mulberry32): every run sees the same inputs.
import { rng } from '../test/rng.js';
import { median } from './median.js';

export const LIBRARIES = ['gyrogl', 'gl-matrix', 'ogl', 'three'];
const LOOP = 1000;
const DEG = 180 / Math.PI;

/** Plain-number inputs shared by all libraries. */
function makeData() {
  const r = rng(20240611);
  const data = { quats: [], quats2: [], pos: [], scl: [], mats: [], mats2: [], eulers: [], vecs: [], ts: [], rotMats: [], projs: [], projMats: [] };
  const unitQuat = () => {
    // Uniform random rotation (K. Shoemake, "Uniform random rotations", Graphics Gems III).
    const u1 = r();
    const u2 = r() * 2 * Math.PI;
    const u3 = r() * 2 * Math.PI;
    const a = Math.sqrt(1 - u1);
    const b = Math.sqrt(u1);
    return [a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3), b * Math.cos(u3)];
  };
  const compose = (q, p, s) => {
    const [x, y, z, w] = q;
    return [
      (1 - 2 * (y * y + z * z)) * s[0], 2 * (x * y + z * w) * s[0], 2 * (x * z - y * w) * s[0], 0,
      2 * (x * y - z * w) * s[1], (1 - 2 * (x * x + z * z)) * s[1], 2 * (y * z + x * w) * s[1], 0,
      2 * (x * z + y * w) * s[2], 2 * (y * z - x * w) * s[2], (1 - 2 * (x * x + y * y)) * s[2], 0,
      p[0], p[1], p[2], 1,
    ]; // prettier-ignore
  };
  for (let i = 0; i < LOOP; i++) {
    const q = unitQuat();
    const q2 = unitQuat();
    const p = [r() * 20 - 10, r() * 20 - 10, r() * 20 - 10];
    const s = [0.5 + r() * 1.5, 0.5 + r() * 1.5, 0.5 + r() * 1.5];
    data.quats.push(q);
    data.quats2.push(q2);
    data.pos.push(p);
    data.scl.push(s);
    data.mats.push(compose(q, p, s));
    data.mats2.push(compose(q2, [r(), r(), r()], [1 + r(), 1 + r(), 1 + r()]));
    data.rotMats.push(compose(q, [0, 0, 0], [1, 1, 1]));
    // Projective (not affine) matrices, last row not (0, 0, 0, 1): a perspective projection
    // (OpenGL clip space) and its product with a model matrix, as a camera's viewProjection.
    const f = 1 / Math.tan((0.5 + r()) / 2);
    const near = 0.1 + r();
    const far = 50 + 100 * r();
    const proj = [f / (1 + r()), 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0];
    data.projs.push(proj);
    data.projMats.push(mul(proj, data.mats[i]));
    // Euler angles away from the gimbal lock (|x| < 80°), any y and z.
    data.eulers.push([(r() * 2 - 1) * 1.4, (r() * 2 - 1) * Math.PI, (r() * 2 - 1) * Math.PI]);
    data.vecs.push([r() * 10 - 5, r() * 10 - 5, r() * 10 - 5]);
    data.ts.push(r());
  }
  return data;
}

// Constructors per library, from plain arrays.
const M = {
  gyrogl: {
    mat4: (m) => new gy.Mat4(...m),
    quat: (q) => new gy.Quat(...q),
    vec3: (v) => new gy.Vec3(...v),
    euler: (e) => new gy.Euler(e[0], e[1], e[2], 'YXZ'),
  },
  'gl-matrix': {
    mat4: (m) => glm.mat4.clone(m),
    quat: (q) => glm.quat.clone(q),
    vec3: (v) => glm.vec3.clone(v),
  },
  ogl: {
    mat4: (m) => new ogl.Mat4(...m),
    quat: (q) => new ogl.Quat(...q),
    vec3: (v) => new ogl.Vec3(...v),
    euler: (e) => new ogl.Euler(e[0], e[1], e[2], 'YXZ'),
  },
  three: {
    mat4: (m) => new THREE.Matrix4().fromArray(m),
    quat: (q) => new THREE.Quaternion(...q),
    vec3: (v) => new THREE.Vector3(...v),
    euler: (e) => new THREE.Euler(e[0], e[1], e[2], 'YXZ'),
  },
};

// Plain arrays in place of each library's objects (the "mixed" mode's second pass).
const PLAIN = { mat4: (m) => m.slice(), quat: (q) => q.slice(), vec3: (v) => v.slice(), euler: (e) => e.slice() };
// Libraries whose functions take plain arrays as inputs.
const TAKES_ARRAYS = ['gyrogl', 'gl-matrix', 'ogl'];

/**
 * The operations. For each library: `setup(data)` returns the loop's context, `body` is the
 * statement run for index i, `read(ctx)` returns 16/4/3 numbers of the result (used to check
 * that the libraries agree, so that every row measures the same computation).
 */
export const OPS = [
  {
    id: 'mat4.multiply',
    label: 'mat4 multiply',
    libs: {
      gyrogl: { setup: (d) => ({ A: d.mats.map(M.gyrogl.mat4), B: d.mats2.map(M.gyrogl.mat4), o: new gy.Mat4() }), body: 'o.multiply(A[i], B[i]);' },
      'gl-matrix': { setup: (d) => ({ A: d.mats.map(M['gl-matrix'].mat4), B: d.mats2.map(M['gl-matrix'].mat4), o: glm.mat4.create(), f: glm.mat4.multiply }), body: 'f(o, A[i], B[i]);' },
      ogl: { setup: (d) => ({ A: d.mats.map(M.ogl.mat4), B: d.mats2.map(M.ogl.mat4), o: new ogl.Mat4() }), body: 'o.multiply(A[i], B[i]);' },
      three: { setup: (d) => ({ A: d.mats.map(M.three.mat4), B: d.mats2.map(M.three.mat4), o: new THREE.Matrix4() }), body: 'o.multiplyMatrices(A[i], B[i]);', read: (c) => c.o.elements },
    },
    check: (d) => mul(d.mats[LOOP - 1], d.mats2[LOOP - 1]),
  },
  {
    id: 'mat4.multiplyProjective',
    label: 'mat4 multiply (projective × affine)',
    libs: {
      gyrogl: { setup: (d) => ({ A: d.projs.map(M.gyrogl.mat4), B: d.mats2.map(M.gyrogl.mat4), o: new gy.Mat4() }), body: 'o.multiply(A[i], B[i]);' },
      'gl-matrix': { setup: (d) => ({ A: d.projs.map(M['gl-matrix'].mat4), B: d.mats2.map(M['gl-matrix'].mat4), o: glm.mat4.create(), f: glm.mat4.multiply }), body: 'f(o, A[i], B[i]);' },
      ogl: { setup: (d) => ({ A: d.projs.map(M.ogl.mat4), B: d.mats2.map(M.ogl.mat4), o: new ogl.Mat4() }), body: 'o.multiply(A[i], B[i]);' },
      three: { setup: (d) => ({ A: d.projs.map(M.three.mat4), B: d.mats2.map(M.three.mat4), o: new THREE.Matrix4() }), body: 'o.multiplyMatrices(A[i], B[i]);', read: (c) => c.o.elements },
    },
    check: (d) => mul(d.projs[LOOP - 1], d.mats2[LOOP - 1]),
  },
  {
    id: 'mat4.invertProjective',
    label: 'mat4 invert (projective)',
    libs: {
      gyrogl: { setup: (d) => ({ A: d.projMats.map(M.gyrogl.mat4), o: new gy.Mat4() }), body: 'o.inverse(A[i]);' },
      'gl-matrix': { setup: (d) => ({ A: d.projMats.map(M['gl-matrix'].mat4), o: glm.mat4.create(), f: glm.mat4.invert }), body: 'f(o, A[i]);' },
      ogl: { setup: (d) => ({ A: d.projMats.map(M.ogl.mat4), o: new ogl.Mat4() }), body: 'o.inverse(A[i]);' },
      three: { setup: (d) => ({ A: d.projMats.map(M.three.mat4), o: new THREE.Matrix4() }), body: 'o.copy(A[i]).invert();', read: (c) => c.o.elements },
    },
    check: (d) => inv(d.projMats[LOOP - 1]),
  },
  {
    id: 'mat4.invert',
    label: 'mat4 invert',
    libs: {
      gyrogl: { setup: (d) => ({ A: d.mats.map(M.gyrogl.mat4), o: new gy.Mat4() }), body: 'o.inverse(A[i]);' },
      'gl-matrix': { setup: (d) => ({ A: d.mats.map(M['gl-matrix'].mat4), o: glm.mat4.create(), f: glm.mat4.invert }), body: 'f(o, A[i]);' },
      ogl: { setup: (d) => ({ A: d.mats.map(M.ogl.mat4), o: new ogl.Mat4() }), body: 'o.inverse(A[i]);' },
      // three.js inverts in place only: copy first (the copy is part of its API's cost).
      three: { setup: (d) => ({ A: d.mats.map(M.three.mat4), o: new THREE.Matrix4() }), body: 'o.copy(A[i]).invert();', read: (c) => c.o.elements },
    },
    check: (d) => inv(d.mats[LOOP - 1]),
  },
  {
    id: 'mat4.compose',
    label: 'mat4 compose (TRS)',
    libs: {
      gyrogl: { setup: (d) => ({ Q: d.quats.map(M.gyrogl.quat), P: d.pos.map(M.gyrogl.vec3), S: d.scl.map(M.gyrogl.vec3), o: new gy.Mat4() }), body: 'o.compose(Q[i], P[i], S[i]);' },
      'gl-matrix': { setup: (d) => ({ Q: d.quats.map(M['gl-matrix'].quat), P: d.pos.map(M['gl-matrix'].vec3), S: d.scl.map(M['gl-matrix'].vec3), o: glm.mat4.create(), f: glm.mat4.fromRotationTranslationScale }), body: 'f(o, Q[i], P[i], S[i]);' },
      ogl: { setup: (d) => ({ Q: d.quats.map(M.ogl.quat), P: d.pos.map(M.ogl.vec3), S: d.scl.map(M.ogl.vec3), o: new ogl.Mat4() }), body: 'o.compose(Q[i], P[i], S[i]);' },
      three: { setup: (d) => ({ Q: d.quats.map(M.three.quat), P: d.pos.map(M.three.vec3), S: d.scl.map(M.three.vec3), o: new THREE.Matrix4() }), body: 'o.compose(P[i], Q[i], S[i]);', read: (c) => c.o.elements },
    },
    check: (d) => d.mats[LOOP - 1],
  },
  {
    id: 'mat4.decompose',
    label: 'mat4 decompose',
    libs: {
      gyrogl: { setup: (d) => ({ A: d.mats.map(M.gyrogl.mat4), q: new gy.Quat(), p: new gy.Vec3(), s: new gy.Vec3() }), body: 'A[i].decompose(q, p, s);', read: (c) => [...c.q, ...c.p, ...c.s] },
      'gl-matrix': { setup: (d) => ({ A: d.mats.map(M['gl-matrix'].mat4), q: glm.quat.create(), p: glm.vec3.create(), s: glm.vec3.create(), f: glm.mat4.decompose }), body: 'f(q, p, s, A[i]);', read: (c) => [...c.q, ...c.p, ...c.s] },
      ogl: { setup: (d) => ({ A: d.mats.map(M.ogl.mat4), q: new ogl.Quat(), p: new ogl.Vec3(), s: new ogl.Vec3() }), body: 'A[i].decompose(q, p, s);', read: (c) => [...c.q, ...c.p, ...c.s] },
      three: { setup: (d) => ({ A: d.mats.map(M.three.mat4), q: new THREE.Quaternion(), p: new THREE.Vector3(), s: new THREE.Vector3() }), body: 'A[i].decompose(p, q, s);', read: (c) => [...c.q.toArray(), ...c.p.toArray(), ...c.s.toArray()] },
    },
    check: (d) => [...d.quats[LOOP - 1], ...d.pos[LOOP - 1], ...d.scl[LOOP - 1]],
    quatSign: true,
  },
  {
    id: 'quat.fromEuler',
    label: 'quat from Euler (YXZ)',
    libs: {
      gyrogl: { setup: (d) => ({ E: d.eulers.map(M.gyrogl.euler), o: new gy.Quat() }), body: 'o.fromEuler(E[i]);' },
      // gl-matrix takes degrees and a lower-case intrinsic order.
      'gl-matrix': { setup: (d) => ({ E: d.eulers.map((e) => e.map((a) => a * DEG)), o: glm.quat.create(), f: glm.quat.fromEuler }), body: 'const e = E[i]; f(o, e[0], e[1], e[2], "yxz");' },
      ogl: { setup: (d) => ({ E: d.eulers.map(M.ogl.euler), o: new ogl.Quat() }), body: 'o.fromEuler(E[i]);' },
      three: { setup: (d) => ({ E: d.eulers.map(M.three.euler), o: new THREE.Quaternion() }), body: 'o.setFromEuler(E[i]);', read: (c) => c.o.toArray() },
    },
    check: (d) => eulerYXZToQuat(d.eulers[LOOP - 1]),
    quatSign: true,
  },
  {
    // A scene graph node's rotation set one angle at a time, as an animation or a slider does:
    // the quaternion follows the Euler angles. Two turns per operation, so that every set is
    // a change (x and z stay as they were set up).
    id: 'transform.rotationY',
    label: 'node rotation.y set, quaternion follows (×2)',
    libs: {
      gyrogl: { setup: (d) => ({ N: nodes(d, () => new Transform()), Y: d.eulers.map((e) => e[1]) }), body: 'const r = N[i].rotation; r.y = Y[i] + 0.5; r.y = Y[i];', read: (c) => c.N[LOOP - 1].quaternion },
      // gl-matrix has no scene graph.
      ogl: { setup: (d) => ({ N: nodes(d, () => new ogl.Transform()), Y: d.eulers.map((e) => e[1]) }), body: 'const r = N[i].rotation; r.y = Y[i] + 0.5; r.y = Y[i];', read: (c) => c.N[LOOP - 1].quaternion },
      three: { setup: (d) => ({ N: nodes(d, () => new THREE.Object3D()), Y: d.eulers.map((e) => e[1]) }), body: 'const r = N[i].rotation; r.y = Y[i] + 0.5; r.y = Y[i];', read: (c) => c.N[LOOP - 1].quaternion.toArray() },
    },
    check: (d) => eulerYXZToQuat(d.eulers[LOOP - 1]),
    quatSign: true,
  },
  {
    id: 'mat4.fromQuat',
    label: 'mat4 from quat',
    libs: {
      gyrogl: { setup: (d) => ({ Q: d.quats.map(M.gyrogl.quat), o: new gy.Mat4() }), body: 'o.fromQuaternion(Q[i]);' },
      'gl-matrix': { setup: (d) => ({ Q: d.quats.map(M['gl-matrix'].quat), o: glm.mat4.create(), f: glm.mat4.fromQuat }), body: 'f(o, Q[i]);' },
      ogl: { setup: (d) => ({ Q: d.quats.map(M.ogl.quat), o: new ogl.Mat4() }), body: 'o.fromQuaternion(Q[i]);' },
      three: { setup: (d) => ({ Q: d.quats.map(M.three.quat), o: new THREE.Matrix4() }), body: 'o.makeRotationFromQuaternion(Q[i]);', read: (c) => c.o.elements },
    },
    check: (d) => d.rotMats[LOOP - 1],
  },
  {
    id: 'euler.fromMat4',
    label: 'Euler from mat4 (YXZ)',
    libs: {
      gyrogl: { setup: (d) => ({ A: d.rotMats.map(M.gyrogl.mat4), o: new gy.Euler(0, 0, 0, 'YXZ') }), body: 'o.fromRotationMatrix(A[i]);' },
      // gl-matrix has no Euler angles.
      ogl: { setup: (d) => ({ A: d.rotMats.map(M.ogl.mat4), o: new ogl.Euler(0, 0, 0, 'YXZ') }), body: 'o.fromRotationMatrix(A[i]);' },
      three: { setup: (d) => ({ A: d.rotMats.map(M.three.mat4), o: new THREE.Euler(0, 0, 0, 'YXZ') }), body: 'o.setFromRotationMatrix(A[i], "YXZ");', read: (c) => [c.o.x, c.o.y, c.o.z] },
    },
    check: (d) => quatToEulerYXZ(d.quats[LOOP - 1]),
  },
  {
    id: 'quat.slerp',
    label: 'quat slerp',
    libs: {
      // OGL's API (and so gyrogl's) interpolates in place: copy the start first.
      gyrogl: { setup: (d) => ({ A: d.quats.map(M.gyrogl.quat), B: d.quats2.map(M.gyrogl.quat), T: d.ts, o: new gy.Quat() }), body: 'o.copy(A[i]).slerp(B[i], T[i]);' },
      'gl-matrix': { setup: (d) => ({ A: d.quats.map(M['gl-matrix'].quat), B: d.quats2.map(M['gl-matrix'].quat), T: d.ts, o: glm.quat.create(), f: glm.quat.slerp }), body: 'f(o, A[i], B[i], T[i]);' },
      ogl: { setup: (d) => ({ A: d.quats.map(M.ogl.quat), B: d.quats2.map(M.ogl.quat), T: d.ts, o: new ogl.Quat() }), body: 'o.copy(A[i]).slerp(B[i], T[i]);' },
      three: { setup: (d) => ({ A: d.quats.map(M.three.quat), B: d.quats2.map(M.three.quat), T: d.ts, o: new THREE.Quaternion() }), body: 'o.slerpQuaternions(A[i], B[i], T[i]);', read: (c) => c.o.toArray() },
    },
    check: (d) => slerp(d.quats[LOOP - 1], d.quats2[LOOP - 1], d.ts[LOOP - 1]),
    quatSign: true,
  },
  {
    id: 'vec3.transformMat4',
    label: 'vec3 transformMat4',
    libs: {
      gyrogl: { setup: (d) => ({ V: d.vecs.map(M.gyrogl.vec3), A: d.mats.map(M.gyrogl.mat4), o: new gy.Vec3() }), body: 'o.copy(V[i]).applyMatrix4(A[i]);' },
      'gl-matrix': { setup: (d) => ({ V: d.vecs.map(M['gl-matrix'].vec3), A: d.mats.map(M['gl-matrix'].mat4), o: glm.vec3.create(), f: glm.vec3.transformMat4 }), body: 'f(o, V[i], A[i]);' },
      ogl: { setup: (d) => ({ V: d.vecs.map(M.ogl.vec3), A: d.mats.map(M.ogl.mat4), o: new ogl.Vec3() }), body: 'o.copy(V[i]).applyMatrix4(A[i]);' },
      three: { setup: (d) => ({ V: d.vecs.map(M.three.vec3), A: d.mats.map(M.three.mat4), o: new THREE.Vector3() }), body: 'o.copy(V[i]).applyMatrix4(A[i]);', read: (c) => c.o.toArray() },
    },
    check: (d) => xform(d.mats[LOOP - 1], d.vecs[LOOP - 1]),
  },
  {
    id: 'vec3.applyQuaternion',
    label: 'vec3 applyQuaternion',
    libs: {
      gyrogl: { setup: (d) => ({ V: d.vecs.map(M.gyrogl.vec3), Q: d.quats.map(M.gyrogl.quat), o: new gy.Vec3() }), body: 'o.copy(V[i]).applyQuaternion(Q[i]);' },
      'gl-matrix': { setup: (d) => ({ V: d.vecs.map(M['gl-matrix'].vec3), Q: d.quats.map(M['gl-matrix'].quat), o: glm.vec3.create(), f: glm.vec3.transformQuat }), body: 'f(o, V[i], Q[i]);' },
      ogl: { setup: (d) => ({ V: d.vecs.map(M.ogl.vec3), Q: d.quats.map(M.ogl.quat), o: new ogl.Vec3() }), body: 'o.copy(V[i]).applyQuaternion(Q[i]);' },
      three: { setup: (d) => ({ V: d.vecs.map(M.three.vec3), Q: d.quats.map(M.three.quat), o: new THREE.Vector3() }), body: 'o.copy(V[i]).applyQuaternion(Q[i]);', read: (c) => c.o.toArray() },
    },
    check: (d) => xform(d.rotMats[LOOP - 1], d.vecs[LOOP - 1]),
  },
];

// The rotation toolkit (docs/rotations.md) against three.js's Quaternion. Inputs derive from
// the shared data: unit vectors from vecs/pos, keyframes from the first KEYS quats.
const KEYS = 32;
const unit3 = (v) => {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
};
const keyTimes = (d) => {
  const t = [0];
  for (let k = 1; k < KEYS; k++) t.push(t[k - 1] + 0.25 + d.ts[k]);
  return t;
};
// Evaluation times inside the keys' range, one per loop index.
const keyQueries = (d) => {
  const t = keyTimes(d);
  return d.ts.map((u, i) => t[0] + ((u + i / LOOP) % 1) * (t[KEYS - 1] - t[0]));
};
// three.js has no keyframe slerp over quaternions outside its animation system: the same
// search as gyrogl's, then its slerpQuaternions.
const KEY_SEARCH =
  'const t = T[i]; let lo = 0; let hi = n - 1; while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (times[mid] < t) lo = mid; else hi = mid; }';
export const ROTATION_OPS = [
  {
    id: 'quat.fromUnitVectors',
    label: 'quat from unit vectors (shortest arc)',
    libs: {
      gyrogl: {
        setup: (d) => ({
          A: d.vecs.map(unit3).map(M.gyrogl.vec3),
          B: d.pos.map(unit3).map(M.gyrogl.vec3),
          o: new gy.Quat(),
        }),
        body: 'o.fromUnitVectors(A[i], B[i]);',
      },
      three: {
        setup: (d) => ({
          A: d.vecs.map(unit3).map(M.three.vec3),
          B: d.pos.map(unit3).map(M.three.vec3),
          o: new THREE.Quaternion(),
        }),
        body: 'o.setFromUnitVectors(A[i], B[i]);',
        read: (c) => c.o.toArray(),
      },
    },
    check: (d) => shortestArc(unit3(d.vecs[LOOP - 1]), unit3(d.pos[LOOP - 1])),
    quatSign: true,
  },
  {
    id: 'quat.angleTo',
    label: 'quat angleTo',
    libs: {
      gyrogl: {
        setup: (d) => ({
          A: d.quats.map(M.gyrogl.quat),
          B: d.quats2.map(M.gyrogl.quat),
          s: new Float64Array(1),
        }),
        body: 's[0] = A[i].angleTo(B[i]);',
        read: (c) => c.s,
      },
      three: {
        setup: (d) => ({
          A: d.quats.map(M.three.quat),
          B: d.quats2.map(M.three.quat),
          s: new Float64Array(1),
        }),
        body: 's[0] = A[i].angleTo(B[i]);',
        read: (c) => c.s,
      },
    },
    check: (d) => [quatAngleBetween(d.quats[LOOP - 1], d.quats2[LOOP - 1])],
  },
  {
    id: 'quat.rotateTowards',
    label: 'quat rotateTowards (0.3 rad)',
    libs: {
      gyrogl: {
        setup: (d) => ({ A: d.quats.map(M.gyrogl.quat), B: d.quats2.map(M.gyrogl.quat), o: new gy.Quat() }),
        body: 'o.copy(A[i]).rotateTowards(B[i], 0.3);',
      },
      three: {
        setup: (d) => ({
          A: d.quats.map(M.three.quat),
          B: d.quats2.map(M.three.quat),
          o: new THREE.Quaternion(),
        }),
        body: 'o.copy(A[i]).rotateTowards(B[i], 0.3);',
        read: (c) => c.o.toArray(),
      },
    },
    check: (d) => {
      const a = d.quats[LOOP - 1];
      const b = d.quats2[LOOP - 1];
      return slerp(a, b, Math.min(1, 0.3 / quatAngleBetween(a, b)));
    },
    quatSign: true,
  },
  {
    id: 'quat.random',
    label: 'random rotation (Math.random)',
    libs: {
      gyrogl: {
        setup: () => ({ o: new gy.Quat(), f: gy.randomQuat }),
        body: 'f(o);',
        read: (c) => [Math.hypot(...c.o)],
      },
      three: {
        setup: () => ({ o: new THREE.Quaternion() }),
        body: 'o.random();',
        read: (c) => [c.o.length()],
      },
    },
    // random: only the length can be checked
    check: () => [1],
  },
  {
    id: 'slerp.keys',
    label: `slerp over ${KEYS} keys`,
    libs: {
      gyrogl: {
        setup: (d) => ({
          S: new gy.Slerp(keyTimes(d), d.quats.slice(0, KEYS)),
          T: keyQueries(d),
          o: new gy.Quat(),
        }),
        body: 'S.at(T[i], o);',
      },
      three: {
        setup: (d) => ({
          times: keyTimes(d),
          K: d.quats.slice(0, KEYS).map(M.three.quat),
          T: keyQueries(d),
          n: KEYS,
          o: new THREE.Quaternion(),
        }),
        body: `${KEY_SEARCH} o.slerpQuaternions(K[lo], K[lo + 1], (t - times[lo]) / (times[lo + 1] - times[lo]));`,
        read: (c) => c.o.toArray(),
      },
    },
    check: (d) => {
      const times = keyTimes(d);
      const t = keyQueries(d)[LOOP - 1];
      let j = 0;
      while (times[j + 1] < t) j++;
      return slerp(d.quats[j], d.quats[j + 1], (t - times[j]) / (times[j + 1] - times[j]));
    },
    quatSign: true,
  },
];
OPS.push(...ROTATION_OPS);

// Independent closed forms for the agreement check (column-major, as everywhere here).
function mul(a, b) {
  const o = new Array(16).fill(0);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) for (let k = 0; k < 4; k++) o[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return o;
}
function inv(m) {
  // Gauss-Jordan on the row-major transpose of the column-major storage.
  const a = [];
  for (let r = 0; r < 4; r++) a.push([0, 1, 2, 3].map((c) => m[c * 4 + r]).concat([0, 1, 2, 3].map((c) => (c === r ? 1 : 0))));
  for (let c = 0; c < 4; c++) {
    let p = c;
    for (let r = c + 1; r < 4; r++) if (Math.abs(a[r][c]) > Math.abs(a[p][c])) p = r;
    [a[c], a[p]] = [a[p], a[c]];
    const d = a[c][c];
    for (let k = 0; k < 8; k++) a[c][k] /= d;
    for (let r = 0; r < 4; r++) {
      if (r === c) continue;
      const f = a[r][c];
      for (let k = 0; k < 8; k++) a[r][k] -= f * a[c][k];
    }
  }
  const o = [];
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) o.push(a[r][4 + c]);
  return o;
}
function xform(m, v) {
  const w = m[3] * v[0] + m[7] * v[1] + m[11] * v[2] + m[15];
  return [0, 1, 2].map((r) => (m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r]) / w);
}
function qmul(a, b) {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}
function eulerYXZToQuat([x, y, z]) {
  // docs/lesson.md#yxz-matrix: R = Ry(y) · Rx(x) · Rz(z), as a product of elementary half-angle quaternions.
  return qmul(qmul([0, Math.sin(y / 2), 0, Math.cos(y / 2)], [Math.sin(x / 2), 0, 0, Math.cos(x / 2)]), [0, 0, Math.sin(z / 2), Math.cos(z / 2)]);
}
function quatToEulerYXZ(q) {
  // docs/lesson.md#yxz-matrix: R[1][2] = -sin b, R[0][2] / R[2][2] = tan a, R[1][0] / R[1][1] = tan g.
  const [x, y, z, w] = q;
  const m12 = 2 * (y * z - x * w);
  const m02 = 2 * (x * z + y * w);
  const m22 = 1 - 2 * (x * x + y * y);
  const m10 = 2 * (x * y + z * w);
  const m11 = 1 - 2 * (x * x + z * z);
  return [Math.asin(Math.max(-1, Math.min(1, -m12))), Math.atan2(m02, m22), Math.atan2(m10, m11)];
}
function quatAngleBetween(a, b) {
  // 2·atan2(|a ∧ b|, |a · b|), the angle of the rotation a⁻¹b
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  let s = 0;
  for (let i = 0; i < 4; i++) for (let j = i + 1; j < 4; j++) s += (a[i] * b[j] - a[j] * b[i]) ** 2;
  return 2 * Math.atan2(Math.sqrt(s), d);
}
function shortestArc(a, b) {
  // (a × b, 1 + a · b) normalised: fine away from opposite directions, as in these inputs
  const c = [
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
    1 + a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
  ];
  const l = Math.hypot(...c);
  return c.map((v) => v / l);
}
function slerp(a, b, t) {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const s = d < 0 ? -1 : 1;
  d *= s;
  const th = Math.acos(Math.min(1, d));
  const k0 = Math.sin((1 - t) * th) / Math.sin(th);
  const k1 = (s * Math.sin(t * th)) / Math.sin(th);
  return a.map((v, i) => k0 * v + k1 * b[i]);
}

/**
 * LOOP scene graph nodes, node i turned to the x and z angles of Euler i (order YXZ, every
 * library's default for its nodes: three.js's is XYZ, so it is set).
 * @param {{eulers: number[][]}} d
 * @param {() => any} make
 */
function nodes(d, make) {
  return d.eulers.map((e) => {
    const n = make();
    n.rotation.order = 'YXZ';
    n.rotation.x = e[0];
    n.rotation.z = e[2];
    return n;
  });
}

/** Compiles the loop of one (library, operation) pair: a function of its own. */
function compile(ctx, body) {
  const names = Object.keys(ctx);
  // eslint-disable-next-line no-new-func
  const f = new Function(...names, `return function run() { for (let i = 0; i < ${LOOP}; i++) { ${body} } };`);
  return f(...names.map((n) => ctx[n]));
}


function sample(run) {
  const t0 = process.hrtime.bigint();
  run();
  return Number(process.hrtime.bigint() - t0);
}

function readResult(spec, ctx) {
  if (spec.read) return Array.from(spec.read(ctx));
  return Array.from(ctx.o);
}

/** Largest error of `got` against `want`, relative to max(1, |want|); q and -q are equal rotations. */
function deviation(got, want, quatSign) {
  const err = (s) => Math.max(...want.map((w, i) => Math.abs(got[i] * (i < 4 ? s : 1) - w) / Math.max(1, Math.abs(w))));
  return quatSign ? Math.min(err(1), err(-1)) : err(1);
}

/** Bytes of used heap growth per operation over `ops` operations (after gc). */
function allocationPerOp(run) {
  if (typeof globalThis.gc !== 'function') return null;
  // 20 loops = 20,000 operations: one 16-byte number per operation would be 320 KB, far
  // above the few hundred bytes the measurement itself costs. The least of three trials is
  // taken (of 5), so that one-off work (a recompilation, a lazily built cache) is not counted.
  const reps = 20;
  let least = Infinity;
  for (let trial = 0; trial < 5; trial++) {
    globalThis.gc();
    const h0 = v8.getHeapStatistics().used_heap_size;
    for (let k = 0; k < reps; k++) run();
    const h1 = v8.getHeapStatistics().used_heap_size;
    least = Math.min(least, (h1 - h0) / (reps * LOOP));
  }
  return Math.max(0, least);
}

/**
 * The "mixed" mode's preparation: every (operation, library) pair runs one loop on the
 * library's objects and, where the library takes arrays, one on plain arrays, all in a
 * shuffled (seeded) order. A pair whose body cannot take plain arrays (a method called on an
 * input, as `A[i].decompose(...)`) throws on them; that pass is skipped and listed.
 * @param {ReturnType<typeof makeData>} data
 * @returns {string[]} the skipped plain-array passes, as 'operation/library'
 */
function mix(data) {
  const tasks = [];
  for (const op of OPS) {
    for (const lib of LIBRARIES) {
      if (!op.libs[lib]) continue;
      tasks.push({ op, lib, plain: false });
      if (TAKES_ARRAYS.includes(lib)) tasks.push({ op, lib, plain: true });
    }
  }
  const r = rng(7);
  for (let i = tasks.length - 1; i > 0; i--) {
    const j = Math.floor(r() * (i + 1));
    [tasks[i], tasks[j]] = [tasks[j], tasks[i]];
  }
  const skipped = [];
  for (const { op, lib, plain } of tasks) {
    const spec = op.libs[lib];
    const own = M[lib];
    if (plain) M[lib] = PLAIN;
    try {
      compile(spec.setup(data), spec.body)();
    } catch {
      skipped.push(`${op.id}/${lib}`);
    } finally {
      M[lib] = own;
    }
  }
  return skipped;
}

/**
 * Runs the math benchmark.
 * @param {{quick?: boolean, mixed?: boolean, ops?: string[], log?: (s: string) => void}} [options]
 *   ops: time only the operations with these ids (all when absent)
 * @returns {{mode: string, skipped: string[], rows: any[]}}
 */
export function runMath({ quick = false, mixed = false, ops, log = () => {} } = {}) {
  const rounds = quick ? 5 : 15;
  const samplesPerRound = quick ? 9 : 41;
  const warmup = quick ? 200 : 500;
  const data = makeData();
  const rows = [];
  const skipped = mixed ? mix(data) : [];
  // Warm the measurement itself (gc, heap statistics) on an empty loop first.
  allocationPerOp(compile({}, ''));
  for (const op of OPS) {
    if (ops && !ops.includes(op.id)) continue;
    const libs = LIBRARIES.filter((l) => op.libs[l]);
    const runs = {};
    const agreement = {};
    const deviations = {};
    for (const lib of libs) {
      const spec = op.libs[lib];
      const ctx = spec.setup(data);
      // A real program's inputs are long-lived: one collection moves them out of the young
      // generation, as it would, so that no library is timed on the layout its constructors
      // happened to leave (gyrogl's Mat4 multiply measured 19 ns before it and 16 after;
      // gl-matrix 16.3 both).
      if (typeof globalThis.gc === 'function') globalThis.gc();
      runs[lib] = compile(ctx, spec.body);
      // Warm up until optimised: `warmup` loops, or 150 ms for the slow ones.
      const until = performance.now() + 150;
      for (let k = 0; k < warmup && performance.now() < until; k++) runs[lib]();
      // gl-matrix stores float32 (about 7 digits); the others float64.
      const dev = deviation(readResult(spec, ctx), op.check(data), op.quatSign);
      agreement[lib] = dev <= (lib === 'gl-matrix' ? 1e-5 : 1e-9);
      deviations[lib] = dev;
    }
    const perRound = Object.fromEntries(libs.map((l) => [l, []]));
    for (let r = 0; r < rounds; r++) {
      // Rotate the order every round so no library always goes first (or right after another).
      for (let j = 0; j < libs.length; j++) {
        const lib = libs[(r + j) % libs.length];
        const s = [];
        for (let k = 0; k < samplesPerRound; k++) s.push(sample(runs[lib]));
        perRound[lib].push(median(s) / LOOP);
      }
    }
    const ns = Object.fromEntries(libs.map((l) => [l, median(perRound[l])]));
    const alloc = Object.fromEntries(libs.map((l) => [l, allocationPerOp(runs[l])]));
    const peers = libs.filter((l) => l !== 'gyrogl');
    const fastestPeer = peers.reduce((a, b) => (ns[a] <= ns[b] ? a : b));
    rows.push({
      id: op.id,
      label: op.label,
      ns,
      alloc,
      agreement,
      deviations,
      fastestPeer,
      // speed of gyrogl relative to the fastest peer: > 1 means gyrogl is faster
      speedup: ns[fastestPeer] / ns.gyrogl,
      rounds,
      samplesPerRound,
      opsPerSample: LOOP,
    });
    log(`  ${op.label}: ${libs.map((l) => `${l} ${ns[l].toFixed(1)} ns`).join(', ')}`);
  }
  return { mode: mixed ? 'mixed' : 'fresh', skipped, rows };
}

// Standalone: node --expose-gc --min-semi-space-size=64 --max-semi-space-size=64 bench/math.js
//   [--quick] [--json] [--mixed] [--ops=quat.pow,mat4.multiply]
if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const quick = process.argv.includes('--quick');
  const json = process.argv.includes('--json');
  const mixed = process.argv.includes('--mixed');
  const ops = process.argv.find((a) => a.startsWith('--ops='))?.slice(6).split(',');
  const result = runMath({ quick, mixed, ops, log: json ? () => {} : (s) => console.log(s) });
  const rows = result.rows;
  if (json) process.stdout.write(JSON.stringify(result));
  else console.table(rows.map((r) => ({ op: r.label, ...r.ns, speedup: r.speedup.toFixed(2), alloc: JSON.stringify(r.alloc) })));
}
