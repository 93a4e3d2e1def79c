// Raycast against OGL 1.0.11's Raycast (the oracle) on the same scene: the same primitives,
// transforms, cameras and mouse positions built once for each library, and the hits compared
// (which meshes, in which order, and every field of mesh.hit). Closed forms written here check
// a few cases by themselves. No WebGL is needed: both libraries read the geometry's CPU data
// (a stub context lets the Geometry constructors store it).
import { describe, it, expect } from 'vitest';
import * as ogl from 'ogl';
import { Raycast, Camera, Mesh, Box, Sphere, Torus, Plane, Transform, Vec3, Quat } from '../../src/index.js';
import { rng } from '../rng.js';
import { stubGl } from './helpers/stubGl.js';

const SEED = Number(process.env.RAYCAST_SEED ?? 20261225);
const RERUN = `RAYCAST_SEED=${SEED} npx vitest run --project unit test/unit/raycast.test.js`;

/** A mesh's program is never used by a ray test; this stands in for one. */
const STUB_PROGRAM = /** @type {any} */ ({ use() {}, uniforms: {} });

/** The scene, described once: primitive, options, and a seeded transform for each mesh. */
function sceneDescription(random) {
  const shapes = [
    ['box', 'Box', { width: 1, height: 1.5, depth: 0.8 }],
    ['sphere', 'Sphere', { radius: 0.7, widthSegments: 16 }],
    ['torus', 'Torus', { radius: 0.8, tube: 0.25, radialSegments: 8, tubularSegments: 24 }],
    ['plane', 'Plane', { width: 2, height: 1.2, widthSegments: 2 }],
    ['ball-bounds', 'Box', { width: 0.6, height: 0.6, depth: 0.6 }],
    ['box2', 'Box', { width: 0.5, height: 0.5, depth: 2 }],
  ];
  const around = () => random() * 4 - 2;
  return shapes.map(([name, kind, options]) => {
    const axis = [random() - 0.5, random() - 0.5, random() - 0.5];
    const len = Math.hypot(...axis) || 1;
    const angle = random() * 2 * Math.PI;
    const s = Math.sin(angle / 2) / len;
    return {
      name,
      kind,
      options,
      sphereBounds: name === 'ball-bounds',
      position: [around(), around(), around()],
      quaternion: [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)],
      scale: [0.6 + random() * 1.2, 0.6 + random() * 1.2, 0.6 + random() * 1.2],
    };
  });
}

const GYROGL = { Camera, Mesh, Transform, Box, Sphere, Torus, Plane, Raycast };

/** Builds the scene with one library: meshes placed, world matrices up to date. */
function build(lib, description) {
  const gl = stubGl();
  const scene = new lib.Transform();
  const meshes = description.map((d) => {
    const geometry = new lib[d.kind](gl, d.options);
    if (d.sphereBounds) geometry.raycast = 'sphere';
    const mesh = new lib.Mesh(gl, { geometry, program: STUB_PROGRAM });
    mesh.name = d.name;
    mesh.position.set(...d.position);
    mesh.quaternion.set(...d.quaternion);
    mesh.scale.set(...d.scale);
    mesh.setParent(scene);
    return mesh;
  });
  scene.updateMatrixWorld();
  return { gl, scene, meshes };
}

function cameras(lib, gl) {
  const perspective = new lib.Camera(gl, { fov: 40, aspect: 1.5, near: 0.1, far: 100 });
  perspective.position.set(1, 2, 9);
  perspective.lookAt([0, 0, 0]);
  perspective.updateMatrixWorld();
  const orthographic = new lib.Camera(gl, {
    left: -4,
    right: 4,
    bottom: -3,
    top: 3,
    zoom: 1.25,
    near: 0.1,
    far: 100,
  });
  orthographic.position.set(-2, 1, 8);
  orthographic.lookAt([0, 0, 0]);
  orthographic.updateMatrixWorld();
  return { perspective, orthographic };
}

const near = (a, b, tol) => Math.abs(a - b) <= tol * Math.max(1, Math.abs(a), Math.abs(b));
function expectVec(got, want, tol, what) {
  for (let k = 0; k < want.length; k++)
    expect(
      near(got[k], want[k], tol),
      `${what}[${k}]: ${Array.from(got)} vs OGL ${Array.from(want)}\n${RERUN}`,
    ).toBe(true);
}
const unit = (v) => {
  const l = Math.hypot(...v);
  return Array.from(v, (x) => x / l);
};

