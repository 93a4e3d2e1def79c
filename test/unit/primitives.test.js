// Primitives: each static builder against OGL 1.0.11's geometry for the same options (the
// oracle), plus geometric properties checked from the positions alone.
import { describe, it, expect } from 'vitest';
import { ConeGeometry } from 'three';
import { Plane as OglPlane } from 'ogl/src/extras/Plane.js';
import { Box as OglBox } from 'ogl/src/extras/Box.js';
import { Sphere as OglSphere } from 'ogl/src/extras/Sphere.js';
import { Cylinder as OglCylinder } from 'ogl/src/extras/Cylinder.js';
import { Torus as OglTorus } from 'ogl/src/extras/Torus.js';
import { Plane } from '../../src/extras/Plane.js';
import { Box } from '../../src/extras/Box.js';
import { Sphere } from '../../src/extras/Sphere.js';
import { Cylinder } from '../../src/extras/Cylinder.js';
import { Cone } from '../../src/extras/Cone.js';
import { Torus } from '../../src/extras/Torus.js';
import { Geometry } from '../../src/core/Geometry.js';
import { stubGl } from './helpers/stubGl.js';

function oglData(Ctor, options) {
  const g = new Ctor(stubGl(), options);
  const a = g.attributes;
  return { position: a.position.data, normal: a.normal.data, uv: a.uv.data, index: a.index.data };
}

// OGL pads some index arrays with zeros (triangles it skipped); those draw nothing.
function realTriangles(index) {
  const out = [];
  for (let i = 0; i < index.length; i += 3) {
    if (index[i] === 0 && index[i + 1] === 0 && index[i + 2] === 0) continue;
    out.push(index[i], index[i + 1], index[i + 2]);
  }
  return out;
}

function expectClose(actual, expected, tol, label) {
  expect(actual.length, `${label} length`).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    if (Math.abs(actual[i] - expected[i]) > tol) {
      throw new Error(`${label}[${i}] = ${actual[i]}, OGL has ${expected[i]}`);
    }
  }
}

function expectSameAsOgl(ours, theirs) {
  expectClose(ours.position, theirs.position, 1e-6, 'position');
  expectClose(ours.normal, theirs.normal, 1e-6, 'normal');
  expectClose(ours.uv, theirs.uv, 1e-6, 'uv');
  expect(Array.from(ours.index)).toEqual(realTriangles(theirs.index));
}

