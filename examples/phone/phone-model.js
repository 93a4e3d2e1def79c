// The phone drawn on the page: a dark body, a light screen on its +z side with a speaker bar
// at its top (+y), a camera bump on the back, and an arrow on the screen pointing to where the
// page's content has its top (turned with screen.orientation.angle). Built in the device's
// own frame (x right, y top, z out of the screen), so its rotation is the device's.
import { Mesh, Transform, Box, Plane, Geometry } from '../../src/index.js';
import { solidProgram } from '../common/solid.js';

/** Sizes in world units: about a phone's proportions (71 × 147 × 8 mm), scaled up. */
export const PHONE = Object.freeze({ width: 0.9, height: 1.8, depth: 0.11 });

/** A flat arrow in the xy-plane pointing to +y: a shaft and a head, as triangles. */
function arrowGeometry(gl, length, width) {
  const s = width / 2;
  const headLength = length * 0.4;
  const y0 = -length / 2;
  const y1 = length / 2 - headLength;
  const y2 = length / 2;
  // prettier-ignore
  const position = new Float32Array([
    -s * 0.45, y0, 0,  s * 0.45, y0, 0,  s * 0.45, y1, 0,
    -s * 0.45, y0, 0,  s * 0.45, y1, 0,  -s * 0.45, y1, 0,
    -s, y1, 0,  s, y1, 0,  0, y2, 0,
  ]);
  const normal = new Float32Array(position.length);
  for (let i = 2; i < normal.length; i += 3) normal[i] = 1;
  return new Geometry(gl, { position: { size: 3, data: position }, normal: { size: 3, data: normal } });
}

/**
 * @param {any} gl
 * @returns {{ phone: Transform, screenUp: Transform }} `phone` takes the device's rotation;
 *   `screenUp` (the arrow's frame) the screen's turn about the device's z
 */
export function createPhone(gl) {
  const { width, height, depth } = PHONE;
  const phone = new Transform();
  const body = new Mesh(gl, { geometry: new Box(gl, { width, height, depth }), program: solidProgram(gl, { color: [0.2, 0.23, 0.3], ambient: 0.5 }) });
  body.setParent(phone);

  const front = depth / 2;
  const screen = new Mesh(gl, {
    geometry: new Plane(gl, { width: width * 0.88, height: height * 0.86 }),
    program: solidProgram(gl, { color: [0.62, 0.8, 0.98], ambient: 0.7 }),
  });
  screen.position.set(0, -height * 0.02, front + 0.004);
  screen.setParent(phone);

  const speaker = new Mesh(gl, {
    geometry: new Box(gl, { width: width * 0.3, height: height * 0.02, depth: 0.01 }),
    program: solidProgram(gl, { color: [0.08, 0.08, 0.1] }),
  });
  speaker.position.set(0, height * 0.46, front + 0.005);
  speaker.setParent(phone);

  const bump = new Mesh(gl, {
    geometry: new Box(gl, { width: width * 0.3, height: width * 0.3, depth: 0.05 }),
    program: solidProgram(gl, { color: [0.45, 0.47, 0.52] }),
  });
  bump.position.set(-width * 0.25, height * 0.36, -front - 0.025);
  bump.setParent(phone);

  const screenUp = new Transform();
  screenUp.position.set(0, -height * 0.02, front + 0.008);
  screenUp.setParent(phone);
  const arrow = new Mesh(gl, { geometry: arrowGeometry(gl, width * 0.7, width * 0.42), program: solidProgram(gl, { color: [0.85, 0.35, 0.05], ambient: 0.75 }) });
  arrow.setParent(screenUp);
  return { phone, screenUp };
}
