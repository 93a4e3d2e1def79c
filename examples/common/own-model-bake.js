// A reader's own model made ready to stand in for the airplane: every primitive of a glTF
// scene baked into one list of triangles (node world matrices applied, each material's base
// colour and texture painted into one atlas texture), or the lesson's JSON format; then
// centred, scaled to the airplane's size and turned so that its nose points along +z. The
// pages share the airplane's one Geometry and one texture between meshes and ghosts, so one
// geometry and one texture is what replaces them.
import { Mat3, Mat4, Quat } from '../../src/index.js';

/** Side of a texture's cell in the atlas, and of the whole atlas at most (pixels). */
const CELL_MAX = 512;
const ATLAS_MAX = 2048;
/** Pixels kept free around each cell's content, so that filtering does not bleed. */
const PAD = 2;
/** The colour of a model without materials (the lesson's JSON format). */
const PLAIN = [0.62, 0.71, 0.84, 1];

/** The nose directions a reader may choose, each with the rotation that turns it to +z. */
export const NOSE_ROTATIONS = Object.freeze({
  '+z': [0, 0, 0, 1],
  '-z': [0, 1, 0, 0],
  '+x': [0, -Math.SQRT1_2, 0, Math.SQRT1_2],
  '-x': [0, Math.SQRT1_2, 0, Math.SQRT1_2],
  '+y': [Math.SQRT1_2, 0, 0, Math.SQRT1_2],
  '-y': [-Math.SQRT1_2, 0, 0, Math.SQRT1_2],
});

/**
 * Triangles (as vertex indices) of a primitive: its index list, or 0 … count − 1, with strips
 * (mode 5) and fans (6) unrolled. Points and lines (modes 0–3) give none.
 */
function triangles(mode, index, count) {
  const at = index ? (i) => index[i] : (i) => i;
  const n = index ? index.length : count;
  const out = [];
  if (mode === 4) for (let i = 0; i + 2 < n; i += 3) out.push(at(i), at(i + 1), at(i + 2));
  else if (mode === 5) for (let i = 0; i + 2 < n; i++) out.push(...(i % 2 ? [at(i + 1), at(i), at(i + 2)] : [at(i), at(i + 1), at(i + 2)]));
  else if (mode === 6) for (let i = 1; i + 1 < n; i++) out.push(at(0), at(i), at(i + 1));
  return out;
}

/** Texture coordinates as floats in [0, 1] (normalized integer types divided out). */
function floatUVs(attribute) {
  if (!attribute) return null;
  const { data, normalized } = attribute;
  if (data instanceof Float32Array || !normalized) return data;
  const max = data instanceof Uint8Array ? 255 : 65535;
  return Float32Array.from(data, (v) => v / max);
}

/**
 * The atlas: one cell per material (its texture × base colour factor, or the factor alone).
 * @param {Array<{ color: number[], image: CanvasImageSource | null }>} looks
 * @returns {{ canvas: HTMLCanvasElement, cells: Array<{ x: number, y: number, size: number }> }}
 */
function paintAtlas(looks) {
  const columns = Math.ceil(Math.sqrt(looks.length));
  const size = Math.max(8, Math.min(CELL_MAX, Math.floor(ATLAS_MAX / columns)));
  const canvas = document.createElement('canvas');
  canvas.width = columns * size;
  canvas.height = Math.ceil(looks.length / columns) * size;
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  const css = (c) => `rgb(${c.slice(0, 3).map((v) => Math.round(v * 255)).join(',')})`;
  const cells = looks.map(({ color, image }, i) => {
    const x = (i % columns) * size;
    const y = Math.floor(i / columns) * size;
    if (image) {
      // The image fills the cell and its border, then the factor multiplies it.
      ctx.drawImage(image, x, y, size, size);
      ctx.globalCompositeOperation = 'multiply';
      ctx.fillStyle = css(color);
      ctx.fillRect(x, y, size, size);
      ctx.globalCompositeOperation = 'source-over';
    } else {
      ctx.fillStyle = css(color);
      ctx.fillRect(x, y, size, size);
    }
    return { x, y, size };
  });
  return { canvas, cells };
}

