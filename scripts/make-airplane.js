#!/usr/bin/env node
// Builds the lesson's low-poly biplane from gyrogl's own primitives and affine transforms,
// and paints its texture atlas, both deterministically (no randomness, no dates):
//
//   node scripts/make-airplane.js      writes assets/airplane.json and assets/airplane.png
//
// Axes: nose towards +z, up +y, wings along x, bounding box centred on the origin and
// 2.5 units from nose to tail, so that yaw turns about y, pitch about x and roll about z.
// The JSON holds flat, non-indexed arrays: position (3 per vertex), normal (3), uv (2).
import { writeFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { dirname, resolve } from 'node:path';
import { PNG } from 'pngjs';
import { Mat3 } from '../src/math/Mat3.js';
import { Mat4 } from '../src/math/Mat4.js';
import { Vec3 } from '../src/math/Vec3.js';
import { Box } from '../src/extras/Box.js';
import { Cylinder } from '../src/extras/Cylinder.js';
import { Cone } from '../src/extras/Cone.js';
import { Sphere } from '../src/extras/Sphere.js';
import { Torus } from '../src/extras/Torus.js';

/** Side of the square texture atlas, in pixels. */
export const ATLAS_SIZE = 1024;
/** Nose-to-tail length of the finished model. */
export const LENGTH = 2.5;

// ---------------------------------------------------------------------------------------
// Atlas layout: rectangles in pixels, y downwards (row 0 is the top of the PNG).
// With the texture's default flipY, a pixel (px, py) is at uv (px / W, 1 - py / H).

const R = {
  fuselage: [0, 0, 1024, 320], // x: nose → tail, y: around the body
  wingTop: [0, 320, 1024, 192], // upper wing, top side: x: -x tip → +x tip, y: leading → trailing edge
  wingBottom: [0, 512, 1024, 192], // lower wing, bottom side
  wingPlain: [0, 704, 1024, 192], // the two inner wing surfaces
  tailplane: [0, 896, 256, 128],
  fin: [256, 896, 128, 128], // x: front → back, y: top → bottom
  blade: [384, 896, 128, 128], // x: across the blade, y: tip → root
  tyre: [512, 896, 128, 128], // x: around the wheel, y: around the tube
  disc: [640, 896, 128, 128], // a round plate: wheel hubs, engine front
  cowl: [768, 896, 128, 128], // x: front → back, y: around
};

// 32 x 32 solid swatches in the last 128 x 128 cell; surfaces of one colour map to a centre.
const SWATCH = {};
const SWATCH_COLOURS = {
  yellow: [240, 186, 38],
  cream: [236, 226, 198],
  red: [190, 38, 34],
  cockpit: [26, 23, 21],
  leather: [112, 62, 32],
  strut: [84, 64, 46],
  glass: [176, 204, 214],
  metal: [150, 152, 158],
  black: [30, 30, 32],
  wood: [136, 84, 42],
};
Object.keys(SWATCH_COLOURS).forEach((name, i) => {
  SWATCH[name] = [896 + (i % 4) * 32, 896 + Math.floor(i / 4) * 32, 32, 32];
});

const C = {
  ...SWATCH_COLOURS,
  yellowDark: [204, 150, 24],
  yellowLight: [250, 206, 84],
  creamDark: [196, 184, 154],
  creamLight: [246, 238, 214],
  redDark: [150, 26, 24],
  blue: [28, 58, 138],
  white: [244, 244, 238],
  woodDark: [104, 60, 28],
  woodLight: [164, 108, 58],
  tread: [62, 62, 66],
  hub: [176, 178, 182],
  hubDark: [96, 98, 104],
  ink: [30, 26, 24],
};

// Texels kept free at each region's edge so that filtering and mipmaps do not pull in a
// neighbour's colour.
const MARGIN = 4;

/**
 * Texture coordinates of a point of a region given in region-local (s, t) ∈ [0, 1]²,
 * s to the right and t downwards in the image.
 */
function atlasUv(rect, s, t) {
  const [x, y, w, h] = rect;
  const cs = Math.min(1, Math.max(0, s));
  const ct = Math.min(1, Math.max(0, t));
  const px = x + MARGIN + cs * (w - 2 * MARGIN);
  const py = y + MARGIN + ct * (h - 2 * MARGIN);
  return [px / ATLAS_SIZE, 1 - py / ATLAS_SIZE];
}

const solid = (name) => () => atlasUv(SWATCH[name], 0.5, 0.5);

// ---------------------------------------------------------------------------------------
// Geometry assembly.

const tmpP = /* @__PURE__ */ new Vec3();
const tmpN = /* @__PURE__ */ new Vec3();
const tmpA = /* @__PURE__ */ new Vec3();
const tmpB = /* @__PURE__ */ new Vec3();
const tmpF = /* @__PURE__ */ new Vec3();

/**
 * @typedef {object} LocalVertex what a uv mapper sees, in the primitive's own frame
 * @property {number[]} p position
 * @property {number[]} n normal
 * @property {number[]} uv the primitive's own uv
 * @property {number[]} face unit normal of the triangle (for picking a region per face)
 */

class Builder {
  constructor() {
    this.position = [];
    this.normal = [];
    this.uv = [];
    /** @type {{name: string, start: number, count: number}[]} vertex ranges per part */
    this.parts = [];
  }

  /**
   * Adds a primitive's triangles, transformed by `matrix`, as separate vertices.
   * @param {string} name part name
   * @param {import('../src/extras/Plane.js').PrimitiveData} data a builder's output
   * @param {Mat4} matrix local → model
   * @param {(v: LocalVertex) => number[]} mapUv atlas uv of a vertex
   */
  add(name, data, matrix, mapUv) {
    const normalMatrix = new Mat3().getNormalMatrix(matrix);
    // A mirroring matrix would turn the triangles inside out; swap two corners to undo it.
    const mirrored = matrix.determinant() < 0;
    const { position: P, normal: N, uv: U, index: I } = data;
    const start = this.position.length / 3;
    for (let t = 0; t < I.length; t += 3) {
      const a = I[t];
      const b = mirrored ? I[t + 2] : I[t + 1];
      const c = mirrored ? I[t + 1] : I[t + 2];
      tmpA.set(P[b * 3] - P[a * 3], P[b * 3 + 1] - P[a * 3 + 1], P[b * 3 + 2] - P[a * 3 + 2]);
      tmpB.set(P[c * 3] - P[a * 3], P[c * 3 + 1] - P[a * 3 + 1], P[c * 3 + 2] - P[a * 3 + 2]);
      tmpF.cross(tmpA, tmpB);
      if (tmpF.len() < 1e-12) continue; // the repeated apex of a cone
      tmpF.normalize();
      if (mirrored) tmpF.negate();
      const face = [tmpF[0], tmpF[1], tmpF[2]];
      for (const i of [a, b, c]) {
        const p = [P[i * 3], P[i * 3 + 1], P[i * 3 + 2]];
        const n = [N[i * 3], N[i * 3 + 1], N[i * 3 + 2]];
        tmpP.set(p[0], p[1], p[2]).applyMatrix4(matrix);
        tmpN.set(n[0], n[1], n[2]).applyMatrix3(normalMatrix).normalize();
        this.position.push(tmpP[0], tmpP[1], tmpP[2]);
        this.normal.push(tmpN[0], tmpN[1], tmpN[2]);
        this.uv.push(...mapUv({ p, n, uv: [U[i * 2], U[i * 2 + 1]], face }));
      }
    }
    this.parts.push({ name, start, count: this.position.length / 3 - start });
  }
}

/** `T(position) · R(axis, angle) · S(scale)` as a new Mat4. */
function trs(position, rotations = [], scale = [1, 1, 1]) {
  const m = new Mat4().translate(position);
  for (const [angle, axis] of rotations) m.rotate(angle, axis);
  return m.scale(scale);
}

/**
 * A matrix that takes a unit-height y-axis primitive (from y = -1/2 to +1/2) onto the
 * segment from `from` to `to`.
 */
function between(from, to) {
  const d = new Vec3(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
  const length = d.len();
  d.normalize();
  const mid = [(from[0] + to[0]) / 2, (from[1] + to[1]) / 2, (from[2] + to[2]) / 2];
  const m = new Mat4().translate(mid);
  // Rotate +y onto d about the axis y × d.
  const axis = new Vec3().cross(new Vec3(0, 1, 0), d);
  if (axis.len() > 1e-9) m.rotate(Math.acos(Math.min(1, Math.max(-1, d[1]))), axis);
  else if (d[1] < 0) m.rotate(Math.PI, [1, 0, 0]);
  return m.scale([1, length, 1]);
}

const deg = Math.PI / 180;
const X = [1, 0, 0];
const Y = [0, 1, 0];
const Z = [0, 0, 1];

// Design dimensions (before the final centring and scaling to LENGTH).
const D = {
  noseZ: 1.06, // front of the cowl
  cowlLength: 0.26,
  bodyR: 0.2,
  tailZ: -1.16,
  tailR: 0.045,
  joinZ: 0.05, // where the straight front body meets the tapering rear body
  upperY: 0.47,
  upperZ: 0.44,
  upperSpan: 2.7,
  upperChord: 0.5,
  lowerY: -0.14,
  lowerZ: 0.36,
  lowerSpan: 2.4,
  lowerChord: 0.45,
  wingThickness: 0.045,
  cockpitZ: -0.02,
  wheelX: 0.34,
  wheelY: -0.56,
  wheelZ: 0.56,
  tyreRadius: 0.1,
  tyreTube: 0.042,
};

/** Radius of the body at z (linear taper behind joinZ), before the x squeeze. */
function bodyRadius(z) {
  if (z >= D.joinZ) return D.bodyR;
  return D.bodyR + ((D.joinZ - z) / (D.joinZ - D.tailZ)) * (D.tailR - D.bodyR);
}

const BODY_SQUEEZE = 0.86; // the body is a little narrower than it is tall

// Fuselage uv: along = 0 at the nose, 1 at the tail; around from the cylinder's own u.
// The body is the cylinder turned by +90° about x, so its u = 0 is underneath, 0.25 at +x,
// 0.5 on top and 0.75 at -x; around = 1 - u puts +x at 0.75 and -x at 0.25.
function fuselageUv(zTop, zBottom) {
  return ({ p, uv, face }) => {
    if (Math.abs(face[1]) > 0.9) return atlasUv(SWATCH.cream, 0.5, 0.5); // end caps
    const z = zBottom + (p[1] + 0.5) * (zTop - zBottom); // p[1] ∈ [-1/2, 1/2] before scaling
    const along = (D.noseZ - z) / (D.noseZ - D.tailZ);
    return atlasUv(R.fuselage, along, 1 - uv[0]);
  };
}

/** A body section from z0 (front) to z1 (back) as a cylinder turned onto the z axis. */
function bodySection(b, name, z0, z1, options) {
  const data = Cylinder.build({
    radiusTop: bodyRadius(z0),
    radiusBottom: bodyRadius(z1),
    height: 1,
    radialSegments: 16,
    ...options,
  });
  // Local +y (the top ring) → +z: rotate +90° about x; stretch y to the section's length.
  const m = trs([0, 0, (z0 + z1) / 2], [[90 * deg, X]], [BODY_SQUEEZE, z0 - z1, 1]);
  b.add(name, data, m, fuselageUv(z0, z1));
}

function planarWing(regionFor) {
  return ({ p, face }, span, chord) => {
    const region = regionFor(face);
    if (!region) return atlasUv(SWATCH.yellow, 0.5, 0.5);
    return atlasUv(region, p[0] / span + 0.5, 0.5 - p[2] / chord);
  };
}

function wing(b, name, { y, z, span, chord, top, bottom }) {
  const data = Box.build({ width: span, height: D.wingThickness, depth: chord });
  const map = planarWing((face) => (face[1] > 0.5 ? top : face[1] < -0.5 ? bottom : null));
  b.add(name, data, trs([0, y, z]), (v) => map(v, span, chord));
}

function strut(b, name, from, to, radius = 0.014, swatch = 'strut') {
  const data = Cylinder.build({
    radiusTop: radius,
    radiusBottom: radius,
    height: 1,
    radialSegments: 6,
    openEnded: true,
  });
  b.add(name, data, between(from, to), solid(swatch));
}

/**
 * Builds the model.
 * @returns {{position: number[], normal: number[], uv: number[], parts: {name: string, start: number, count: number}[]}}
 *   unrounded flat arrays in model space, and each part's vertex range
 */
export function buildAirplaneGeometry() {
  const b = new Builder();

  // Fuselage: a straight front section behind the cowl, then a long taper to the tail.
  const cowlBack = D.noseZ - D.cowlLength;
  bodySection(b, 'fuselage', cowlBack, D.joinZ, { heightSegments: 2, openEnded: true });
  bodySection(b, 'fuselage', D.joinZ, D.tailZ, { heightSegments: 5 });

  // Engine cowl, slightly narrowing to the front, with a round front plate.
  {
    const data = Cylinder.build({
      radiusTop: 0.185,
      radiusBottom: D.bodyR + 0.012,
      height: 1,
      radialSegments: 16,
    });
    const m = trs(
      [0, 0, D.noseZ - D.cowlLength / 2],
      [[90 * deg, X]],
      [BODY_SQUEEZE + 0.03, D.cowlLength, 1],
    );
    b.add('cowl', data, m, ({ p, uv, face }) => {
      if (face[1] > 0.9) return atlasUv(R.disc, uv[0], 1 - uv[1]); // front plate
      if (face[1] < -0.9) return atlasUv(SWATCH.red, 0.5, 0.5);
      return atlasUv(R.cowl, 0.5 - p[1], 1 - uv[0]);
    });
  }

  // Spinner and a two-bladed propeller, slightly pitched, at the nose.
  const propZ = D.noseZ + 0.06;
  b.add(
    'spinner',
    Cone.build({ radius: 0.075, height: 0.17, radialSegments: 12 }),
    trs([0, 0, propZ + 0.07], [[90 * deg, X]]),
    solid('red'),
  );
  for (const side of [0, 1]) {
    const data = Box.build({ width: 0.075, height: 0.5, depth: 0.022 });
    // Blade along local y from the hub outwards, turned 18° about its own axis for pitch.
    const m = trs([0, 0, propZ], [[(side * 180 + 20) * deg, Z]])
      .translate([0, 0.29, 0])
      .rotate(18 * deg, Y);
    b.add('propeller', data, m, ({ p, face }) => {
      if (Math.abs(face[2]) < 0.5) return atlasUv(SWATCH.wood, 0.5, 0.5);
      return atlasUv(R.blade, p[0] / 0.075 + 0.5, 0.5 - p[1] / 0.5);
    });
  }

  // Wings: upper one a little forward of the lower (stagger) and wider.
  wing(b, 'upperWing', {
    y: D.upperY,
    z: D.upperZ,
    span: D.upperSpan,
    chord: D.upperChord,
    top: R.wingTop,
    bottom: R.wingPlain,
  });
  wing(b, 'lowerWing', {
    y: D.lowerY,
    z: D.lowerZ,
    span: D.lowerSpan,
    chord: D.lowerChord,
    top: R.wingPlain,
    bottom: R.wingBottom,
  });

  // Interplane struts (front and rear spar, each side), leaning forward with the stagger.
  const halfT = D.wingThickness / 2;
  for (const sx of [-1, 1]) {
    for (const spar of [0.28, -0.2]) {
      const x = sx * 0.95;
      strut(
        b,
        'struts',
        [x, D.lowerY + halfT, D.lowerZ + spar * D.lowerChord],
        [x, D.upperY - halfT, D.upperZ + spar * D.upperChord],
      );
    }
    // Cabane struts from the top of the body to the centre of the upper wing.
    for (const spar of [0.26, -0.18]) {
      const z = D.upperZ + spar * D.upperChord;
      strut(b, 'struts', [sx * 0.09, bodyRadius(z) * 0.9, z - 0.04], [sx * 0.2, D.upperY - halfT, z]);
    }
    // Flying wires: thin diagonals between the interplane struts.
    const front = 0.28;
    const rear = -0.2;
    strut(
      b,
      'wires',
      [sx * 0.95, D.lowerY + halfT, D.lowerZ + front * D.lowerChord],
      [sx * 0.95, D.upperY - halfT, D.upperZ + rear * D.upperChord],
      0.004,
      'black',
    );
    strut(
      b,
      'wires',
      [sx * 0.12, D.lowerY + halfT, D.lowerZ],
      [sx * 0.95, D.upperY - halfT, D.upperZ + front * D.upperChord],
      0.004,
      'black',
    );
  }

  // Tailplane and a fin whose top is swept back (a shear, z' = z - 0.45 y).
  const tailplaneZ = D.tailZ + 0.2;
  {
    const span = 0.9;
    const chord = 0.3;
    const data = Box.build({ width: span, height: 0.025, depth: chord });
    b.add('tailplane', data, trs([0, 0.03, tailplaneZ]), ({ p, face }) => {
      if (Math.abs(face[1]) < 0.5) return atlasUv(SWATCH.yellow, 0.5, 0.5);
      return atlasUv(R.tailplane, p[0] / span + 0.5, 0.5 - p[2] / chord);
    });
  }
  {
    const height = 0.34;
    const chord = 0.32;
    const data = Box.build({ width: 0.026, height, depth: chord });
    // Column-major: element 6 is column 1 (y), row 2 (z), so z' = z - 0.45 y.
    const shear = new Mat4(1, 0, 0, 0, 0, 1, -0.45, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    const m = new Mat4().translate([0, 0.03 + height / 2, D.tailZ + chord / 2 - 0.02]).multiply(shear);
    b.add('fin', data, m, ({ p, face }) => {
      if (Math.abs(face[0]) < 0.5) return atlasUv(SWATCH.cream, 0.5, 0.5);
      return atlasUv(R.fin, 0.5 - p[2] / chord, 0.5 - p[1] / height);
    });
  }

  // Landing gear: two wheels (tyre torus + hub), an axle, V legs, a tail skid.
  for (const sx of [-1, 1]) {
    const centre = [sx * D.wheelX, D.wheelY, D.wheelZ];
    // The torus's axis is z; turn it onto x.
    const tyre = Torus.build({
      radius: D.tyreRadius,
      tube: D.tyreTube,
      radialSegments: 8,
      tubularSegments: 18,
    });
    b.add('wheels', tyre, trs(centre, [[90 * deg, Y]]), ({ uv }) => atlasUv(R.tyre, uv[0], uv[1]));
    const hub = Cylinder.build({
      radiusTop: D.tyreRadius - 0.01,
      radiusBottom: D.tyreRadius - 0.01,
      height: 0.05,
      radialSegments: 12,
    });
    b.add('wheels', hub, trs(centre, [[90 * deg, Z]]), ({ uv, face }) =>
      Math.abs(face[1]) > 0.9 ? atlasUv(R.disc, uv[0], 1 - uv[1]) : atlasUv(SWATCH.metal, 0.5, 0.5),
    );
    const top = -bodyRadius(0.5) * 0.8;
    strut(b, 'gear', centre, [sx * 0.1, top, D.wheelZ + 0.16], 0.016, 'metal');
    strut(b, 'gear', centre, [sx * 0.1, top, D.wheelZ - 0.34], 0.016, 'metal');
  }
  strut(b, 'gear', [-D.wheelX, D.wheelY, D.wheelZ], [D.wheelX, D.wheelY, D.wheelZ], 0.012, 'metal');
  strut(
    b,
    'gear',
    [0, -bodyRadius(D.tailZ + 0.15) * 0.7, D.tailZ + 0.15],
    [0, -0.19, D.tailZ - 0.01],
    0.012,
    'metal',
  );

  // Open cockpit: a dark well ringed by a leather coaming, a pilot and a small windscreen.
  {
    const rTop = bodyRadius(D.cockpitZ);
    const well = Cylinder.build({ radiusTop: 0.105, radiusBottom: 0.105, height: 0.05, radialSegments: 16 });
    b.add('cockpit', well, trs([0, rTop - 0.012, D.cockpitZ], [], [1, 1, 1.3]), solid('cockpit'));
    const ring = Torus.build({ radius: 0.115, tube: 0.02, radialSegments: 6, tubularSegments: 20 });
    b.add(
      'cockpit',
      ring,
      trs([0, rTop + 0.012, D.cockpitZ], [[-90 * deg, X]], [1, 1.3, 1]),
      solid('leather'),
    );
    // The pilot's leather-helmeted head shows which way is up from any side.
    const head = Sphere.build({ radius: 0.058, widthSegments: 10, heightSegments: 6 });
    b.add('cockpit', head, trs([0, rTop + 0.055, D.cockpitZ - 0.02]), solid('leather'));
    const screen = Box.build({ width: 0.16, height: 0.09, depth: 0.006 });
    b.add('cockpit', screen, trs([0, rTop + 0.05, D.cockpitZ + 0.18], [[-28 * deg, X]]), solid('glass'));
  }

  return { position: b.position, normal: b.normal, uv: b.uv, parts: b.parts };
}

// ---------------------------------------------------------------------------------------
// Painting.

class Canvas {
  constructor(width, height) {
    this.width = width;
    this.height = height;
    this.data = new Uint8Array(width * height * 4);
  }

  /** Blends colour c into pixel (x, y) with coverage a ∈ [0, 1]. */
  blend(x, y, c, a = 1) {
    if (x < 0 || y < 0 || x >= this.width || y >= this.height || a <= 0) return;
    const i = (y * this.width + x) * 4;
    const d = this.data;
    d[i] = Math.round(d[i] * (1 - a) + c[0] * a);
    d[i + 1] = Math.round(d[i + 1] * (1 - a) + c[1] * a);
    d[i + 2] = Math.round(d[i + 2] * (1 - a) + c[2] * a);
    d[i + 3] = 255;
  }

  rect(x, y, w, h, c) {
    for (let py = Math.max(0, Math.round(y)); py < Math.min(this.height, Math.round(y + h)); py++) {
      for (let px = Math.max(0, Math.round(x)); px < Math.min(this.width, Math.round(x + w)); px++)
        this.blend(px, py, c);
    }
  }

  /**
   * Fills the pixels of the box [x0, x1) × [y0, y1) whose sample points satisfy `inside`,
   * with 4 × 4 supersampling for smooth edges.
   */
  shape(x0, y0, x1, y1, c, inside) {
    for (let py = Math.floor(y0); py < Math.ceil(y1); py++) {
      for (let px = Math.floor(x0); px < Math.ceil(x1); px++) {
        let hits = 0;
        for (let j = 0; j < 4; j++)
          for (let i = 0; i < 4; i++) if (inside(px + (i + 0.5) / 4, py + (j + 0.5) / 4)) hits++;
        this.blend(px, py, c, hits / 16);
      }
    }
  }

  disc(cx, cy, r, c) {
    this.shape(
      cx - r - 1,
      cy - r - 1,
      cx + r + 1,
      cy + r + 1,
      c,
      (x, y) => (x - cx) ** 2 + (y - cy) ** 2 <= r * r,
    );
  }

  /** A stroked polyline with round ends, width w. */
  stroke(points, w, c) {
    const xs = points.map((p) => p[0]);
    const ys = points.map((p) => p[1]);
    const h = w / 2;
    this.shape(
      Math.min(...xs) - h - 1,
      Math.min(...ys) - h - 1,
      Math.max(...xs) + h + 1,
      Math.max(...ys) + h + 1,
      c,
      (x, y) => {
        for (let k = 0; k + 1 < points.length; k++)
          if (segmentDistance(x, y, points[k], points[k + 1]) <= h) return true;
        return points.length === 1 && Math.hypot(x - points[0][0], y - points[0][1]) <= h;
      },
    );
  }
}

function segmentDistance(x, y, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.min(1, Math.max(0, ((x - a[0]) * dx + (y - a[1]) * dy) / len2)) : 0;
  return Math.hypot(x - a[0] - t * dx, y - a[1] - t * dy);
}

/** The strokes of the digit 2 in a unit box (x right, y down). */
function digitTwo() {
  const pts = [];
  // upper bowl: a half circle from the left, over the top, to the right
  for (let k = 0; k <= 12; k++) {
    const a = Math.PI + (k / 12) * Math.PI * 0.95;
    pts.push([0.5 + 0.38 * Math.cos(a), 0.32 + 0.27 * Math.sin(a)]);
  }
  pts.push([0.12, 0.92], [0.92, 0.92]);
  return pts;
}

/**
 * Draws "22" with its top-left at (x, y), each digit w × h; `turned` rotates it by 180°
 * about its centre (for the side of the body where the image runs the other way).
 */
function number22(cv, x, y, w, h, stroke, colour, turned) {
  const gap = w * 0.3;
  const total = 2 * w + gap;
  for (const k of [0, 1]) {
    const pts = digitTwo().map(([u, v]) => {
      let px = x + k * (w + gap) + u * w;
      let py = y + v * h;
      if (turned) {
        px = 2 * x + total - px;
        py = 2 * y + h - py;
      }
      return [px, py];
    });
    cv.stroke(pts, stroke, colour);
  }
}

function roundel(cv, cx, cy, r) {
  cv.disc(cx, cy, r + 3, C.white); // thin white outline reads well on yellow
  cv.disc(cx, cy, r, C.blue);
  cv.disc(cx, cy, r * 0.66, C.white);
  cv.disc(cx, cy, r * 0.33, C.red);
}

function paintWing(cv, rect, span, chord, roundels) {
  const [x0, y0, w, h] = rect;
  cv.rect(x0, y0, w, h, C.yellow);
  // leading edge plywood band, a shade lighter
  cv.rect(x0, y0, w, h * 0.14, C.yellowLight);
  // ribs every ~0.12 units of span
  const ribs = Math.round(span / 0.12);
  for (let k = 1; k < ribs; k++) cv.rect(x0 + (k * w) / ribs - 1, y0 + h * 0.14, 2, h * 0.86, C.yellowDark);
  // spar lines
  cv.rect(x0, y0 + h * 0.14 - 1, w, 2, C.yellowDark);
  // ailerons at the outer trailing edge, outlined
  const hinge = y0 + h * 0.74;
  for (const [a, b] of [
    [0.015, 0.33],
    [0.67, 0.985],
  ]) {
    cv.rect(x0 + a * w, hinge - 1.5, (b - a) * w, 3, C.ink);
    cv.rect(x0 + a * w - 1.5, hinge, 3, y0 + h - hinge - MARGIN, C.ink);
    cv.rect(x0 + b * w - 1.5, hinge, 3, y0 + h - hinge - MARGIN, C.ink);
  }
  // a black edge just inside the margin so the outline reads from afar
  cv.rect(x0, y0 + h - MARGIN - 3, w, 3 + MARGIN, C.yellowDark);
  if (roundels) {
    const r = (h - 2 * MARGIN) * 0.36;
    for (const s of [0.17, 0.83]) roundel(cv, x0 + s * w, y0 + h * 0.5, r);
  }
  void chord;
}

/**
 * Paints the atlas.
 * @returns {Canvas}
 */
function paintAtlas() {
  const cv = new Canvas(ATLAS_SIZE, ATLAS_SIZE);
  cv.rect(0, 0, ATLAS_SIZE, ATLAS_SIZE, C.metal); // opaque everywhere, also in unused corners

  // Fuselage: x = nose → tail, y = around (0 and 1 underneath, 0.25 the -x side,
  // 0.5 the top, 0.75 the +x side).
  {
    const [x0, y0, w, h] = R.fuselage;
    const at = (z) => x0 + MARGIN + ((D.noseZ - z) / (D.noseZ - D.tailZ)) * (w - 2 * MARGIN);
    const around = (f) => y0 + MARGIN + f * (h - 2 * MARGIN);
    cv.rect(x0, y0, w, h, C.cream);
    // a darker varnished top decking
    cv.rect(x0, around(0.42), w, around(0.58) - around(0.42), C.creamDark);
    // red cheat lines along both sides, and a red nose band
    for (const side of [0.25, 0.75]) {
      const centre = around(side + (side < 0.5 ? 0.07 : -0.07));
      cv.rect(x0, centre - 7, w, 14, C.red);
      cv.rect(x0, centre - 9, w, 2, C.redDark);
      cv.rect(x0, centre + 7, w, 2, C.redDark);
    }
    cv.rect(x0, y0, at(D.noseZ - 0.14) - x0, h, C.red);
    // panel lines around the body
    for (const z of [0.72, 0.52, 0.3, 0.12, -0.2, -0.45, -0.7, -0.92])
      cv.rect(at(z) - 1, y0, 2, h, C.creamDark);
    // longitudinal stringer lines at the edges of the top decking
    cv.rect(x0, around(0.42) - 1, w, 2, C.creamDark);
    cv.rect(x0, around(0.58) - 1, w, 2, C.creamDark);
    // the number, behind the cockpit, upright on each side
    const digitW = 34;
    const digitH = 52;
    const nx = at(-0.3);
    number22(cv, nx, around(0.75 - 0.035) - digitH / 2 - 8, digitW, digitH, 9, C.ink, false);
    number22(cv, nx, around(0.25 + 0.035) - digitH / 2 + 8, digitW, digitH, 9, C.ink, true);
    // small access hatch outline on both sides
    for (const side of [0.25, 0.75]) {
      const cy = around(side);
      cv.rect(at(0.42), cy - 18, 2, 36, C.creamDark);
      cv.rect(at(0.3), cy - 18, 2, 36, C.creamDark);
    }
  }

  paintWing(cv, R.wingTop, D.upperSpan, D.upperChord, true);
  paintWing(cv, R.wingBottom, D.lowerSpan, D.lowerChord, true);
  paintWing(cv, R.wingPlain, D.upperSpan, D.upperChord, false);

  // Tailplane: yellow with ribs and an elevator hinge line.
  {
    const [x0, y0, w, h] = R.tailplane;
    cv.rect(x0, y0, w, h, C.yellow);
    cv.rect(x0, y0, w, h * 0.15, C.yellowLight);
    for (let k = 1; k < 8; k++) cv.rect(x0 + (k * w) / 8 - 1, y0 + h * 0.15, 2, h * 0.85, C.yellowDark);
    cv.rect(x0, y0 + h * 0.62 - 1.5, w, 3, C.ink);
    cv.rect(x0 + w / 2 - 1.5, y0 + h * 0.62, 3, h * 0.38, C.ink);
  }

  // Fin: cream in front, rudder stripes blue, white, red from the hinge back.
  {
    const [x0, y0, w, h] = R.fin;
    cv.rect(x0, y0, w, h, C.cream);
    const hinge = 0.42;
    const stripe = (1 - hinge) / 3;
    [C.blue, C.white, C.red].forEach((c, k) =>
      cv.rect(x0 + (hinge + k * stripe) * w, y0, stripe * w + 1, h, c),
    );
    cv.rect(x0 + hinge * w - 1.5, y0, 3, h, C.ink);
    for (let k = 1; k < 4; k++) cv.rect(x0, y0 + (k * h) / 4 - 1, hinge * w, 2, C.creamDark);
  }

  // Propeller blade: wood with grain along the blade and yellow tips.
  {
    const [x0, y0, w, h] = R.blade;
    cv.rect(x0, y0, w, h, C.wood);
    for (let k = 0; k < 9; k++) {
      const x = x0 + 10 + k * 13 + 3 * Math.sin(k * 1.7);
      cv.rect(x, y0, 3, h, k % 2 ? C.woodDark : C.woodLight);
    }
    cv.rect(x0, y0, w, h * 0.13, C.yellow);
    cv.rect(x0, y0 + h * 0.13, w, 2, C.ink);
  }

  // Tyre: black, with tread grooves on the outside (y near 0 and 1) and a sidewall ring.
  {
    const [x0, y0, w, h] = R.tyre;
    cv.rect(x0, y0, w, h, C.black);
    for (const f of [0.06, 0.94]) cv.rect(x0, y0 + f * h - 1.5, w, 3, C.tread);
    for (const f of [0.24, 0.76]) cv.rect(x0, y0 + f * h - 1, w, 2, C.tread);
    for (let k = 0; k < 18; k++) {
      cv.rect(x0 + (k * w) / 18, y0, 2, h * 0.1, C.tread);
      cv.rect(x0 + (k * w) / 18, y0 + h * 0.9, 2, h * 0.1, C.tread);
    }
  }

  // Round plate: grey with a dark rim, a dark centre and five bolts.
  {
    const [x0, y0, w, h] = R.disc;
    cv.rect(x0, y0, w, h, C.hubDark);
    const cx = x0 + w / 2;
    const cy = y0 + h / 2;
    const r = w / 2 - MARGIN;
    cv.disc(cx, cy, r * 0.88, C.hub);
    cv.disc(cx, cy, r * 0.3, C.hubDark);
    cv.disc(cx, cy, r * 0.16, C.ink);
    for (let k = 0; k < 5; k++) {
      const a = (k / 5) * Math.PI * 2;
      cv.disc(cx + r * 0.55 * Math.cos(a), cy + r * 0.55 * Math.sin(a), 4, C.hubDark);
    }
  }

  // Cowl: red metal with cooling louvers, a polished front lip.
  {
    const [x0, y0, w, h] = R.cowl;
    cv.rect(x0, y0, w, h, C.red);
    cv.rect(x0, y0, w * 0.12, h, C.metal);
    for (let k = 0; k < 8; k++) cv.rect(x0 + w * 0.45, y0 + 8 + k * 15, w * 0.35, 3, C.redDark);
  }

  for (const [name, rect] of Object.entries(SWATCH))
    cv.rect(rect[0], rect[1], rect[2], rect[3], SWATCH_COLOURS[name]);
  return cv;
}

// ---------------------------------------------------------------------------------------
// Output.

const round5 = (v) => {
  const r = Math.round(v * 1e5) / 1e5;
  return r === 0 ? 0 : r; // no "-0"
};

/**
 * Builds the airplane and its texture.
 * @returns {{json: Buffer, png: Buffer, vertexCount: number, parts: {name: string, start: number, count: number}[]}}
 *   the bytes of assets/airplane.json and assets/airplane.png, and each part's vertex range
 */
export function makeAirplane() {
  const g = buildAirplaneGeometry();
  // Centre the bounding box on the origin and scale to LENGTH from nose to tail.
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < g.position.length; i++) {
    const k = i % 3;
    min[k] = Math.min(min[k], g.position[i]);
    max[k] = Math.max(max[k], g.position[i]);
  }
  const s = LENGTH / (max[2] - min[2]);
  const position = g.position.map((v, i) => round5((v - (min[i % 3] + max[i % 3]) / 2) * s));
  const normal = g.normal.map(round5);
  const uv = g.uv.map(round5);
  const json = Buffer.from(JSON.stringify({ position, normal, uv }) + '\n');

  const cv = paintAtlas();
  const png = new PNG({ width: cv.width, height: cv.height });
  png.data = Buffer.from(cv.data);
  const pngBytes = PNG.sync.write(png, { deflateLevel: 9, filterType: -1 });
  return { json, png: pngBytes, vertexCount: position.length / 3, parts: g.parts };
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const { json, png, vertexCount } = makeAirplane();
  writeFileSync(resolve(root, 'assets/airplane.json'), json);
  writeFileSync(resolve(root, 'assets/airplane.png'), png);
  console.log(
    `assets/airplane.json: ${vertexCount} vertices, ${json.length} bytes; assets/airplane.png: ${png.length} bytes`,
  );
}
