// Checking a glTF 2.0 document's JSON before any data is read: every index in range, every
// accessor inside its buffer view and every view inside its buffer (by the sizes the file
// declares; the bytes themselves are checked when they arrive, gltfData.js), the node tree a
// tree, and only the parts of glTF this loader draws. The result is the document in a
// normalised form (defaults filled in) that gltfData.js and GLTFLoader read.
import { describe } from '../math/describe.js';
import { integer, numbers, object, optionalString, pathOf, reference, scalar, topList } from './gltfCheck.js';

/** Bytes per component, by accessor componentType. */
export const COMPONENT_BYTES = Object.freeze({ 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 });

/** Components per element, by accessor type. */
export const TYPE_SIZE = Object.freeze({ SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 });

const FLOAT = 5126;
const UNSIGNED_BYTE = 5121;
const UNSIGNED_SHORT = 5123;
const UNSIGNED_INT = 5125;

/**
 * What a primitive's vertex attributes may be: accessor type and component types (for
 * integer types only normalized ones, which the GPU maps to [0, 1]). Other semantics
 * (JOINTS_n, WEIGHTS_n, TEXCOORD_2 ...) are checked as accessors but not read.
 */
const SEMANTICS = Object.freeze({
  POSITION: { types: ['VEC3'], components: [FLOAT] },
  NORMAL: { types: ['VEC3'], components: [FLOAT] },
  TANGENT: { types: ['VEC4'], components: [FLOAT] },
  TEXCOORD_0: { types: ['VEC2'], components: [FLOAT, UNSIGNED_BYTE, UNSIGNED_SHORT] },
  TEXCOORD_1: { types: ['VEC2'], components: [FLOAT, UNSIGNED_BYTE, UNSIGNED_SHORT] },
  COLOR_0: { types: ['VEC3', 'VEC4'], components: [FLOAT, UNSIGNED_BYTE, UNSIGNED_SHORT] },
});

/** Extensions a file may require, and what each is for, to say so when one is required. */
const EXTENSION_PURPOSE = Object.freeze({
  KHR_draco_mesh_compression: 'Draco-compressed meshes',
  KHR_texture_basisu: 'KTX2 (Basis Universal) textures',
  EXT_meshopt_compression: 'meshopt-compressed buffers',
  KHR_mesh_quantization: 'quantized vertex attributes',
  EXT_texture_webp: 'WebP textures',
  KHR_texture_transform: 'texture transforms',
});

const MAG_FILTERS = [9728, 9729];
const MIN_FILTERS = [9728, 9729, 9984, 9985, 9986, 9987];
const WRAPS = [33071, 33648, 10497];
const ALPHA_MODES = ['OPAQUE', 'MASK', 'BLEND'];

/** One of `allowed`, or `fallback` when undefined. */
function oneOf(path, value, allowed, fallback) {
  if (value === undefined) return fallback;
  if (!allowed.includes(value)) {
    const expected = `one of ${allowed.map((a) => JSON.stringify(a)).join(', ')}`;
    path.fail(`expected ${expected}, got ${describe(value, true)}`, expected);
  }
  return value;
}

function checkAsset(url, json) {
  const asset = object(pathOf(url, 'asset'), json.asset);
  const version = asset.version;
  const expected = 'the string "2.0" (glTF 2.0)';
  if (typeof version !== 'string') pathOf(url, 'asset').at('version').fail(`expected ${expected}, got ${describe(version, true)}`, expected);
  if (!/^2\.\d+$/.test(version)) pathOf(url, 'asset').at('version').fail(`glTF ${version} is not supported (expected ${expected})`, expected);
  if (asset.minVersion !== undefined && asset.minVersion !== '2.0') {
    pathOf(url, 'asset').at('minVersion').fail(`the file needs glTF ${describe(asset.minVersion, true)} (this loader reads 2.0)`, '"2.0"');
  }
}

function checkExtensions(url, json) {
  const required = json.extensionsRequired;
  if (required === undefined) return;
  if (!Array.isArray(required)) pathOf(url, 'extensionsRequired').fail(`expected an array of strings, got ${describe(required, true)}`, 'an array of strings');
  required.forEach((name, i) => {
    const path = pathOf(url, 'extensionsRequired', i);
    if (typeof name !== 'string') path.fail(`expected a string, got ${describe(name, true)}`, 'an extension name');
    const purpose = EXTENSION_PURPOSE[name] ? ` (${EXTENSION_PURPOSE[name]})` : '';
    path.fail(`the file requires the extension ${name}${purpose}, which gyrogl's GLTFLoader does not support`, 'no required extensions');
  });
}

