// Program uniforms of every type, the renderer's state cache (counted GL calls), shader and
// input errors, remove() and restore(). window.coreReady is true when loaded.
import { Renderer } from '/src/core/Renderer.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Geometry } from '/src/core/Geometry.js';
import { Program } from '/src/core/Program.js';
import { Mesh } from '/src/core/Mesh.js';
import { Texture } from '/src/core/Texture.js';
import { Vec3 } from '/src/math/Vec3.js';
import { Mat3 } from '/src/math/Mat3.js';
import { Mat4 } from '/src/math/Mat4.js';
import { glErrors } from './gl-read.js';
import { setup as scratch, dispose } from './scratch.js';

const SIZE = 32;

const setup = ({ webgl } = {}) => scratch({ webgl, size: SIZE });

function fullScreen(gl) {
  return new Geometry(gl, { position: { size: 2, data: new Float32Array([-1, -1, 3, -1, -1, 3]) } });
}

const CLIP_VERTEX = 'attribute vec2 position; void main() { gl_Position = vec4(position, 0.0, 1.0); }';

/**
 * A full-screen triangle added to the scene of `ctx`, drawn by a new Program of CLIP_VERTEX and
 * `fragment` with `uniforms`; returns the program.
 */
function fullScreenProgram({ gl, scene }, fragment, uniforms) {
  const program = new Program(gl, { vertex: CLIP_VERTEX, fragment, uniforms });
  new Mesh(gl, { geometry: fullScreen(gl), program }).setParent(scene);
  return program;
}

function centre(gl) {
  const p = new Uint8Array(4);
  gl.readPixels(SIZE / 2, SIZE / 2, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, p);
  return Array.from(p);
}

function dataTexture(gl, rgba) {
  return new Texture(gl, { image: new Uint8Array(rgba), width: 1, height: 1 });
}

function faceCanvas(color) {
  const c = document.createElement('canvas');
  c.width = c.height = 2;
  const ctx = c.getContext('2d');
  ctx.fillStyle = color;
  ctx.fillRect(0, 0, 2, 2);
  return c;
}

// Every check is a line; the fragment is green when all pass, else red with the number of the
// first failing check in the blue channel.
const UNIFORM_FRAGMENT = /* glsl */ `
precision highp float;
uniform float uFloat;
uniform int uInt;
uniform bool uBool;
uniform vec2 uVec2;
uniform vec3 uVec3;
uniform vec4 uVec4;
uniform ivec2 uIvec2;
uniform ivec3 uIvec3;
uniform ivec4 uIvec4;
uniform bvec2 uBvec2;
uniform bvec3 uBvec3;
uniform bvec4 uBvec4;
uniform mat2 uMat2;
uniform mat3 uMat3;
uniform mat4 uMat4;
uniform float uFloats[3];
uniform vec3 uVecs[2];
struct Light { vec3 color; float strength; };
uniform Light uLights[2];
uniform sampler2D uTex;
uniform sampler2D uTexs[2];
uniform samplerCube uCube;
bool near(float a, float b) { return abs(a - b) < 1e-3; }
bool near(vec4 a, vec4 b) { return all(lessThan(abs(a - b), vec4(2.0 / 255.0))); }
void main() {
  int fail = 0;
  if (!near(uFloat, 1.5)) fail = 1;
  if (uInt != -3) fail = 2;
  if (!uBool) fail = 3;
  if (!near(uVec2.x, 1.0) || !near(uVec2.y, 2.0)) fail = 4;
  if (!near(uVec3.x, 3.0) || !near(uVec3.y, 4.0) || !near(uVec3.z, 5.0)) fail = 5;
  if (!near(uVec4.w, 9.0) || !near(uVec4.x, 6.0)) fail = 6;
  if (uIvec2 != ivec2(1, -2)) fail = 7;
  if (uIvec3 != ivec3(3, 4, -5)) fail = 8;
  if (uIvec4 != ivec4(6, 7, 8, -9)) fail = 9;
  if (uBvec2 != bvec2(true, false)) fail = 10;
  if (uBvec3 != bvec3(false, true, false)) fail = 11;
  if (uBvec4 != bvec4(true, true, false, true)) fail = 12;
  // column-major: uMat2 * (1, 0) is the first column
  if (!near((uMat2 * vec2(1.0, 0.0)).y, 2.0) || !near((uMat2 * vec2(0.0, 1.0)).x, 3.0)) fail = 13;
  if (!near(uMat3[2][1], 8.0) || !near(uMat3[0][2], 3.0)) fail = 14;
  if (!near(uMat4[3][0], 13.0) || !near(uMat4[1][2], 7.0) || !near(uMat4[3][3], 16.0)) fail = 15;
  if (!near(uFloats[0], 0.25) || !near(uFloats[2], 0.75)) fail = 16;
  if (!near(uVecs[1].z, 6.0) || !near(uVecs[0].x, 1.0)) fail = 17;
  if (!near(uLights[1].color.y, 0.5) || !near(uLights[0].strength, 2.0) || !near(uLights[1].strength, 3.0)) fail = 18;
  if (!near(texture2D(uTex, vec2(0.5)), vec4(1.0, 128.0 / 255.0, 0.0, 1.0))) fail = 19;
  if (!near(texture2D(uTexs[0], vec2(0.5)), vec4(0.0, 0.0, 1.0, 1.0))) fail = 20;
  if (!near(texture2D(uTexs[1], vec2(0.5)), vec4(0.0, 1.0, 0.0, 1.0))) fail = 21;
  if (!near(textureCube(uCube, vec3(1.0, 0.0, 0.0)), vec4(1.0, 0.0, 0.0, 1.0))) fail = 22;
  if (!near(textureCube(uCube, vec3(0.0, -1.0, 0.0)), vec4(0.0, 0.0, 1.0, 1.0))) fail = 23;
  gl_FragColor = fail == 0 ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, float(fail) / 255.0, 1.0);
}
`;

