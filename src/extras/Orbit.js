// Orbit controls: the camera moves on a sphere around a target, driven by pointer and wheel
// input. Spherical coordinates as in three.js's OrbitControls and OGL's Orbit: theta is the
// azimuth about +y measured from +z towards +x, phi the polar angle from +y.
import { Vec3 } from '../math/Vec3.js';

const NONE = -1;
const ROTATE = 0;
const DOLLY = 1;
const PAN = 2;
const DOLLY_PAN = 3;

const scratch = /* @__PURE__ */ new Vec3();

/**
 * @typedef {object} OrbitCamera what Orbit needs of a camera (our Camera or OGL's)
 * @property {Vec3} position
 * @property {(target: ArrayLike<number>) => any} lookAt
 * @property {ArrayLike<number>} matrix local matrix; columns 0 and 1 are the camera's right and up
 * @property {number} [fov] vertical field of view in degrees (default 45 when absent)
 * @property {string} [type] 'perspective' or 'orthographic' (for zoomStyle 'fov')
 * @property {() => any} [perspective]
 * @property {() => any} [orthographic]
 * @property {() => any} [updateMatrix]
 */

/**
 * Orbit controls, OGL 1.0.11-compatible: `const orbit = new Orbit(camera)`, then call
 * `orbit.update()` once per frame before rendering.
 *
 * Input (Pointer Events, so mouse, pen and touch alike): primary-button drag rotates,
 * middle-button drag dollies, right-button drag or shift/ctrl/meta + primary drag pans,
 * the wheel zooms; one finger rotates, two fingers pinch to zoom and move to pan.
 * Pointer listeners are passive; the wheel and contextmenu listeners are not (they must
 * prevent page scrolling and the context menu). On an Element, `touch-action: none` is set
 * while the controls are attached so touch drags are not taken by the browser; `remove()`
 * restores it and detaches every listener this object added.
 *
 * Angles are in radians; distances in world units. Drag amounts are scaled by the element's
 * client height, so a drag of the element's height with rotateSpeed 1 is a full turn.
 * @example
 * const orbit = new Orbit(camera, { element: renderer.gl.canvas, target: new Vec3(0, 1, 0) });
 * requestAnimationFrame(function frame() {
 *   orbit.update();
 *   renderer.render({ scene, camera });
 *   requestAnimationFrame(frame);
 * });
 */
