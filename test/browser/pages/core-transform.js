// Transforms, meshes and cameras of gyrogl and of OGL 1.0.11 fed the same inputs; the test
// compares both with closed forms computed in Node. window.coreReady is true when loaded.
import * as ogl from '/node_modules/ogl/src/index.js';
import { Renderer } from '/src/core/Renderer.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Geometry } from '/src/core/Geometry.js';
import { Program } from '/src/core/Program.js';
import { Mesh } from '/src/core/Mesh.js';
import { Quat } from '/src/math/Quat.js';
import { Euler } from '/src/math/Euler.js';
import { Vec3 } from '/src/math/Vec3.js';

const libs = {
  gyrogl: { Renderer, Camera, Transform, Geometry, Program, Mesh, Quat, Euler, Vec3 },
  ogl,
};

const contexts = {};
function meshFor(libName) {
  const L = libs[libName];
  if (!contexts[libName]) {
    const renderer = new L.Renderer({ width: 16, height: 16 });
    const gl = renderer.gl;
    const geometry = new L.Geometry(gl, {
      position: { size: 3, data: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]) },
    });
    const program = new L.Program(gl, {
      vertex:
        'attribute vec3 position; uniform mat4 modelViewMatrix; uniform mat4 projectionMatrix; void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
      fragment: 'precision mediump float; void main() { gl_FragColor = vec4(1.0); }',
    });
    contexts[libName] = { gl, geometry, program };
  }
  const { gl, geometry, program } = contexts[libName];
  return new L.Mesh(gl, { geometry, program });
}

const arr = (m) => Array.from(m);

/** worldMatrix of a mesh after `rotation.x/y/z = euler` (or `quaternion = new Quat(...)`), optional position/scale/parent. */
function worldMatrices(libName, cases) {
  const L = libs[libName];
  return cases.map((c) => {
    const mesh = meshFor(libName);
    let root = mesh;
    if (c.parent) {
      root = new L.Transform();
      root.position.set(...c.parent.position);
      root.rotation.set(...c.parent.euler);
      mesh.setParent(root);
    }
    if (c.euler) {
      mesh.rotation.x = c.euler[0];
      mesh.rotation.y = c.euler[1];
      mesh.rotation.z = c.euler[2];
    }
    if (c.quat) mesh.quaternion = new L.Quat(...c.quat);
    if (c.position) mesh.position.set(...c.position);
    if (c.scale) mesh.scale.set(...c.scale);
    root.updateMatrixWorld();
    return {
      world: arr(mesh.worldMatrix),
      local: arr(mesh.matrix),
      quaternion: arr(mesh.quaternion),
      rotation: arr(mesh.rotation),
    };
  });
}

/** The rotation <-> quaternion sync of gyrogl, step by step. */
function syncSteps(e, q, e2, q2) {
  const mesh = meshFor('gyrogl');
  const out = {};
  const snap = (name) => {
    mesh.updateMatrixWorld();
    out[name] = {
      rotation: arr(mesh.rotation),
      quaternion: arr(mesh.quaternion),
      world: arr(mesh.worldMatrix),
      order: mesh.rotation.order,
    };
  };
  mesh.rotation.x = e[0];
  mesh.rotation.y = e[1];
  mesh.rotation.z = e[2];
  snap('afterEulerFields');

  const first = new Quat(...q);
  mesh.quaternion = first;
  out.adoptedQuat = mesh.quaternion === first;
  snap('afterQuatAssign');

  first.set(...q2);
  snap('afterMutatingAssignedQuat');

  const euler = new Euler(e2[0], e2[1], e2[2]);
  mesh.rotation = euler;
  out.adoptedEuler = mesh.rotation === euler;
  snap('afterEulerAssign');

  euler.y = e[1];
  snap('afterMutatingAssignedEuler');

  // Objects replaced by a later assignment no longer drive the mesh.
  const second = new Quat(...q);
  mesh.quaternion = second;
  snap('afterSecondQuat');
  first.set(0, 0, 0, 1);
  snap('afterMutatingOldQuat');

  const euler2 = new Euler(e2[0], e2[1], e2[2]);
  mesh.rotation = euler2;
  snap('afterSecondEuler');
  euler.x = 1.0;
  snap('afterMutatingOldEuler');

  mesh.quaternion.fromAxisAngle([0, 0, 1], 0.5);
  snap('afterFromAxisAngle');

  mesh.rotation.set(e[0], e[1], e[2]);
  snap('afterRotationSet');

  let threw = null;
  try {
    mesh.quaternion = [0, 0, 0, 1];
  } catch (err) {
    threw = `${err.name}: ${err.message}`;
  }
  out.plainArrayError = threw;
  return out;
}

function cameras(libName, opts) {
  const L = libs[libName];
  const { gl } = contexts[libName] || (meshFor(libName), contexts[libName]);
  const camera = new L.Camera(gl, opts.camera);
  camera.position.set(...opts.position);
  camera.lookAt(opts.target);
  camera.updateMatrixWorld();
  const projected = new L.Vec3(...opts.point);
  camera.project(projected);
  const back = new L.Vec3(...projected);
  camera.unproject(back);
  camera.updateFrustum();
  const inside = opts.spheres.map(([x, y, z, r]) => camera.frustumIntersectsSphere(new L.Vec3(x, y, z), r));
  return {
    projection: arr(camera.projectionMatrix),
    view: arr(camera.viewMatrix),
    world: arr(camera.worldMatrix),
    worldPosition: arr(camera.worldPosition),
    projected: arr(projected),
    back: arr(back),
    inside,
    frustum: camera.frustum.map((p) => [...arr(p), p.constant]),
  };
}

function lookAtAndDecompose(libName, target, position) {
  const L = libs[libName];
  const t = new L.Transform();
  t.position.set(...position);
  t.lookAt(target);
  t.updateMatrixWorld();
  const looked = arr(t.worldMatrix);
  const d = new L.Transform();
  d.matrix.copy(t.worldMatrix);
  d.decompose();
  d.updateMatrix();
  return {
    looked,
    decomposedPosition: arr(d.position),
    decomposedMatrix: arr(d.matrix),
    rotationFromQuat: arr(d.rotation),
  };
}

function graph() {
  const a = new Transform();
  const b = new Transform();
  const c = new Transform();
  b.setParent(a);
  c.setParent(b);
  const visited = [];
  a.traverse((n) => {
    visited.push(n === a ? 'a' : n === b ? 'b' : 'c');
    return n === b && visited.includes('stop');
  });
  let cycle = null;
  try {
    a.setParent(c);
  } catch (err) {
    cycle = err.message;
  }
  b.removeChild(c);
  const afterRemove = { bChildren: b.children.length, cParent: c.parent };
  c.setParent(a);
  c.setParent(b);
  return {
    visited,
    cycle,
    afterRemove,
    aChildren: a.children.length,
    bChildren: b.children.length,
    cParentIsB: c.parent === b,
  };
}

window.core = { worldMatrices, syncSteps, cameras, lookAtAndDecompose, graph };
window.coreReady = true;