/** The hits of gyrogl's and OGL's tests, field by field. */
function expectSameHits(ours, theirs, { triangles }, what) {
  expect(
    ours.map((m) => m.name),
    `${what}\n${RERUN}`,
  ).toEqual(theirs.map((m) => m.name));
  for (let i = 0; i < ours.length; i++) {
    const a = ours[i].hit;
    const b = theirs[i].hit;
    const at = `${what}, ${ours[i].name}`;
    expect(
      near(a.distance, b.distance, 1e-9),
      `${at} distance ${a.distance} vs ${b.distance}\n${RERUN}`,
    ).toBe(true);
    expectVec(a.point, b.point, 1e-9, `${at} point`);
    expectVec(a.localPoint, b.localPoint, 1e-9, `${at} localPoint`);
    if (!triangles) continue;
    expectVec(a.faceNormal, b.faceNormal, 1e-9, `${at} faceNormal`);
    // OGL leaves the local face normal unnormalised (the edge cross product); gyrogl's is unit.
    expectVec(a.localFaceNormal, unit(b.localFaceNormal), 1e-9, `${at} localFaceNormal`);
    expect(Math.hypot(...a.localFaceNormal)).toBeCloseTo(1, 12);
    expectVec(a.uv, b.uv, 1e-8, `${at} uv`);
    expectVec(a.localNormal, b.localNormal, 1e-8, `${at} localNormal`);
    expectVec(a.normal, b.normal, 1e-8, `${at} normal`);
  }
}

describe('Raycast against OGL 1.0.11 on the same scene', () => {
  const description = sceneDescription(rng(SEED));
  const ours = build(GYROGL, description);
  const theirs = build(ogl, description);
  const ourCameras = cameras(GYROGL, ours.gl);
  const theirCameras = cameras(ogl, theirs.gl);
  const RAYS = 150;

  for (const kind of ['perspective', 'orthographic']) {
    it(`${kind} camera: castMouse, intersectBounds and intersectMeshes agree for ${RAYS} mouse positions`, () => {
      const random = rng(SEED + (kind === 'perspective' ? 1 : 2));
      const a = new Raycast();
      const b = new ogl.Raycast();
      let boundsHits = 0;
      let meshHits = 0;
      for (let r = 0; r < RAYS; r++) {
        // The middle 60% of the view, where the scene is (and a few rays that miss everything).
        const mouse = [random() * 1.2 - 0.6, random() * 1.2 - 0.6];
        const what = `${kind} ray ${r} through ${mouse}`;
        expect(a.castMouse(ourCameras[kind], mouse)).toBe(a);
        b.castMouse(theirCameras[kind], mouse);
        expectVec(a.origin, b.origin, 1e-12, `${what} origin`);
        expectVec(a.direction, b.direction, 1e-12, `${what} direction`);
        expect(Math.hypot(...a.direction)).toBeCloseTo(1, 14);

        const bounds = a.intersectBounds(ours.meshes);
        expectSameHits(bounds, b.intersectBounds(theirs.meshes), { triangles: false }, `${what}, bounds`);
        boundsHits += bounds.length;

        const hits = a.intersectMeshes(ours.meshes);
        expectSameHits(hits, b.intersectMeshes(theirs.meshes), { triangles: true }, `${what}, meshes`);
        meshHits += hits.length;

        const options = { cullFace: false, maxDistance: 10 };
        expectSameHits(
          a.intersectMeshes(ours.meshes, options),
          b.intersectMeshes(theirs.meshes, options),
          { triangles: true },
          `${what}, ${JSON.stringify(options)}`,
        );
      }
      // The comparison means something only if many rays hit something.
      expect(boundsHits, RERUN).toBeGreaterThan(RAYS * 0.3);
      expect(meshHits, RERUN).toBeGreaterThan(RAYS * 0.15);
      expect(boundsHits).toBeGreaterThan(meshHits); // bounds are looser than triangles
    });
  }

  it('one mesh or a list, and an output array that is reused', () => {
    const a = new Raycast();
    a.castMouse(ourCameras.perspective, [0, 0]);
    const out = [];
    const list = a.intersectBounds(ours.meshes, { output: out });
    expect(list).toBe(out);
    for (const mesh of ours.meshes) {
      const one = a.intersectBounds(mesh);
      expect(one.length).toBe(list.includes(mesh) ? 1 : 0);
    }
    a.intersectBounds([], { output: out });
    expect(out).toEqual([]);
  });
});