function checkBuffers(url, json, bin) {
  return topList(url, json, 'buffers').map((b, i) => {
    const path = pathOf(url, 'buffers', i);
    const byteLength = integer(path.at('byteLength'), b.byteLength, { min: 1 });
    const uri = optionalString(path.at('uri'), b.uri);
    if (uri === undefined && !(i === 0 && bin)) {
      const expected = 'a uri (only the first buffer of a .glb may leave it out)';
      path.at('uri').fail(`the field is missing and the file has no binary chunk for it (expected ${expected})`, expected);
    }
    return { byteLength, uri: uri ?? null, name: b.name };
  });
}

function checkBufferViews(url, json, buffers) {
  return topList(url, json, 'bufferViews').map((v, i) => {
    const path = pathOf(url, 'bufferViews', i);
    const buffer = reference(path.at('buffer'), v.buffer, 'buffers', buffers.length);
    const byteOffset = integer(path.at('byteOffset'), v.byteOffset, { fallback: 0 });
    const byteLength = integer(path.at('byteLength'), v.byteLength, { min: 1 });
    const available = buffers[buffer].byteLength;
    if (byteOffset + byteLength > available) {
      path.fail(`bytes ${byteOffset} to ${byteOffset + byteLength} run past the end of buffers[${buffer}] (byteLength ${available})`, `a range inside buffers[${buffer}]`);
    }
    const byteStride = v.byteStride === undefined ? 0 : integer(path.at('byteStride'), v.byteStride, { min: 4, max: 252 });
    if (byteStride % 4 !== 0) path.at('byteStride').fail(`${byteStride} is not a multiple of 4`, 'a multiple of 4 from 4 to 252');
    return { buffer, byteOffset, byteLength, byteStride };
  });
}

function checkAccessors(url, json, views) {
  return topList(url, json, 'accessors').map((a, i) => {
    const path = pathOf(url, 'accessors', i);
    if (a.sparse !== undefined) path.at('sparse').fail('sparse accessors are not supported by this loader', 'an accessor without sparse');
    if (a.bufferView === undefined) {
      path.at('bufferView').fail('the field is missing (an accessor of zeros without data is not supported)', 'an index into bufferViews');
    }
    const bufferView = reference(path.at('bufferView'), a.bufferView, 'bufferViews', views.length);
    const componentType = oneOf(path.at('componentType'), a.componentType, Object.keys(COMPONENT_BYTES).map(Number));
    if (componentType === undefined) path.at('componentType').fail('the field is missing', 'a component type');
    const type = oneOf(path.at('type'), a.type, Object.keys(TYPE_SIZE));
    if (type === undefined) path.at('type').fail('the field is missing', 'an accessor type');
    const count = integer(path.at('count'), a.count, { min: 1 });
    const byteOffset = integer(path.at('byteOffset'), a.byteOffset, { fallback: 0 });
    const normalized = a.normalized ?? false;
    if (typeof normalized !== 'boolean') path.at('normalized').fail(`expected true or false, got ${describe(normalized, true)}`, 'a boolean');
    const size = TYPE_SIZE[type];
    const elementBytes = size * COMPONENT_BYTES[componentType];
    const view = views[bufferView];
    const stride = view.byteStride || elementBytes;
    if (stride < elementBytes) {
      path.fail(`an element has ${elementBytes} bytes, more than the byteStride ${stride} of bufferViews[${bufferView}]`, `elements of at most ${stride} bytes`);
    }
    // The last element ends at byteOffset + stride·(count − 1) + elementBytes; checking it
    // before reading is what keeps an absurd count from allocating anything.
    const end = byteOffset + stride * (count - 1) + elementBytes;
    if (end > view.byteLength) {
      path.fail(
        `${count} elements of ${elementBytes} bytes from byte ${byteOffset} need ${end} bytes, past the end of bufferViews[${bufferView}] (byteLength ${view.byteLength})`,
        `elements inside bufferViews[${bufferView}]`,
      );
    }
    return { bufferView, byteOffset, componentType, normalized, count, type, size, stride, min: a.min, max: a.max };
  });
}