const sub = (p, i, j) => [p[j * 3] - p[i * 3], p[j * 3 + 1] - p[i * 3 + 1], p[j * 3 + 2] - p[i * 3 + 2]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Checks that hold for every primitive; returns the number of non-degenerate triangles. */
function checkWellFormed(data, { convexCentre = null } = {}) {
  const { position, normal, uv, index } = data;
  const n = position.length / 3;
  expect(normal.length).toBe(n * 3);
  expect(uv.length).toBe(n * 2);
  expect(index.length % 3).toBe(0);
  expect(index instanceof (n > 65536 ? Uint32Array : Uint16Array)).toBe(true);
  for (let i = 0; i < n; i++) {
    const len = Math.hypot(normal[i * 3], normal[i * 3 + 1], normal[i * 3 + 2]);
    if (Math.abs(len - 1) > 1e-6) throw new Error(`normal ${i} has length ${len}`);
  }
  for (let i = 0; i < uv.length; i++) {
    if (!(uv[i] >= 0 && uv[i] <= 1)) throw new Error(`uv[${i}] = ${uv[i]} is outside [0, 1]`);
  }
  let real = 0;
  for (let t = 0; t < index.length; t += 3) {
    const [a, b, c] = [index[t], index[t + 1], index[t + 2]];
    for (const v of [a, b, c]) if (!(v < n)) throw new Error(`index[${t}] = ${v} >= ${n}`);
    const face = cross(sub(position, a, b), sub(position, a, c));
    const area2 = Math.hypot(...face);
    if (area2 < 1e-9) continue; // the repeated apex of a cone
    real++;
    const sumNormal = [0, 1, 2].map((k) => normal[a * 3 + k] + normal[b * 3 + k] + normal[c * 3 + k]);
    if (!(dot(face, sumNormal) > 0))
      throw new Error(`triangle ${t / 3} (${a}, ${b}, ${c}) is wound against its normals`);
    if (convexCentre) {
      // Independent of the normal data: a convex solid's faces face away from its centre.
      const centroid = [0, 1, 2].map(
        (k) => (position[a * 3 + k] + position[b * 3 + k] + position[c * 3 + k]) / 3 - convexCentre[k],
      );
      if (!(dot(face, centroid) > 0)) throw new Error(`triangle ${t / 3} faces inwards`);
    }
  }
  return real;
}

/** One test a case of `cases`: `Ours.build(options)` against OGL's `Theirs` for the same options. */
function itMatchesOgl(cases, Ours, Theirs) {
  it.each(cases)('matches OGL for %o', (options) => {
    expectSameAsOgl(Ours.build(options), oglData(Theirs, options));
  });
}

describe('Plane', () => {
  const cases = [
    {},
    { width: 2, height: 3 },
    { width: 1.5, height: 0.5, widthSegments: 4, heightSegments: 3 },
    { widthSegments: 7, heightSegments: 1 },
  ];
  itMatchesOgl(cases, Plane, OglPlane);
  it('is well formed, faces +z, spans width × height', () => {
    const d = Plane.build({ width: 2, height: 3, widthSegments: 3, heightSegments: 2 });
    expect(checkWellFormed(d)).toBe(12);
    for (let i = 0; i < d.position.length / 3; i++) {
      expect(d.position[i * 3 + 2]).toBe(0);
      expect([d.normal[i * 3], d.normal[i * 3 + 1], d.normal[i * 3 + 2]]).toEqual([0, 0, 1]);
    }
    expect(Math.max(...d.position.filter((_, i) => i % 3 === 0))).toBeCloseTo(1, 6);
    expect(Math.min(...d.position.filter((_, i) => i % 3 === 1))).toBeCloseTo(-1.5, 6);
    // uv (0, 1) is the top-left corner.
    expect([d.position[0], d.position[1], d.uv[0], d.uv[1]]).toEqual([-1, 1.5, 0, 1]);
  });
  it('buildPlane writes at the given vertex and quad offsets as OGL', () => {
    const mk = () => ({
      p: new Float32Array(60),
      n: new Float32Array(60),
      t: new Float32Array(40),
      i: new Uint16Array(30),
    });
    const ours = mk();
    const theirs = mk();
    const args = [2, 1, -3, 2, 1, 2, 0, 1, -1, 1, 3, 2];
    Plane.buildPlane(ours.p, ours.n, ours.t, ours.i, ...args);
    OglPlane.buildPlane(theirs.p, theirs.n, theirs.t, theirs.i, ...args);
    expect(Array.from(ours.p)).toEqual(Array.from(theirs.p));
    expect(Array.from(ours.n)).toEqual(Array.from(theirs.n));
    expect(Array.from(ours.t)).toEqual(Array.from(theirs.t));
    expect(Array.from(ours.i)).toEqual(Array.from(theirs.i));
  });
  it('switches to Uint32 indices above 65536 vertices', () => {
    const d = Plane.build({ widthSegments: 300, heightSegments: 300 });
    expect(d.index).toBeInstanceOf(Uint32Array);
    expect(Math.max(...d.index.subarray(d.index.length - 6))).toBe(301 * 301 - 1);
    expect(Plane.build({ widthSegments: 255, heightSegments: 255 }).index).toBeInstanceOf(Uint16Array);
  });
});

describe('Box', () => {
  const cases = [
    {},
    { width: 2, height: 0.1, depth: 0.5 },
    { width: 1, height: 2, depth: 3, widthSegments: 2, heightSegments: 3, depthSegments: 4 },
    { widthSegments: 1, heightSegments: 1, depthSegments: 5 },
  ];
  itMatchesOgl(cases, Box, OglBox);
  it.each(cases)('is a closed box with outward faces for %o', (options) => {
    const d = Box.build(options);
    checkWellFormed(d, { convexCentre: [0, 0, 0] });
    const half = [(options.width ?? 1) / 2, (options.height ?? 1) / 2, (options.depth ?? 1) / 2];
    // Every vertex lies on the face its normal names.
    for (let i = 0; i < d.position.length / 3; i++) {
      const axis = [0, 1, 2].find((k) => d.normal[i * 3 + k] !== 0);
      expect(d.position[i * 3 + axis]).toBeCloseTo(d.normal[i * 3 + axis] * half[axis], 6);
    }
  });
});

describe('Sphere', () => {
  const cases = [
    {},
    { radius: 1, widthSegments: 8 },
    { radius: 2, widthSegments: 5, heightSegments: 7 },
    { widthSegments: 12, heightSegments: 6, thetaStart: 0.3, thetaLength: 1.2 },
    { widthSegments: 12, heightSegments: 6, phiStart: 1, phiLength: Math.PI },
    { widthSegments: 6, heightSegments: 4, thetaLength: Math.PI / 2 },
  ];
  it.each(cases)('matches OGL for %o (OGL’s zero padding dropped)', (options) => {
    expectSameAsOgl(Sphere.build(options), oglData(OglSphere, options));
  });
  it('lies on the sphere, faces outwards, leaves out only the pole triangles', () => {
    const d = Sphere.build({ radius: 1.5, widthSegments: 10, heightSegments: 6 });
    expect(checkWellFormed(d, { convexCentre: [0, 0, 0] })).toBe(10 * 6 * 2 - 2 * 10);
    for (let i = 0; i < d.position.length / 3; i++) {
      expect(Math.hypot(d.position[i * 3], d.position[i * 3 + 1], d.position[i * 3 + 2])).toBeCloseTo(1.5, 6);
    }
  });
});

describe('Cylinder', () => {
  const cases = [
    {},
    { radiusTop: 0.2, radiusBottom: 0.6, height: 2, radialSegments: 12, heightSegments: 3 },
    { radiusTop: 0.3, radiusBottom: 0.3, openEnded: true, radialSegments: 5 },
    { radiusTop: 0, radiusBottom: 0.5, radialSegments: 16 },
    { radiusTop: 0.4, radiusBottom: 0, radialSegments: 7, heightSegments: 2 },
    { radialSegments: 6, thetaStart: 0.5, thetaLength: Math.PI },
  ];
  itMatchesOgl(cases, Cylinder, OglCylinder);
  it.each(cases.slice(0, 5))('is well formed and faces outwards for %o', (options) => {
    checkWellFormed(Cylinder.build(options), { convexCentre: [0, 0, 0] });
  });
  it('has the radius it was given at each ring', () => {
    const d = Cylinder.build({
      radiusTop: 0.2,
      radiusBottom: 0.6,
      height: 2,
      radialSegments: 9,
      heightSegments: 4,
      openEnded: true,
    });
    for (let i = 0; i < d.position.length / 3; i++) {
      const y = d.position[i * 3 + 1];
      const expected = 0.2 + ((1 - y) / 2) * 0.4; // linear from 0.2 at y = 1 to 0.6 at y = -1
      expect(Math.hypot(d.position[i * 3], d.position[i * 3 + 2])).toBeCloseTo(expected, 6);
    }
  });
});

describe('Cone', () => {
  it('is OGL’s Cylinder with radiusTop 0', () => {
    const options = { radius: 0.7, height: 1.3, radialSegments: 11, heightSegments: 2 };
    const theirs = oglData(OglCylinder, {
      radiusTop: 0,
      radiusBottom: 0.7,
      height: 1.3,
      radialSegments: 11,
      heightSegments: 2,
    });
    expectSameAsOgl(Cone.build(options), theirs);
    expectSameAsOgl(Cone.build({ openEnded: true }), oglData(OglCylinder, { radiusTop: 0, openEnded: true }));
  });
  it('has its apex at +height/2 and base at -height/2, as three.js ConeGeometry', () => {
    const d = Cone.build({ radius: 0.7, height: 1.3, radialSegments: 12 });
    checkWellFormed(d, { convexCentre: [0, 0, 0] });
    const three = new ConeGeometry(0.7, 1.3, 12);
    three.computeBoundingBox();
    const box = three.boundingBox;
    const ys = d.position.filter((_, i) => i % 3 === 1);
    expect(Math.max(...ys)).toBeCloseTo(box.max.y, 6);
    expect(Math.min(...ys)).toBeCloseTo(box.min.y, 6);
    expect(box.max.y).toBeCloseTo(0.65, 6);
    // Every vertex at the top is the apex (on the axis); the base ring has radius 0.7.
    for (let i = 0; i < d.position.length / 3; i++) {
      const r = Math.hypot(d.position[i * 3], d.position[i * 3 + 2]);
      if (d.position[i * 3 + 1] > 0.6) expect(r).toBeCloseTo(0, 6);
      else expect(r === 0 || Math.abs(r - 0.7) < 1e-6).toBe(true);
    }
  });
  it('lights its side as a cone: normals lean up by atan(radius / height)', () => {
    const d = Cone.build({ radius: 1, height: 2, radialSegments: 8, openEnded: true });
    for (let i = 0; i < d.position.length / 3; i++) {
      expect(d.normal[i * 3 + 1]).toBeCloseTo(Math.sin(Math.atan(1 / 2)), 6);
    }
  });
  it('names its own option in errors', () => {
    expect(() => Cone.build({ radius: NaN })).toThrow(/^Cone: option "radius" is NaN; expected a finite number$/);
    expect(() => Cone.build({ radialSegments: 0 })).toThrow(/Cone: option "radialSegments"/);
  });
});

describe('Torus', () => {
  const cases = [
    {},
    { radius: 1, tube: 0.1, radialSegments: 12, tubularSegments: 48 },
    { radialSegments: 3, tubularSegments: 5, arc: Math.PI },
  ];
  itMatchesOgl(cases, Torus, OglTorus);
  it('is well formed with normals pointing away from the centre line', () => {
    const d = Torus.build({ radius: 1, tube: 0.25, radialSegments: 10, tubularSegments: 20 });
    expect(checkWellFormed(d)).toBe(400);
    for (let i = 0; i < d.position.length / 3; i++) {
      const [x, y, z] = [d.position[i * 3], d.position[i * 3 + 1], d.position[i * 3 + 2]];
      const ring = Math.hypot(x, y);
      // distance to the centre line (circle of radius 1 in the xy-plane) is the tube radius
      expect(Math.hypot(ring - 1, z)).toBeCloseTo(0.25, 6);
      const outward = [x - x / ring, y - y / ring, z];
      expect(dot(outward, [d.normal[i * 3], d.normal[i * 3 + 1], d.normal[i * 3 + 2]])).toBeCloseTo(0.25, 6);
    }
  });
});

describe('option checks', () => {
  // RangeError for a number out of the option's domain, TypeError for a value that is no number.
  it.each([
    [() => Plane.build({ width: NaN }), RangeError, 'Plane: option "width" is NaN; expected a finite number'],
    [() => Plane.build({ widthSegments: 1.5 }), RangeError, 'Plane: option "widthSegments" is 1.5; expected an integer >= 1'],
    [() => Box.build({ depth: Infinity }), RangeError, 'Box: option "depth" is Infinity; expected a finite number'],
    [() => Box.build({ heightSegments: 0 }), RangeError, 'Box: option "heightSegments" is 0; expected an integer >= 1'],
    [() => Sphere.build({ radius: '1' }), TypeError, 'Sphere: option "radius" is \'1\'; expected a finite number'],
    [() => Sphere.build({ widthSegments: -3 }), RangeError, 'Sphere: option "widthSegments" is -3; expected an integer >= 1'],
    [() => Cylinder.build({ height: undefined, radiusTop: null }), TypeError, 'Cylinder: option "radiusTop" is null; expected a finite number'],
    [() => Torus.build({ tubularSegments: 2.5 }), RangeError, 'Torus: option "tubularSegments" is 2.5; expected an integer >= 1'],
  ])('%s throws a message naming the class, the option and what was expected', (fn, ErrorClass, message) => {
    let thrown = null;
    try {
      fn();
    } catch (err) {
      thrown = err;
    }
    expect(thrown).toBeInstanceOf(ErrorClass);
    expect(thrown.message).toBe(message);
  });
});

describe('constructors', () => {
  // gyrogl's Geometry needs no more of a context than OGL's does.
  it.each([
    ['Plane', Plane, { width: 2, widthSegments: 3 }],
    ['Box', Box, { depth: 2, depthSegments: 2 }],
    ['Sphere', Sphere, { radius: 1, widthSegments: 7 }],
    ['Cylinder', Cylinder, { radiusTop: 0.1, heightSegments: 2 }],
    ['Cone', Cone, { radius: 0.3, radialSegments: 5 }],
    ['Torus', Torus, { tube: 0.1, tubularSegments: 9 }],
  ])(
    'new %s(gl, options) is a Geometry holding build(options), keeping extra attributes',
    (_, Ctor, options) => {
      const extra = { size: 1, data: new Float32Array(1) };
      const g = new Ctor(stubGl(), { ...options, attributes: { extra } });
      expect(g).toBeInstanceOf(Geometry);
      const d = Ctor.build(options);
      for (const key of ['position', 'normal', 'uv', 'index'])
        expect(Array.from(g.attributes[key].data)).toEqual(Array.from(d[key]));
      expect([g.attributes.position.size, g.attributes.normal.size, g.attributes.uv.size]).toEqual([3, 3, 2]);
      expect(g.attributes.extra).toBe(extra);
      expect(g.drawRange.count).toBe(d.index.length);
    },
  );
  it('makes a Cone a kind of Cylinder and reports bad options from the constructor', () => {
    expect(new Cone(stubGl())).toBeInstanceOf(Cylinder);
    expect(() => new Cone(stubGl(), { radius: NaN })).toThrow(/Cone: option "radius"/);
    expect(() => new Cone(stubGl(), { height: NaN })).toThrow(/Cone: option "height"/);
    expect(() => new Sphere(stubGl(), { widthSegments: 0 })).toThrow(/Sphere: option "widthSegments"/);
  });
});
