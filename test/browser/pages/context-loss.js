// A scene with every kind of GL resource (the airplane from its files, textures from an image,
// a canvas and a typed array, a RenderTarget, a Polyline, an AxesHelper), its context lost and
// restored with WEBGL_lose_context. window.contextLoss is ready when window.contextLossReady.
import { installCounter, liveCounts, forgetLive } from './lifetime-counter.js';
import { TEXTURED_FRAGMENT } from './textured.js';
import { Renderer } from '/src/core/Renderer.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Geometry } from '/src/core/Geometry.js';
import { Program } from '/src/core/Program.js';
import { Mesh } from '/src/core/Mesh.js';
import { Texture } from '/src/core/Texture.js';
import { RenderTarget } from '/src/core/RenderTarget.js';
import { Polyline } from '/src/extras/Polyline.js';
import { AxesHelper } from '/src/extras/AxesHelper.js';
import { Box } from '/src/extras/Box.js';
import { loadModel, loadTexture } from '/src/extras/loaders.js';
import { Vec3 } from '/src/math/Vec3.js';
import { Color } from '/src/math/Color.js';
import { LIT_TEXTURED_VERTEX as LIT_VERTEX } from '/examples/common/shaders.js';
import { toBase64, glErrors } from './gl-read.js';

installCounter();

const SIZE = 256;
const CLEAR = [0.2, 0.3, 0.4, 1];

const LIT_FRAGMENT = /* glsl */ `
precision highp float;
uniform sampler2D tMap;
uniform float uShade;
varying vec2 vUv;
varying vec3 vNormal;
void main() {
  float light = uShade + (1.0 - uShade) * max(dot(normalize(vNormal), normalize(vec3(0.3, 0.8, 0.5))), 0.0);
  gl_FragColor = vec4(texture2D(tMap, vUv).rgb * light, 1.0);
}`;
const FLAT_FRAGMENT = TEXTURED_FRAGMENT;
const SOLID_FRAGMENT = /* glsl */ `
precision highp float;
uniform vec3 uColor;
varying vec3 vNormal;
void main() {
  gl_FragColor = vec4(uColor * (0.5 + 0.5 * abs(vNormal.z)), 1.0);
}`;

function quad(gl) {
  return new Geometry(gl, {
    position: { size: 3, data: new Float32Array([-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0]) },
    normal: { size: 3, data: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]) },
    uv: { size: 2, data: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]) },
    index: { data: new Uint16Array([0, 1, 2, 0, 2, 3]) },
  });
}

function paintedCanvas() {
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const g = c.getContext('2d');
  g.fillStyle = '#e02020';
  g.fillRect(0, 0, 32, 32);
  g.fillStyle = '#20c040';
  g.fillRect(32, 0, 32, 32);
  g.fillStyle = '#2040e0';
  g.fillRect(0, 32, 32, 32);
  g.fillStyle = '#f0d020';
  g.fillRect(32, 32, 32, 32);
  return c;
}

function checker() {
  const data = new Uint8Array(8 * 8 * 4);
  for (let y = 0; y < 8; y++) {
    for (let x = 0; x < 8; x++)
      data.set((x + y) % 2 ? [255, 0, 255, 255] : [0, 255, 255, 255], (y * 8 + x) * 4);
  }
  return data;
}

let S = null;

function dataQuadMesh(gl) {
  const texture = new Texture(gl, {
    image: checker(),
    width: 8,
    height: 8,
    generateMipmaps: false,
    minFilter: gl.NEAREST,
    magFilter: gl.NEAREST,
  });
  const program = new Program(gl, {
    vertex: LIT_VERTEX,
    fragment: FLAT_FRAGMENT,
    uniforms: { tMap: { value: texture } },
  });
  const mesh = new Mesh(gl, { geometry: quad(gl), program });
  mesh.position.set(1.1, -0.7, 0);
  return { mesh, texture };
}

