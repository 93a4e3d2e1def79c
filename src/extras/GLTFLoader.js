// Loading a glTF 2.0 model (.gltf or .glb) into gyrogl objects: a Transform per node, a
// Mesh per primitive with a lit default program, Textures for the base colour. The file is
// read and checked by parseGLTF (pure, tested in Node); this file makes the GL objects.
import { Geometry } from '../core/Geometry.js';
import { Mesh } from '../core/Mesh.js';
import { Texture } from '../core/Texture.js';
import { Transform } from '../core/Transform.js';
import { ModelError } from './ModelError.js';
import { DEFAULT_MAX_MODEL_BYTES } from './loadModel.js';
import { decodeImage } from './loadTexture.js';
import { fetchChecked, readBytesLimited } from './fetchLimited.js';
import { pathOf } from './gltfCheck.js';
import { parseGLTF } from './parseGLTF.js';
import { createGLTFProgram } from './gltfProgram.js';

/**
 * @typedef {object} GLTFMaterial
 * A material as OGL's GLTFLoader gives it: the glTF fields, defaults filled in, each texture
 * reference with its Texture added.
 * @property {string} [name]
 * @property {[number, number, number, number]} baseColorFactor linear RGBA, 0 … 1
 * @property {{ index: number, texCoord: number, texture: Texture } | undefined} baseColorTexture
 * @property {number} metallicFactor
 * @property {number} roughnessFactor
 * @property {{ index: number, texCoord: number, texture: Texture } | undefined} metallicRoughnessTexture
 * @property {{ index: number, texCoord: number, texture: Texture } | undefined} normalTexture
 * @property {{ index: number, texCoord: number, texture: Texture } | undefined} occlusionTexture
 * @property {{ index: number, texCoord: number, texture: Texture } | undefined} emissiveTexture
 * @property {[number, number, number]} emissiveFactor
 * @property {'OPAQUE' | 'MASK' | 'BLEND'} alphaMode
 * @property {number} alphaCutoff
 * @property {boolean} doubleSided
 */

/**
 * @typedef {object} GLTF
 * What {@link GLTFLoader.load} gives, in the shape of OGL 1.0.11's GLTFLoader.
 * @property {Record<string, any>} json the file's JSON
 * @property {Uint8Array[]} buffers each buffer's bytes
 * @property {(HTMLImageElement | ImageBitmap)[]} images decoded
 * @property {Texture[]} textures one per glTF texture
 * @property {GLTFMaterial[]} materials
 * @property {{ name?: string, primitives: Mesh[] }[]} meshes one Mesh per primitive (a mesh used
 *   by several nodes: these are the first node's; the others get Meshes that share geometry and program)
 * @property {Transform[]} nodes one per glTF node, matrices up to date
 * @property {Transform[][]} scenes each scene's root nodes
 * @property {Transform[]} scene the default scene (`json.scene`, else the first scene, else
 *   every root node)
 */

/**
 * An image's bytes decoded; an error names the image.
 * @param {string} url
 * @param {number} index
 * @param {{ bytes: Uint8Array, mimeType: string, size: { width: number, height: number } | null, name?: string }} image
 * @param {any} gl
 */
async function decode(url, index, { bytes, mimeType, size, name }, gl) {
  const limit = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  const tooBig = (width, height, how) =>
    pathOf(url, 'images', index).fail(`the image is ${width}×${height} pixels${how}, larger than this GPU's MAX_TEXTURE_SIZE of ${limit}`, `at most ${limit} pixels a side`);
  // Before decoding: a small file may declare a picture far too large to decode.
  if (size && (size.width > limit || size.height > limit)) tooBig(size.width, size.height, ' (as its header says)');
  let image;
  try {
    image = await decodeImage(new Blob([/** @type {BlobPart} */ (bytes)], { type: mimeType }), false, false);
  } catch (err) {
    return pathOf(url, 'images', index).fail(`the ${mimeType} image (${bytes.length} bytes) could not be decoded`, 'an image this browser decodes', err);
  }
  const width = 'naturalWidth' in image ? image.naturalWidth : image.width;
  const height = 'naturalHeight' in image ? image.naturalHeight : image.height;
  if (width > limit || height > limit) tooBig(width, height, '');
  if (name !== undefined) /** @type {any} */ (image).name = name;
  return image;
}

