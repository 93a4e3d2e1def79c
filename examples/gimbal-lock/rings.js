// A three-ring gimbal built from the scene graph: a fixed stand, an outer ring that turns
// about the first axis of the Euler sequence, a middle ring hung inside it on the second
// axis, an inner ring hung inside that on the third axis, and a mount for the airplane.
// Because each ring is the child of the previous one, the mount's world rotation is the
// intrinsic product R_a(θ0) · R_b(θ1) · R_c(θ2) — the Euler angles, built physically.
import { Transform, Mesh, Program, Torus, Cylinder } from '../../src/index.js';
import { NORMAL_VERTEX, LIT_INPUTS } from '../common/shaders.js';

/** Axis colours, as the axes helper draws them: x red, y green, z blue (CSS in demo.css). */
export const AXIS_HEX = ['#d43c3c', '#2f9e44', '#2f6fd6'];
const AXIS_RGB = AXIS_HEX.map((h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255));
const STAND_RGB = [0.55, 0.58, 0.64];
const UNIT = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

const VERTEX = NORMAL_VERTEX;

const FRAGMENT =
  LIT_INPUTS +
  /* glsl */ `
uniform vec3 uColor;
void main() {
  // The same light as the airplane's (LIT_INPUTS), in view space.
  vec3 n = normalize(vNormal);
  vec3 light = normalize(LIGHT);
  float diffuse = max(dot(n, light), 0.0);
  float rim = pow(1.0 - abs(n.z), 2.0) * 0.15;
  gl_FragColor = vec4(uColor * (0.5 + 0.5 * diffuse) + rim, 1.0);
}
`;

/** Axis letter or index → index 0..2. */
function axisIndex(a) {
  return typeof a === 'number' ? a : 'xyz'.indexOf(a.toLowerCase());
}

const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/**
 * Sets q (a Quat) to the rotation whose matrix has columns X, Y = Z × X, Z: it takes local
 * +x to X and local +z to Z (X ⟂ Z, unit).
 */
function orientXZ(q, X, Z) {
  q.fromMatrix3([...X, ...cross(Z, X), ...Z]);
}

/** Sets q to a rotation taking local +y (a Cylinder's axis) to Y (unit), +z to Z (⟂ Y). */
function orientYZ(q, Y, Z) {
  q.fromMatrix3([...cross(Y, Z), ...Y, ...Z]);
}

/**
 * Builds the gimbal. Call `configure(seq)` before first use and whenever the order changes,
 * then `setAngles(angles)` for every pose.
 * @param {any} gl the renderer's context
 * @param {{ radii?: number[], tube?: number }} [options] ring radii outer → inner, tube radius
 */
