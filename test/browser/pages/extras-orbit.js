// Our Orbit on the left canvas, OGL 1.0.11's on the right, each moving its own camera.
// test/browser/extras-orbit.test.js sends synthetic and real input and reads the cameras.
import { Camera } from '/src/core/Camera.js';
import { Orbit } from '/src/extras/Orbit.js';
import { Vec3 } from '/src/math/Vec3.js';
import * as OGL from '/node_modules/ogl/src/index.js';

const oursCanvas = document.getElementById('ours');
const oglCanvas = document.getElementById('ogl');

const sides = {};

/** (Re)creates both cameras at `position` looking at the origin, with fresh controls. */
function reset({ position = [0, 0, 10], fov = 35, options = {} } = {}) {
  sides.ours?.orbit.remove();
  sides.ogl?.orbit.remove();
  const make = (L, element, V) => {
    const camera = new L.Camera(null, { fov, aspect: 4 / 3 });
    camera.position.set(position[0], position[1], position[2]);
    camera.lookAt([0, 0, 0]);
    const orbit = new L.Orbit(camera, { element, target: new V(0, 0, 0), ...options });
    return { camera, orbit };
  };
  sides.ours = make({ Camera, Orbit }, oursCanvas, Vec3);
  sides.ogl = make(OGL, oglCanvas, OGL.Vec3);
  return true;
}

function state(side) {
  const { camera, orbit } = sides[side];
  return { position: Array.from(camera.position), target: Array.from(orbit.target), fov: camera.fov };
}

/** Dispatches a synthetic PointerEvent on `target` ('ours', 'window' ...). */
function pointer(type, init, target = 'ours') {
  const el = target === 'window' ? window : target === 'ours' ? oursCanvas : oglCanvas;
  el.dispatchEvent(
    new PointerEvent(type, {
      bubbles: true,
      cancelable: true,
      pointerId: 1,
      pointerType: 'mouse',
      isPrimary: true,
      ...init,
    }),
  );
}

/** Adds and removes of event listeners while `fn` runs: what an Orbit leaves behind. */
function audit(fn) {
  const proto = EventTarget.prototype;
  const add = proto.addEventListener;
  const rem = proto.removeEventListener;
  const live = [];
  const added = [];
  const capture = (o) => (typeof o === 'boolean' ? o : !!(o && o.capture));
  proto.addEventListener = function (type, listener, options) {
    if (
      !live.some(
        (e) =>
          e.target === this && e.type === type && e.listener === listener && e.capture === capture(options),
      )
    ) {
      live.push({ target: this, type, listener, capture: capture(options) });
    }
    added.push({
      type,
      passive: options && typeof options === 'object' ? !!options.passive : false,
      on: this === window ? 'window' : 'element',
    });
    return add.call(this, type, listener, options);
  };
  proto.removeEventListener = function (type, listener, options) {
    const i = live.findIndex(
      (e) =>
        e.target === this && e.type === type && e.listener === listener && e.capture === capture(options),
    );
    if (i >= 0) live.splice(i, 1);
    return rem.call(this, type, listener, options);
  };
  try {
    fn();
  } finally {
    proto.addEventListener = add;
    proto.removeEventListener = rem;
  }
  return { added, left: live.map((e) => e.type) };
}

window.extras = {
  reset,
  state: () => ({ ours: state('ours'), ogl: state('ogl') }),
  update(n = 1, side = 'both') {
    for (let i = 0; i < n; i++) {
      if (side !== 'ogl') sides.ours.orbit.update();
      if (side !== 'ours') sides.ogl.orbit.update();
    }
    return window.extras.state();
  },
  pointer,
  wheel(deltaY, target = 'ours') {
    const el = target === 'ours' ? oursCanvas : oglCanvas;
    const e = new WheelEvent('wheel', {
      bubbles: true,
      cancelable: true,
      deltaY,
      clientX: 200,
      clientY: 150,
    });
    el.dispatchEvent(e);
    return e.defaultPrevented;
  },
  contextmenu() {
    const e = new MouseEvent('contextmenu', { bubbles: true, cancelable: true, button: 2 });
    oursCanvas.dispatchEvent(e);
    return e.defaultPrevented;
  },
  remove: () => sides.ours.orbit.remove(),
  /** Moves our camera by hand, optionally telling the Orbit with forcePosition(). */
  place(position, force) {
    sides.ours.camera.position.set(position[0], position[1], position[2]);
    if (force) sides.ours.orbit.forcePosition();
  },
  setEnabled: (v) => (sides.ours.orbit.enabled = v),
  touchAction: () => oursCanvas.style.touchAction,
  /** Builds an Orbit, starts a drag, removes it: reports listeners added and left behind. */
  audit() {
    const el = document.createElement('div');
    document.body.appendChild(el);
    const camera = new Camera(null, { fov: 35 });
    camera.position.set(0, 0, 5);
    let orbit;
    const report = audit(() => {
      orbit = new Orbit(camera, { element: el });
      el.dispatchEvent(
        new PointerEvent('pointerdown', {
          bubbles: true,
          pointerId: 3,
          pointerType: 'mouse',
          button: 0,
          clientX: 5,
          clientY: 5,
        }),
      );
      orbit.remove();
    });
    el.remove();
    return report;
  },
};
reset();
window.extrasReady = true;