export class Orbit {
  /**
   * @param {OrbitCamera} object the camera (or any Transform with lookAt) to move
   * @param {object} [options]
   * @param {HTMLElement|Document} [options.element=document] where input is listened for
   * @param {boolean} [options.enabled=true] when false, input is ignored (update() still eases)
   * @param {Vec3} [options.target=new Vec3()] the point orbited and looked at (kept, not copied)
   * @param {number} [options.ease=0.25] fraction of the remaining way covered per update (0 means 1: no easing)
   * @param {number} [options.inertia=0.85] fraction of the motion kept for the next update (0..1)
   * @param {boolean} [options.enableRotate=true]
   * @param {number} [options.rotateSpeed=0.1]
   * @param {boolean} [options.autoRotate=false] turn about the target by itself
   * @param {number} [options.autoRotateSpeed=1] turns per minute at 60 updates per second
   * @param {boolean} [options.enableZoom=true]
   * @param {number} [options.zoomSpeed=1] one wheel step scales the distance by 0.95^zoomSpeed
   * @param {'dolly'|'fov'} [options.zoomStyle='dolly'] move the camera, or change its fov
   * @param {boolean} [options.enablePan=true]
   * @param {number} [options.panSpeed=0.1]
   * @param {number} [options.minPolarAngle=0] radians from +y
   * @param {number} [options.maxPolarAngle=Math.PI]
   * @param {number} [options.minAzimuthAngle=-Infinity] radians
   * @param {number} [options.maxAzimuthAngle=Infinity]
   * @param {number} [options.minDistance=0]
   * @param {number} [options.maxDistance=Infinity]
   */
  constructor(
    object,
    {
      element = typeof document === 'undefined' ? undefined : document,
      enabled = true,
      target = new Vec3(),
      ease = 0.25,
      inertia = 0.85,
      enableRotate = true,
      rotateSpeed = 0.1,
      autoRotate = false,
      autoRotateSpeed = 1,
      enableZoom = true,
      zoomSpeed = 1,
      zoomStyle = 'dolly',
      enablePan = true,
      panSpeed = 0.1,
      minPolarAngle = 0,
      maxPolarAngle = Math.PI,
      minAzimuthAngle = -Infinity,
      maxAzimuthAngle = Infinity,
      minDistance = 0,
      maxDistance = Infinity,
    } = {},
  ) {
    /** The camera (or Transform) the controls move. @type {OrbitCamera} */
    this.object = object;
    /** Where input is listened for. @type {HTMLElement|Document} */
    this.element = element;
    /** When false, input is ignored (update() still eases). @type {boolean} */
    this.enabled = enabled;
    /** The point orbited and looked at. @type {Vec3} */
    this.target = target;
    // As in OGL, 0 would freeze the camera: it means "no easing" / "no inertia" instead.
    /** Fraction of the remaining way covered per update (1: no easing). @type {number} */
    this.ease = ease || 1;
    /** Fraction of the motion kept for the next update (0..1). @type {number} */
    this.inertia = inertia || 0;
    /** Whether dragging rotates. @type {boolean} */
    this.enableRotate = enableRotate;
    /** Rotation per drag of the element's height, in turns. @type {number} */
    this.rotateSpeed = rotateSpeed;
    /** Whether the camera turns about the target by itself. @type {boolean} */
    this.autoRotate = autoRotate;
    /** Turns per minute at 60 updates per second, when autoRotate. @type {number} */
    this.autoRotateSpeed = autoRotateSpeed;
    /** Whether the wheel and pinch zoom. @type {boolean} */
    this.enableZoom = enableZoom;
    /** One wheel step scales the distance by 0.95^zoomSpeed. @type {number} */
    this.zoomSpeed = zoomSpeed;
    /** 'dolly' moves the camera, 'fov' changes its field of view. @type {'dolly'|'fov'} */
    this.zoomStyle = zoomStyle;
    /** Whether right-button or modified drags pan. @type {boolean} */
    this.enablePan = enablePan;
    /** Pan speed. @type {number} */
    this.panSpeed = panSpeed;
    /** Smallest angle from +y, radians. @type {number} */
    this.minPolarAngle = minPolarAngle;
    /** Largest angle from +y, radians. @type {number} */
    this.maxPolarAngle = maxPolarAngle;
    /** Smallest azimuth, radians. @type {number} */
    this.minAzimuthAngle = minAzimuthAngle;
    /** Largest azimuth, radians. @type {number} */
    this.maxAzimuthAngle = maxAzimuthAngle;
    /** Smallest distance to the target. @type {number} */
    this.minDistance = minDistance;
    /** Largest distance to the target. @type {number} */
    this.maxDistance = maxDistance;
    /** Which mouse button does what (MouseEvent.button values). */
    this.mouseButtons = { ORBIT: 0, ZOOM: 1, PAN: 2 };
    /** Camera position minus target, as of the last update. @type {Vec3} */
    this.offset = new Vec3();

    // Where the camera is, where it is going, and the change requested since the last update.
    this._current = { radius: 1, phi: 0, theta: 0 };
    this._goal = { radius: 1, phi: 0, theta: 0 };
    this._delta = { scale: 1, phi: 0, theta: 0 };
    this._panDelta = new Vec3();

    this._state = NONE;
    /** Active pointers by pointerId. @type {Map<number, {x: number, y: number, touch: boolean}>} */
    this._pointers = new Map();
    this._last = { x: 0, y: 0 };
    this._pinch = 0;
    this._tracking = false;
    this._touchAction = null;

    this._onPointerDown = this._onPointerDown.bind(this);
    this._onPointerMove = this._onPointerMove.bind(this);
    this._onPointerUp = this._onPointerUp.bind(this);
    this._onWheel = this._onWheel.bind(this);
    this._onContextMenu = this._onContextMenu.bind(this);

    this._readPosition();

    if (element) {
      element.addEventListener('pointerdown', this._onPointerDown, { passive: true });
      element.addEventListener('wheel', this._onWheel, { passive: false });
      element.addEventListener('contextmenu', this._onContextMenu);
      const style = /** @type {HTMLElement} */ (element).style;
      if (style) {
        this._touchAction = style.touchAction;
        style.touchAction = 'none';
      }
    }
  }

  /** Sets the current and goal spherical coordinates from the object's position. */
  _readPosition() {
    const { position } = this.object;
    const t = this.target;
    const o = this.offset.set(position[0] - t[0], position[1] - t[1], position[2] - t[2]);
    const r = Math.hypot(o[0], o[1], o[2]);
    const theta = Math.atan2(o[0], o[2]);
    const phi = Math.acos(Math.min(Math.max(r > 0 ? o[1] / r : 1, -1), 1));
    this._current.radius = this._goal.radius = r;
    this._current.theta = this._goal.theta = theta;
    this._current.phi = this._goal.phi = phi;
  }