/** Builds the scene. */
async function setup({ webgl = 2 } = {}) {
  const canvas = document.createElement('canvas');
  document.body.appendChild(canvas);
  const renderer = new Renderer({ canvas, width: SIZE, height: SIZE, webgl });
  const gl = renderer.gl;
  gl.clearColor(...CLEAR);
  const calls = { lost: 0, restored: 0, lostWhileRendering: null };
  renderer.onContextLost = () => {
    calls.lost++;
  };
  // GL state outside the state cache (here the clear colour) is the application's to set again.
  renderer.onContextRestored = () => {
    calls.restored++;
    gl.clearColor(...CLEAR);
  };

  const camera = new Camera(gl, { fov: 40, aspect: 1 });
  camera.position.set(0.5, 1.2, 5.5);
  camera.lookAt([0, 0, 0]);
  const scene = new Transform();
  const parts = {};

  // The airplane: model and texture from the files in assets/.
  const geometry = await loadModel(gl, '/assets/airplane.json');
  const planeTexture = await loadTexture(gl, '/assets/airplane.png');
  const planeProgram = new Program(gl, {
    vertex: LIT_VERTEX,
    fragment: LIT_FRAGMENT,
    uniforms: { tMap: { value: planeTexture }, uShade: { value: 0.45 } },
  });
  parts.airplane = new Mesh(gl, { geometry, program: planeProgram });
  parts.airplane.position.set(0, 0.7, 0);
  parts.airplane.rotation.set(0.3, -0.6, 0.1);
  parts.airplane.scale.set(0.9, 0.9, 0.9);

  // A canvas texture with mipmaps.
  const canvasTexture = new Texture(gl, { image: paintedCanvas() });
  parts.canvasQuad = new Mesh(gl, {
    geometry: quad(gl),
    program: new Program(gl, {
      vertex: LIT_VERTEX,
      fragment: FLAT_FRAGMENT,
      uniforms: { tMap: { value: canvasTexture } },
    }),
  });
  parts.canvasQuad.position.set(-1.1, -0.7, 0);

  // A typed-array texture, nearest filtering, no mipmaps.
  const data = dataQuadMesh(gl);
  parts.dataQuad = data.mesh;
  S = { dataTexture: data.texture };

  // A render target: a small scene drawn into it every frame, shown on a quad.
  const target = new RenderTarget(gl, { width: 64, height: 64 });
  const inner = new Transform();
  const box = new Mesh(gl, {
    geometry: new Box(gl),
    program: new Program(gl, {
      vertex: LIT_VERTEX,
      fragment: SOLID_FRAGMENT,
      uniforms: { uColor: { value: new Color(1, 0.6, 0.1) } },
    }),
  });
  box.rotation.set(0.5, 0.7, 0);
  box.setParent(inner);
  new AxesHelper(gl, { size: 1.2 }).setParent(inner);
  const innerCamera = new Camera(gl, { fov: 45 });
  innerCamera.position.set(0, 0, 3.5);
  parts.targetQuad = new Mesh(gl, {
    geometry: quad(gl),
    program: new Program(gl, {
      vertex: LIT_VERTEX,
      fragment: FLAT_FRAGMENT,
      uniforms: { tMap: { value: target.texture } },
    }),
  });
  parts.targetQuad.position.set(0, -0.7, 0);

  const line = new Polyline(gl, {
    points: [
      new Vec3(-1.8, -1.5, 0),
      new Vec3(-0.6, -1.2, 0.3),
      new Vec3(0.6, -1.6, 0),
      new Vec3(1.8, -1.3, 0.2),
    ],
    uniforms: { uColor: { value: new Color(1, 1, 0.2) }, uThickness: { value: 4 } },
  });
  parts.polyline = line.mesh;
  parts.axes = new AxesHelper(gl, { size: 1.6 });

  for (const part of Object.values(parts)) part.setParent(scene);
  S = { ...S, canvas, renderer, gl, camera, scene, parts, target, inner, innerCamera, calls, ext: null };
  return { parts: Object.keys(parts), registry: renderer.resourceCount };
}

/** Draws one frame: the render target's scene, then the main scene. */
function frame() {
  const { renderer, scene, camera, target, inner, innerCamera } = S;
  renderer.render({ scene: inner, camera: innerCamera, target });
  renderer.render({ scene, camera });
}

/**
 * Draws a frame (with only the part `only` visible, or everything) and reads it back in the
 * same task.
 */
