// The shortcuts taken in the per-frame path of src/core for speed, each against an
// independent oracle: a child of an identity parent copies its local matrix (oracle: gl-matrix's
// product), Mesh decides the face flip from a 3x3 determinant for affine world matrices and
// from the 4x4 one otherwise (oracle: gl-matrix's determinant), and the renderer's
// enable/disable cache skips repeated calls and forgets everything on resetState (oracle: the
// calls a recording stub context receives), and a Transform's rotation → quaternion sync reuses
// the half-angle sines and cosines of the angles that did not change (oracles: three.js's
// setFromEuler, and gyrogl's Quat.fromEuler bit for bit, the textbook form kept beside it).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import * as THREE from 'three';
import { Transform } from '../../src/core/Transform.js';
import { Quat } from '../../src/math/Quat.js';
import { Euler } from '../../src/math/Euler.js';
import { Mesh } from '../../src/core/Mesh.js';
import { Renderer } from '../../src/core/Renderer.js';
import { RenderList } from '../../src/core/RenderList.js';
import { unitQuat, vec3, posScale } from './helpers/matchers.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

const DEPTH_TEST = 0x0b71;
const CULL_FACE = 0x0b44;
const BLEND = 0x0be2;
const DITHER = 0x0bd0;

/**
 * A WebGL context stand-in that records every call: upper-case names are distinct numbers
 * (enums), everything else is a function that logs its name and returns null.
 */
function recordingContext() {
  const calls = [];
  const enums = new Map([
    ['DEPTH_TEST', DEPTH_TEST],
    ['CULL_FACE', CULL_FACE],
    ['BLEND', BLEND],
    ['DITHER', DITHER],
  ]);
  const canvas = { width: 0, height: 0, style: {}, addEventListener() {}, getContext: () => gl };
  const target = { canvas };
  const gl = new Proxy(target, {
    get(t, key) {
      if (key in t) return t[key];
      if (typeof key !== 'string') return undefined;
      if (/^[A-Z0-9_]+$/.test(key)) {
        if (!enums.has(key)) enums.set(key, 0x10000 + enums.size);
        return enums.get(key);
      }
      // WebGL 2 natives the renderer binds (createVertexArray...) must exist as functions.
      return (...args) => {
        calls.push([key, ...args]);
        return key === 'getParameter' ? 16 : null;
      };
    },
    set(t, key, value) {
      t[key] = value;
      return true;
    },
  });
  return { gl, canvas, calls };
}

describe('Transform: a child of an identity parent', () => {
  const trs = fc.tuple(unitQuat(), vec3(), fc.tuple(posScale(), posScale(), posScale()));

  it('gets world = parent · local exactly as gl-matrix multiplies them (identity and general parents)', () => {
    property(
      fc.property(trs, trs, fc.boolean(), ([q, p, s], [pq, pp, ps], identityParent) => {
        const root = new Transform();
        const parent = new Transform();
        parent.setParent(root);
        if (!identityParent) {
          parent.quaternion.set(pq[0], pq[1], pq[2], pq[3]);
          parent.position.set(pp[0], pp[1], pp[2]);
          parent.scale.set(ps[0], ps[1], ps[2]);
        }
        const child = new Transform();
        child.setParent(parent);
        child.quaternion.set(q[0], q[1], q[2], q[3]);
        child.position.set(p[0], p[1], p[2]);
        child.scale.set(s[0], s[1], s[2]);
        root.updateMatrixWorld();
        const local = glm.fromRotationTranslationScale([], q, p, s);
        const parentWorld = identityParent
          ? glm.identity([])
          : glm.fromRotationTranslationScale([], pq, pp, ps);
        const expected = glm.multiply([], parentWorld, local);
        for (let i = 0; i < 16; i++) {
          // identity parent: the copy must be the product bit for bit (up to the sign of zero)
          if (identityParent) expect(child.worldMatrix[i] === expected[i]).toBe(true);
          else
            expect(Math.abs(child.worldMatrix[i] - expected[i])).toBeLessThanOrEqual(
              1e-12 * (1 + Math.abs(expected[i])),
            );
        }
      }),
      { numRuns: 300 },
    );
  });

  it('an identity written with -0 entries counts as the identity; a near-identity does not', () => {
    const parent = new Transform();
    parent.matrixAutoUpdate = false;
    parent.matrix.set(1, -0, 0, 0, -0, 1, 0, 0, 0, 0, 1, -0, 0, -0, 0, 1);
    parent.worldMatrixNeedsUpdate = true;
    const child = new Transform();
    child.setParent(parent);
    child.position.set(1, 2, 3);
    child.rotation.set(0.3, -0.2, 0.1);
    parent.updateMatrixWorld();
    expect(Array.from(child.worldMatrix)).toEqual(Array.from(child.matrix));

    // 1 + 2^-52 in one entry: the product, not the copy (its translation picks up 1 + 2^-52 times x)
    parent.matrix[0] = 1 + 2 ** -52;
    parent.worldMatrixNeedsUpdate = true;
    parent.updateMatrixWorld();
    const expected = glm.multiply([], Array.from(parent.matrix), Array.from(child.matrix));
    expect(Array.from(child.worldMatrix)).toEqual(expected);
    expect(child.worldMatrix[12]).not.toBe(child.matrix[12]);
  });
});