/** A ray from `origin` along `direction` (not normalised here). */
function rayFrom(origin, direction) {
  const ray = new Raycast();
  ray.origin.set(origin[0], origin[1], origin[2]);
  ray.direction.set(direction[0], direction[1], direction[2]);
  return ray;
}

describe('Raycast by closed forms', () => {
  const gl = stubGl();
  const cube = () => new Mesh(gl, { geometry: new Box(gl), program: STUB_PROGRAM });

  it('a ray down −z from (0.2, 0.1, 5) meets the unit cube at z = 0.5: distance 4.5, uv and normal of the +z face', () => {
    const mesh = cube();
    mesh.updateMatrixWorld();
    const ray = rayFrom([0.2, 0.1, 5], [0, 0, -1]);
    const [hit] = ray.intersectMeshes([mesh]);
    expect(hit).toBe(mesh);
    expect(mesh.hit.distance).toBeCloseTo(4.5, 14);
    expectVec(mesh.hit.point, [0.2, 0.1, 0.5], 1e-14, 'point');
    expectVec(mesh.hit.faceNormal, [0, 0, 1], 1e-14, 'faceNormal');
    expectVec(mesh.hit.normal, [0, 0, 1], 1e-14, 'normal');
    expectVec(mesh.hit.uv, [0.7, 0.6], 1e-14, 'uv'); // the face's uv runs 0..1 from its -x, -y corner
  });

  it('moved by (3, 0, 0) and scaled by 2, the cube is hit at x − 3 ∈ [−1, 1] only; from inside at the far face', () => {
    const mesh = cube();
    mesh.position.set(3, 0, 0);
    mesh.scale.set(2, 2, 2);
    mesh.updateMatrixWorld();
    const ray = rayFrom([3.9, 0, 5], [0, 0, -1]);
    expect(ray.intersectMeshes([mesh]).length).toBe(1);
    expect(mesh.hit.distance).toBeCloseTo(4, 13);
    ray.origin.set(4.1, 0, 5);
    expect(ray.intersectMeshes([mesh])).toEqual([]);
    // From inside, the bounds hit at the origin; the triangles (culling off) at the far face z = −1.
    ray.origin.set(3, 0, 0);
    expect(ray.intersectBounds([mesh]).length).toBe(1);
    expect(mesh.hit.distance).toBe(0);
    expect(ray.intersectMeshes([mesh], { cullFace: false }).length).toBe(1);
    expect(mesh.hit.distance).toBeCloseTo(1, 13);
    expect(ray.intersectMeshes([mesh])).toEqual([]); // every face seen from inside is a back face
  });

  it('maxDistance keeps hits up to that many world units', () => {
    const mesh = cube();
    mesh.updateMatrixWorld();
    const ray = rayFrom([0, 0, 5], [0, 0, -1]);
    expect(ray.intersectMeshes([mesh], { maxDistance: 4.4 })).toEqual([]);
    expect(ray.intersectMeshes([mesh], { maxDistance: 4.6 }).length).toBe(1);
  });

  it('intersectSphere, intersectBox and intersectTriangle: distances of the textbook cases', () => {
    const ray = rayFrom([0, 0, 0], [1, 0, 0]);
    const sphere = { center: new Vec3(5, 1, 0), radius: 2 };
    expect(ray.intersectSphere(sphere)).toBeCloseTo(5 - Math.sqrt(3), 14); // √(r² − 1²) before the centre
    expect(ray.intersectSphere({ center: new Vec3(-5, 0, 0), radius: 2 })).toBe(0); // behind
    expect(ray.intersectSphere({ center: new Vec3(0.5, 0, 0), radius: 2 })).toBeCloseTo(2.5, 14); // inside: the exit
    const box = { min: new Vec3(2, -1, -1), max: new Vec3(3, 1, 1) };
    expect(ray.intersectBox(box)).toBe(2);
    expect(ray.intersectBox({ min: new Vec3(2, 1.5, -1), max: new Vec3(3, 2, 1) })).toBe(0); // parallel, outside the y slab
    expect(ray.intersectBox({ min: new Vec3(-1, -1, -1), max: new Vec3(3, 1, 1) })).toBe(3); // inside: the exit
    const [a, b, c] = [new Vec3(4, -1, -1), new Vec3(4, 1, -1), new Vec3(4, 0, 2)];
    // (b − a) × (c − a) = (6, 0, 0): the front faces +x, so a ray along +x sees its back.
    expect(ray.intersectTriangle(a, b, c)).toBe(0);
    const normal = new Vec3();
    expect(ray.intersectTriangle(a, b, c, false, ray.origin, ray.direction, normal)).toBeCloseTo(4, 14);
    expectVec(normal, [6, 0, 0], 1e-14, 'normal');
    expect(ray.intersectTriangle(a, c, b)).toBeCloseTo(4, 14); // the other winding faces the ray
  });

  it('intersectPlane gives the point and leaves the ray alone (OGL moves its origin there)', () => {
    const ray = new Raycast();
    ray.origin.set(1, 5, 0);
    ray.direction.set(0, -1, 1).normalize();
    const p = ray.intersectPlane({ origin: [0, 1, 0], normal: [0, 1, 0] });
    expectVec(/** @type {Vec3} */ (p), [1, 1, 4], 1e-14, 'point');
    expectVec(ray.origin, [1, 5, 0], 0, 'origin');
    expect(ray.intersectPlane({ origin: [0, 9, 0], normal: [0, 1, 0] })).toBe(0); // behind
    expect(ray.intersectPlane({ origin: [9, 0, 0], normal: [1, 0, 0] })).toBe(0); // parallel
    const out = new Vec3();
    expect(ray.intersectPlane({ origin: [0, 1, 0], normal: [0, 1, 0] }, ray.origin, ray.direction, out)).toBe(
      out,
    );
  });

  it('getBarycoord gives weights that rebuild the point; a flat triangle gives OGL’s (−2, −1, −1)', () => {
    const random = rng(SEED + 3);
    const ray = new Raycast();
    for (let k = 0; k < 50; k++) {
      const v = () => new Vec3(random() * 4 - 2, random() * 4 - 2, random() * 4 - 2);
      const [a, b, c] = [v(), v(), v()];
      const w = [random(), random(), random()];
      const sum = w[0] + w[1] + w[2];
      const p = new Vec3(...[0, 1, 2].map((i) => (w[0] * a[i] + w[1] * b[i] + w[2] * c[i]) / sum));
      expectVec(
        ray.getBarycoord(p, a, b, c),
        w.map((x) => x / sum),
        1e-9,
        `barycoord ${k}\n${RERUN}`,
      );
    }
    const a = new Vec3(0, 0, 0);
    expect(Array.from(ray.getBarycoord(a, a, new Vec3(1, 1, 1), new Vec3(2, 2, 2)))).toEqual([-2, -1, -1]);
  });

  it('castMouse rejects a mouse position that is not two finite numbers, naming it', () => {
    const camera = new Camera(gl);
    camera.updateMatrixWorld();
    const ray = new Raycast();
    expect(() => ray.castMouse(camera, [NaN, 0])).toThrow(TypeError);
    expect(() => ray.castMouse(camera, /** @type {any} */ ({}))).toThrow(
      /Raycast\.castMouse: mouse is an object; expected \[x, y\]/,
    );
    expect(() => ray.castMouse(camera, [0, Infinity])).toThrow(/mouse is an array of length 2/);
    // The centre of a camera at the origin looks down −z.
    ray.castMouse(camera);
    expectVec(ray.direction, [0, 0, -1], 1e-14, 'direction');
  });

  it('works on a mesh whose world matrix comes from its parents', () => {
    const parent = new Transform();
    parent.quaternion.copy(new Quat().fromAxisAngle([0, 1, 0], Math.PI / 2)); // +z turns to +x
    parent.position.set(0, 0, -3);
    const mesh = cube();
    mesh.position.set(0, 0, 2); // world: (2, 0, -3)
    mesh.setParent(parent);
    parent.updateMatrixWorld();
    const ray = rayFrom([2, 0, 5], [0, 0, -1]);
    expect(ray.intersectMeshes([mesh]).length).toBe(1);
    expect(mesh.hit.distance).toBeCloseTo(7.5, 13);
  });
});