/** One primitive: attributes by semantic, indices, material and mode, checked against the accessors. */
function checkPrimitive(path, p, accessors, materialCount) {
  const attributes = object(path.at('attributes'), p.attributes);
  if (attributes.POSITION === undefined) path.at('attributes').at('POSITION').fail('the field is missing (every primitive needs positions)', 'an index into accessors');
  /** @type {Record<string, number>} */
  const checked = {};
  let vertexCount = -1;
  for (const [semantic, value] of Object.entries(attributes)) {
    const at = path.at('attributes').at(semantic);
    const index = reference(at, value, 'accessors', accessors.length);
    const a = accessors[index];
    const rule = SEMANTICS[semantic];
    if (rule) {
      const integerOk = a.componentType === FLOAT || a.normalized;
      if (!rule.types.includes(a.type) || !rule.components.includes(a.componentType) || !integerOk) {
        const what = `${a.type} of componentType ${a.componentType}${a.normalized ? ' (normalized)' : ''}`;
        at.fail(`accessors[${index}] is ${what}, which ${semantic} cannot be`, `${rule.types.join(' or ')} of ${rule.components.join('/')}${rule.components.length > 1 ? ' (integers normalized)' : ''}`);
      }
    }
    if (vertexCount < 0) vertexCount = a.count;
    else if (a.count !== vertexCount) {
      at.fail(`accessors[${index}] has ${a.count} elements, but the primitive's other attributes have ${vertexCount}`, `${vertexCount} elements`);
    }
    checked[semantic] = index;
  }
  let indices = null;
  if (p.indices !== undefined) {
    indices = reference(path.at('indices'), p.indices, 'accessors', accessors.length);
    const a = accessors[indices];
    if (a.type !== 'SCALAR' || ![UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT].includes(a.componentType) || a.normalized) {
      path.at('indices').fail(`accessors[${indices}] is ${a.type} of componentType ${a.componentType}`, 'SCALAR unsigned integers (5121, 5123 or 5125)');
    }
  }
  const material = p.material === undefined ? null : reference(path.at('material'), p.material, 'materials', materialCount);
  const mode = integer(path.at('mode'), p.mode, { max: 6, fallback: 4 });
  if (p.targets !== undefined) path.at('targets').fail('morph targets are not supported by this loader', 'a primitive without targets');
  return { attributes: checked, indices, material, mode, vertexCount };
}

function checkMeshes(url, json, accessors, materialCount) {
  return topList(url, json, 'meshes').map((m, i) => {
    const path = pathOf(url, 'meshes', i);
    if (!Array.isArray(m.primitives) || m.primitives.length === 0) {
      path.at('primitives').fail(`expected a non-empty array of primitives, got ${describe(m.primitives, true)}`, 'a non-empty array');
    }
    const primitives = m.primitives.map((p, k) => checkPrimitive(path.at('primitives').at(k), object(path.at('primitives').at(k), p), accessors, materialCount));
    return { name: m.name, primitives, extras: m.extras };
  });
}

/** A textureInfo (baseColorTexture ...): an index into textures, texture coordinates 0. */
function checkTextureInfo(path, info, textureCount) {
  if (info === undefined) return undefined;
  object(path, info);
  const index = reference(path.at('index'), info.index, 'textures', textureCount);
  const texCoord = integer(path.at('texCoord'), info.texCoord, { fallback: 0 });
  if (texCoord !== 0) path.at('texCoord').fail(`TEXCOORD_${texCoord} is not supported (only TEXCOORD_0)`, '0');
  return { index, texCoord };
}

function checkMaterials(url, json, textureCount) {
  return topList(url, json, 'materials').map((m, i) => {
    const path = pathOf(url, 'materials', i);
    const pbr = object(path.at('pbrMetallicRoughness'), m.pbrMetallicRoughness, true) ?? {};
    const pbrPath = path.at('pbrMetallicRoughness');
    const unit = { min: 0, max: 1 };
    const factor = (key, fallback) => (pbr[key] === undefined ? fallback : scalar(pbrPath.at(key), pbr[key], unit));
    const doubleSided = m.doubleSided ?? false;
    if (typeof doubleSided !== 'boolean') path.at('doubleSided').fail(`expected true or false, got ${describe(doubleSided, true)}`, 'a boolean');
    return {
      name: m.name,
      baseColorFactor: pbr.baseColorFactor === undefined ? [1, 1, 1, 1] : [...numbers(pbrPath.at('baseColorFactor'), pbr.baseColorFactor, 4, unit)],
      baseColorTexture: checkTextureInfo(pbrPath.at('baseColorTexture'), pbr.baseColorTexture, textureCount),
      metallicFactor: factor('metallicFactor', 1),
      roughnessFactor: factor('roughnessFactor', 1),
      metallicRoughnessTexture: checkTextureInfo(pbrPath.at('metallicRoughnessTexture'), pbr.metallicRoughnessTexture, textureCount),
      normalTexture: checkTextureInfo(path.at('normalTexture'), m.normalTexture, textureCount),
      occlusionTexture: checkTextureInfo(path.at('occlusionTexture'), m.occlusionTexture, textureCount),
      emissiveTexture: checkTextureInfo(path.at('emissiveTexture'), m.emissiveTexture, textureCount),
      emissiveFactor: m.emissiveFactor === undefined ? [0, 0, 0] : [...numbers(path.at('emissiveFactor'), m.emissiveFactor, 3, unit)],
      alphaMode: oneOf(path.at('alphaMode'), m.alphaMode, ALPHA_MODES, 'OPAQUE'),
      alphaCutoff: m.alphaCutoff === undefined ? 0.5 : scalar(path.at('alphaCutoff'), m.alphaCutoff, { min: 0 }),
      doubleSided,
      extensions: m.extensions,
      extras: m.extras,
    };
  });
}