/**
 * @typedef {object} BakedModel
 * @property {Float32Array} position 3 per vertex, in the model's own (scene) coordinates
 * @property {Float32Array} normal 3 per vertex, unit length
 * @property {Float32Array} uv 2 per vertex, into `atlas` (v downwards: flipY false)
 * @property {HTMLCanvasElement} atlas
 * @property {number} triangles
 * @property {number} skipped primitives that are points or lines, not drawn
 */

/**
 * Bakes a GLTFLoader result: each triangle primitive of the default scene with its node's
 * world matrix applied, one vertex per triangle corner (flat normals where the file has
 * none). Texture coordinates outside [0, 1] are clamped (a repeated texture shows once).
 * @param {import('../../src/extras/GLTFLoader.js').GLTF} gltf
 * @returns {BakedModel}
 */
export function bakeGLTF(gltf) {
  const meshes = [];
  for (const root of gltf.scene) {
    root.updateMatrixWorld(true);
    root.traverse((node) => {
      if (/** @type {any} */ (node).geometry) meshes.push(node);
    });
  }
  const looks = [];
  const lookOf = new Map();
  const lookIndex = (material) => {
    if (!lookOf.has(material)) {
      lookOf.set(material, looks.length);
      looks.push({ color: material?.baseColorFactor ?? [1, 1, 1, 1], image: material?.baseColorTexture?.texture.image ?? null });
    }
    return lookOf.get(material);
  };
  const parts = [];
  let corners = 0;
  let skipped = 0;
  for (const mesh of meshes) {
    const { attributes } = mesh.geometry;
    const list = triangles(mesh.mode, attributes.index?.data, attributes.position.count);
    if (list.length === 0) {
      skipped++;
      continue;
    }
    const material = mesh.program.gltfMaterial ?? null;
    const uv = material?.baseColorTexture ? floatUVs(attributes.uv) : null;
    parts.push({ mesh, list, look: lookIndex(material), uv });
    corners += list.length;
  }
  const { canvas, cells } = paintAtlas(looks.length ? looks : [{ color: PLAIN, image: null }]);
  const position = new Float32Array(corners * 3);
  const normal = new Float32Array(corners * 3);
  const uvOut = new Float32Array(corners * 2);
  const normalMatrix = new Mat3();
  let k = 0;
  for (const { mesh, list, look, uv } of parts) {
    const m = mesh.worldMatrix;
    normalMatrix.getNormalMatrix(m);
    const p = mesh.geometry.attributes.position.data;
    const n = mesh.geometry.attributes.normal?.data;
    const cell = cells[look];
    const inner = cell.size - 2 * PAD;
    for (let t = 0; t < list.length; t += 3) {
      const start = k;
      for (let c = 0; c < 3; c++, k++) {
        const v = list[t + c];
        const [x, y, z] = [p[3 * v], p[3 * v + 1], p[3 * v + 2]];
        position[3 * k] = m[0] * x + m[4] * y + m[8] * z + m[12];
        position[3 * k + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
        position[3 * k + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
        if (n) {
          const [a, b, d] = [n[3 * v], n[3 * v + 1], n[3 * v + 2]];
          const nx = normalMatrix[0] * a + normalMatrix[3] * b + normalMatrix[6] * d;
          const ny = normalMatrix[1] * a + normalMatrix[4] * b + normalMatrix[7] * d;
          const nz = normalMatrix[2] * a + normalMatrix[5] * b + normalMatrix[8] * d;
          const len = Math.hypot(nx, ny, nz) || 1;
          normal.set([nx / len, ny / len, nz / len], 3 * k);
        }
        const [u, w] = uv ? [Math.min(1, Math.max(0, uv[2 * v])), Math.min(1, Math.max(0, uv[2 * v + 1]))] : [0.5, 0.5];
        uvOut[2 * k] = (cell.x + PAD + u * inner) / canvas.width;
        uvOut[2 * k + 1] = (cell.y + PAD + w * inner) / canvas.height;
      }
      if (!n) flatNormal(position, normal, start);
    }
  }
  return { position, normal, uv: uvOut, atlas: canvas, triangles: corners / 3, skipped };
}

/** The face normal of the triangle whose first corner is vertex `k`, written to its three corners. */
function flatNormal(position, normal, k) {
  const p = (i, c) => position[3 * (k + i) + c];
  const e1 = [p(1, 0) - p(0, 0), p(1, 1) - p(0, 1), p(1, 2) - p(0, 2)];
  const e2 = [p(2, 0) - p(0, 0), p(2, 1) - p(0, 1), p(2, 2) - p(0, 2)];
  const c = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
  const len = Math.hypot(...c) || 1;
  for (let i = 0; i < 3; i++) normal.set([c[0] / len, c[1] / len, c[2] / len], 3 * (k + i));
}

/**
 * Bakes the lesson's JSON format (parseModel's attributes), drawn in one plain colour.
 * @param {import('../../src/extras/parseModel.js').ModelAttributes} attributes
 * @returns {BakedModel}
 */
export function bakeAttributes(attributes) {
  const list = triangles(4, attributes.index?.data, attributes.position.data.length / 3);
  const { canvas, cells } = paintAtlas([{ color: PLAIN, image: null }]);
  const position = new Float32Array(list.length * 3);
  const normal = new Float32Array(list.length * 3);
  const uv = new Float32Array(list.length * 2);
  const p = attributes.position.data;
  const n = attributes.normal?.data;
  list.forEach((v, k) => {
    position.set([p[3 * v], p[3 * v + 1], p[3 * v + 2]], 3 * k);
    if (n) normal.set([n[3 * v], n[3 * v + 1], n[3 * v + 2]], 3 * k);
    uv.set([(cells[0].x + cells[0].size / 2) / canvas.width, (cells[0].y + cells[0].size / 2) / canvas.height], 2 * k);
  });
  if (!n) for (let k = 0; k < list.length; k += 3) flatNormal(position, normal, k);
  return { position, normal, uv, atlas: canvas, triangles: list.length / 3, skipped: 0 };
}

/**
 * The centre of the bounding box and the largest distance of a vertex from it.
 * @param {ArrayLike<number>} position 3 per vertex
 * @returns {{ center: number[], radius: number }}
 */
export function boundsOf(position) {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < position.length; i += 3) {
    for (let c = 0; c < 3; c++) {
      min[c] = Math.min(min[c], position[i + c]);
      max[c] = Math.max(max[c], position[i + c]);
    }
  }
  const center = min.map((v, c) => (v + max[c]) / 2);
  let radius = 0;
  for (let i = 0; i < position.length; i += 3) {
    radius = Math.max(radius, Math.hypot(position[i] - center[0], position[i + 1] - center[1], position[i + 2] - center[2]));
  }
  return { center, radius };
}

/**
 * The baked model centred on the origin, scaled so that its radius is `radius`, and turned so
 * that the chosen nose direction points along +z: p' = s · R · (p − c), n' = R · n.
 * @param {BakedModel} model
 * @param {number} radius the airplane's radius
 * @param {keyof typeof NOSE_ROTATIONS} nose
 * @returns {{ position: Float32Array, normal: Float32Array }}
 */
export function placeModel(model, radius, nose) {
  const { center, radius: own } = boundsOf(model.position);
  if (!(own > 0)) throw new Error('the model has no size: all its vertices are at one point');
  const s = radius / own;
  const r = new Mat4().fromQuaternion(new Quat(...NOSE_ROTATIONS[nose]));
  const position = new Float32Array(model.position.length);
  const normal = new Float32Array(model.normal.length);
  for (let i = 0; i < position.length; i += 3) {
    const [x, y, z] = [0, 1, 2].map((c) => (model.position[i + c] - center[c]) * s);
    const [a, b, d] = [model.normal[i], model.normal[i + 1], model.normal[i + 2]];
    for (let c = 0; c < 3; c++) {
      position[i + c] = r[c] * x + r[4 + c] * y + r[8 + c] * z;
      normal[i + c] = r[c] * a + r[4 + c] * b + r[8 + c] * d;
    }
  }
  return { position, normal };
}
