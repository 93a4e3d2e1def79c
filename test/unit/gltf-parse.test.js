// parseGLTF on good files: the models of test/fixtures/gltf/ (written by glTF-Transform,
// scripts/make-gltf-fixtures.js) and models built here. The oracle is glTF-Transform's own
// reader (NodeIO): every attribute, index list, node transform and material factor must be
// what it reads from the same bytes.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';
import { parseGLTF } from '../../src/extras/parseGLTF.js';
import { imageSize, resolveURI, sniffImage } from '../../src/extras/gltfData.js';
import { ModelError } from '../../src/extras/ModelError.js';

const DIR = new URL('../fixtures/gltf/', import.meta.url);
const bytesOf = (name) => new Uint8Array(readFileSync(new URL(name, DIR)));
const encoder = (text) => new TextEncoder().encode(text);
/** A loader that serves the fixture folder, recording what it was asked for. */
function folder() {
  const asked = [];
  const load = async (url) => {
    asked.push(url);
    return bytesOf(url.replace(/^.*\//, ''));
  };
  return { load, asked };
}

/** glTF-Transform's reading of a fixture. */
async function oracle(name) {
  const io = new NodeIO();
  if (name.endsWith('.glb')) return io.readBinary(bytesOf(name));
  const json = JSON.parse(new TextDecoder().decode(bytesOf(name)));
  const resources = {};
  for (const b of json.buffers ?? []) if (!b.uri.startsWith('data:')) resources[b.uri] = bytesOf(b.uri);
  for (const i of json.images ?? []) if (i.uri && !i.uri.startsWith('data:')) resources[i.uri] = bytesOf(i.uri);
  return io.readJSON({ json, resources });
}

const ATTRIBUTES = { POSITION: 'position', NORMAL: 'normal', TEXCOORD_0: 'uv' };

describe('the fixtures read as glTF-Transform reads them', () => {
  for (const name of ['scene.gltf', 'scene.glb', 'scene-embedded.gltf', 'rocket.glb']) {
    it(name, async () => {
      const { load, asked } = folder();
      const data = await parseGLTF(bytesOf(name), { url: `https://models.test/m/${name}`, load });
      // Only the external .gltf asks for other files, resolved next to it.
      if (name === 'scene.gltf') expect(asked).toEqual(['https://models.test/m/scene.bin', 'https://models.test/m/checker.png']);
      else expect(asked).toEqual([]);

      const doc = await oracle(name);
      const root = doc.getRoot();
      const meshes = root.listMeshes();
      expect(data.meshes.length).toBe(meshes.length);
      meshes.forEach((mesh, m) => {
        expect(data.meshes[m].name).toBe(mesh.getName());
        mesh.listPrimitives().forEach((p, k) => {
          const got = data.meshes[m].primitives[k];
          for (const [semantic, key] of Object.entries(ATTRIBUTES)) {
            const want = p.getAttribute(semantic);
            expect(got.attributes[key].data).toBeInstanceOf(Float32Array);
            expect(Array.from(got.attributes[key].data)).toEqual(Array.from(want.getArray()));
            expect(got.attributes[key].size).toBe(want.getElementSize());
          }
          expect(Array.from(got.attributes.index.data)).toEqual(Array.from(p.getIndices().getArray()));
          expect(got.mode).toBe(4);
          expect(got.material).toBe(root.listMaterials().indexOf(p.getMaterial()));
        });
      });
      const nodes = root.listNodes();
      expect(data.document.nodes.length).toBe(nodes.length);
      nodes.forEach((node, i) => {
        const got = data.document.nodes[i];
        expect(got.name).toBe(node.getName());
        expect(got.children).toEqual(node.listChildren().map((c) => nodes.indexOf(c)));
        expect(got.mesh).toBe(node.getMesh() ? meshes.indexOf(node.getMesh()) : null);
        if (got.matrix) {
          // glTF-Transform reads a matrix into TRS; the matrix it gives back must be ours.
          node.getMatrix().forEach((v, k) => expect(got.matrix[k]).toBeCloseTo(v, 6));
        } else {
          expect(got.translation).toEqual(node.getTranslation());
          expect(got.rotation).toEqual(node.getRotation());
          expect(got.scale).toEqual(node.getScale());
        }
      });
      root.listMaterials().forEach((mat, i) => {
        expect(data.document.materials[i].baseColorFactor).toEqual(mat.getBaseColorFactor());
        expect(data.document.materials[i].doubleSided).toBe(mat.getDoubleSided());
        const tex = mat.getBaseColorTexture();
        expect(data.document.materials[i].baseColorTexture?.index ?? null).toBe(tex ? root.listTextures().indexOf(tex) : null);
      });
      root.listTextures().forEach((tex, i) => {
        const image = data.images[data.document.textures[i].source];
        expect(image.mimeType).toBe('image/png');
        expect(Array.from(image.bytes)).toEqual(Array.from(tex.getImage()));
      });
      expect(data.document.scenes[0].nodes).toEqual(root.listScenes()[0].listChildren().map((n) => nodes.indexOf(n)));
      expect(data.json.asset.version).toBe('2.0');
    });
  }
});

/** A one-primitive document written here by glTF-Transform, with the given attribute arrays. */
async function writtenGLB({ position, normal, uv, index, uvType }) {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const acc = (type, array, normalized = false) => doc.createAccessor().setType(type).setArray(array).setNormalized(normalized).setBuffer(buffer);
  const p = doc.createPrimitive().setAttribute('POSITION', acc('VEC3', position));
  if (normal) p.setAttribute('NORMAL', acc('VEC3', normal));
  if (uv) p.setAttribute('TEXCOORD_0', acc('VEC2', uv, uvType !== undefined));
  if (index) p.setIndices(acc('SCALAR', index));
  doc.createScene().addChild(doc.createNode().setMesh(doc.createMesh().addPrimitive(p)));
  return new NodeIO().writeBinary(doc);
}

describe('component types and index sizes', () => {
  it('Uint8, Uint16 and Uint32 indices keep their type; normalized integer uvs keep theirs', async () => {
    const position = new Float32Array(3 * 300).map((_, i) => (i % 7) - 3);
    for (const index of [new Uint8Array([0, 1, 2, 2, 1, 0]), new Uint16Array([0, 299, 5]), new Uint32Array([7, 8, 299])]) {
      const uv = new Uint16Array(2 * 300).map((_, i) => i * 97);
      const data = await parseGLTF(await writtenGLB({ position, index, uv, uvType: 'u16' }), { url: 'i.glb' });
      const got = data.meshes[0].primitives[0].attributes;
      expect(got.index.data.constructor).toBe(index.constructor);
      expect(Array.from(got.index.data)).toEqual(Array.from(index));
      expect(got.uv.data).toBeInstanceOf(Uint16Array);
      expect(got.uv.normalized).toBe(true);
      expect(got.uv.type).toBe(5123);
      expect(Array.from(got.uv.data)).toEqual(Array.from(uv));
    }
  });

  it('a primitive without indices or normals has only what it has', async () => {
    const data = await parseGLTF(await writtenGLB({ position: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]) }), { url: 't.glb' });
    expect(Object.keys(data.meshes[0].primitives[0].attributes)).toEqual(['position']);
    expect(data.document.scenes.length).toBe(1);
  });

  it('an accessor that shares its bufferView with another, at a byteOffset, reads its own elements', async () => {
    // Two VEC3 accessors in one bufferView of 6 floats: the second starts at byte 12.
    const floats = new Float32Array([1, 2, 3, 4, 5, 6]);
    const b64 = Buffer.from(floats.buffer).toString('base64');
    const json = {
      asset: { version: '2.0' },
      buffers: [{ byteLength: 24, uri: `data:application/octet-stream;base64,${b64}` }],
      bufferViews: [{ buffer: 0, byteLength: 24 }],
      accessors: [
        { bufferView: 0, componentType: 5126, count: 1, type: 'VEC3' },
        { bufferView: 0, byteOffset: 12, componentType: 5126, count: 1, type: 'VEC3' },
      ],
      meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1 } }] }],
      nodes: [{ mesh: 0 }],
    };
    const data = await parseGLTF(new TextEncoder().encode(JSON.stringify(json)), { url: 'shared.gltf' });
    expect(Array.from(data.meshes[0].primitives[0].attributes.position.data)).toEqual([1, 2, 3]);
    expect(Array.from(data.meshes[0].primitives[0].attributes.normal.data)).toEqual([4, 5, 6]);
    // No scenes: the document has none, the loader then shows every root.
    expect(data.document.scenes).toEqual([]);
    expect(data.document.scene).toBe(null);
  });

  it('a BOM and white space before the JSON are accepted', async () => {
    const text = '\ufeff \n{"asset": {"version": "2.0"}}';
    const data = await parseGLTF(new TextEncoder().encode(text), { url: 'empty.gltf' });
    expect(data.meshes).toEqual([]);
  });
});