export function createGimbal(gl, { radii = [3, 2.55, 2.1], tube = 0.07 } = {}) {
  const root = new Transform();
  const standRadius = radii[0] + 0.5;
  const program = (rgb) => new Program(gl, { vertex: VERTEX, fragment: FRAGMENT, uniforms: { uColor: { value: rgb.slice() } } });
  const pinGeometry = new Cylinder(gl, { radiusTop: 0.045, radiusBottom: 0.045, height: 1, radialSegments: 12 });

  // The stand: a grey half ring with two pins holding the outer ring on the first axis.
  const stand = new Transform();
  stand.setParent(root);
  const standArc = new Mesh(gl, {
    geometry: new Torus(gl, { radius: standRadius, tube: tube * 0.8, radialSegments: 10, tubularSegments: 48, arc: Math.PI }),
    program: program(STAND_RGB),
  });
  standArc.setParent(stand);
  const standPins = makePins(program(STAND_RGB), standRadius, radii[0]);
  standPins.setParent(stand);

  const nodes = [];
  const rings = [];
  const pins = [];
  let parent = root;
  for (let k = 0; k < 3; k++) {
    const node = new Transform();
    node.setParent(parent);
    const ring = new Mesh(gl, {
      geometry: new Torus(gl, { radius: radii[k], tube, radialSegments: 12, tubularSegments: 96 }),
      program: program(AXIS_RGB[0]),
    });
    ring.setParent(node);
    nodes.push(node);
    rings.push(ring);
    // Pins carrying the next ring: on the next axis, from this ring in to the next one.
    if (k < 2) {
      const p = makePins(program(AXIS_RGB[0]), radii[k], radii[k + 1]);
      p.setParent(node);
      pins.push(p);
    }
    parent = node;
  }
  const mount = new Transform();
  mount.setParent(nodes[2]);

  /** Two pins on the local y axis between radius `outer` and radius `inner`. */
  function makePins(prog, outer, inner) {
    const group = new Transform();
    for (const sign of [1, -1]) {
      const pin = new Mesh(gl, { geometry: pinGeometry, program: prog });
      pin.scale.set(1, outer - inner + 2 * tube, 1);
      pin.position.set(0, (sign * (outer + inner)) / 2, 0);
      pin.setParent(group);
    }
    return group;
  }

  let axes = [1, 0, 2];

  /**
   * Sets which coordinate axis each ring turns about, and orients the rings as in a real
   * gimbal: ring k lies in the plane of its own axis and the next ring's axis (the inner
   * ring: its own axis and the first axis), so that its pins sit on the ring. At zero angles
   * the three rings are mutually perpendicular.
   * @param {string} seq a Tait-Bryan intrinsic sequence such as 'YXZ'
   */
  function configure(seq) {
    axes = [0, 1, 2].map((i) => axisIndex(seq[i]));
    const [a0, a1, a2] = axes;
    // The normal of ring k is the axis NOT in its plane.
    const normals = [a2, a0, a1];
    for (let k = 0; k < 3; k++) {
      rings[k].program.uniforms.uColor.value = AXIS_RGB[axes[k]].slice();
    }
    for (let k = 0; k < 3; k++) orientXZ(rings[k].quaternion, UNIT[axes[k]], UNIT[normals[k]]);
    // stand pins on the first axis; ring k's pins carry ring k+1 on axis a_{k+1}
    orientYZ(standPins.quaternion, UNIT[a0], UNIT[a1]);
    for (let k = 0; k < 2; k++) {
      orientYZ(pins[k].quaternion, UNIT[axes[k + 1]], UNIT[normals[k]]);
      for (const pin of pins[k].children) pin.program.uniforms.uColor.value = AXIS_RGB[axes[k + 1]].slice();
    }
    // The stand's half ring (built from +x through +y to -x) has its ends on ±(first axis)
    // and its normal on the second axis; with +y = -(third axis) it bows away from the
    // default camera for the lesson's order, holding the pins without hiding the rings.
    const X = UNIT[a0];
    const Y = UNIT[a2].map((v) => -v);
    orientXZ(standArc.quaternion, X, cross(X, Y));
  }

  /**
   * Turns the rings: outer by angles[0] about its axis, middle by angles[1], inner by angles[2].
   * @param {ArrayLike<number>} angles radians, in the letter order of the sequence
   */
  function setAngles(angles) {
    for (let k = 0; k < 3; k++) nodes[k].quaternion.fromAxisAngle(UNIT[axes[k]], angles[k]);
    root.updateMatrixWorld(true);
  }

  /**
   * The world direction of each ring's axis, read back from the scene graph: ring k turns
   * about local axis a_k, whose world direction is the world matrix of node k times e_{a_k}.
   * @returns {number[][]} three unit 3-vectors
   */
  function worldAxes() {
    return [0, 1, 2].map((k) => {
      const m = nodes[k].worldMatrix;
      const c = axes[k] * 4;
      return [m[c], m[c + 1], m[c + 2]];
    });
  }

  return { root, nodes, rings, mount, stand, configure, setAngles, worldAxes, get axes() { return axes.slice(); } };
}
