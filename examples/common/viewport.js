// The demo frame's picture: a Renderer on the stage's canvas, an orbit camera, a scene with
// the axes helper, kept at the stage's size and pixel ratio, and the frame loop that draws
// only when something changed (the state, the camera, the size).
import { Renderer, Camera, Transform, Orbit, AxesHelper, Vec3 } from '../../src/index.js';

const MAX_DPR = 2;
const dpr = () => Math.min(window.devicePixelRatio || 1, MAX_DPR);

/**
 * Throws when WebGL is not available (the Renderer's error).
 * @param {HTMLCanvasElement} canvas
 * @param {{ position?: number[], target?: number[], fov?: number, minAspect?: number, axesSize?: number, axesQuaternion?: number[] }} view
 *   camera position and orbit target (world units), vertical field of view in degrees, the
 *   axes helper's length and rotation ([x, y, z, w], for a page whose world frame is not the
 *   scene's); a
 *   scene wider than it is tall gives the stage aspect (width / height) at which it just fits
 *   side to side, and on a narrower stage the view widens to keep it in (see {@link fieldOfView})
 */
export function createViewport(canvas, view = {}) {
  const renderer = new Renderer({ canvas, dpr: dpr(), antialias: true });
  const gl = renderer.gl;
  const setClearColor = () => gl.clearColor(0.97, 0.97, 0.98, 1);
  setClearColor();
  const fov = view.fov ?? 35;
  const camera = new Camera(gl, { fov });
  camera.position.set(...(view.position ?? [0, 0, 10]));
  const scene = new Transform();
  const orbit = new Orbit(camera, { element: canvas, target: new Vec3(...(view.target ?? [0, 0, 0])) });
  const axes = new AxesHelper(gl, { size: view.axesSize ?? 3 });
  // A page whose world frame is not the scene's (e.g. z up) turns the axes helper into it.
  if (view.axesQuaternion) axes.quaternion.set(...view.axesQuaternion);
  axes.setParent(scene);

  let dirty = true;
  const lastView = new Float64Array(16);
  const viewChanged = () => camera.worldMatrix.some((v, i) => v !== lastView[i]);

  // After a lost WebGL context the renderer rebuilds its GL objects by itself; the clear colour
  // (set on the context directly) is ours to set again, and the picture must be drawn anew.
  renderer.onContextRestored = () => {
    setClearColor();
    dirty = true;
  };

  const viewport = {
    gl, renderer, camera, scene, orbit, axes,
    /** Draws now (and remembers the camera, so that an unmoved camera draws nothing more). */
    render() {
      orbit.update();
      renderer.render({ scene, camera });
      lastView.set(camera.worldMatrix);
      dirty = false;
      viewport.afterRender?.();
    },
    /** @type {(() => void) | null} called after every draw (e.g. to place labels on the picture) */
    afterRender: null,
    /** The picture is out of date: the next frame draws it. */
    invalidate() {
      dirty = true;
    },
    /**
     * Sizes the drawing buffer and the camera to `stage`.
     * @param {HTMLElement} stage
     * @returns {[number, number]} the CSS size in pixels
     */
    fit(stage) {
      const rect = stage.getBoundingClientRect();
      const w = Math.max(1, Math.floor(rect.width));
      const h = Math.max(1, Math.floor(rect.height));
      renderer.dpr = dpr();
      renderer.setSize(w, h);
      camera.perspective({ fov: fieldOfView(fov, view.minAspect ?? 0, w / h), aspect: w / h });
      dirty = true;
      return [w, h];
    },
    /**
     * Runs the frame loop: `step(dt)` (seconds, at most 0.1) first, then a draw when needed.
     * @param {(dt: number) => void} step
     */
    loop(step) {
      let lastTime = NaN;
      const frame = (now) => {
        // A frame's timestamp may precede the call that asked for it: the first frame, and any
        // out-of-order stamp, advances nothing.
        const dt = Number.isFinite(lastTime) ? Math.max(0, Math.min(0.1, (now - lastTime) / 1000)) : 0;
        lastTime = now;
        step(dt);
        orbit.update();
        if (dirty || viewChanged()) viewport.render();
        requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    },
  };
  return viewport;
}

/**
 * The vertical field of view that shows at least what `fov` shows side to side on a stage of
 * aspect `minAspect`: the same `fov` on a wider stage, a wider one on a narrower stage, where
 * tan(fov' / 2) · aspect = tan(fov / 2) · minAspect keeps the horizontal half-width (at most
 * 100°).
 * @param {number} fov degrees
 * @param {number} minAspect 0 for none
 * @param {number} aspect the stage's width / height
 * @returns {number} degrees
 */
export function fieldOfView(fov, minAspect, aspect) {
  if (!(aspect < minAspect)) return fov;
  const half = Math.atan((Math.tan((fov / 2) * (Math.PI / 180)) * minAspect) / aspect);
  return Math.min(100, (2 * half * 180) / Math.PI);
}

/**
 * Calls `onChange` when the stage's size changes, and when devicePixelRatio does (moving the
 * window to another screen, zooming), which resizes nothing.
 * @param {HTMLElement} stage
 * @param {() => void} onChange
 */
export function watchSize(stage, onChange) {
  new ResizeObserver(onChange).observe(stage);
  const watchDpr = () => {
    const query = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    query.addEventListener('change', () => {
      onChange();
      watchDpr();
    }, { once: true });
  };
  watchDpr();
}
