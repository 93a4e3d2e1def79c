// Builds the same small scenes with gyrogl and with OGL 1.0.11 (the pixel oracle) and reads
// the pixels back. Every scene is written once, against a "library" object, so both libraries
// get exactly the same calls. window.core is ready when `window.coreReady` is true.
import * as ogl from '/node_modules/ogl/src/index.js';
import { Renderer } from '/src/core/Renderer.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Geometry } from '/src/core/Geometry.js';
import { Program } from '/src/core/Program.js';
import { Mesh } from '/src/core/Mesh.js';
import { Texture } from '/src/core/Texture.js';
import { Quat } from '/src/math/Quat.js';
import { Euler } from '/src/math/Euler.js';
import { LIT_TEXTURED_VERTEX as TEX_VERTEX } from '/examples/common/shaders.js';
import { toBase64, glErrors } from './gl-read.js';

const libs = {
  gyrogl: { Renderer, Camera, Transform, Geometry, Program, Mesh, Texture, Quat, Euler },
  ogl,
};

const SIZE = 160;

// A 64×64 texture painted on a canvas: four coloured quadrants and a diagonal stripe, so that
// flips, rotations and filtering all show.
export function paintTexture(w = 64, h = 64) {
  const c = document.createElement('canvas');
  c.width = w;
  c.height = h;
  const ctx = c.getContext('2d');
  ctx.fillStyle = '#e02020'; // top left
  ctx.fillRect(0, 0, w / 2, h / 2);
  ctx.fillStyle = '#20c040'; // top right
  ctx.fillRect(w / 2, 0, w / 2, h / 2);
  ctx.fillStyle = '#2040e0'; // bottom left
  ctx.fillRect(0, h / 2, w / 2, h / 2);
  ctx.fillStyle = '#f0d020'; // bottom right
  ctx.fillRect(w / 2, h / 2, w / 2, h / 2);
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = Math.max(2, w / 16);
  ctx.beginPath();
  ctx.moveTo(0, h);
  ctx.lineTo(w, 0);
  ctx.stroke();
  return c;
}

const TEX_FRAGMENT = /* glsl */ `
  precision highp float;
  uniform sampler2D tMap;
  uniform float uLight;
  varying vec2 vUv;
  varying vec3 vNormal;
  void main() {
    vec3 n = normalize(vNormal);
    float shade = mix(1.0, 0.55 + 0.45 * max(dot(n, normalize(vec3(0.4, 0.7, 1.0))), 0.0), uLight);
    vec4 tex = texture2D(tMap, vUv);
    gl_FragColor = vec4(tex.rgb * shade, 1.0);
  }
`;

