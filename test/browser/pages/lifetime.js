// Resource lifetime: objects are made, drawn and removed, and the live GL objects are counted
// by the wrappers of lifetime-counter.js (installed before the library makes anything).
// window.lifetime is ready when window.lifetimeReady is true.
import { installCounter, liveCounts, createdCounts } from './lifetime-counter.js';
import { TEXTURED_VERTEX, TEXTURED_FRAGMENT } from './textured.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Geometry } from '/src/core/Geometry.js';
import { Program } from '/src/core/Program.js';
import { Mesh } from '/src/core/Mesh.js';
import { Texture } from '/src/core/Texture.js';
import { RenderTarget } from '/src/core/RenderTarget.js';
import { Polyline } from '/src/extras/Polyline.js';
import { AxesHelper } from '/src/extras/AxesHelper.js';
import { GridHelper } from '/src/extras/GridHelper.js';
import { Box } from '/src/extras/Box.js';
import { Sphere } from '/src/extras/Sphere.js';
import { InstancedMesh } from '/src/extras/InstancedMesh.js';
import { loadModel, loadTexture } from '/src/extras/loaders.js';
import { Vec3 } from '/src/math/Vec3.js';
import { glErrors } from './gl-read.js';
import { setup, dispose } from './scratch.js';

installCounter();

// Each mesh is a small textured quad in clip space, placed by a uniform.
const VERTEX = /* glsl */ `
attribute vec2 position;
attribute vec2 uv;
uniform vec2 offset;
varying vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = vec4(position + offset, 0.0, 1.0);
}`;
const FRAGMENT = TEXTURED_FRAGMENT;
// Own sources per program: a different constant makes a different program.
const fragmentFor = (i) =>
  FRAGMENT.replace('texture2D(tMap, vUv)', `texture2D(tMap, vUv) * ${(1 - i * 1e-6).toFixed(6)}`);

const LIT_VERTEX = TEXTURED_VERTEX;

function quadGeometry(gl, i) {
  // Each quad has its own data, so every geometry owns distinct buffers.
  const s = 0.02 + (i % 7) * 0.001;
  return new Geometry(gl, {
    position: { size: 2, data: new Float32Array([-s, -s, s, -s, s, s, -s, s]) },
    uv: { size: 2, data: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]) },
    index: { data: new Uint16Array([0, 1, 2, 0, 2, 3]) },
  });
}

function texelTexture(gl, i) {
  const data = new Uint8Array(4 * 4 * 4);
  for (let k = 0; k < data.length; k += 4) data.set([(i * 37) & 255, (i * 91) & 255, 200, 255], k);
  return new Texture(gl, {
    image: data,
    width: 4,
    height: 4,
    generateMipmaps: false,
    minFilter: gl.NEAREST,
    magFilter: gl.NEAREST,
  });
}

/** How many pixels of the canvas are not the black clear colour. */
function litPixels(gl) {
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let n = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i] || px[i + 1] || px[i + 2]) n++;
  return n;
}

