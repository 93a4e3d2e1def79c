// loadModel and loadTexture against the Vite server (real fetch, real image decoding); the
// textured quad is also drawn with OGL's `texture.image = img` path for comparison.
// Driven by test/browser/extras-loaders.test.js.
import { Renderer } from '/src/core/Renderer.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Program } from '/src/core/Program.js';
import { Mesh } from '/src/core/Mesh.js';
import { loadModel, loadTexture, ModelError, TextureError } from '/src/extras/loaders.js';
import * as OGL from '/node_modules/ogl/src/index.js';
import { TEXTURED_VERTEX, TEXTURED_FRAGMENT } from './textured.js';
import { glErrors } from './gl-read.js';

const W = 64;
const H = 64;
const ours = new Renderer({ canvas: document.getElementById('ours'), width: W, height: H });
const ogl = new OGL.Renderer({ canvas: document.getElementById('ogl'), width: W, height: H });
for (const r of [ours, ogl]) r.gl.clearColor(1, 1, 1, 1);

const vertex = TEXTURED_VERTEX;
const fragment = TEXTURED_FRAGMENT;

/** Serialisable form of an error. */
function describe(err) {
  return {
    name: err.name,
    message: err.message,
    url: err.url,
    field: err.field,
    index: err.index,
    expected: err.expected,
    reason: err.reason,
    isModelError: err instanceof ModelError,
    isTextureError: err instanceof TextureError,
  };
}

function read(gl) {
  const px = new Uint8Array(W * H * 4);
  gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return Array.from(px);
}

/** Draws `geometry` with texture `map` (a plain orthographic view of the xy square -1..1). */
function drawWith(L, renderer, geometry, map) {
  const gl = renderer.gl;
  const camera = new L.Camera(gl, { left: -1, right: 1, bottom: -1, top: 1, near: 0.1, far: 10 });
  camera.position.set(0, 0, 5);
  const scene = new L.Transform();
  const program = new L.Program(gl, {
    vertex,
    fragment,
    uniforms: { tMap: { value: map } },
    cullFace: false,
  });
  new L.Mesh(gl, { geometry, program }).setParent(scene);
  renderer.render({ scene, camera });
  return read(gl);
}

const lib = { Camera, Transform, Program, Mesh };

window.extras = {
  /** loadModel → counts of each attribute, or the error. */
  async model(url, options = {}) {
    try {
      const geometry = await loadModel(ours.gl, url, options);
      const counts = {};
      for (const [k, a] of Object.entries(geometry.attributes))
        counts[k] = [a.data.constructor.name, a.data.length, a.size];
      return { counts, errors: glErrors(ours.gl) };
    } catch (err) {
      return { error: describe(err), errors: glErrors(ours.gl) };
    }
  },

  /** loadModel with a signal aborted right after the call. */
  async abortModel(url) {
    const c = new AbortController();
    const p = loadModel(ours.gl, url, { signal: c.signal });
    c.abort();
    try {
      await p;
      return 'resolved';
    } catch (err) {
      return describe(err);
    }
  },

  /** loadTexture → draw the good quad with it, or the error. */
  async texture(url, options = {}) {
    try {
      const texture = await loadTexture(ours.gl, url, options);
      const geometry = await loadModel(ours.gl, '/test/fixtures/models/good-quad.json');
      const pixels = drawWith(lib, ours, geometry, texture);
      return { pixels, width: texture.image.width, height: texture.image.height, errors: glErrors(ours.gl) };
    } catch (err) {
      return { error: describe(err), errors: glErrors(ours.gl) };
    }
  },

  /** The same quad and image through OGL: new Texture(gl), then texture.image = img. */
  async oglTexture(url) {
    const gl = ogl.gl;
    const img = new Image();
    img.src = url;
    await img.decode();
    const texture = new OGL.Texture(gl);
    texture.image = img;
    const data = await (await fetch('/test/fixtures/models/good-quad.json')).json();
    const geometry = new OGL.Geometry(gl, {
      position: { size: 3, data: new Float32Array(data.position) },
      uv: { size: 2, data: new Float32Array(data.uv) },
      normal: { size: 3, data: new Float32Array(data.normal) },
      index: { data: new Uint16Array(data.index) },
    });
    const pixels = drawWith(OGL, ogl, geometry, texture);
    return { pixels, errors: glErrors(gl) };
  },

  /** A PNG one pixel wider than MAX_TEXTURE_SIZE, as a blob URL. */
  async oversizedURL() {
    const limit = ours.gl.getParameter(ours.gl.MAX_TEXTURE_SIZE);
    const canvas = document.createElement('canvas');
    canvas.width = limit + 1;
    canvas.height = 1;
    const ctx = canvas.getContext('2d');
    ctx.fillStyle = '#0f0';
    ctx.fillRect(0, 0, canvas.width, 1);
    const blob = await new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
    return { url: URL.createObjectURL(blob), limit };
  },
};
window.extrasReady = true;