/** Draws the uniform-check shader; returns the centre pixel and GL errors. */
function uniformTypes(webgl = 2) {
  const ctx = setup({ webgl });
  const { gl, renderer, scene } = ctx;
  const cube = new Texture(gl, {
    target: gl.TEXTURE_CUBE_MAP,
    image: ['#f00', '#0f0', '#ff0', '#00f', '#0ff', '#f0f'].map(faceCanvas),
  });
  fullScreenProgram(ctx, UNIFORM_FRAGMENT, {
    uFloat: { value: 1.5 },
    uInt: { value: -3 },
    uBool: { value: true },
    uVec2: { value: [1, 2] },
    uVec3: { value: new Vec3(3, 4, 5) },
    uVec4: { value: new Float32Array([6, 7, 8, 9]) },
    uIvec2: { value: [1, -2] },
    uIvec3: { value: [3, 4, -5] },
    uIvec4: { value: new Int32Array([6, 7, 8, -9]) },
    uBvec2: { value: [true, false] },
    uBvec3: { value: [false, true, false] },
    uBvec4: { value: [1, 1, 0, 1] },
    uMat2: { value: [1, 2, 3, 4] },
    uMat3: { value: new Mat3(1, 2, 3, 4, 5, 6, 7, 8, 9) },
    uMat4: { value: new Mat4(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16) },
    uFloats: { value: [0.25, 0.5, 0.75] },
    uVecs: { value: [new Vec3(1, 2, 3), [4, 5, 6]] },
    uLights: [
      { color: { value: [1, 0, 0] }, strength: { value: 2 } },
      { color: { value: [0, 0.5, 0] }, strength: { value: 3 } },
    ],
    uTex: { value: dataTexture(gl, [255, 128, 0, 255]) },
    uTexs: { value: [dataTexture(gl, [0, 0, 255, 255]), dataTexture(gl, [0, 255, 0, 255])] },
    uCube: { value: cube },
  });
  renderer.render({ scene });
  const result = { pixel: centre(gl), errors: glErrors(gl), isWebgl2: renderer.isWebgl2 };
  dispose(ctx);
  return result;
}

