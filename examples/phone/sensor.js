// The phone's orientation sensor as the page hears it: `deviceorientation` events (those whose
// angles are null, which desktops and some phones send, are ignored), the compass of
// `deviceorientationabsolute` where the browser has one, the screen's turn
// (screen.orientation.angle), and iOS's permission, which only a tap may ask for.

/** No usable event within this long (ms) means no sensor: the sliders drive the view. */
export const SENSOR_WAIT_MS = 1000;

/** True where the browser asks before it sends orientation events (iOS 13 and later). */
export function needsPermission() {
  return typeof DeviceOrientationEvent !== 'undefined' && typeof (/** @type {any} */ (DeviceOrientationEvent).requestPermission) === 'function';
}

/** The screen's turn from the device's natural orientation, degrees counter-clockwise. */
export function screenAngle() {
  const angle = screen.orientation?.angle ?? /** @type {any} */ (window).orientation ?? 0;
  return Number.isFinite(angle) ? ((angle % 360) + 360) % 360 : 0;
}

/**
 * Whether this document may hear the sensor's events: a frame of another origin may not unless
 * its <iframe> allows the features (Chrome says so on the console at the first listener).
 * @param {string[]} features Permissions Policy feature names
 */
export function policyAllows(features) {
  const policy = /** @type {any} */ (document).permissionsPolicy ?? /** @type {any} */ (document).featurePolicy;
  return typeof policy?.allowsFeature !== 'function' || features.every((f) => policy.allowsFeature(f));
}

/** The event's three angles, or null when any is missing (null, or not a finite number). */
function anglesOf(e) {
  const { alpha, beta, gamma } = e;
  return [alpha, beta, gamma].every((v) => typeof v === 'number' && Number.isFinite(v)) ? { alpha, beta, gamma } : null;
}

/**
 * Listens to the sensor.
 * @param {object} on
 * @param {(angles: { alpha: number, beta: number, gamma: number }) => void} on.angles  a usable event, as delivered
 * @param {(alpha: number) => void} on.compass  α of a usable `deviceorientationabsolute` event
 * @param {(status: 'live' | 'none' | 'denied', why?: 'policy') => void} on.status  'none' once no
 *   usable event came in SENSOR_WAIT_MS, or at once (why: 'policy') in a frame not allowed the
 *   sensor; 'denied' after a refusal
 * @param {(angle: number) => void} on.screen  the screen turned (degrees)
 * @returns {{ requestPermission: () => Promise<'granted' | 'denied' | string> }} asks iOS for the
 *   sensor; call it from a tap
 */
export function listenToSensor(on) {
  let live = false;
  let refused = false;
  screen.orientation?.addEventListener('change', () => on.screen(screenAngle()));
  window.addEventListener('orientationchange', () => on.screen(screenAngle()));
  if (!policyAllows(['accelerometer', 'gyroscope'])) {
    on.status('none', 'policy');
    return { requestPermission: async () => 'denied (this frame is not allowed the sensor)' };
  }
  const timer = setTimeout(() => {
    if (!live && !refused) on.status('none');
  }, SENSOR_WAIT_MS);
  window.addEventListener('deviceorientation', (e) => {
    const angles = anglesOf(e);
    if (!angles) return;
    if (!live) {
      live = true;
      clearTimeout(timer);
      on.status('live');
    }
    on.angles(angles);
  });
  if (policyAllows(['magnetometer'])) {
    window.addEventListener('deviceorientationabsolute', (e) => {
      const angles = anglesOf(e);
      if (angles) on.compass(angles.alpha);
    });
  }

  return {
    async requestPermission() {
      let answer;
      try {
        answer = await /** @type {any} */ (DeviceOrientationEvent).requestPermission();
      } catch (err) {
        // Safari throws when the call does not come from a tap; a refusal all the same.
        answer = `denied (${err && err.message ? err.message : String(err)})`;
      }
      if (answer !== 'granted' && !live) {
        refused = true;
        clearTimeout(timer);
        on.status('denied');
      }
      return answer;
    },
  };
}