/** A Texture per glTF texture; glTF's texture coordinates start at the image's top left, so no flip. */
function makeTextures(gl, doc, images) {
  return doc.textures.map(({ source, sampler, name }) => {
    const s = sampler === null ? null : doc.samplers[sampler];
    /** @type {Record<string, any>} */
    const options = { image: images[source], flipY: false, wrapS: s?.wrapS ?? gl.REPEAT, wrapT: s?.wrapT ?? gl.REPEAT };
    if (s?.magFilter !== undefined) options.magFilter = s.magFilter;
    if (s?.minFilter !== undefined) options.minFilter = s.minFilter;
    const texture = new Texture(gl, options);
    /** @type {any} */ (texture).name = name;
    return texture;
  });
}

/** The materials with a Texture beside each texture index. */
function makeMaterials(doc, textures) {
  const withTexture = (info) => (info === undefined ? undefined : { ...info, texture: textures[info.index] });
  return doc.materials.map((m) => ({
    ...m,
    baseColorTexture: withTexture(m.baseColorTexture),
    metallicRoughnessTexture: withTexture(m.metallicRoughnessTexture),
    normalTexture: withTexture(m.normalTexture),
    occlusionTexture: withTexture(m.occlusionTexture),
    emissiveTexture: withTexture(m.emissiveTexture),
  }));
}

/** A Mesh per primitive, each with its Geometry and default program. */
function makeMeshes(gl, data, materials) {
  const white = new Texture(gl, { image: new Uint8Array([255, 255, 255, 255]), width: 1, height: 1, generateMipmaps: false });
  return data.meshes.map(({ name, extras, primitives }) => ({
    name,
    primitives: primitives.map(({ attributes, material, mode }) => {
      /** @type {Record<string, any>} */
      const geometryAttributes = {};
      for (const [key, a] of Object.entries(attributes)) {
        geometryAttributes[key] = { data: a.data, size: a.size, type: a.type, normalized: a.normalized, count: a.count, min: a.min, max: a.max };
      }
      const geometry = new Geometry(gl, geometryAttributes);
      const program = createGLTFProgram(gl, { attributes, material: material === null ? null : materials[material], white });
      /** @type {Mesh & { name?: string, extras?: any }} */
      const mesh = new Mesh(gl, { geometry, program, mode });
      mesh.name = name;
      mesh.extras = extras;
      return mesh;
    }),
  }));
}

/** A Transform per node, its primitives as children, the hierarchy, matrices up to date. */
function makeNodes(gl, doc, meshes) {
  const used = new Set();
  const nodes = doc.nodes.map((n) => {
    /** @type {Transform & { name?: string, extras?: any, extensions?: any }} */
    const node = new Transform();
    node.name = n.name;
    node.extras = n.extras;
    node.extensions = n.extensions;
    if (n.matrix) {
      node.matrix.copy(n.matrix);
      node.decompose();
    } else {
      node.position.copy(/** @type {number[]} */ (n.translation));
      node.quaternion.copy(/** @type {number[]} */ (n.rotation));
      node.scale.copy(/** @type {number[]} */ (n.scale));
    }
    node.updateMatrix();
    if (n.mesh !== null) {
      const first = !used.has(n.mesh);
      used.add(n.mesh);
      for (const primitive of meshes[n.mesh].primitives) {
        const mesh = first ? primitive : new Mesh(gl, { geometry: primitive.geometry, program: primitive.program, mode: primitive.mode });
        if (!first) Object.assign(mesh, { name: primitive.name, extras: primitive.extras });
        mesh.setParent(node);
      }
    }
    return node;
  });
  doc.nodes.forEach((n, i) => n.children.forEach((c) => nodes[c].setParent(nodes[i])));
  for (let i = 0; i < nodes.length; i++) if (doc.parents[i] < 0) nodes[i].updateMatrixWorld(true);
  return nodes;
}

/** The scenes as lists of root nodes, and the default scene. */
function makeScenes(doc, nodes) {
  const scenes = doc.scenes.map((s) => Object.assign(s.nodes.map((i) => nodes[i]), { name: s.name, extras: s.extras }));
  const roots = nodes.filter((_, i) => doc.parents[i] < 0);
  return { scenes, scene: scenes[doc.scene ?? 0] ?? roots };
}

/**
 * A loader for files the glTF refers to: resolved URLs fetched with `fetch`, the bytes of all
 * files together limited to `budget.left`.
 */
function fetchingLoader(fetchImpl, signal, budget, maxBytes) {
  return async (target) => {
    const response = await fetchChecked(fetchImpl, target, signal, ModelError);
    const bytes = await readBytesLimited(response, target, budget.left, signal, ModelError);
    budget.left -= bytes.length;
    if (budget.left < 0) throw new ModelError(`${target}: the model's files together exceed ${maxBytes} bytes (option maxBytes)`, { url: target });
    return bytes;
  };
}