function picture(only = null) {
  const { gl, parts } = S;
  for (const [name, part] of Object.entries(parts)) part.visible = !only || name === only;
  frame();
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  for (const part of Object.values(parts)) part.visible = true;
  return { width: SIZE, height: SIZE, pixels: toBase64(px), errors: glErrors(gl, 16) };
}

/** Every part alone, then all together. */
function pictures() {
  const out = {};
  for (const name of Object.keys(S.parts)) out[name] = picture(name);
  out.all = picture();
  return out;
}

/** Loses the context and resolves after the 'webglcontextlost' event. */
async function lose() {
  const { canvas, gl, renderer } = S;
  const before = { live: liveCounts(gl), registry: renderer.resourceCount };
  // getExtension returns null while the context is lost: keep the extension for restoreContext.
  S.ext = gl.getExtension('WEBGL_lose_context');
  const lost = new Promise((resolve) => canvas.addEventListener('webglcontextlost', resolve, { once: true }));
  S.ext.loseContext();
  const glLostAtOnce = gl.isContextLost();
  // A frame between the loss and its event: render() must not throw either.
  let threwBeforeEvent = null;
  try {
    frame();
  } catch (err) {
    threwBeforeEvent = String(err);
  }
  const event = await lost;
  // The browser decides whether the context may come back after the event's dispatch ends.
  await new Promise((resolve) => setTimeout(resolve, 0));
  // Objects of the lost context died without delete calls.
  forgetLive(gl);
  return {
    before,
    glLostAtOnce,
    threwBeforeEvent,
    defaultPrevented: event.defaultPrevented,
    isContextLost: renderer.isContextLost,
    lostCalls: S.calls.lost,
  };
}

/**
 * While lost: frames are drawn (and do nothing), and one mesh is removed and replaced by a
 * new one with its own geometry, program and texture, made while the context is gone.
 */
function whileLost() {
  const { gl, scene, parts, renderer } = S;
  const out = { threw: [], errorsAfter: null };
  for (let i = 0; i < 3; i++) {
    try {
      frame();
    } catch (err) {
      out.threw.push(String(err));
    }
  }
  try {
    parts.dataQuad.remove();
    S.dataTexture.remove();
    const data = dataQuadMesh(gl);
    parts.dataQuad = data.mesh;
    S.dataTexture = data.texture;
    parts.dataQuad.setParent(scene);
    // A direct draw of the new mesh is harmless too.
    parts.dataQuad.draw({ camera: S.camera });
    frame();
  } catch (err) {
    out.threw.push(String(err));
  }
  out.isContextLost = renderer.isContextLost;
  out.glLost = gl.isContextLost();
  out.registry = renderer.resourceCount;
  // While lost, getError reports CONTEXT_LOST_WEBGL once, then NO_ERROR.
  out.errorsAfter = glErrors(gl, 16);
  return out;
}

/** Restores the context and resolves after the renderer has rebuilt everything. */
async function restore() {
  const { canvas, gl, renderer } = S;
  const restored = new Promise((resolve) =>
    canvas.addEventListener('webglcontextrestored', resolve, { once: true }),
  );
  S.ext.restoreContext();
  await restored;
  // This listener runs after the renderer's: its restore is done, nothing drawn yet.
  const state = renderer.state;
  const out = {
    isContextLost: renderer.isContextLost,
    glLost: gl.isContextLost(),
    restoredCalls: S.calls.restored,
    lostCalls: S.calls.lost,
    generation: renderer.contextGeneration,
    registry: renderer.resourceCount,
    cache: {
      currentProgram: state.currentProgram,
      currentGeometry: state.currentGeometry,
      framebuffer: state.framebuffer,
      viewportWidth: state.viewport.width,
      depthTest: state.capabilities[gl.DEPTH_TEST] ?? null,
      sameObject: S.parts.airplane.geometry.glState === state,
    },
    liveAfterRestore: liveCounts(gl),
    errors: glErrors(gl, 16),
  };
  frame();
  out.liveAfterFrame = liveCounts(gl);
  return out;
}

window.contextLoss = { setup, pictures, lose, whileLost, restore };
window.contextLossReady = true;