function checkImages(url, json, viewCount) {
  return topList(url, json, 'images').map((img, i) => {
    const path = pathOf(url, 'images', i);
    const uri = optionalString(path.at('uri'), img.uri);
    const mimeType = optionalString(path.at('mimeType'), img.mimeType);
    if (uri === undefined && img.bufferView === undefined) path.fail('neither uri nor bufferView is given', 'a uri or a bufferView');
    const bufferView = uri === undefined ? reference(path.at('bufferView'), img.bufferView, 'bufferViews', viewCount) : null;
    if (bufferView !== null && mimeType === undefined) path.at('mimeType').fail('the field is missing (an image in a bufferView needs one)', 'image/png or image/jpeg');
    return { uri: uri ?? null, bufferView, mimeType: mimeType ?? null, name: img.name };
  });
}

function checkSamplers(url, json) {
  return topList(url, json, 'samplers').map((s, i) => {
    const path = pathOf(url, 'samplers', i);
    return {
      magFilter: oneOf(path.at('magFilter'), s.magFilter, MAG_FILTERS, undefined),
      minFilter: oneOf(path.at('minFilter'), s.minFilter, MIN_FILTERS, undefined),
      wrapS: oneOf(path.at('wrapS'), s.wrapS, WRAPS, 10497),
      wrapT: oneOf(path.at('wrapT'), s.wrapT, WRAPS, 10497),
    };
  });
}

function checkTextures(url, json, imageCount, samplerCount) {
  return topList(url, json, 'textures').map((t, i) => {
    const path = pathOf(url, 'textures', i);
    if (t.source === undefined) path.at('source').fail('the field is missing (images of extensions such as KTX2 are not supported)', 'an index into images');
    const source = reference(path.at('source'), t.source, 'images', imageCount);
    const sampler = t.sampler === undefined ? null : reference(path.at('sampler'), t.sampler, 'samplers', samplerCount);
    return { source, sampler, name: t.name };
  });
}

/** The node's local transform: a matrix, or translation, rotation and scale. */
function checkTransform(path, n) {
  if (n.matrix !== undefined) return { matrix: [...numbers(path.at('matrix'), n.matrix, 16)], translation: null, rotation: null, scale: null };
  const translation = n.translation === undefined ? [0, 0, 0] : [...numbers(path.at('translation'), n.translation, 3)];
  const rotation = n.rotation === undefined ? [0, 0, 0, 1] : [...numbers(path.at('rotation'), n.rotation, 4, { min: -1, max: 1 })];
  const length = Math.hypot(...rotation);
  // Exporters write unit quaternions in float32: 1e-3 allows their rounding, not a wrong value.
  if (Math.abs(length - 1) > 1e-3) path.at('rotation').fail(`the quaternion has length ${length}, not 1`, 'a unit quaternion [x, y, z, w]');
  const scale = n.scale === undefined ? [1, 1, 1] : [...numbers(path.at('scale'), n.scale, 3)];
  return { matrix: null, translation, rotation, scale };
}