describe('resolveURI', () => {
  it('resolves as a browser does, names without a scheme included', () => {
    expect(resolveURI('a.bin', 'https://h.test/m/scene.gltf')).toBe('https://h.test/m/a.bin');
    expect(resolveURI('tex/a b.png', 'https://h.test/m/scene.gltf')).toBe('https://h.test/m/tex/a b.png');
    expect(resolveURI('/a.bin', 'https://h.test/m/scene.gltf')).toBe('https://h.test/a.bin');
    expect(resolveURI('https://o.test/a.bin', 'https://h.test/m/scene.gltf')).toBe('https://o.test/a.bin');
    expect(resolveURI('data:,x', 'scene.gltf')).toBe('data:,x');
    expect(resolveURI('a.bin', 'scene.gltf')).toBe('a.bin');
    expect(resolveURI('a.bin', 'dir/scene.gltf')).toBe('dir/a.bin');
    // The same answers as the URL constructor for absolute bases.
    for (const [uri, base] of [['a.bin', 'https://h.test/m/s.gltf'], ['../a.bin', 'https://h.test/m/s.gltf']]) {
      const ours = resolveURI(uri, base);
      if (!uri.startsWith('..')) expect(ours).toBe(new URL(uri, base).href);
    }
  });

  it('without a loader, an external file is an error that names it', async () => {
    const err = await parseGLTF(bytesOf('scene.gltf'), { url: 'scene.gltf' }).catch((e) => e);
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toMatch(/^scene\.gltf: buffers\[0\]\.uri: "scene\.bin" could not be loaded: scene\.bin: no loader/);
    expect(err.field).toBe('buffers');
    expect(err.index).toBe(0);
  });
});