  /**
   * Applies the input since the last call (and auto-rotation), clamps to the limits, eases
   * towards the goal and moves the object there, looking at the target. Call once per frame.
   * Does not allocate.
   * @returns {void}
   */
  update() {
    const goal = this._goal;
    const cur = this._current;
    const delta = this._delta;
    if (this.autoRotate) delta.theta -= ((2 * Math.PI) / 3600) * this.autoRotateSpeed;

    goal.radius *= delta.scale;
    goal.theta += delta.theta;
    goal.phi += delta.phi;
    goal.theta = Math.max(this.minAzimuthAngle, Math.min(this.maxAzimuthAngle, goal.theta));
    goal.phi = Math.max(this.minPolarAngle, Math.min(this.maxPolarAngle, goal.phi));
    goal.radius = Math.max(this.minDistance, Math.min(this.maxDistance, goal.radius));

    const ease = this.ease;
    cur.phi += (goal.phi - cur.phi) * ease;
    cur.theta += (goal.theta - cur.theta) * ease;
    cur.radius += (goal.radius - cur.radius) * ease;

    const t = this.target;
    const pan = this._panDelta;
    t.set(t[0] + pan[0], t[1] + pan[1], t[2] + pan[2]);

    // phi is kept off 0 so the view direction never becomes parallel to the up vector.
    const ring = cur.radius * Math.sin(Math.max(1e-6, cur.phi));
    const o = this.offset.set(
      ring * Math.sin(cur.theta),
      cur.radius * Math.cos(cur.phi),
      ring * Math.cos(cur.theta),
    );
    this.object.position.set(t[0] + o[0], t[1] + o[1], t[2] + o[2]);
    this.object.lookAt(t);

    const inertia = this.inertia;
    delta.theta *= inertia;
    delta.phi *= inertia;
    pan.set(pan[0] * inertia, pan[1] * inertia, pan[2] * inertia);
    delta.scale = 1;
  }

  /**
   * Takes the object's current position (set by hand) as the new orbit position, with no
   * easing, and turns the object towards the target.
   * @returns {void}
   */
  forcePosition() {
    this._readPosition();
    this.object.lookAt(this.target);
  }

  /**
   * Detaches every listener this Orbit added (also those of a drag in progress) and
   * restores the element's touch-action. The object keeps where it is.
   * @returns {void}
   */
  remove() {
    const element = this.element;
    if (element) {
      element.removeEventListener('pointerdown', this._onPointerDown);
      element.removeEventListener('wheel', this._onWheel);
      element.removeEventListener('contextmenu', this._onContextMenu);
      const style = /** @type {HTMLElement} */ (element).style;
      if (style && this._touchAction !== null) style.touchAction = this._touchAction;
    }
    this._stopTracking();
    this._pointers.clear();
    this._state = NONE;
  }

  /** Height used to turn pixels into angles and distances (never 0). */
  _height() {
    const el = this.element;
    const h =
      el === document
        ? document.body && document.body.clientHeight
        : /** @type {HTMLElement} */ (el).clientHeight;
    return h || (typeof window !== 'undefined' && window.innerHeight) || 1;
  }

  _startTracking() {
    if (this._tracking) return;
    this._tracking = true;
    window.addEventListener('pointermove', this._onPointerMove, { passive: true });
    window.addEventListener('pointerup', this._onPointerUp, { passive: true });
    window.addEventListener('pointercancel', this._onPointerUp, { passive: true });
  }

  _stopTracking() {
    if (!this._tracking) return;
    this._tracking = false;
    window.removeEventListener('pointermove', this._onPointerMove);
    window.removeEventListener('pointerup', this._onPointerUp);
    window.removeEventListener('pointercancel', this._onPointerUp);
  }

  _rotateBy(dx, dy) {
    const k = (2 * Math.PI * this.rotateSpeed) / this._height();
    this._delta.theta -= dx * k;
    this._delta.phi -= dy * k;
  }

  _panBy(dx, dy) {
    const object = this.object;
    const t = this.target;
    const p = object.position;
    // World units per pixel at the target's distance (the view is 2·d·tan(fov/2) tall).
    const distance = Math.hypot(p[0] - t[0], p[1] - t[1], p[2] - t[2]);
    const fov = object.fov || 45;
    const scale = (2 * this.panSpeed * distance * Math.tan(((fov / 2) * Math.PI) / 180)) / this._height();
    if (typeof object.updateMatrix === 'function') object.updateMatrix();
    const m = object.matrix;
    // Columns 0 and 1 of the camera's matrix: its right and up directions.
    const right = -dx * scale;
    const up = dy * scale;
    const pan = this._panDelta;
    scratch.set(m[0] * right + m[4] * up, m[1] * right + m[5] * up, m[2] * right + m[6] * up);
    pan.set(pan[0] + scratch[0], pan[1] + scratch[1], pan[2] + scratch[2]);
  }

  /** Zooms by `factor` (> 1 brings the camera closer, or narrows the fov). */
  _dolly(factor) {
    if (this.zoomStyle === 'dolly') {
      this._delta.scale /= factor;
      return;
    }
    const object = this.object;
    object.fov /= factor;
    if (object.type === 'orthographic' && object.orthographic) object.orthographic();
    else if (object.perspective) object.perspective();
  }

