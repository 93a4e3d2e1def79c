// A glTF 2.0 file, from its bytes to checked data: the container read (gltfContainer.js), the
// document checked (gltfDocument.js), the buffers and images loaded and the accessors read
// (gltfData.js). Pure: no DOM, no WebGL, so that every bad file can be tested in Node.
import { readGLTFContainer } from './gltfContainer.js';
import { checkDocument } from './gltfDocument.js';
import { loadBuffers, loadImages, readMeshes } from './gltfData.js';
import { ModelError } from './ModelError.js';

/**
 * @typedef {object} GLTFData
 * What {@link parseGLTF} read; GLTFLoader makes the GL objects from it.
 * @property {Record<string, any>} json the file's JSON, as parsed (not modified)
 * @property {import('./gltfDocument.js').GLTFDocument} document the checked document, defaults filled in
 * @property {Uint8Array[]} buffers each buffer's bytes
 * @property {ReturnType<typeof readMeshes>} meshes each mesh's primitives with their attribute data
 * @property {{ bytes: Uint8Array, mimeType: string, size: { width: number, height: number } | null, name?: string }[]} images
 *   each image's encoded bytes, and the size its header declares
 */

/**
 * Reads a glTF 2.0 file (.gltf JSON or .glb) and everything it refers to, and checks it.
 *
 * Supported: buffers in the GLB, in data: URIs or in files (through `load`); images in
 * buffer views, data: URIs or files; attributes POSITION, NORMAL, TANGENT, TEXCOORD_0,
 * TEXCOORD_1, COLOR_0 (others, such as JOINTS_0, are checked but not read) and indices; every
 * primitive mode; the node tree with matrices or translation, rotation and scale; materials'
 * factors and texture references. Rejected with a clear error: required extensions, sparse
 * accessors, accessors without a buffer view, morph targets and texture coordinates other
 * than TEXCOORD_0. Skins, animations and cameras are ignored.
 *
 * Nothing is allocated in proportion to a count the file declares before the bytes that
 * count needs are known to exist.
 *
 * @param {Uint8Array | ArrayBuffer} bytes the whole .gltf or .glb file
 * @param {object} options
 * @param {string} options.url the file's URL or name: first in every error message, and the
 *   base for relative URIs
 * @param {import('./gltfData.js').ResourceLoader} [options.load] loads a file the glTF refers
 *   to (a resolved URL) and resolves to its bytes, or rejects with a ModelError; without it,
 *   only self-contained files (GLB, data: URIs) can be read
 * @returns {Promise<GLTFData>}
 * @throws {import('./ModelError.js').ModelError} naming the file, the field, the index and
 *   the path of the first problem (`Duck.gltf: accessors[3].count: ...`)
 */
export async function parseGLTF(bytes, { url, load = noExternalFiles(url) }) {
  const view = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  const { json, bin } = readGLTFContainer(view, url);
  const document = checkDocument(json, url, { bin });
  const buffers = await loadBuffers(document, bin, url, load);
  const meshes = readMeshes(url, document, buffers);
  const images = await loadImages(url, document, buffers, load);
  return { json, document, buffers, meshes, images };
}

/** The loader used when none is given: every external file is an error. */
function noExternalFiles(url) {
  return async (target) => {
    throw new ModelError(`${target}: no loader for files outside ${url} (pass options.load)`, { url: target });
  };
}