function readCentre(gl) {
  const px = new Uint8Array(4);
  gl.readPixels(gl.drawingBufferWidth >> 1, gl.drawingBufferHeight >> 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return Array.from(px);
}

/**
 * Makes `count` meshes, each with its own geometry and texture, and its own program or one
 * shared program; draws them all; removes them all. Returns the live-object counts at each
 * stage and the renderer's registry size.
 */
function manyMeshes({ count = 1000, ownProgram = false, webgl = 2, batch = 250 } = {}) {
  const ctx = setup({ webgl, size: 256 });
  const { renderer, gl, scene } = ctx;
  const stages = {};
  const snap = (name) => {
    stages[name] = { live: liveCounts(gl), registry: renderer.resourceCount, errors: glErrors(gl, 16) };
  };
  snap('start');
  const shared = ownProgram ? null : new Program(gl, { vertex: VERTEX, fragment: FRAGMENT, uniforms: {} });
  snap('shared');

  // Several rounds, so that a leak per mesh would add up and freed objects are not only the
  // last ones made.
  const rounds = Math.ceil(count / batch);
  let made = 0;
  let peak = null;
  let pixel = null;
  for (let round = 0; round < rounds; round++) {
    const meshes = [];
    const textures = [];
    const n = Math.min(batch, count - made);
    for (let k = 0; k < n; k++) {
      const i = made + k;
      const texture = texelTexture(gl, i);
      const program = shared ?? new Program(gl, { vertex: VERTEX, fragment: fragmentFor(i), uniforms: {} });
      const geometry = quadGeometry(gl, i);
      const mesh = new Mesh(gl, { geometry, program });
      // Shared program: per-mesh uniform values are set just before each draw.
      const offset = [((i % 40) / 20 - 1) * 0.95, ((Math.floor(i / 40) % 40) / 20 - 1) * 0.95];
      mesh.onBeforeRender(() => {
        program.uniforms.tMap = { value: texture };
        program.uniforms.offset = { value: offset };
      });
      mesh.setParent(scene);
      meshes.push(mesh);
      textures.push(texture);
    }
    made += n;
    renderer.render({ scene, sort: false });
    if (round === 0) pixel = litPixels(gl);
    if (!peak) {
      peak = { live: liveCounts(gl), registry: renderer.resourceCount, errors: glErrors(gl, 16), meshes: n };
    }
    for (let k = 0; k < n; k++) {
      meshes[k].remove({ program: ownProgram });
      textures[k].remove();
    }
    // A removed mesh is gone from the scene.
    if (scene.children.length !== 0) throw new Error(`scene still has ${scene.children.length} children`);
    renderer.render({ scene });
  }
  snap('removed');
  if (shared) shared.remove();
  snap('end');
  const created = createdCounts(gl);
  dispose(ctx);
  return { stages, peak, made, created, pixel };
}

/** A 96-pixel scratch renderer and a camera at `eye` looking at the origin. */
function setupWithCamera(eye) {
  const ctx = setup({ size: 96 });
  const camera = new Camera(ctx.gl, { fov: 40 });
  camera.position.set(eye[0], eye[1], eye[2]);
  camera.lookAt([0, 0, 0]);
  return { ...ctx, camera };
}

/** Helpers and extras: made, drawn, removed. */
function extras() {
  const ctx = setupWithCamera([3, 2, 5]);
  const { renderer, gl, scene, camera } = ctx;
  const start = { live: liveCounts(gl), registry: renderer.resourceCount };
  const results = {};
  const cases = {
    polyline: () => {
      const line = new Polyline(gl, { points: [new Vec3(-1, 0, 0), new Vec3(0, 1, 0), new Vec3(1, 0, 0)] });
      line.mesh.setParent(scene);
      return () => line.mesh.remove();
    },
    axes: () => {
      const axes = new AxesHelper(gl, { size: 2 });
      axes.setParent(scene);
      return () => axes.remove();
    },
    grid: () => {
      const grid = new GridHelper(gl, { size: 4, divisions: 4 });
      grid.setParent(scene);
      return () => grid.remove();
    },
    boxAndSphere: () => {
      const program = new Program(gl, { vertex: LIT_VERTEX, fragment: FRAGMENT, uniforms: {} });
      const texture = texelTexture(gl, 3);
      program.uniforms.tMap = { value: texture };
      const a = new Mesh(gl, { geometry: new Box(gl), program });
      const b = new Mesh(gl, { geometry: new Sphere(gl), program });
      a.setParent(scene);
      b.setParent(scene);
      return () => {
        a.remove({ program: false });
        b.remove();
        texture.remove();
      };
    },
    instanced: () => {
      const program = new Program(gl, {
        vertex: /* glsl */ `
          attribute vec3 position;
          attribute vec3 instancePosition;
          attribute vec4 instanceQuaternion;
          uniform mat4 modelViewMatrix;
          uniform mat4 projectionMatrix;
          ${InstancedMesh.ROTATE_GLSL}
          void main() {
            vec3 p = rotateByQuaternion(position, instanceQuaternion) + instancePosition;
            gl_Position = projectionMatrix * modelViewMatrix * vec4(p, 1.0);
          }`,
        fragment: 'precision highp float; void main() { gl_FragColor = vec4(1.0, 0.5, 0.0, 1.0); }',
        uniforms: {},
      });
      const mesh = new InstancedMesh(gl, {
        geometry: new Box(gl, { width: 0.2, height: 0.2, depth: 0.2 }),
        program,
        count: 20,
      });
      for (let i = 0; i < 20; i++) mesh.setPositionAt(i, [i * 0.1 - 1, 0, 0]);
      mesh.setParent(scene);
      return () => mesh.remove();
    },
    renderTargets: () => {
      const targets = [
        new RenderTarget(gl, { width: 32, height: 32 }),
        new RenderTarget(gl, { width: 32, height: 32, depth: true, stencil: true }),
        new RenderTarget(gl, { width: 32, height: 32, depth: false, stencil: true }),
        new RenderTarget(gl, { width: 32, height: 32, depthTexture: true }),
        new RenderTarget(gl, { width: 32, height: 32, color: 2 }),
      ];
      const axes = new AxesHelper(gl);
      const inner = new Transform();
      axes.setParent(inner);
      // Not the two-attachment target: a GLSL 1 shader writes only gl_FragColor, and WebGL 2
      // refuses to draw into draw buffers the shader has no output for.
      for (const target of targets.slice(0, 4)) renderer.render({ scene: inner, camera, target });
      targets[0].setSize(48, 40);
      renderer.render({ scene: inner, camera, target: targets[0] });
      return () => {
        for (const target of targets) target.remove();
        axes.remove();
      };
    },
  };
  for (const [name, make] of Object.entries(cases)) {
    const before = { live: liveCounts(gl), registry: renderer.resourceCount };
    const remove = make();
    renderer.render({ scene, camera });
    const during = { live: liveCounts(gl), registry: renderer.resourceCount };
    remove();
    renderer.render({ scene, camera });
    const after = { live: liveCounts(gl), registry: renderer.resourceCount };
    results[name] = { before, during, after, children: scene.children.length, errors: glErrors(gl, 16) };
  }
  const end = { live: liveCounts(gl), registry: renderer.resourceCount };
  dispose(ctx);
  return { start, end, results };
}

/** The airplane from its files, drawn and removed. */
async function airplane() {
  const ctx = setupWithCamera([0, 1, 6]);
  const { renderer, gl, scene, camera } = ctx;
  const start = { live: liveCounts(gl), registry: renderer.resourceCount };
  const geometry = await loadModel(gl, '/assets/airplane.json');
  const texture = await loadTexture(gl, '/assets/airplane.png');
  const program = new Program(gl, {
    vertex: LIT_VERTEX,
    fragment: FRAGMENT,
    uniforms: { tMap: { value: texture } },
  });
  const mesh = new Mesh(gl, { geometry, program });
  mesh.setParent(scene);
  renderer.render({ scene, camera });
  const during = { live: liveCounts(gl), registry: renderer.resourceCount };
  mesh.remove();
  texture.remove();
  renderer.render({ scene, camera });
  const end = { live: liveCounts(gl), registry: renderer.resourceCount, errors: glErrors(gl, 16) };
  dispose(ctx);
  return { start, during, end };
}

/**
 * restore() by hand on a live context replaces the GL objects without leaking them;
 * remove() then restore() brings a resource back, drawing as before.
 */
function manualRestore() {
  const ctx = setup({ size: 32 });
  const { renderer, gl, scene } = ctx;
  const texture = texelTexture(gl, 5);
  const program = new Program(gl, {
    vertex: VERTEX,
    fragment: FRAGMENT,
    uniforms: { tMap: { value: texture }, offset: { value: [0, 0] } },
  });
  const geometry = new Geometry(gl, {
    position: { size: 2, data: new Float32Array([-1, -1, 3, -1, -1, 3]) },
    uv: { size: 2, data: new Float32Array([0, 0, 2, 0, 0, 2]) },
  });
  const target = new RenderTarget(gl, { width: 16, height: 16 });
  const mesh = new Mesh(gl, { geometry, program });
  mesh.setParent(scene);
  // Draws through the target and to the screen, then counts and reads the centre pixel.
  const drawAndCount = () => {
    renderer.render({ scene, target });
    renderer.render({ scene });
    return { live: liveCounts(gl), registry: renderer.resourceCount, pixel: readCentre(gl) };
  };
  const restoreAll = () => [geometry, program, texture, target].forEach((r) => r.restore());
  const first = drawAndCount();

  restoreAll();
  const restored = { ...drawAndCount(), errors: glErrors(gl, 16) };

  mesh.remove({ geometry: true, program: true });
  texture.remove();
  target.remove();
  const removed = { live: liveCounts(gl), registry: renderer.resourceCount };
  let useAfterRemove = null;
  try {
    program.use();
  } catch (err) {
    useAfterRemove = err.message;
  }

  restoreAll();
  mesh.setParent(scene);
  const back = { ...drawAndCount(), errors: glErrors(gl, 16) };
  dispose(ctx);
  return { first, restored, removed, back, useAfterRemove };
}

/** Constructors that throw leave nothing behind. */
function failedConstructors() {
  const ctx = setup({ size: 16 });
  const { renderer, gl } = ctx;
  const start = { live: liveCounts(gl), registry: renderer.resourceCount };
  const messages = [];
  try {
    new Geometry(gl, {
      position: { size: 3, data: new Float32Array(9) },
      uv: { size: 2, data: new Float32Array(6) },
      normal: { size: 3, data: [0, 0, 1] },
    });
  } catch (err) {
    messages.push(err.message);
  }
  try {
    new Program(gl, {
      vertex: VERTEX,
      fragment: 'precision highp float; void main() { gl_FragColor = nope; }',
    });
  } catch (err) {
    messages.push(err.message.split('\n')[0]);
  }
  const end = { live: liveCounts(gl), registry: renderer.resourceCount, errors: glErrors(gl, 16) };
  dispose(ctx);
  return { start, end, messages };
}

window.lifetime = { manyMeshes, extras, airplane, manualRestore, failedConstructors };
window.lifetimeReady = true;
