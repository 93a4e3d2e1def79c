// InstancedMesh in a real WebGL context: every instance lands where its instancePosition and
// instanceQuaternion say (pixels read back against positions computed here from closed-form
// rotations), everything in ONE draw call, gl.getError() clean; WebGL 2 and WebGL 1.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { openPage } from './setup/page.js';

let handle;
beforeAll(async () => {
  handle = await openPage('/bench/pages/blank.html', { width: 200, height: 200 });
});
afterAll(async () => {
  await handle?.close();
});

const SIZE = 64; // canvas pixels; the orthographic camera shows x, y in [-4, 4]
const ARM = 0.75; // the test shape is a bar from x = 0.25 to 1.25 (y in ±0.15), centre (ARM, 0)

/** Canvas pixel (column, row from the bottom, as readPixels) of a world point (x, y). */
function pixelOf(x, y) {
  return [Math.floor(((x + 4) / 8) * SIZE), Math.floor(((y + 4) / 8) * SIZE)];
}

/**
 * Draws instances in the page and reads the canvas back.
 * @param {{webgl: 1 | 2, instances: {p: number[], q: number[], c: number[]}[], moves?: {i: number, p: number[]}[], cull?: boolean}} spec
 */
async function render(spec) {
  return handle.page.evaluate(async (spec) => {
    // A real dynamic import in the page (vitest would rewrite a literal import() here).
    // eslint-disable-next-line no-new-func
    const load = new Function('url', 'return import(url)');
    const { Renderer, Camera, Transform, Geometry, Program } = await load('/src/index.js');
    const { InstancedMesh } = await load('/src/extras/InstancedMesh.js');
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    const renderer = new Renderer({ canvas, width: 64, height: 64, webgl: spec.webgl, preserveDrawingBuffer: true });
    const gl = renderer.gl;
    gl.clearColor(0, 0, 0, 1);
    const camera = new Camera(gl, { left: -4, right: 4, bottom: -4, top: 4, near: 0.1, far: 20 });
    camera.position.set(0, 0, 5);
    const scene = new Transform();
    // The bar: two triangles from (0.25, -0.15) to (1.25, 0.15).
    const geometry = new Geometry(gl, {
      position: { size: 3, data: new Float32Array([0.25, -0.15, 0, 1.25, -0.15, 0, 1.25, 0.15, 0, 0.25, -0.15, 0, 1.25, 0.15, 0, 0.25, 0.15, 0]) },
      instanceColor: { size: 3, instanced: 1, data: new Float32Array(spec.instances.flatMap((s) => s.c)) },
    });
    const program = new Program(gl, {
      vertex: `
        attribute vec3 position;
        attribute vec3 instancePosition;
        attribute vec4 instanceQuaternion;
        attribute vec3 instanceColor;
        uniform mat4 modelViewMatrix;
        uniform mat4 projectionMatrix;
        varying vec3 vColor;
        ${InstancedMesh.ROTATE_GLSL}
        void main() {
          vColor = instanceColor;
          vec3 p = rotateByQuaternion(position, instanceQuaternion) + instancePosition;
          gl_Position = projectionMatrix * modelViewMatrix * vec4(p, 1.0);
        }`,
      fragment: `
        precision mediump float;
        varying vec3 vColor;
        void main() { gl_FragColor = vec4(vColor, 1.0); }`,
      cullFace: false,
    });
    const mesh = new InstancedMesh(gl, { geometry, program, count: spec.instances.length });
    spec.instances.forEach((s, i) => mesh.setPositionAt(i, s.p).setQuaternionAt(i, s.q));
    mesh.setParent(scene);
    if (spec.cull) mesh.addFrustumCull();

    // Count draw calls of every kind, on the context and on the instancing extension.
    let draws = 0;
    const count = (obj, name) => {
      if (!obj || typeof obj[name] !== 'function') return;
      const f = obj[name];
      obj[name] = function (...args) {
        draws++;
        return f.apply(this, args);
      };
    };
    for (const n of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced']) count(gl, n);
    for (const n of ['vertexAttribDivisor', 'drawArraysInstanced', 'drawElementsInstanced', 'createVertexArray', 'bindVertexArray', 'deleteVertexArray']) {
      if (renderer[n]) count(renderer, n.startsWith('draw') ? n : '__none__');
    }

    const read = () => {
      const px = new Uint8Array(64 * 64 * 4);
      gl.readPixels(0, 0, 64, 64, gl.RGBA, gl.UNSIGNED_BYTE, px);
      return Array.from(px);
    };
    renderer.render({ scene, camera });
    const first = { pixels: read(), draws, instancedCount: geometry.instancedCount, error: gl.getError() };
    let second = null;
    if (spec.moves) {
      draws = 0;
      for (const m of spec.moves) mesh.setPositionAt(m.i, m.p);
      renderer.render({ scene, camera });
      second = { pixels: read(), draws, instancedCount: geometry.instancedCount, error: gl.getError() };
    }
    let uncull = null;
    if (spec.cull) {
      mesh.removeFrustumCull();
      draws = 0;
      renderer.render({ scene, camera });
      uncull = { pixels: read(), draws, instancedCount: geometry.instancedCount, error: gl.getError() };
    }
    const errors = [];
    try {
      mesh.setPositionAt(spec.instances.length, [0, 0, 0]);
    } catch (e) {
      errors.push(`${e.name}: ${e.message}`);
    }
    try {
      new InstancedMesh(gl, { geometry, program, count: 0 });
    } catch (e) {
      errors.push(`${e.name}: ${e.message}`);
    }
    const webgl2 = renderer.isWebgl2;
    canvas.remove();
    return { first, second, uncull, errors, webgl2, noError: gl.NO_ERROR };
  }, spec);
}

function pixel(pixels, [x, y]) {
  const i = (y * SIZE + x) * 4;
  return pixels.slice(i, i + 3);
}

function expectColor(pixels, at, rgb) {
  const got = pixel(pixels, at);
  for (let k = 0; k < 3; k++) expect(Math.abs(got[k] - rgb[k] * 255), `pixel ${at} = ${got}, want ${rgb}`).toBeLessThanOrEqual(2);
}

// Closed-form quaternions (docs/lesson.md#axis-angle: q = (u sin(t/2), cos(t/2))) and where they send the
// bar's centre (ARM, 0, 0): an independent oracle, not the code under test.
const s = Math.SQRT1_2;
const INSTANCES = [
  // identity: the bar points along +x
  { p: [-3, -3, 0], q: [0, 0, 0, 1], c: [1, 0, 0], centre: [ARM, 0] },
  // 90° about z: +x goes to +y
  { p: [2, -3, 0], q: [0, 0, s, s], c: [0, 1, 0], centre: [0, ARM] },
  // 180° about y: +x goes to -x
  { p: [2, 2, 0], q: [0, 1, 0, 0], c: [0, 0, 1], centre: [-ARM, 0] },
  // 180° about (1, 1, 0)/√2: swaps x and y (and negates z), so +x goes to +y and the bar
  // stays in the picture plane
  { p: [-3, 1, 0], q: [s, s, 0, 0], c: [1, 1, 0], centre: [0, ARM] },
  // -90° about z: +x goes to -y
  { p: [-1, 2.5, 0], q: [0, 0, -s, s], c: [1, 0, 1], centre: [0, -ARM] },
];

function checkInstances(pixels, instances) {
  for (const inst of instances) {
    const [cx, cy] = inst.centre;
    // Where the bar must be ...
    expectColor(pixels, pixelOf(inst.p[0] + cx, inst.p[1] + cy), inst.c);
    // ... and where an unrotated bar would be must be background when it was turned.
    if (cx !== ARM) expectColor(pixels, pixelOf(inst.p[0] + ARM, inst.p[1]), [0, 0, 0]);
  }
}

describe.each([2, 1])('InstancedMesh in WebGL %i', (webgl) => {
  it('puts every instance at its position with its rotation, in one draw call, no GL error', async () => {
    const r = await render({ webgl, instances: INSTANCES });
    expect(r.webgl2).toBe(webgl === 2);
    expect(r.first.error).toBe(r.noError);
    expect(r.first.draws).toBe(1);
    expect(r.first.instancedCount).toBe(INSTANCES.length);
    checkInstances(r.first.pixels, INSTANCES);
    // The origin is far from every instance: background.
    expectColor(r.first.pixels, pixelOf(0, 0), [0, 0, 0]);
    expect(handle.problems).toEqual([]);
  });

  it('moves an instance after setPositionAt (the attribute is re-uploaded)', async () => {
    const moved = [0.5, -0.5, 0];
    const r = await render({ webgl, instances: INSTANCES, moves: [{ i: 0, p: moved }] });
    expect(r.second.error).toBe(r.noError);
    expect(r.second.draws).toBe(1);
    expectColor(r.second.pixels, pixelOf(moved[0] + ARM, moved[1]), [1, 0, 0]);
    expectColor(r.second.pixels, pixelOf(-3 + ARM, -3), [0, 0, 0]);
    checkInstances(r.second.pixels, INSTANCES.slice(1));
    expect(handle.problems).toEqual([]);
  });

  it('culls instances outside the frustum per instance, and draws all again after removeFrustumCull', async () => {
    // Two extra instances far outside the view (x = ±40).
    const outside = [
      { p: [40, 0, 0], q: [0, 0, 0, 1], c: [1, 1, 1], centre: [ARM, 0] },
      { p: [-40, 0, 0], q: [0, 0, 0, 1], c: [1, 1, 1], centre: [ARM, 0] },
    ];
    const all = [outside[0], ...INSTANCES.slice(0, 3), outside[1], ...INSTANCES.slice(3)];
    const r = await render({ webgl, instances: all, cull: true });
    expect(r.first.error).toBe(r.noError);
    expect(r.first.draws).toBe(1);
    expect(r.first.instancedCount).toBe(INSTANCES.length);
    checkInstances(r.first.pixels, INSTANCES);
    expect(r.uncull.instancedCount).toBe(all.length);
    expect(r.uncull.error).toBe(r.noError);
    checkInstances(r.uncull.pixels, INSTANCES);
    expect(handle.problems).toEqual([]);
  });

  it('rejects an index out of range and a count that is not a positive integer, naming them', async () => {
    const r = await render({ webgl, instances: INSTANCES.slice(0, 2) });
    expect(r.errors).toHaveLength(2);
    expect(r.errors[0]).toMatch(/RangeError: gyrogl InstancedMesh\.setPositionAt: index 2 is not an integer in \[0, 1\]/);
    expect(r.errors[1]).toMatch(/^RangeError: gyrogl InstancedMesh: option 'count' is 0; expected a positive integer$/);
  });
});