  /**
   * One wheel step: out for `delta` > 0 (wheel or drag down), in for < 0, none for 0.
   * @param {number} delta
   */
  _dollyStep(delta) {
    const factor = Math.pow(0.95, this.zoomSpeed);
    if (delta > 0) this._dolly(factor);
    else if (delta < 0) this._dolly(1 / factor);
  }

  /** The two touch pointers' distance and midpoint, into `this._last` and the return value. */
  _pinchState() {
    let ax = 0;
    let ay = 0;
    let bx = 0;
    let by = 0;
    let k = 0;
    for (const p of this._pointers.values()) {
      if (k === 0) {
        ax = p.x;
        ay = p.y;
      } else {
        bx = p.x;
        by = p.y;
      }
      if (++k === 2) break;
    }
    this._last.x = (ax + bx) / 2;
    this._last.y = (ay + by) / 2;
    return Math.hypot(ax - bx, ay - by);
  }

  /** Starts the gesture the current touches call for. */
  _touchGesture() {
    const n = this._pointers.size;
    if (n === 1 && this.enableRotate) {
      const p = this._pointers.values().next().value;
      this._last.x = p.x;
      this._last.y = p.y;
      this._state = ROTATE;
    } else if (n === 2 && (this.enableZoom || this.enablePan)) {
      this._pinch = this._pinchState();
      this._state = DOLLY_PAN;
    } else {
      this._state = NONE;
    }
  }

  /** @param {PointerEvent} e */
  _onPointerDown(e) {
    if (!this.enabled) return;
    const touch = e.pointerType === 'touch';
    if (!touch && this._pointers.size > 0) return;
    this._pointers.set(e.pointerId, { x: e.clientX, y: e.clientY, touch });
    if (touch) {
      this._touchGesture();
    } else {
      const b = this.mouseButtons;
      const modified = e.shiftKey || e.ctrlKey || e.metaKey;
      let state = NONE;
      if (e.button === b.ORBIT && !modified && this.enableRotate) state = ROTATE;
      else if (e.button === b.ORBIT && modified && this.enablePan) state = PAN;
      else if (e.button === b.ZOOM && this.enableZoom) state = DOLLY;
      else if (e.button === b.PAN && this.enablePan) state = PAN;
      this._state = state;
      this._last.x = e.clientX;
      this._last.y = e.clientY;
      if (state === NONE) {
        this._pointers.delete(e.pointerId);
        return;
      }
    }
    this._startTracking();
  }

  /** @param {PointerEvent} e */
  _onPointerMove(e) {
    const p = this._pointers.get(e.pointerId);
    if (!p) return;
    p.x = e.clientX;
    p.y = e.clientY;
    if (!this.enabled) return;
    const last = this._last;
    switch (this._state) {
      case ROTATE:
        if (!this.enableRotate) return;
        this._rotateBy(p.x - last.x, p.y - last.y);
        break;
      case PAN:
        if (!this.enablePan) return;
        this._panBy(p.x - last.x, p.y - last.y);
        break;
      case DOLLY:
        if (!this.enableZoom) return;
        // Dragging down zooms out, up zooms in, one wheel step per event (as OGL).
        this._dollyStep(p.y - last.y);
        break;
      case DOLLY_PAN: {
        const lastX = last.x;
        const lastY = last.y;
        const distance = this._pinchState();
        if (this.enableZoom && this._pinch > 0 && distance > 0) {
          this._dolly(Math.pow(distance / this._pinch, this.zoomSpeed));
        }
        this._pinch = distance;
        if (this.enablePan) this._panBy(last.x - lastX, last.y - lastY);
        return;
      }
      default:
        return;
    }
    last.x = p.x;
    last.y = p.y;
  }

  /** @param {PointerEvent} e */
  _onPointerUp(e) {
    const p = this._pointers.get(e.pointerId);
    if (!p) return;
    this._pointers.delete(e.pointerId);
    if (p.touch && this._pointers.size > 0) {
      // Lifting one of two fingers continues as a one-finger rotation from here.
      this._touchGesture();
      return;
    }
    this._state = NONE;
    if (this._pointers.size === 0) this._stopTracking();
  }

  /** @param {WheelEvent} e */
  _onWheel(e) {
    if (!this.enabled || !this.enableZoom) return;
    if (this._state !== NONE && this._state !== ROTATE) return;
    e.preventDefault();
    e.stopPropagation();
    this._dollyStep(e.deltaY);
  }

  /** @param {MouseEvent} e */
  _onContextMenu(e) {
    if (!this.enabled) return;
    e.preventDefault();
  }
}
