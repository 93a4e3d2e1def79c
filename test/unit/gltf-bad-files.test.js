// Bad glTF files, made here from the good fixtures (test/fixtures/gltf/, written by
// glTF-Transform) by one change each: every one rejects with a ModelError whose message
// starts with the file's name and names the field and the index. Then seeded random damage to
// a GLB (every result parses or is a ModelError, never another error), and GLTFLoader.load's
// byte limit, hangs and missing files through an injected fetch (no WebGL needed: each of
// these rejects before a GL object is made).
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseGLTF } from '../../src/extras/parseGLTF.js';
import { GLTFLoader } from '../../src/extras/GLTFLoader.js';
import { ModelError } from '../../src/extras/ModelError.js';
import { rng } from '../rng.js';

const DIR = new URL('../fixtures/gltf/', import.meta.url);
const bytesOf = (name) => new Uint8Array(readFileSync(new URL(name, DIR)));
const GOOD_JSON = JSON.parse(new TextDecoder().decode(bytesOf('scene.gltf')));
const GOOD_BIN = bytesOf('scene.bin');
const GOOD_GLB = bytesOf('scene.glb');
const PNG = bytesOf('checker.png');
const encode = (text) => new TextEncoder().encode(text);

/** A loader over named files: scene.bin and checker.png unless `files` says otherwise. */
const filesLoader = (files = {}) => async (url) => {
  const name = url.replace(/^.*\//, '');
  const all = { 'scene.bin': GOOD_BIN, 'checker.png': PNG, ...files };
  if (!(name in all)) throw new ModelError(`${url}: HTTP 404 Not Found`, { url });
  return all[name];
};

/** The scene's JSON changed by `edit`, as .gltf bytes. */
function gltfWith(edit) {
  const json = structuredClone(GOOD_JSON);
  edit(json);
  return encode(JSON.stringify(json));
}

/** The GLB's 32-bit word at `offset` set to `value`. */
function glbWithWord(offset, value) {
  const out = GOOD_GLB.slice();
  new DataView(out.buffer).setUint32(offset, value, true);
  return out;
}

/** A copy of scene.bin with float32 or uint16 `value` at `offset`. */
function binWith(offset, value, kind) {
  const out = GOOD_BIN.slice();
  const dv = new DataView(out.buffer);
  if (kind === 'f32') dv.setFloat32(offset, value, true);
  else dv.setUint16(offset, value, true);
  return out;
}

const jsonChunkLength = new DataView(GOOD_GLB.buffer, GOOD_GLB.byteOffset).getUint32(12, true);

// [name, bytes, field, index, message pattern, extra files for the loader]
const CASES = [
  // The container
  ['empty.glb', new Uint8Array(0), 'magic', null, /the file is empty/],
  ['short.glb', GOOD_GLB.slice(0, 10), 'header', null, /the file has 10 bytes, fewer than the 12 of a GLB header/],
  ['three-bytes.glb', GOOD_GLB.slice(0, 3), 'magic', null, /starts with "glT": neither a GLB .* nor glTF JSON/],
  ['header-only.glb', GOOD_GLB.slice(0, 11), 'header', null, /11 bytes, fewer than the 12 of a GLB header/],
  ['truncated.glb', GOOD_GLB.slice(0, GOOD_GLB.length >> 1), 'length', null, /header gives \d+ bytes, but the file has \d+ \(truncated\?\)/],
  ['wrong-magic.glb', glbWithWord(0, 0x58546c67), 'magic', null, /starts with "glTX.*neither a GLB/],
  ['version-1.glb', glbWithWord(4, 1), 'version', null, /GLB version 1 is not supported/],
  ['chunk-too-long.glb', glbWithWord(12, 1e6), 'chunks', 0, /says it has 1000000 bytes, but only \d+ follow/],
  ['bin-first.glb', glbWithWord(16, 0x004e4942), 'chunks', 0, /first chunk is of type "BIN\." \(expected "JSON"\)/],
  ['bad-json-chunk.glb', (() => { const g = GOOD_GLB.slice(); g[20] = 0x5b; return g; })(), 'chunks', 0, /invalid JSON at line 1/],
  ['bin-truncated.glb', glbWithWord(8, 20 + jsonChunkLength + 8 + 16).slice(0, 20 + jsonChunkLength + 8 + 16), 'chunks', 1, /says it has \d+ bytes, but only 16 follow/],
  ['html.gltf', encode('<!doctype html><h1>404</h1>'), 'magic', null, /starts with "<!doctyp"/],
  ['truncated.gltf', bytesOf('scene.gltf').slice(0, 500), 'JSON', null, /invalid JSON at the end of the text \(line \d+, column \d+; is the file truncated\?\)/],
  ['trailing-comma.gltf', encode('{"asset": {"version": "2.0"},}'), 'JSON', null, /invalid JSON at line 1, column 30/],
  ['invalid-utf8.gltf', new Uint8Array([0x7b, 0x22, 0xff, 0x22, 0x7d]), 'JSON', null, /not valid UTF-8/],
  ['array.gltf', encode('{"a": 1'), 'JSON', null, /end of the text/],
  // The document
  ['no-asset.gltf', gltfWith((j) => delete j.asset), 'asset', null, /expected an object, the field is missing/],
  ['version-1.gltf', gltfWith((j) => (j.asset.version = '1.0')), 'asset', null, /asset\.version: glTF 1\.0 is not supported/],
  ['draco.gltf', gltfWith((j) => (j.extensionsRequired = ['KHR_draco_mesh_compression'])), 'extensionsRequired', 0, /requires the extension KHR_draco_mesh_compression \(Draco-compressed meshes\), which gyrogl's GLTFLoader does not support/],
  ['ktx2.gltf', gltfWith((j) => (j.extensionsRequired = ['KHR_texture_basisu'])), 'extensionsRequired', 0, /KHR_texture_basisu \(KTX2/],
  ['meshopt.gltf', gltfWith((j) => (j.extensionsRequired = ['EXT_meshopt_compression'])), 'extensionsRequired', 0, /EXT_meshopt_compression \(meshopt/],
  ['unknown-ext.gltf', gltfWith((j) => (j.extensionsRequired = ['VENDOR_x'])), 'extensionsRequired', 0, /requires the extension VENDOR_x, which/],
  ['nodes-object.gltf', gltfWith((j) => (j.nodes = {})), 'nodes', null, /^nodes: expected an array of objects, got an object/],
  ['node-null.gltf', gltfWith((j) => (j.nodes[2] = null)), 'nodes', 2, /expected an object, got null/],
  ['absurd-count.gltf', gltfWith((j) => (j.accessors[0].count = 1e9)), 'accessors', 0, /1000000000 elements of 12 bytes from byte 0 need \d+ bytes, past the end of bufferViews\[0\] \(byteLength 768\)/],
  ['huge-count.gltf', gltfWith((j) => (j.accessors[2].count = 1e300)), 'accessors', 2, /count: expected an integer ≥ 1, got 1e\+300/],
  ['count-fraction.gltf', gltfWith((j) => (j.accessors[1].count = 2.5)), 'accessors', 1, /count: expected an integer ≥ 1, got 2\.5/],
  ['count-zero.gltf', gltfWith((j) => (j.accessors[1].count = 0)), 'accessors', 1, /count: expected an integer ≥ 1, got 0/],
  ['accessor-offset.gltf', gltfWith((j) => (j.accessors[3].byteOffset = 200)), 'accessors', 3, /past the end of bufferViews\[1\]/],
  ['component-type.gltf', gltfWith((j) => (j.accessors[0].componentType = 5130)), 'accessors', 0, /componentType: expected one of 5120, .* got 5130/],
  ['accessor-view.gltf', gltfWith((j) => (j.accessors[4].bufferView = 9)), 'accessors', 4, /bufferView: 9 is out of range \(expected an index into bufferViews, from 0 to 3\)/],
  ['no-view.gltf', gltfWith((j) => delete j.accessors[5].bufferView), 'accessors', 5, /bufferView: the field is missing/],
  ['sparse.gltf', gltfWith((j) => (j.accessors[6].sparse = { count: 1 })), 'accessors', 6, /sparse accessors are not supported/],
  ['view-past-buffer.gltf', gltfWith((j) => (j.bufferViews[3].byteLength = 5000)), 'bufferViews', 3, /bytes 1496 to 6496 run past the end of buffers\[0\] \(byteLength 2264\)/],
  ['view-stride.gltf', gltfWith((j) => (j.bufferViews[0].byteStride = 30)), 'bufferViews', 0, /byteStride: 30 is not a multiple of 4/],
  ['view-buffer.gltf', gltfWith((j) => (j.bufferViews[1].buffer = 1)), 'bufferViews', 1, /buffer: 1 is out of range \(expected an index into buffers, from 0 to 0\)/],
  ['buffer-missing.gltf', gltfWith((j) => (j.buffers[0].uri = 'gone.bin')), 'buffers', 0, /uri: "gone\.bin" could not be loaded: https:\/\/models\.test\/bad\/gone\.bin: HTTP 404 Not Found/],
  ['buffer-short.gltf', gltfWith(() => {}), 'buffers', 0, /byteLength: "scene\.bin" has 2000 bytes, fewer than the 2264 declared \(truncated\?\)/, { 'scene.bin': GOOD_BIN.slice(0, 2000) }],
  ['buffer-no-uri.gltf', gltfWith((j) => delete j.buffers[0].uri), 'buffers', 0, /uri: the field is missing and the file has no binary chunk/],
  ['bad-data-uri.gltf', gltfWith((j) => (j.buffers[0].uri = 'data:application/octet-stream;base64,@@@')), 'buffers', 0, /uri: the data: URI does not decode/],
  ['short-data-uri.gltf', gltfWith((j) => (j.buffers[0].uri = 'data:application/octet-stream;base64,AAAA')), 'buffers', 0, /the data: URI has 3 bytes, fewer than the 2264 declared/],
  ['no-position.gltf', gltfWith((j) => delete j.meshes[1].primitives[0].attributes.POSITION), 'meshes', 1, /primitives\[0\]\.attributes\.POSITION: the field is missing/],
  ['position-vec2.gltf', gltfWith((j) => (j.meshes[0].primitives[0].attributes.POSITION = 2)), 'meshes', 0, /attributes\.POSITION: accessors\[2\] is VEC2 of componentType 5126, which POSITION cannot be/],
  ['counts-differ.gltf', gltfWith((j) => (j.meshes[1].primitives[0].attributes.NORMAL = 1)), 'meshes', 1, /attributes\.NORMAL: accessors\[1\] has 24 elements, but the primitive's other attributes have 16/],
  ['indices-float.gltf', gltfWith((j) => (j.meshes[0].primitives[0].indices = 0)), 'meshes', 0, /indices: accessors\[0\] is VEC3 of componentType 5126/],
  ['index-range.gltf', gltfWith(() => {}), 'meshes', 0, /indices: accessors\[3\]\[0\] is 65535, out of range \(expected less than 24, the vertex count\)/, { 'scene.bin': binWith(768, 65535, 'u16') }],
  ['nan-position.gltf', gltfWith(() => {}), 'meshes', 0, /attributes\.POSITION: accessors\[0\] holds NaN at component 0/, { 'scene.bin': binWith(0, NaN, 'f32') }],
  ['morph.gltf', gltfWith((j) => (j.meshes[0].primitives[0].targets = [{ POSITION: 0 }])), 'meshes', 0, /targets: morph targets are not supported/],
  ['no-primitives.gltf', gltfWith((j) => (j.meshes[1].primitives = [])), 'meshes', 1, /primitives: expected a non-empty array of primitives, got an array/],
  ['material-range.gltf', gltfWith((j) => (j.meshes[2].primitives[0].material = 7)), 'meshes', 2, /material: 7 is out of range \(expected an index into materials, from 0 to 2\)/],
  ['mode-9.gltf', gltfWith((j) => (j.meshes[0].primitives[0].mode = 9)), 'meshes', 0, /mode: expected an integer from 0 to 6, got 9/],
  ['color-range.gltf', gltfWith((j) => (j.materials[1].pbrMetallicRoughness.baseColorFactor = [2, 0, 0, 1])), 'materials', 1, /baseColorFactor\[0\]: expected a number from 0 to 1, got 2/],
  ['texture-range.gltf', gltfWith((j) => (j.materials[0].pbrMetallicRoughness.baseColorTexture.index = 3)), 'materials', 0, /baseColorTexture\.index: 3 is out of range/],
  ['texcoord-1.gltf', gltfWith((j) => (j.materials[0].pbrMetallicRoughness.baseColorTexture.texCoord = 1)), 'materials', 0, /TEXCOORD_1 is not supported/],
  ['texture-source.gltf', gltfWith((j) => (j.textures[0].source = 2)), 'textures', 0, /source: 2 is out of range \(expected an index into images, from 0 to 0\)/],
  ['image-missing.gltf', gltfWith((j) => (j.images[0].uri = 'gone.png')), 'images', 0, /uri: "gone\.png" could not be loaded/],
  ['image-not-image.gltf', gltfWith(() => {}), 'images', 0, /not a PNG, JPEG, WebP or GIF image \(11 bytes starting with "not a pi"\)/, { 'checker.png': encode('not a pic!!') }],
  ['child-range.gltf', gltfWith((j) => j.nodes[3].children.push(12)), 'nodes', 3, /children\[2\]: 12 is out of range \(expected an index into nodes, from 0 to 4\)/],
  ['mesh-range.gltf', gltfWith((j) => (j.nodes[4].mesh = 3)), 'nodes', 4, /mesh: 3 is out of range \(expected an index into meshes, from 0 to 2\)/],
  ['self-child.gltf', gltfWith((j) => (j.nodes[2].children = [2])), 'nodes', 2, /children\[0\]: node 2 lists itself as its child/],
  ['two-parents.gltf', gltfWith((j) => (j.nodes[4].children = [0])), 'nodes', 4, /children\[0\]: node 0 is already a child of node 1/],
  // base (3) → arm (1) → box (0) → base: a cycle; scenes[0] then lists a node that is no root.
  ['cycle.gltf', gltfWith((j) => (j.nodes[0].children = [3])), 'nodes', 3, /children\[0\]: the node tree has a cycle: 3 → 1 → 0 → 3/],
  ['matrix-15.gltf', gltfWith((j) => j.nodes[1].matrix.pop()), 'nodes', 1, /matrix: expected an array of 16 finite numbers, got an array of length 15/],
  ['matrix-nan.gltf', gltfWith((j) => (j.nodes[1].matrix[5] = 'NaN')), 'nodes', 1, /matrix\[5\]: expected a finite number, got the string "NaN"/],
  ['rotation-length.gltf', gltfWith((j) => (j.nodes[3].rotation = [0, 0.5, 0, 0.5])), 'nodes', 3, /rotation: the quaternion has length 0\.707\d*, not 1/],
  ['scale-null.gltf', gltfWith((j) => (j.nodes[0].scale = [1, null, 1])), 'nodes', 0, /scale\[1\]: expected a finite number, got null/],
  ['scene-range.gltf', gltfWith((j) => j.scenes[0].nodes.push(5)), 'scenes', 0, /nodes\[2\]: 5 is out of range/],
  ['scene-child.gltf', gltfWith((j) => j.scenes[0].nodes.push(2)), 'scenes', 0, /nodes\[2\]: node 2 is a child of node 3, not a root/],
  ['scene-index.gltf', gltfWith((j) => (j.scene = 1)), 'scene', null, /^scene: 1 is out of range \(expected an index into scenes, from 0 to 0\)/],
];

describe('every bad file rejects with a ModelError naming the file, the field and the index', () => {
  it('the cases cover every kind of fault asked for', () => {
    const names = CASES.map(([n]) => n).join(' ');
    for (const kind of ['truncated.glb', 'wrong-magic', 'truncated.gltf', 'absurd-count', 'accessor-offset', 'child-range', 'cycle', 'buffer-missing', 'draco', 'ktx2', 'meshopt']) {
      expect(names).toContain(kind);
    }
    expect(new Set(CASES.map(([n]) => n)).size).toBe(CASES.length);
  });

  for (const [name, bytes, field, index, pattern, files] of CASES) {
    it(name, async () => {
      const url = `https://models.test/bad/${name}`;
      const err = await parseGLTF(bytes, { url, load: filesLoader(files) }).then(
        () => null,
        (e) => e,
      );
      expect(err, 'loaded without an error').toBeInstanceOf(ModelError);
      expect(err.url).toBe(url);
      expect(err.field).toBe(field);
      expect(err.index).toBe(index);
      expect(typeof err.expected).toBe('string');
      expect(err.message.startsWith(`${url}: ${index === null ? field : `${field}[${index}]`}`), err.message).toBe(true);
      expect(err.message.slice(url.length + 2)).toMatch(pattern);
    });
  }
});

describe('seeded random damage to a GLB', () => {
  it('every damaged file parses or rejects with a ModelError (never another error)', async () => {
    // Re-run one case: the seed is in the failure message; RUNS bounds the work, not a clock.
    const RUNS = 400;
    const random = rng(28);
    let rejected = 0;
    for (let run = 0; run < RUNS; run++) {
      const bytes = GOOD_GLB.slice();
      const kind = run % 3;
      if (kind === 0) {
        // Cut short anywhere.
        const cut = Math.floor(random() * bytes.length);
        const err = await parseGLTF(bytes.slice(0, cut), { url: 'cut.glb' }).then(() => null, (e) => e);
        expect(err, `run ${run}: cut at ${cut}`).toBeInstanceOf(ModelError);
        rejected++;
        continue;
      }
      // Flip 1 to 4 bytes, in the JSON chunk (kind 1) or anywhere (kind 2).
      const span = kind === 1 ? 20 + jsonChunkLength : bytes.length;
      const flips = [];
      for (let k = 0; k < 1 + Math.floor(random() * 4); k++) {
        const at = Math.floor(random() * span);
        const value = Math.floor(random() * 256);
        flips.push([at, value]);
        bytes[at] = value;
      }
      const err = await parseGLTF(bytes, { url: 'flipped.glb' }).then(() => null, (e) => e);
      if (err !== null) {
        expect(err, `run ${run}: bytes ${JSON.stringify(flips)} gave ${err}`).toBeInstanceOf(ModelError);
        expect(err.message.startsWith('flipped.glb: ')).toBe(true);
        rejected++;
      }
    }
    // Most damage is caught; some (a changed float in the binary chunk) is a valid file.
    expect(rejected).toBeGreaterThan(RUNS / 2);
  });
});

describe('GLTFLoader.load: limits, hangs and missing files', () => {
  /** A fetch over named bodies (bytes or streams); unknown names are 404. */
  const serving = (bodies) => {
    const calls = [];
    const fetch = async (url, init) => {
      calls.push(url);
      const name = String(url).replace(/^.*\//, '');
      if (!(name in bodies)) return new Response('missing', { status: 404, statusText: 'Not Found' });
      const body = typeof bodies[name] === 'function' ? bodies[name](init) : bodies[name];
      return new Response(body, { status: 200 });
    };
    return { fetch, calls };
  };
  const gl = /** @type {any} */ ({});

  it('a missing buffer file rejects naming the glTF, buffers[0] and the URL that failed', async () => {
    const { fetch, calls } = serving({ 'scene.gltf': bytesOf('scene.gltf') });
    const err = await GLTFLoader.load(gl, 'https://h.test/m/scene.gltf', { fetch }).catch((e) => e);
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toBe('https://h.test/m/scene.gltf: buffers[0].uri: "scene.bin" could not be loaded: https://h.test/m/scene.bin: HTTP 404 Not Found');
    expect([err.field, err.index]).toEqual(['buffers', 0]);
    expect(calls).toEqual(['https://h.test/m/scene.gltf', 'https://h.test/m/scene.bin']);
  });

  it('a missing glTF file itself is an HTTP error naming it', async () => {
    const err = await GLTFLoader.load(gl, 'https://h.test/none.glb', serving({})).catch((e) => e);
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toBe('https://h.test/none.glb: HTTP 404 Not Found');
  });

  it('maxBytes counts every file together, and an endless buffer stops at it', async () => {
    const total = bytesOf('scene.gltf').length + GOOD_BIN.length;
    const files = { 'scene.gltf': bytesOf('scene.gltf'), 'scene.bin': GOOD_BIN };
    let err = await GLTFLoader.load(gl, 'https://h.test/scene.gltf', { ...serving(files), maxBytes: total - 1 }).catch((e) => e);
    expect(err).toBeInstanceOf(ModelError);
    expect(err.message).toMatch(/buffers\[0\]\.uri: "scene\.bin" could not be loaded: https:\/\/h\.test\/scene\.bin: the file is at least \d+ bytes, over the limit of \d+ bytes/);
    // An endless stream for the buffer: it is cancelled just past the limit.
    let pulled = 0;
    let cancelled = false;
    const endless = () =>
      new ReadableStream({
        pull(c) {
          pulled += 65536;
          c.enqueue(new Uint8Array(65536));
        },
        cancel() {
          cancelled = true;
        },
      });
    err = await GLTFLoader.load(gl, 'https://h.test/scene.gltf', { ...serving({ 'scene.gltf': bytesOf('scene.gltf'), 'scene.bin': endless }), maxBytes: 1 << 20 }).catch((e) => e);
    expect(err).toBeInstanceOf(ModelError);
    expect(err.field).toBe('buffers');
    expect(cancelled).toBe(true);
    expect(pulled).toBeLessThan((1 << 20) + 4 * 65536);
  });

  it('an image whose header declares more pixels than the GPU takes is refused before decoding', async () => {
    // checker.png with its IHDR saying 100000 × 64: 366 bytes that would decode to 25 MB.
    const png = PNG.slice();
    new DataView(png.buffer).setUint32(16, 100000);
    const files = { 'scene.gltf': bytesOf('scene.gltf'), 'scene.bin': GOOD_BIN, 'checker.png': png };
    let decoded = 0;
    const stubGL = { MAX_TEXTURE_SIZE: 0x0d33, getParameter: (p) => (p === 0x0d33 ? 4096 : null) };
    const before = globalThis.createImageBitmap;
    globalThis.createImageBitmap = async () => {
      decoded++;
      throw new Error('not reached');
    };
    try {
      const err = await GLTFLoader.load(stubGL, 'https://h.test/scene.gltf', serving(files)).catch((e) => e);
      expect(err).toBeInstanceOf(ModelError);
      expect(err.message).toBe("https://h.test/scene.gltf: images[0]: the image is 100000×64 pixels (as its header says), larger than this GPU's MAX_TEXTURE_SIZE of 4096");
      expect(decoded).toBe(0);
    } finally {
      globalThis.createImageBitmap = before;
    }
  });

  it('a buffer that never arrives is ended by the signal, with its reason', async () => {
    const stalled = () => new ReadableStream({ start() {} });
    const signal = AbortSignal.timeout(100);
    const err = await GLTFLoader.load(gl, 'https://h.test/scene.gltf', { ...serving({ 'scene.gltf': bytesOf('scene.gltf'), 'scene.bin': stalled }), signal }).catch((e) => e);
    expect(signal.aborted).toBe(true);
    expect(err).toBe(signal.reason);
  });
});