/** Values changed in place (same array object) must be sent again: the cache compares values. */
function inPlaceChanges() {
  const ctx = setup();
  const { gl, renderer, scene } = ctx;
  const uB = [0.25, 0.5];
  const program = fullScreenProgram(
    ctx,
    'precision highp float; uniform float uA; uniform vec2 uB; void main() { gl_FragColor = vec4(uA, uB, 1.0); }',
    { uA: { value: 0 }, uB: { value: uB } },
  );
  const out = [];
  renderer.render({ scene });
  out.push(centre(gl));
  program.uniforms.uA.value = 1;
  uB[0] = 1;
  uB[1] = 0;
  renderer.render({ scene });
  out.push(centre(gl));
  renderer.render({ scene });
  out.push(centre(gl));
  const result = { pixels: out, errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

/**
 * Upload counts when a value changes by less than, or by at least, what a float32 holds: the
 * shader gets float32 numbers, so only a change that reaches them is sent again.
 */
function float32Changes() {
  const ctx = setup();
  const { gl, renderer, scene } = ctx;
  const uB = [0.25, 0.5];
  const program = fullScreenProgram(
    ctx,
    'precision highp float; uniform float uA; uniform vec2 uB; uniform int uI; void main() { gl_FragColor = vec4(uA, uB, float(uI)); }',
    { uA: { value: 0.1 }, uB: { value: uB }, uI: { value: 1 } },
  );
  renderer.render({ scene });
  const counter = countCalls(gl, ['uniform1f', 'uniform2fv', 'uniform1i']);
  const steps = {};
  const step = (name, change) => {
    change();
    renderer.render({ scene });
    steps[name] = counter.take();
  };
  // 1e-12 is far below half a float32 step of these values (0.1: 7.5e-9, 0.5: 3e-8).
  step('below', () => {
    program.uniforms.uA.value = 0.1 + 1e-12;
    uB[1] = 0.5 - 1e-12;
  });
  step('above', () => {
    program.uniforms.uA.value = 0.1 + 1e-7;
    uB[1] = 0.5 + 1e-7;
  });
  step('int', () => {
    program.uniforms.uI.value = 2;
  });
  step('intSame', () => {
    program.uniforms.uI.value = 2;
  });
  const result = { steps, pixel: centre(gl), errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

const COUNTED = [
  'useProgram',
  'enable',
  'disable',
  'bindTexture',
  'activeTexture',
  'texImage2D',
  'texParameteri',
  'pixelStorei',
  'uniformMatrix4fv',
  'uniformMatrix3fv',
  'uniform1i',
  'uniform1f',
  'bindBuffer',
  'bindVertexArray',
  'viewport',
  'cullFace',
  'frontFace',
  'depthMask',
  'depthFunc',
  'blendFunc',
  'blendFuncSeparate',
  'blendEquation',
  'bindFramebuffer',
  'drawArrays',
  'drawElements',
  'clear',
  'vertexAttribPointer',
];

function countCalls(gl, names = COUNTED) {
  const counts = {};
  for (const name of names) {
    const original = gl[name].bind(gl);
    counts[name] = 0;
    gl[name] = (...args) => {
      counts[name]++;
      return original(...args);
    };
  }
  return {
    take() {
      const snapshot = { ...counts };
      for (const k in counts) counts[k] = 0;
      return snapshot;
    },
  };
}

/** GL calls made by each of several frames of a textured, lit mesh (and a transparent one). */
function stateCache() {
  const ctx = setup();
  const { gl, renderer, scene } = ctx;
  const counter = countCalls(gl);
  const camera = new Camera(gl, { fov: 35 });
  camera.position.set(0, 0, 5);
  camera.lookAt([0, 0, 0]);
  const geometry = new Geometry(gl, {
    position: { size: 3, data: new Float32Array([-1, -1, 0, 1, -1, 0, 0, 1, 0]) },
    normal: { size: 3, data: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]) },
    uv: { size: 2, data: new Float32Array([0, 0, 1, 0, 0.5, 1]) },
    index: { data: new Uint16Array([0, 1, 2]) },
  });
  const texture = dataTexture(gl, [200, 100, 50, 255]);
  const program = new Program(gl, {
    vertex: `attribute vec3 position; attribute vec3 normal; attribute vec2 uv;
      uniform mat4 modelViewMatrix; uniform mat4 projectionMatrix; uniform mat3 normalMatrix;
      varying vec2 vUv; varying vec3 vN;
      void main() { vUv = uv; vN = normalMatrix * normal; gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }`,
    fragment: `precision highp float; uniform sampler2D tMap; varying vec2 vUv; varying vec3 vN;
      void main() { gl_FragColor = texture2D(tMap, vUv) * (0.5 + 0.5 * abs(normalize(vN).z)); }`,
    uniforms: { tMap: { value: texture } },
  });
  const mesh = new Mesh(gl, { geometry, program });
  mesh.setParent(scene);
  const frames = {};
  renderer.render({ scene, camera });
  frames.first = counter.take();
  renderer.render({ scene, camera });
  frames.unchanged = counter.take();
  mesh.rotation.y = 0.3;
  renderer.render({ scene, camera });
  frames.rotated = counter.take();

  // A second, transparent mesh: blending goes on and off once per frame, nothing else repeats.
  const glass = new Program(gl, {
    vertex: program.sources.vertex,
    fragment: 'precision highp float; void main() { gl_FragColor = vec4(1.0, 1.0, 1.0, 0.5); }',
    transparent: true,
  });
  const pane = new Mesh(gl, { geometry, program: glass });
  pane.position.z = 0.5;
  pane.setParent(scene);
  renderer.render({ scene, camera });
  counter.take();
  renderer.render({ scene, camera });
  frames.twoPrograms = counter.take();

  // Renderer.enable / disable are cached too.
  renderer.enable(gl.SCISSOR_TEST);
  renderer.enable(gl.SCISSOR_TEST);
  renderer.disable(gl.SCISSOR_TEST);
  renderer.disable(gl.SCISSOR_TEST);
  frames.enableTwice = counter.take();

  const result = {
    frames,
    errors: glErrors(gl),
    cachedState: {
      cullFace: renderer.state.cullFace === gl.BACK,
      depthFunc: renderer.state.depthFunc === gl.LEQUAL,
    },
  };
  dispose(ctx);
  return result;
}

/** Records every shader and program created, to check they are deleted after an error. */
function trackObjects(gl) {
  const made = { shaders: [], programs: [] };
  const cs = gl.createShader.bind(gl);
  const cp = gl.createProgram.bind(gl);
  gl.createShader = (t) => {
    const s = cs(t);
    made.shaders.push(s);
    return s;
  };
  gl.createProgram = () => {
    const p = cp();
    made.programs.push(p);
    return p;
  };
  return made;
}

const GOOD_FRAGMENT =
  'precision highp float;\nuniform vec3 uColor;\nvoid main() {\n  gl_FragColor = vec4(uColor, 1.0);\n}\n';
/** Paints the clip-space geometry in one colour (RGB in 0..1). */
function flatProgram(gl, color) {
  return new Program(gl, {
    vertex: CLIP_VERTEX,
    fragment: GOOD_FRAGMENT,
    uniforms: { uColor: { value: color } },
  });
}
const SHADERS = {
  vertex: {
    vertex:
      'attribute vec2 position;\nvarying vec2 vPos;\n\nvoid main() {\n  vPos = position;\n  gl_Position = vec4(positon, 0.0, 1.0);\n}\n',
    fragment: GOOD_FRAGMENT,
  },
  fragment: {
    vertex: CLIP_VERTEX,
    fragment:
      'precision highp float;\nuniform vec3 uColor;\n\n\nvoid main() {\n  vec3 c = uColor\n  gl_FragColor = vec4(c, 1.0);\n}\n',
  },
  link: {
    vertex:
      'attribute vec2 position;\nvarying vec3 vValue;\nvoid main() { vValue = vec3(position, 1.0); gl_Position = vec4(position, 0.0, 1.0); }\n',
    fragment:
      'precision highp float;\nvarying vec2 vValue;\nvoid main() { gl_FragColor = vec4(vValue, 0.0, 1.0); }\n',
  },
};

/** Builds a Program from broken sources; returns the error's fields and whether GL objects survive. */
function brokenShader(which) {
  const ctx = setup();
  const { gl } = ctx;
  const made = trackObjects(gl);
  let error = null;
  try {
    new Program(gl, SHADERS[which]);
  } catch (err) {
    error = {
      message: err.message,
      stage: err.stage,
      log: err.log,
      source: err.source,
      line: err.line,
      isError: err instanceof Error,
    };
  }
  const result = {
    error,
    shadersMade: made.shaders.length,
    programsMade: made.programs.length,
    shadersAlive: made.shaders.filter((s) => gl.isShader(s)).length,
    programsAlive: made.programs.filter((p) => gl.isProgram(p)).length,
    errors: glErrors(gl),
  };
  dispose(ctx);
  return result;
}

/** A failed setShaders keeps the old program drawing. */
function failedRecompile() {
  const ctx = setup();
  const { gl, renderer, scene } = ctx;
  const program = flatProgram(gl, [0, 0, 1]);
  new Mesh(gl, { geometry: fullScreen(gl), program }).setParent(scene);
  renderer.render({ scene });
  const before = centre(gl);
  let stage = null;
  try {
    program.setShaders(SHADERS.fragment);
  } catch (err) {
    stage = err.stage;
  }
  renderer.render({ scene });
  const after = centre(gl);
  program.setShaders({
    vertex: CLIP_VERTEX,
    fragment:
      'precision highp float; uniform vec3 uColor; void main() { gl_FragColor = vec4(uColor.bgr, 1.0); }',
  });
  renderer.render({ scene });
  const recompiled = centre(gl);
  const result = { before, after, recompiled, stage, errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

/** A uniform the shader uses but nobody supplied: drawn anyway, warned about once. */
function missingUniform() {
  const ctx = setup();
  const { gl, renderer, scene } = ctx;
  fullScreenProgram(ctx, GOOD_FRAGMENT);
  for (let i = 0; i < 5; i++) renderer.render({ scene });
  const result = { pixel: centre(gl), errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

/** Errors at the boundaries: no WebGL, bad constructor arguments. */
function inputErrors() {
  const out = {};
  const original = HTMLCanvasElement.prototype.getContext;
  const asked = [];
  HTMLCanvasElement.prototype.getContext = function (type) {
    asked.push(type);
    return null;
  };
  try {
    new Renderer();
  } catch (err) {
    out.noWebgl = err.message;
  } finally {
    HTMLCanvasElement.prototype.getContext = original;
  }
  out.asked = asked;
  const ctx = setup();
  const { gl } = ctx;
  const attempt = (name, f) => {
    try {
      f();
      out[name] = null;
    } catch (err) {
      out[name] = `${err.name}: ${err.message}`;
    }
  };
  attempt('plainArray', () => new Geometry(gl, { position: { size: 3, data: [0, 0, 0] } }));
  attempt('badLength', () => new Geometry(gl, { position: { size: 3, data: new Float32Array(7) } }));
  attempt('noData', () => new Geometry(gl, { uv: { size: 2 } }));
  attempt('meshNoGl', () => new Mesh(undefined, {}));
  attempt(
    'meshNoGeometry',
    () =>
      new Mesh(gl, {
        program: flatProgram(gl, [1, 1, 1]),
      }),
  );
  attempt('programNoVertex', () => new Program(gl, { fragment: GOOD_FRAGMENT }));
  attempt('textureNoSize', () => {
    const t = new Texture(gl, { image: new Uint8Array(4) });
    t.update();
  });
  out.errors = glErrors(gl);
  dispose(ctx);
  return out;
}

/** remove() deletes the GL objects. */
function removal() {
  const ctx = setup();
  const { gl, renderer, scene } = ctx;
  const texture = dataTexture(gl, [255, 0, 0, 255]);
  const geometry = new Geometry(gl, {
    position: { size: 2, data: new Float32Array([-1, -1, 3, -1, -1, 3]) },
    index: { data: new Uint16Array([0, 1, 2]) },
  });
  const program = new Program(gl, {
    vertex: CLIP_VERTEX,
    fragment:
      'precision highp float; uniform sampler2D tMap; void main() { gl_FragColor = texture2D(tMap, vec2(0.5)); }',
    uniforms: { tMap: { value: texture } },
  });
  const mesh = new Mesh(gl, { geometry, program });
  mesh.setParent(scene);
  renderer.render({ scene });
  const drawn = centre(gl);
  const buffers = [geometry.attributes.position.buffer, geometry.attributes.index.buffer];
  const vaos = Object.values(geometry.VAOs);
  const glProgram = program.program;
  const glTexture = texture.texture;
  const before = {
    buffers: buffers.map((b) => gl.isBuffer(b)),
    vaos: vaos.map((v) => gl.isVertexArray(v)),
    program: gl.isProgram(glProgram),
    texture: gl.isTexture(glTexture),
  };
  mesh.remove();
  texture.remove();
  const after = {
    buffers: buffers.map((b) => gl.isBuffer(b)),
    vaos: vaos.map((v) => gl.isVertexArray(v)),
    program: gl.isProgram(glProgram),
    texture: gl.isTexture(glTexture),
  };
  const detached = scene.children.length === 0 && mesh.parent === null;
  const keptData = geometry.attributes.position.data.length;
  renderer.render({ scene });
  const result = { drawn, before, after, detached, keptData, vaoCount: vaos.length, errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

/** Lose and restore the context, rebuild through restore(), and draw the same picture. */
async function contextRestore() {
  const ctx = setup();
  const { gl, renderer, scene, canvas } = ctx;
  const texture = dataTexture(gl, [10, 200, 30, 255]);
  const geometry = new Geometry(gl, {
    position: { size: 2, data: new Float32Array([-1, -1, 3, -1, -1, 3]) },
  });
  const program = new Program(gl, {
    vertex: CLIP_VERTEX,
    fragment:
      'precision highp float; uniform sampler2D tMap; void main() { gl_FragColor = texture2D(tMap, vec2(0.5)); }',
    uniforms: { tMap: { value: texture } },
  });
  new Mesh(gl, { geometry, program }).setParent(scene);
  renderer.render({ scene });
  const before = centre(gl);
  const ext = gl.getExtension('WEBGL_lose_context');
  const restored = new Promise((resolve) =>
    canvas.addEventListener('webglcontextrestored', resolve, { once: true }),
  );
  canvas.addEventListener('webglcontextlost', (e) => e.preventDefault(), { once: true });
  ext.loseContext();
  await new Promise((r) => setTimeout(r, 20));
  ext.restoreContext();
  await restored;
  renderer.resetState();
  gl.clearColor(0, 0, 0, 1);
  geometry.restore();
  program.restore();
  texture.restore();
  renderer.render({ scene });
  const after = centre(gl);
  const result = { before, after, errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

/** WebGL 1 without OES_vertex_array_object: attributes are bound on every draw. */
function withoutVAO() {
  const original = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, attrs) {
    const gl = original.call(this, type, attrs);
    if (gl && type === 'webgl') {
      const getExtension = gl.getExtension.bind(gl);
      gl.getExtension = (name) => (name === 'OES_vertex_array_object' ? null : getExtension(name));
    }
    return gl;
  };
  let ctx;
  try {
    ctx = setup({ webgl: 1 });
  } finally {
    HTMLCanvasElement.prototype.getContext = original;
  }
  const { gl, renderer, scene } = ctx;
  const a = flatProgram(gl, [1, 0, 0]);
  const b = flatProgram(gl, [0, 0, 1]);
  const left = new Geometry(gl, { position: { size: 2, data: new Float32Array([-1, -1, 0, -1, -1, 1]) } });
  const right = new Geometry(gl, {
    position: { size: 2, data: new Float32Array([0, -1, 1, -1, 1, 1]) },
    index: { data: new Uint16Array([0, 1, 2]) },
  });
  new Mesh(gl, { geometry: left, program: a }).setParent(scene);
  new Mesh(gl, { geometry: right, program: b }).setParent(scene);
  renderer.render({ scene });
  renderer.render({ scene });
  const px = (x, y) => {
    const p = new Uint8Array(4);
    gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, p);
    return Array.from(p);
  };
  const result = {
    hasVAO: !!renderer.createVertexArray,
    isWebgl2: renderer.isWebgl2,
    left: px(4, 4),
    right: px(SIZE - 3, 4),
    errors: glErrors(gl),
  };
  dispose(ctx);
  return result;
}

/** dpr and setSize; what the renderer adds to the context. */
function sizes() {
  const canvas = document.createElement('canvas');
  document.body.appendChild(canvas);
  const renderer = new Renderer({ canvas, width: 30, height: 20, dpr: 2 });
  const gl = renderer.gl;
  const out = { first: [canvas.width, canvas.height, canvas.style.width, canvas.style.height] };
  renderer.setSize(40, 10);
  out.resized = [
    canvas.width,
    canvas.height,
    canvas.style.width,
    canvas.style.height,
    renderer.width,
    renderer.height,
  ];
  gl.clearColor(0, 0, 0, 1);
  const scene = new Transform();
  const program = flatProgram(gl, [1, 1, 0]);
  new Mesh(gl, { geometry: fullScreen(gl), program }).setParent(scene);
  renderer.render({ scene });
  const corner = new Uint8Array(4);
  gl.readPixels(79, 19, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, corner);
  out.corner = Array.from(corner);
  out.viewport = Array.from(gl.getParameter(gl.VIEWPORT));
  out.backReference = gl.renderer === renderer;
  out.ownKeys = Object.keys(gl);
  out.errors = glErrors(gl);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  canvas.remove();
  return out;
}

/** Visibility, frustum culling and the draw order of opaque, transparent and UI meshes. */
function renderList() {
  const ctx = setup();
  const { gl, renderer, scene } = ctx;
  const camera = new Camera(gl, { fov: 45 });
  camera.position.set(0, 0, 10);
  camera.lookAt([0, 0, 0]);
  const geometry = new Geometry(gl, {
    position: { size: 3, data: new Float32Array([-0.5, -0.5, 0, 0.5, -0.5, 0, 0, 0.5, 0]) },
  });
  const vertex =
    'attribute vec3 position; uniform mat4 modelViewMatrix; uniform mat4 projectionMatrix; void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }';
  const opaque = new Program(gl, {
    vertex,
    fragment: 'precision highp float; void main() { gl_FragColor = vec4(1.0); }',
  });
  const glass = new Program(gl, {
    vertex,
    fragment: 'precision highp float; void main() { gl_FragColor = vec4(0.5); }',
    transparent: true,
  });
  const ui = new Program(gl, {
    vertex,
    fragment: 'precision highp float; void main() { gl_FragColor = vec4(0.2); }',
    transparent: true,
    depthTest: false,
  });
  const order = [];
  const make = (name, program, z, x = 0) => {
    const m = new Mesh(gl, { geometry, program });
    m.position.set(x, 0, z);
    m.onBeforeRender(() => order.push(name));
    m.setParent(scene);
    return m;
  };
  make('ui', ui, 0);
  make('glassNear', glass, 2);
  make('glassFar', glass, -2);
  make('opaqueFar', opaque, -3);
  make('opaqueNear', opaque, 3);
  make('outside', opaque, 0, 100);
  const kept = make('outsideNotCulled', opaque, 0, -100);
  kept.frustumCulled = false;
  const hidden = new Transform();
  hidden.visible = false;
  hidden.setParent(scene);
  const child = new Mesh(gl, { geometry, program: opaque });
  child.onBeforeRender(() => order.push('hiddenChild'));
  child.setParent(hidden);
  renderer.render({ scene, camera });
  const result = { order, errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

/** An instanced attribute: one triangle drawn twice, offset per instance; draw range. */
function instancing(webgl) {
  const ctx = setup({ webgl });
  const { gl, renderer, scene } = ctx;
  const geometry = new Geometry(gl, {
    position: { size: 2, data: new Float32Array([-0.4, -0.4, 0.4, -0.4, 0, 0.4]) },
    offset: { size: 2, instanced: 1, data: new Float32Array([-0.5, 0, 0.5, 0]) },
  });
  const program = new Program(gl, {
    vertex:
      'attribute vec2 position; attribute vec2 offset; void main() { gl_Position = vec4(position + offset, 0.0, 1.0); }',
    fragment: GOOD_FRAGMENT,
    uniforms: { uColor: { value: [0, 1, 0] } },
  });
  new Mesh(gl, { geometry, program }).setParent(scene);
  const px = (x, y) => {
    const p = new Uint8Array(4);
    gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, p);
    return Array.from(p);
  };
  renderer.render({ scene });
  const both = [px(SIZE / 4, SIZE / 2 - 2), px((3 * SIZE) / 4, SIZE / 2 - 2), px(SIZE / 2, SIZE / 2 - 2)];
  geometry.setInstancedCount(1);
  renderer.render({ scene });
  const one = [px(SIZE / 4, SIZE / 2 - 2), px((3 * SIZE) / 4, SIZE / 2 - 2)];
  const result = { isInstanced: geometry.isInstanced, both, one, errors: glErrors(gl) };
  dispose(ctx);
  return result;
}

window.core = {
  instancing,
  sizes,
  renderList,
  uniformTypes,
  inPlaceChanges,
  float32Changes,
  stateCache,
  brokenShader,
  failedRecompile,
  missingUniform,
  inputErrors,
  removal,
  contextRestore,
  withoutVAO,
};
window.coreReady = true;
