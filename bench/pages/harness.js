// Benchmark page: ?lib=gyrogl|ogl|three|raw&n=1000[&mode=instanced][&range=36][&count=1].
// Loads the airplane, builds the scene of that library (./scene-<lib>[-instanced].js) and
// exposes window.bench: run(frames, first) times update + render of each frame (JS time) and
// the whole frame until the GPU is done. With range=k every draw call draws only the first k
// vertices (setDrawRange: the same JS work, a fraction of SwiftShader's vertex work). With
// count=1 the draw calls are counted (wrappers installed on the WebGL prototypes before the
// library loads, so even bound copies are counted); timing runs are made without them.
//
// Chrome's gl.finish() returns before SwiftShader has drawn anything (measured: 0.01 ms for
// a frame whose pixels take 600 ms), so the frame ends with gl.finish() AND a 1-pixel
// readPixels, which has to wait for every draw call before it.
import { WIDTH, HEIGHT } from './common.js';

const params = new URLSearchParams(location.search);
const lib = params.get('lib');
const n = Number(params.get('n'));
const mode = params.get('mode') || 'meshes';
const counting = params.get('count') === '1';
const range = Number(params.get('range')) || 0;

let draws = 0;
if (counting) {
  for (const proto of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype]) {
    for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced']) {
      const f = proto[name];
      if (typeof f !== 'function') continue;
      proto[name] = function (...args) {
        draws++;
        return f.apply(this, args);
      };
    }
  }
}

async function main() {
  const [model, image] = await Promise.all([
    fetch('/assets/airplane.json').then((r) => r.json()),
    new Promise((resolve, reject) => {
      const img = new Image();
      img.onload = () => resolve(img);
      img.onerror = () => reject(new Error('bench: /assets/airplane.png did not load'));
      img.src = '/assets/airplane.png';
    }),
  ]);
  const canvas = document.getElementById('c');
  const module = await import(`./scene-${lib}${mode === 'instanced' ? '-instanced' : ''}.js`);
  const scene = await module.setup({ canvas, width: WIDTH, height: HEIGHT, n, model, image, range });
  const gl = scene.gl;
  const pixel = new Uint8Array(4);

  window.bench = {
    lib,
    n,
    mode,
    range,
    /** Times `frames` frames starting at frame number `first` (60 frames per second of scene time). */
    run(frames, first = 0) {
      const js = new Float64Array(frames);
      const total = new Float64Array(frames);
      for (let k = 0; k < frames; k++) {
        const t = (first + k) / 60;
        const t0 = performance.now();
        scene.frame(t);
        const t1 = performance.now();
        gl.finish();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        const t2 = performance.now();
        js[k] = t1 - t0;
        total[k] = t2 - t0;
      }
      return { js: Array.from(js), total: Array.from(total) };
    },
    /**
     * Draws frame t and reads the whole canvas back (RGBA rows from the bottom, base64), for
     * tests that check every library's scene draws the same picture.
     */
    pixels(t = 1) {
      scene.frame(t);
      const px = new Uint8Array(WIDTH * HEIGHT * 4);
      gl.readPixels(0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, px);
      let s = '';
      for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode(...px.subarray(i, i + 0x8000));
      return { width: WIDTH, height: HEIGHT, error: gl.getError(), data: btoa(s) };
    },
    /** Compares gl.finish with a 1-pixel readPixels (which must wait for every pixel). */
    syncCost(frames = 5) {
      const px = new Uint8Array(4);
      const out = [];
      for (let k = 0; k < frames; k++) {
        scene.frame(k / 60);
        const t0 = performance.now();
        gl.finish();
        const t1 = performance.now();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        const t2 = performance.now();
        out.push([t1 - t0, t2 - t1]);
      }
      return { isolated: crossOriginIsolated, out };
    },
    /** One frame's draw calls (count=1 pages only), GL error and share of non-black pixels. */
    check(t = 1) {
      draws = 0;
      scene.frame(t);
      const calls = draws;
      const error = gl.getError();
      const px = new Uint8Array(WIDTH * HEIGHT * 4);
      gl.readPixels(0, 0, WIDTH, HEIGHT, gl.RGBA, gl.UNSIGNED_BYTE, px);
      let lit = 0;
      for (let i = 0; i < px.length; i += 4) if (px[i] + px[i + 1] + px[i + 2] > 30) lit++;
      return { draws: counting ? calls : null, error, lit: lit / (WIDTH * HEIGHT) };
    },
  };
  window.benchReady = true;
}

main().catch((err) => {
  window.benchError = String((err && err.stack) || err);
  console.error(err);
});