/**
 * glTF 2.0 models into gyrogl objects, with OGL 1.0.11's name and result shape, so that OGL's
 * glTF code runs with its import changed: `const gltf = await GLTFLoader.load(gl, 'duck.glb')`,
 * then `gltf.scene.forEach((root) => root.setParent(scene))`.
 *
 * Supported, as teaching needs it: `.gltf` with external or data: URI buffers and images,
 * and `.glb`; meshes with POSITION, NORMAL, TEXCOORD_0, TANGENT, TEXCOORD_1, COLOR_0 and
 * indices (any primitive mode); the node tree with a matrix or translation, rotation and
 * scale (world matrices as OGL's loader gives them); materials' factors and textures, and a
 * default lit program per primitive showing the base colour factor × base colour texture
 * (see createGLTFProgram in gltfProgram.js; replace `mesh.program` to draw otherwise).
 *
 * Not supported: **skins, morph targets, animations, cameras and lights** (skins, animations,
 * cameras and lights are ignored, so a skinned mesh is drawn in its bind pose, still; morph
 * targets are rejected), sparse accessors, and every extension a
 * file lists in `extensionsRequired` (Draco, KTX2, meshopt ...), which is rejected with an
 * error naming the file and the extension. Differences from OGL: docs/differences-from-ogl.md.
 *
 * Every problem rejects with a {@link ModelError} whose message names the file, the field, the
 * index and the path (`model.gltf: accessors[3].count: ...`): a GLB that is truncated or has
 * the wrong magic, JSON that does not parse, accessors past the end of their buffer, absurd
 * counts, references out of range, cycles in the node tree, buffers or images that are
 * missing or too short. The checks run before any GL object is made; nothing is allocated
 * in proportion to a count the file declares.
 *
 * @example
 * import { GLTFLoader, Transform } from 'gyrogl';
 *
 * const scene = new Transform();
 * const gltf = await GLTFLoader.load(gl, 'models/rocket.glb');
 * for (const root of gltf.scene) root.setParent(scene);
 * // Every primitive is a Mesh with a lit program of its material:
 * const first = gltf.meshes[0].primitives[0];
 * console.log(first.geometry.attributes.position.count, gltf.materials[0]?.baseColorFactor);
 */
export class GLTFLoader {
  /**
   * Loads a glTF or GLB file and the files it refers to (resolved against `src`).
   * @param {import('../core/Renderer.js').GLContext} gl the context of a Renderer
   * @param {string | URL} src the .gltf or .glb file
   * @param {object} [options]
   * @param {typeof fetch} [options.fetch=globalThis.fetch] how every file is fetched (tests, or a
   *   page that serves the files a reader dropped: any fetch-like function that returns a Response)
   * @param {AbortSignal} [options.signal] aborts the loading; the promise then rejects with its reason
   * @param {number} [options.maxBytes=DEFAULT_MAX_MODEL_BYTES] the most bytes all files together may have (64 MiB)
   * @returns {Promise<GLTF>}
   * @throws {ModelError}
   */
  static async load(gl, src, options = {}) {
    const { fetch: fetchImpl = globalThis.fetch, signal, maxBytes = DEFAULT_MAX_MODEL_BYTES } = options;
    const url = String(src);
    if (typeof fetchImpl !== 'function') throw new ModelError(`${url}: no fetch() available (pass options.fetch)`, { url });
    const budget = { left: maxBytes };
    const load = fetchingLoader(fetchImpl, signal, budget, maxBytes);
    const bytes = await load(url);
    const data = await parseGLTF(bytes, { url, load });
    signal?.throwIfAborted();
    const images = [];
    for (let i = 0; i < data.images.length; i++) images.push(await decode(url, i, data.images[i], gl));
    signal?.throwIfAborted();
    return GLTFLoader.build(gl, data, images);
  }

  /**
   * Makes the GL objects from data that {@link parseGLTF} read and images already decoded.
   * @param {import('../core/Renderer.js').GLContext} gl
   * @param {import('./parseGLTF.js').GLTFData} data
   * @param {(HTMLImageElement | ImageBitmap)[]} images one per `data.images`, in order
   * @returns {GLTF}
   */
  static build(gl, data, images) {
    const doc = data.document;
    const textures = makeTextures(gl, doc, images);
    const materials = /** @type {GLTFMaterial[]} */ (makeMaterials(doc, textures));
    const meshes = makeMeshes(gl, data, materials);
    const nodes = makeNodes(gl, doc, meshes);
    const { scenes, scene } = makeScenes(doc, nodes);
    return { json: data.json, buffers: data.buffers, images, textures, materials, meshes, nodes, scenes, scene };
  }
}
