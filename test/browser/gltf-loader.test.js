// GLTFLoader in headless Chrome against OGL 1.0.11's GLTFLoader on the same files (the
// fixtures of test/fixtures/gltf/, written by glTF-Transform): every node's world matrix
// equal, the result in OGL's shape, and what the default program draws where OGL's matrices
// put each primitive. One page for the whole file.
import { describe, it, expect } from 'vitest';
import { usePage } from './setup/page.js';

const F = '/test/fixtures/gltf/';
const h = usePage('/test/browser/pages/extras.html?part=gltf', { width: 200, height: 220, waitFor: () => window.gltfReady });
const call = (name, ...args) => h.page.evaluate((n, a) => window.gltf[n](...a), name, args);

/** The largest difference between two lists of matrices. */
function maxDifference(a, b) {
  let d = 0;
  a.forEach((m, i) => m.world.forEach((v, k) => (d = Math.max(d, Math.abs(v - b[i].world[k])))));
  return d;
}

/** A unit square facing +z, with uvs, one material. */
const quad = (material, images = [], textures = []) => {
  const floats = new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 1, 1, 1, 0, 0, 0]);
  const bytes = new Uint8Array(floats.buffer);
  return {
    asset: { version: '2.0' },
    buffers: [{ byteLength: bytes.length, uri: `data:application/octet-stream;base64,${Buffer.from(bytes).toString('base64')}` }],
    bufferViews: [{ buffer: 0, byteLength: bytes.length }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: 4, type: 'VEC3', byteOffset: 0 },
      { bufferView: 0, componentType: 5126, count: 4, type: 'VEC3', byteOffset: 48 },
      { bufferView: 0, componentType: 5126, count: 4, type: 'VEC2', byteOffset: 96 },
    ],
    // A triangle fan (mode 6) of the four corners.
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TEXCOORD_0: 2 }, material: 0, mode: 6 }] }],
    materials: [material],
    images,
    textures,
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
    scene: 0,
  };
};

describe('world matrices as OGL gives them', () => {
  for (const file of ['scene.gltf', 'scene.glb', 'scene-embedded.gltf', 'rocket.glb']) {
    it(file, async () => {
      const r = await call('compare', F + file);
      expect(r.ours.map((n) => n.name)).toEqual(r.ogl.map((n) => n.name));
      expect(r.ours.length).toBeGreaterThanOrEqual(5);
      expect(maxDifference(r.ours, r.ogl)).toBeLessThan(1e-6);
      // Not all identity: the test would pass for a loader that ignored transforms otherwise.
      expect(r.ours.filter((n) => n.world[12] !== 0 || n.world[13] !== 0 || n.world[14] !== 0).length).toBeGreaterThan(2);
      expect(r.scene).toEqual(r.oglScene);
      expect(r.keys).toEqual(expect.arrayContaining(['json', 'scene', 'scenes', 'meshes', 'nodes', 'materials', 'textures']));
      for (const m of r.meshes) {
        for (const p of m.primitives) {
          expect(p.mode).toBe(4);
          expect(p.attributes).toEqual(['index', 'normal', 'position', 'uv']);
          expect(typeof p.parent).toBe('string');
        }
      }
      expect(r.errors).toEqual([]);
      if (file.startsWith('scene')) {
        expect(r.materials).toEqual([
          { name: 'checker', baseColorFactor: [1, 0.9, 0.8, 1], texture: true },
          { name: 'red', baseColorFactor: [0.85, 0.1, 0.1, 1], texture: false },
          { name: 'green', baseColorFactor: [0.1, 0.7, 0.2, 1], texture: false },
        ]);
        expect(r.textures).toEqual([[64, 64]]);
      }
    });
  }
});