describe('Mesh: the face flip of a mirroring world matrix', () => {
  const gl = /** @type {any} */ ({ canvas: {}, renderer: {}, TRIANGLES: 4 });
  /** Draws the mesh with stub program and geometry, returning the flipFaces the program got. */
  function flipOf(mesh) {
    let flip = null;
    mesh.program.use = (o) => (flip = o.flipFaces);
    mesh.draw();
    return flip;
  }
  const make = () =>
    new Mesh(gl, {
      geometry: /** @type {any} */ ({ draw() {} }),
      program: /** @type {any} */ ({ use() {}, cullFace: 0x0405, uniforms: {} }),
    });

  it('affine world matrices: flips exactly when gl-matrix says det < 0', () => {
    property(
      fc.property(
        unitQuat(),
        vec3(),
        fc.tuple(posScale(), posScale(), posScale()),
        fc.tuple(fc.boolean(), fc.boolean(), fc.boolean()),
        (q, p, s, signs) => {
          const scale = s.map((v, i) => (signs[i] ? -v : v));
          const mesh = make();
          mesh.quaternion.set(q[0], q[1], q[2], q[3]);
          mesh.position.set(p[0], p[1], p[2]);
          mesh.scale.set(scale[0], scale[1], scale[2]);
          mesh.updateMatrixWorld();
          const det = glm.determinant(glm.fromRotationTranslationScale([], q, p, scale));
          expect(flipOf(mesh)).toBe(det < 0);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('a non-affine world matrix uses the 4x4 determinant (its 3x3 part has the other sign)', () => {
    const mesh = make();
    mesh.matrixAutoUpdate = false;
    // upper 3x3 = identity (det +1), but the last row makes the 4x4 determinant -1
    mesh.worldMatrix.set(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0);
    expect(glm.determinant(Array.from(mesh.worldMatrix))).toBe(-1);
    expect(flipOf(mesh)).toBe(true);
    mesh.worldMatrix.set(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2);
    expect(flipOf(mesh)).toBe(false);
  });

  it('no flip without face culling, whatever the determinant', () => {
    const mesh = make();
    mesh.program.cullFace = false;
    mesh.scale.set(-1, 1, 1);
    mesh.updateMatrixWorld();
    expect(flipOf(mesh)).toBe(false);
  });
});

describe('Renderer: the enable/disable cache', () => {
  function setup() {
    const { gl, canvas, calls } = recordingContext();
    const renderer = new Renderer({ canvas: /** @type {any} */ (canvas) });
    calls.length = 0;
    const toggles = () => calls.filter(([name]) => name === 'enable' || name === 'disable');
    return { renderer, gl, calls, toggles };
  }

  it('sends a change once, skips repeats, and mirrors the value in state.capabilities', () => {
    const { renderer, toggles } = setup();
    renderer.enable(DEPTH_TEST);
    renderer.enable(DEPTH_TEST);
    renderer.disable(BLEND); // a fresh context has BLEND off, but the cache has not seen it yet
    renderer.disable(BLEND);
    renderer.enable(CULL_FACE);
    renderer.disable(DEPTH_TEST);
    renderer.disable(DEPTH_TEST);
    expect(toggles()).toEqual([
      ['enable', DEPTH_TEST],
      ['disable', BLEND],
      ['enable', CULL_FACE],
      ['disable', DEPTH_TEST],
    ]);
    expect(renderer.state.capabilities[DEPTH_TEST]).toBe(false);
    expect(renderer.state.capabilities[CULL_FACE]).toBe(true);
    expect(renderer.state.capabilities[BLEND]).toBe(false);
  });

  it('starts with DITHER on (the WebGL default) and forgets everything on resetState', () => {
    const { renderer, toggles } = setup();
    renderer.enable(DITHER);
    expect(toggles()).toEqual([]);
    renderer.enable(DEPTH_TEST);
    renderer.disable(DITHER);
    renderer.resetState();
    expect(renderer.state.capabilities).toEqual({ [DITHER]: true });
    renderer.enable(DEPTH_TEST);
    renderer.enable(DITHER);
    expect(toggles()).toEqual([
      ['enable', DEPTH_TEST],
      ['disable', DITHER],
      ['enable', DEPTH_TEST],
    ]);
  });
});

describe('RenderList: the draw order without a copy when the scene order is one run', () => {
  // OGL 1.0.11's three groups and comparators, written out here: opaque, transparent with
  // depth test, transparent without ("UI"), each sorted by Array#sort and then joined.
  const oglOpaque = (a, b) => {
    if (a.renderOrder !== b.renderOrder) return a.renderOrder - b.renderOrder;
    if (a.program.id !== b.program.id) return a.program.id - b.program.id;
    if (a.zDepth !== b.zDepth) return a.zDepth - b.zDepth;
    return b.id - a.id;
  };
  const oglTransparent = (a, b) => {
    if (a.renderOrder !== b.renderOrder) return a.renderOrder - b.renderOrder;
    if (a.zDepth !== b.zDepth) return b.zDepth - a.zDepth;
    return b.id - a.id;
  };
  const oglUI = (a, b) => {
    if (a.renderOrder !== b.renderOrder) return a.renderOrder - b.renderOrder;
    if (a.program.id !== b.program.id) return a.program.id - b.program.id;
    return b.id - a.id;
  };
  const PROGRAMS = [
    { id: 1, transparent: false, depthTest: true },
    { id: 2, transparent: false, depthTest: true },
    { id: 3, transparent: true, depthTest: true },
    { id: 4, transparent: true, depthTest: false },
  ];
  // Depths from a few values, so that many meshes tie; the camera's projection-view matrix is
  // the identity, so a mesh's depth is the z of its translation.
  const mesh = fc.record({
    renderOrder: fc.constantFrom(0, 0, 0, 1, -2),
    program: fc.constantFrom(...PROGRAMS),
    z: fc.constantFrom(0, 0, 0, 0.5, -0.25, 0.75),
  });
  // Scene order: creation order, its reverse, or shuffled.
  const sceneOf = (specs, how, shuffle) => {
    const nodes = specs.map((s, i) => {
      const worldMatrix = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, s.z, 1];
      return { ...s, id: i + 1, visible: true, draw() {}, children: [], worldMatrix, zDepth: NaN };
    });
    if (how === 'reversed') nodes.reverse();
    if (how === 'shuffled') {
      for (let i = 0; i < Math.min(nodes.length, shuffle.length); i++) {
        const j = shuffle[i] % nodes.length;
        [nodes[i], nodes[j]] = [nodes[j], nodes[i]];
      }
    }
    return { visible: true, children: nodes };
  };
  const camera = { projectionViewMatrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] };
  const ids = (list) => list.map((n) => n.id);

  it('is the order OGL draws in, for ties, runs and shuffles', () => {
    const list = new RenderList({ sortOpaque: oglOpaque, sortTransparent: oglTransparent, sortUI: oglUI });
    property(
      fc.property(
        fc.array(mesh, { maxLength: 40 }),
        fc.constantFrom('created', 'reversed', 'shuffled'),
        fc.array(fc.nat(), { maxLength: 40 }),
        (specs, how, shuffle) => {
          const scene = sceneOf(specs, how, shuffle);
          const inScene = [...scene.children];
          const got = ids(list.collect(scene, /** @type {any} */ (camera), false, true, false));
          for (const n of inScene)
            expect(n.zDepth).toBe(n.renderOrder === 0 && n.program.depthTest ? n.worldMatrix[14] : 0);
          const group = (g) => inScene.filter((n) => g(n.program));
          const opaque = group((p) => !p.transparent).sort(oglOpaque);
          const transparent = group((p) => p.transparent && p.depthTest).sort(oglTransparent);
          const ui = group((p) => p.transparent && !p.depthTest).sort(oglUI);
          expect(got).toEqual(ids([...opaque, ...transparent, ...ui]));
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('draws meshes that tie on everything newest first (the reversed run)', () => {
    const scene = sceneOf(
      Array.from({ length: 50 }, () => ({ renderOrder: 0, program: PROGRAMS[0], z: 0 })),
      'created',
      [],
    );
    const list = new RenderList({ sortOpaque: oglOpaque, sortTransparent: oglTransparent, sortUI: oglUI });
    expect(ids(list.collect(scene, /** @type {any} */ (camera), false, true, false))).toEqual(
      Array.from({ length: 50 }, (_, i) => 50 - i),
    );
  });

  it('gives what Array#sort gives with any replaced comparator, even an inconsistent one', () => {
    const comparators = {
      zero: () => 0,
      one: () => 1,
      minusOne: () => -1,
      nan: () => NaN,
      byId: (a, b) => a.id - b.id,
      byIdDown: (a, b) => b.id - a.id,
    };
    const groupOf = (n) => (!n.program.transparent ? 0 : n.program.depthTest ? 1 : 2);
    property(
      fc.property(
        fc.array(mesh, { maxLength: 30 }),
        fc.constantFrom('created', 'reversed', 'shuffled'),
        fc.array(fc.nat(), { maxLength: 30 }),
        fc.constantFrom(...Object.keys(comparators)),
        (specs, how, shuffle, name) => {
          const sortOpaque = comparators[name];
          const scene = sceneOf(specs, how, shuffle);
          const inScene = [...scene.children];
          const list = new RenderList({ sortOpaque, sortTransparent: oglTransparent, sortUI: oglUI });
          const got = ids(list.collect(scene, /** @type {any} */ (camera), false, true, false));
          // The renderer's one-list comparator: group first, then the group's comparator.
          const compare = (a, b) => {
            const ga = groupOf(a);
            const gb = groupOf(b);
            if (ga !== gb) return ga - gb;
            return ga === 0 ? sortOpaque(a, b) : ga === 1 ? oglTransparent(a, b) : oglUI(a, b);
          };
          expect(got).toEqual(ids(inScene.sort(compare)));
        },
      ),
      { numRuns: 2000 },
    );
  });
});

describe('Transform: the rotation → quaternion sync', () => {
  const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
  // An angle, with the values a cache could confuse: 0 and -0, and repeats of a few.
  const angleOrSpecial = fc.oneof(
    fc.double({ min: -20, max: 20, noNaN: true }),
    fc.constantFrom(0, -0, 0.4, -0.4, Math.PI, 1e-300),
  );
  const step = fc.oneof(
    fc.record({ kind: fc.constantFrom('x', 'y', 'z'), a: angleOrSpecial }),
    fc.record({ kind: fc.constant('set'), a: fc.tuple(angleOrSpecial, angleOrSpecial, angleOrSpecial) }),
    fc.record({ kind: fc.constant('order'), a: fc.constantFrom(...ORDERS) }),
    // The quaternion set directly: rotation follows without a sync back.
    fc.record({ kind: fc.constant('quat'), a: unitQuat() }),
    // A new Euler adopted, and the old one (no longer driving) changed.
    fc.record({ kind: fc.constant('adopt'), a: fc.tuple(angleOrSpecial, angleOrSpecial, angleOrSpecial) }),
  );

  it('gives the quaternion of the angles after every change, as Quat.fromEuler and three.js make it', () => {
    property(
      fc.property(fc.array(step, { minLength: 1, maxLength: 40 }), (steps) => {
        const node = new Transform();
        for (const { kind, a } of steps) {
          if (kind === 'x' || kind === 'y' || kind === 'z') node.rotation[kind] = a;
          else if (kind === 'set') node.rotation.set(a[0], a[1], a[2]);
          else if (kind === 'order') node.rotation.order = a;
          else if (kind === 'quat') node.quaternion.set(a[0], a[1], a[2], a[3]);
          else {
            const old = node.rotation;
            node.rotation = new Euler(a[0], a[1], a[2], old.order);
            old.y = 1.5;
          }
          if (kind === 'quat') continue;
          const e = node.rotation;
          const textbook = new Quat().fromEuler(e);
          for (let i = 0; i < 4; i++) expect(Object.is(node.quaternion[i], textbook[i])).toBe(true);
          const three = new THREE.Quaternion().setFromEuler(new THREE.Euler(e[0], e[1], e[2], e.order));
          const q = node.quaternion;
          expect(
            Math.max(...[three.x, three.y, three.z, three.w].map((v, i) => Math.abs(v - q[i]))),
          ).toBeLessThanOrEqual(1e-15);
        }
      }),
      { numRuns: 500 },
    );
  });

  it("still throws fromEuler's RangeError for an angle that is not finite, and recovers", () => {
    const node = new Transform();
    node.rotation.y = 0.3;
    expect(() => (node.rotation.x = NaN)).toThrow(/Quat\.fromEuler/);
    node.rotation.x = 0.2;
    const want = new Quat().fromEuler(new Euler(0.2, 0.3, 0));
    expect([...node.quaternion]).toEqual([...want]);
  });
});