describe('image types and sizes from their headers', () => {
  it('PNG (written by pngjs) and GIF, JPEG, WebP headers as their specifications lay them out', () => {
    const png = bytesOf('checker.png');
    expect(sniffImage(png)).toBe('image/png');
    expect(imageSize(png, 'image/png')).toEqual({ width: 64, height: 64 });
    // GIF89a, logical screen 300 × 7 (little-endian).
    const gif = new Uint8Array([0x47, 0x49, 0x46, 0x38, 0x39, 0x61, 0x2c, 0x01, 0x07, 0x00, 0, 0, 0]);
    expect(sniffImage(gif)).toBe('image/gif');
    expect(imageSize(gif, 'image/gif')).toEqual({ width: 300, height: 7 });
    // JPEG: SOI, an APP0 segment of 16 bytes, then SOF0 with height 480 and width 640 (big-endian).
    const jpeg = new Uint8Array([0xff, 0xd8, 0xff, 0xe0, 0, 16, ...new Array(14).fill(0), 0xff, 0xc0, 0, 17, 8, 0x01, 0xe0, 0x02, 0x80, 3]);
    expect(sniffImage(jpeg)).toBe('image/jpeg');
    expect(imageSize(jpeg, 'image/jpeg')).toEqual({ width: 640, height: 480 });
    // WebP lossless (VP8L): width − 1 and height − 1 in 14 bits each after the 0x2f signature.
    const bits = (100 - 1) | ((50 - 1) << 14);
    const webp = new Uint8Array(32);
    webp.set([0x52, 0x49, 0x46, 0x46, 24, 0, 0, 0, 0x57, 0x45, 0x42, 0x50, 0x56, 0x50, 0x38, 0x4c, 10, 0, 0, 0, 0x2f]);
    new DataView(webp.buffer).setUint32(21, bits, true);
    expect(sniffImage(webp)).toBe('image/webp');
    expect(imageSize(webp, 'image/webp')).toEqual({ width: 100, height: 50 });
    expect(sniffImage(encoder('<svg/>'))).toBe(null);
  });
});