describe('what the default program draws', () => {
  it('each primitive shows its base colour or texture where OGL’s matrices put it', async () => {
    for (const file of ['scene.gltf', 'scene.glb']) {
      const r = await call('draw', F + file, [0, 0, 9]);
      expect(r.errors).toEqual([]);
      const by = Object.fromEntries(r.primitives.map((p) => [p.material, p]));
      for (const p of r.primitives) expect(p.drawn, `${file} ${p.name}`).toBeGreaterThan(20);
      const [rr, rg, rb] = by.red.pixel;
      expect(rr, `red at ${by.red.at}: ${by.red.pixel}`).toBeGreaterThan(3 * Math.max(rg, rb));
      const [gr, gg, gb] = by.green.pixel;
      expect(gg, `green at ${by.green.at}: ${by.green.pixel}`).toBeGreaterThan(2 * Math.max(gr, gb));
      // The checker's orange or teal (or its white corner), never the white background.
      const [cr, cg, cb] = by.checker.pixel;
      expect(Math.max(cr, cg, cb) - Math.min(cr, cg, cb), `checker at ${by.checker.at}: ${by.checker.pixel}`).toBeGreaterThan(60);
    }
  });

  it('a face turned to the camera shows its base colour clearly (at least 85 % of it)', async () => {
    for (const color of [[0.2, 0.6, 0.9], [0.9, 0.3, 0.1], [1, 1, 1]]) {
      const r = await call('drawJSON', quad({ pbrMetallicRoughness: { baseColorFactor: [...color, 1] } }));
      expect(r.errors).toEqual([]);
      color.forEach((c, k) => {
        expect(r.centre[k], `${color} → ${r.centre}`).toBeGreaterThanOrEqual(Math.floor(0.85 * 255 * c));
        expect(r.centre[k]).toBeLessThanOrEqual(Math.ceil(255 * c) + 1);
      });
    }
  });

  it('a base colour texture in a data: URI is drawn, both of its colours', async () => {
    const png = (await import('node:fs')).readFileSync(new URL('../fixtures/gltf/checker.png', import.meta.url));
    const r = await call(
      'drawJSON',
      quad({ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }, [{ uri: `data:image/png;base64,${png.toString('base64')}` }], [{ source: 0 }]),
      [0, 0, 3.2],
    );
    expect(r.errors).toEqual([]);
    const rgb = r.colours.map((c) => c.split(',').map(Number));
    // Orange (240, 140, 20) and teal (20, 150, 160), shaded.
    expect(rgb.some(([R, G, B]) => R > 180 && B < 60 && G > 90), r.colours.join(' ')).toBe(true);
    expect(rgb.some(([R, G, B]) => R < 60 && G > 100 && B > 110), r.colours.join(' ')).toBe(true);
  });
});

describe('image headers', () => {
  it('imageSize reads the size of the PNG, JPEG and WebP images Chrome writes', async () => {
    const r = await call('sizes', 37, 23);
    expect(Object.keys(r).length).toBe(4);
    for (const [type, { sniffed, size }] of Object.entries(r)) {
      expect(sniffed, type).toBe(type.split(' ')[0]);
      expect(size, type).toEqual({ width: 37, height: 23 });
    }
  });
});

describe('bad files in a browser', () => {
  it('an image the browser cannot decode, and a required extension, name the file, field and index', async () => {
    // A PNG signature followed by garbage: recognised as PNG, refused by the decoder.
    const fake = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 1, 2, 3, 4, 5, 6, 7, 8]).toString('base64');
    const json = quad({ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }, [{ uri: `data:image/png;base64,${fake}` }], [{ source: 0 }]);
    const r = await h.page.evaluate(async (j) => {
      const url = `data:model/gltf+json,${encodeURIComponent(JSON.stringify(j))}`;
      const err = await window.gltf.error(url);
      return { ...err, starts: err?.message.startsWith(`${url}: images[0]: `) };
    }, json);
    expect(r).toMatchObject({ name: 'ModelError', isModelError: true, field: 'images', index: 0, starts: true });
    expect(r.message).toMatch(/the image\/png image \(16 bytes\) could not be decoded$/);
    json.extensionsRequired = ['KHR_draco_mesh_compression'];
    const d = await h.page.evaluate(async (j) => window.gltf.error(`data:model/gltf+json,${encodeURIComponent(JSON.stringify(j))}`), json);
    expect(d).toMatchObject({ field: 'extensionsRequired', index: 0 });
    expect(d.message).toMatch(/extensionsRequired\[0\]: the file requires the extension KHR_draco_mesh_compression \(Draco-compressed meshes\)/);
    expect(h.problems).toEqual([]);
  });
});