/** The nodes, and each node's parent (−1 for a root); no node has two parents, no node is its own ancestor. */
function checkNodes(url, json, meshCount) {
  const list = topList(url, json, 'nodes');
  const parents = new Int32Array(list.length).fill(-1);
  const nodes = list.map((n, i) => {
    const path = pathOf(url, 'nodes', i);
    const children = n.children ?? [];
    if (!Array.isArray(children)) path.at('children').fail(`expected an array of node indices, got ${describe(children, true)}`, 'an array of node indices');
    children.forEach((c, k) => {
      const at = path.at('children').at(k);
      const child = reference(at, c, 'nodes', list.length);
      if (child === i) at.fail(`node ${i} lists itself as its child (the node tree has a cycle)`, 'another node');
      if (parents[child] >= 0) at.fail(`node ${child} is already a child of node ${parents[child]} (a node has one parent)`, 'a node without a parent');
      parents[child] = i;
    });
    const mesh = n.mesh === undefined ? null : reference(path.at('mesh'), n.mesh, 'meshes', meshCount);
    return { name: n.name, mesh, children: [...children], ...checkTransform(path, n), extras: n.extras, extensions: n.extensions };
  });
  // With one parent each, a node not reached from a root lies on (or below) a cycle:
  // follow its parents until one repeats to name the cycle.
  const reached = new Uint8Array(list.length);
  const stack = [];
  for (let i = 0; i < list.length; i++) if (parents[i] < 0) stack.push(i);
  while (stack.length) {
    const i = /** @type {number} */ (stack.pop());
    reached[i] = 1;
    for (const c of nodes[i].children) stack.push(c);
  }
  const stray = reached.indexOf(0);
  if (stray >= 0) {
    const seen = new Map();
    let i = stray;
    while (!seen.has(i)) {
      seen.set(i, seen.size);
      i = parents[i];
    }
    const cycle = [...seen.keys()].slice(seen.get(i)).reverse();
    const k = nodes[cycle[0]].children.indexOf(cycle[1 % cycle.length]);
    pathOf(url, 'nodes', cycle[0]).at('children').at(k).fail(`the node tree has a cycle: ${[...cycle, cycle[0]].join(' → ')}`, 'a tree (no node its own ancestor)');
  }
  return { nodes, parents };
}

function checkScenes(url, json, parents) {
  const scenes = topList(url, json, 'scenes').map((s, i) => {
    const path = pathOf(url, 'scenes', i);
    const list = s.nodes ?? [];
    if (!Array.isArray(list)) path.at('nodes').fail(`expected an array of node indices, got ${describe(list, true)}`, 'an array of node indices');
    const seen = new Set();
    list.forEach((n, k) => {
      const at = path.at('nodes').at(k);
      reference(at, n, 'nodes', parents.length);
      if (parents[n] >= 0) at.fail(`node ${n} is a child of node ${parents[n]}, not a root`, 'a root node');
      if (seen.has(n)) at.fail(`node ${n} is listed twice`, 'each root node once');
      seen.add(n);
    });
    return { name: s.name, nodes: [...list], extras: s.extras };
  });
  const scene = json.scene === undefined ? null : reference(pathOf(url, 'scene'), json.scene, 'scenes', scenes.length);
  return { scenes, scene };
}

/**
 * @typedef {ReturnType<typeof checkDocument>} GLTFDocument
 * A checked glTF document, defaults filled in.
 */

/**
 * Checks a glTF 2.0 document's JSON against what this loader supports and against itself
 * (references in range, data ranges inside their buffers as declared, the node tree a tree).
 * Pure: no DOM, no WebGL; nothing is allocated in proportion to a count the file declares.
 * @param {Record<string, any>} json the parsed glTF JSON (not modified)
 * @param {string} url the file's name, for error messages
 * @param {{ bin?: Uint8Array | null }} [options] the GLB's binary chunk, if any
 * @throws {import('./ModelError.js').ModelError} naming the file, the field (`accessors`),
 *   the index and the path (`accessors[3].count`) of the first problem
 */
export function checkDocument(json, url, { bin = null } = {}) {
  checkAsset(url, json);
  checkExtensions(url, json);
  const buffers = checkBuffers(url, json, bin);
  const bufferViews = checkBufferViews(url, json, buffers);
  const accessors = checkAccessors(url, json, bufferViews);
  const images = checkImages(url, json, bufferViews.length);
  const samplers = checkSamplers(url, json);
  const textures = checkTextures(url, json, images.length, samplers.length);
  const materials = checkMaterials(url, json, textures.length);
  const meshes = checkMeshes(url, json, accessors, materials.length);
  const { nodes, parents } = checkNodes(url, json, meshes.length);
  const { scenes, scene } = checkScenes(url, json, parents);
  return { buffers, bufferViews, accessors, images, samplers, textures, materials, meshes, nodes, parents, scenes, scene };
}