// A unit cube, 24 vertices, indexed, with uv 0..1 on every face and outward normals.
function cubeData() {
  const faces = [
    // normal, u axis, v axis
    [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
    ],
    [
      [0, 0, -1],
      [-1, 0, 0],
      [0, 1, 0],
    ],
    [
      [1, 0, 0],
      [0, 0, -1],
      [0, 1, 0],
    ],
    [
      [-1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
    [
      [0, 1, 0],
      [1, 0, 0],
      [0, 0, -1],
    ],
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
  ];
  const position = [];
  const normal = [];
  const uv = [];
  const index = [];
  faces.forEach(([n, u, v], f) => {
    for (const [a, b] of [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ]) {
      for (let k = 0; k < 3; k++) position.push(0.5 * n[k] + (a - 0.5) * u[k] + (b - 0.5) * v[k]);
      normal.push(...n);
      uv.push(a, b);
    }
    index.push(f * 4, f * 4 + 1, f * 4 + 2, f * 4, f * 4 + 2, f * 4 + 3);
  });
  return {
    position: new Float32Array(position),
    normal: new Float32Array(normal),
    uv: new Float32Array(uv),
    index: new Uint16Array(index),
  };
}

function canvasFor(name) {
  const canvas = document.createElement('canvas');
  canvas.dataset.lib = name;
  document.body.appendChild(canvas);
  return canvas;
}

// Reads the drawing buffer top row first (as a PNG is stored).
function readTopDown(gl, w, h) {
  const raw = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, raw);
  const out = new Uint8Array(raw.length);
  for (let y = 0; y < h; y++) out.set(raw.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
  return out;
}

/**
 * Draws scene `name` with library `libName` and options; returns pixels (base64 RGBA, top row
 * first), size, gl errors after each draw, and some facts about the objects.
 */
function draw(libName, name, opts = {}) {
  const L = libs[libName];
  const canvas = canvasFor(libName);
  const renderer = new L.Renderer({
    canvas,
    width: SIZE,
    height: SIZE,
    preserveDrawingBuffer: true,
    webgl: opts.webgl ?? 2,
  });
  const gl = renderer.gl;
  gl.clearColor(1, 1, 1, 1);
  const errors = [];
  const facts = { isWebgl2: renderer.isWebgl2 };
  const scene = new L.Transform();
  let camera = null;

  if (name === 'triangle') {
    // Clip-space triangle with vertex colours, no camera.
    const geometry = new L.Geometry(gl, {
      position: { size: 2, data: new Float32Array([-0.8, -0.8, 0.8, -0.8, 0.0, 0.8]) },
      color: { size: 3, data: new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]) },
    });
    const program = new L.Program(gl, {
      vertex: `attribute vec2 position; attribute vec3 color; varying vec3 vColor;
        void main() { vColor = color; gl_Position = vec4(position, 0.0, 1.0); }`,
      fragment: `precision highp float; varying vec3 vColor; void main() { gl_FragColor = vec4(vColor, 1.0); }`,
    });
    new L.Mesh(gl, { geometry, program }).setParent(scene);
  } else if (name === 'solid') {
    // Clip-space triangle in one colour given as a vec3 uniform.
    const geometry = new L.Geometry(gl, {
      position: { size: 2, data: new Float32Array([-0.8, -0.8, 0.8, -0.8, 0.0, 0.8]) },
    });
    const program = new L.Program(gl, {
      vertex: `attribute vec2 position; void main() { gl_Position = vec4(position, 0.0, 1.0); }`,
      fragment: `precision highp float; uniform vec3 uColor; void main() { gl_FragColor = vec4(uColor, 1.0); }`,
      uniforms: { uColor: { value: opts.color } },
    });
    new L.Mesh(gl, { geometry, program }).setParent(scene);
  } else if (name === 'quad' || name === 'cube') {
    const texture = new L.Texture(gl);
    texture.image = paintTexture(opts.texW ?? 64, opts.texH ?? 64);
    camera = new L.Camera(gl, { fov: 35 });
    camera.position.set(0, 0, name === 'quad' ? (opts.distance ?? 3.2) : 4);
    camera.lookAt([0, 0, 0]);
    let geometry;
    if (name === 'quad') {
      geometry = new L.Geometry(gl, {
        position: {
          size: 3,
          data: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0]),
        },
        uv: { size: 2, data: new Float32Array([0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1]) },
        normal: { size: 3, data: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]) },
      });
    } else {
      const d = cubeData();
      geometry = new L.Geometry(gl, {
        position: { size: 3, data: d.position },
        uv: { size: 2, data: d.uv },
        normal: { size: 3, data: d.normal },
        index: { data: d.index },
      });
    }
    const program = new L.Program(gl, {
      vertex: TEX_VERTEX,
      fragment: TEX_FRAGMENT,
      uniforms: { tMap: { value: texture }, uLight: { value: name === 'cube' ? 1 : 0 } },
    });
    const mesh = new L.Mesh(gl, { geometry, program });
    mesh.setParent(scene);
    if (opts.euler) {
      mesh.rotation.x = opts.euler[0];
      mesh.rotation.y = opts.euler[1];
      mesh.rotation.z = opts.euler[2];
    }
    if (opts.quat) {
      // The lesson's axis-angle program assigns a whole quaternion.
      const q = new L.Quat(...opts.quat);
      mesh.quaternion = q;
    }
    if (opts.scale) mesh.scale.set(...opts.scale);
    facts.textureSize = [texture.width, texture.height];
  } else if (name === 'cubes') {
    // A grid of cubes, most sharing one program and one geometry (the renderer draws such a
    // run with only the matrices sent again), some mirrored or squashed, two with a program
    // of their own and two with a smaller cube's geometry. With callbacks, cube 4 darkens the
    // shared program's light before its draw and cube 5 restores it after its own (cubes 4, 5
    // unlit, 6 lit), and cube 6 dims it to 0.3 after its own (cube 8). Every cube must look as
    // OGL draws it.
    const texture = new L.Texture(gl);
    texture.image = paintTexture();
    camera = new L.Camera(gl, { fov: 35 });
    camera.position.set(0.3, 0.5, 9);
    camera.lookAt([0, 0, 0]);
    const d = cubeData();
    const geometry = new L.Geometry(gl, {
      position: { size: 3, data: d.position },
      uv: { size: 2, data: d.uv },
      normal: { size: 3, data: d.normal },
      index: { data: d.index },
    });
    // Cubes 5 and 8 are a smaller cube: the same program with another geometry.
    const small = new L.Geometry(gl, {
      position: { size: 3, data: d.position.map((v) => v * 0.6) },
      uv: { size: 2, data: d.uv },
      normal: { size: 3, data: d.normal },
      index: { data: d.index },
    });
    const makeProgram = () =>
      new L.Program(gl, {
        vertex: TEX_VERTEX,
        fragment: TEX_FRAGMENT,
        uniforms: { tMap: { value: texture }, uLight: { value: 1 } },
      });
    const shared = makeProgram();
    const other = makeProgram();
    // opts.scales: other scales, from cube 0 on.
    const scales = opts.scales ?? [
      [1, 1, 1],
      [-1, 1, 1],
      [0.6, 1.3, 0.8],
      [1, -1, -1],
      [1, 1, 1],
      [1, 1, 1],
      [-0.7, 0.7, 0.7],
      [1, 1, 1],
      [1, 1, 1],
    ];
    // opts.count: only the first cubes (with 2, a run of two meshes and nothing else).
    for (let i = 0; i < (opts.count ?? 9); i++) {
      const mesh = new L.Mesh(gl, {
        geometry: i === 5 || i === 8 ? small : geometry,
        program: i === 2 || i === 7 ? other : shared,
      });
      mesh.position.set(((i % 3) - 1) * 2.4, (Math.floor(i / 3) - 1) * 2.4, 0);
      mesh.rotation.set(0.5 + 0.3 * i, 0.7 - 0.2 * i, 0.1 * i);
      mesh.scale.set(...scales[i]);
      // Drawn in index order, so that the callbacks below sit between known neighbours.
      mesh.renderOrder = i + 1;
      mesh.setParent(scene);
      if (opts.callbacks) {
        if (i === 4) mesh.onBeforeRender(() => (shared.uniforms.uLight.value = 0));
        if (i === 5) mesh.onAfterRender(() => (shared.uniforms.uLight.value = 1));
        if (i === 6) mesh.onAfterRender(() => (shared.uniforms.uLight.value = 0.3));
      }
    }
  } else {
    throw new Error(`core-scene: unknown scene ${name}`);
  }

  const frames = opts.frames ?? 1;
  for (let i = 0; i < frames; i++) {
    renderer.render({ scene, camera });
    errors.push(glErrors(gl));
  }
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const pixels = toBase64(readTopDown(gl, w, h));
  // Free the context: Chrome keeps only 16 alive and warns when it drops one.
  if (!opts.keep) {
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    canvas.remove();
  }
  return { width: w, height: h, pixels, errors, facts };
}

window.core = { draw, SIZE };
window.coreReady = true;
