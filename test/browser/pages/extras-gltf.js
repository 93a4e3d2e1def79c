// GLTFLoader in a real browser, beside OGL 1.0.11's GLTFLoader loading the same files: the
// nodes' world matrices of both, and what gyrogl's default program draws. Driven by
// test/browser/gltf-loader.test.js.
import { Renderer, Camera, Transform, GLTFLoader, ModelError } from '/src/index.js';
import * as OGL from '/node_modules/ogl/src/index.js';
import { glErrors } from './gl-read.js';
import { imageSize, sniffImage } from '/src/extras/gltfData.js';

const SIZE = 96;
const ours = new Renderer({ canvas: document.getElementById('ours'), width: SIZE, height: SIZE });
const ogl = new OGL.Renderer({ canvas: document.getElementById('ogl'), width: 8, height: 8 });
ours.gl.clearColor(1, 1, 1, 1);

/** A node's name and world matrix. */
const matrices = (nodes) => nodes.map((n) => ({ name: n.name ?? null, world: Array.from(n.worldMatrix) }));

/** The pixel at (x, y) from the top left, RGBA bytes. */
function pixel(gl, x, y) {
  const px = new Uint8Array(4);
  gl.readPixels(x, gl.drawingBufferHeight - 1 - y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return Array.from(px);
}

window.gltf = {
  /** Both loaders on one file: world matrices, our result's shape, GL errors. */
  async compare(url) {
    const mine = await GLTFLoader.load(ours.gl, url);
    const theirs = await OGL.GLTFLoader.load(ogl.gl, url);
    return {
      ours: matrices(mine.nodes),
      ogl: matrices(theirs.nodes),
      scene: mine.scene.map((n) => n.name),
      // OGL leaves `scene` undefined when the file names no default scene; gyrogl takes the first.
      oglScene: (theirs.scene ?? theirs.scenes[0]).map((n) => n.name),
      meshes: mine.meshes.map((m) => ({ name: m.name, primitives: m.primitives.map((p) => ({ mode: p.mode, attributes: Object.keys(p.geometry.attributes).sort(), parent: p.parent?.name })) })),
      materials: mine.materials.map((m) => ({ name: m.name, baseColorFactor: m.baseColorFactor, texture: !!m.baseColorTexture?.texture })),
      textures: mine.textures.map((t) => [t.image.width, t.image.height]),
      keys: Object.keys(mine).sort(),
      errors: glErrors(ours.gl),
    };
  },

  /**
   * Draws each primitive of `url` alone (the others hidden), the camera at `eye` looking at
   * the origin, and reads the pixel where OGL's world matrix puts the centre of the
   * primitive's bounding box: what the default program shows there.
   */
  async draw(url, eye = [0, 0, 6]) {
    const mine = await GLTFLoader.load(ours.gl, url);
    const theirs = await OGL.GLTFLoader.load(ogl.gl, url);
    const scene = new Transform();
    mine.scene.forEach((root) => root.setParent(scene));
    const camera = new Camera(ours.gl, { fov: 35, aspect: 1 });
    camera.position.set(...eye);
    camera.lookAt([0, 0, 0]);
    camera.updateMatrixWorld();
    const all = mine.meshes.flatMap((m) => m.primitives);
    const theirPrimitives = theirs.meshes.flatMap((m) => m.primitives);
    const out = [];
    all.forEach((mesh, i) => {
      all.forEach((m) => (m.visible = m === mesh));
      ours.render({ scene, camera });
      // The centre of the box in OGL's world, projected by gyrogl's camera.
      const geometry = theirPrimitives[i].geometry;
      geometry.computeBoundingBox();
      const c = new OGL.Vec3().copy(geometry.bounds.center).applyMatrix4(theirPrimitives[i].worldMatrix);
      const p = new OGL.Vec3().copy(c).applyMatrix4(new OGL.Mat4().multiply(camera.projectionMatrix, camera.viewMatrix));
      const x = Math.round(((p[0] + 1) / 2) * SIZE);
      const y = Math.round(((1 - p[1]) / 2) * SIZE);
      const px = new Uint8Array(SIZE * SIZE * 4);
      ours.gl.readPixels(0, 0, SIZE, SIZE, ours.gl.RGBA, ours.gl.UNSIGNED_BYTE, px);
      let drawn = 0;
      for (let k = 0; k < px.length; k += 4) if (px[k] + px[k + 1] + px[k + 2] < 750) drawn++;
      out.push({ name: mesh.name, material: mesh.program.gltfMaterial?.name ?? null, at: [x, y], pixel: pixel(ours.gl, x, y), drawn });
    });
    return { primitives: out, errors: glErrors(ours.gl) };
  },

  /** A glTF built from JSON in the page (data: URIs), drawn face-on: the centre pixel and a sample of others. */
  async drawJSON(json, eye = [0, 0, 3]) {
    const url = `data:model/gltf+json,${encodeURIComponent(JSON.stringify(json))}`;
    // A name for messages: data: URLs are long.
    const fetchData = (u) => fetch(u);
    const mine = await GLTFLoader.load(ours.gl, url, { fetch: fetchData });
    const scene = new Transform();
    mine.scene.forEach((root) => root.setParent(scene));
    const camera = new Camera(ours.gl, { fov: 35, aspect: 1 });
    camera.position.set(...eye);
    camera.lookAt([0, 0, 0]);
    ours.render({ scene, camera });
    const colours = new Set();
    for (let y = 8; y < SIZE; y += 16) for (let x = 8; x < SIZE; x += 16) colours.add(pixel(ours.gl, x, y).join(','));
    return { centre: pixel(ours.gl, SIZE / 2, SIZE / 2), colours: [...colours], errors: glErrors(ours.gl) };
  },

  /** The loader's error for a file, as plain data. */
  async error(url) {
    try {
      await GLTFLoader.load(ours.gl, url);
      return null;
    } catch (err) {
      return { name: err.name, message: err.message, field: err.field, index: err.index, isModelError: err instanceof ModelError };
    }
  },
};
/** imageSize and sniffImage on images this browser encodes (canvas.toBlob), of a given size. */
window.gltf.sizes = async (width, height) => {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  canvas.getContext('2d').fillRect(0, 0, 3, 3);
  const out = {};
  for (const [type, quality] of [['image/png'], ['image/jpeg', 0.9], ['image/webp', 0.9], ['image/webp', 1]]) {
    const blob = await new Promise((r) => canvas.toBlob(r, type, quality));
    const bytes = new Uint8Array(await blob.arrayBuffer());
    const sniffed = sniffImage(bytes);
    out[`${blob.type} ${quality ?? ''}`.trim()] = { sniffed, size: imageSize(bytes, sniffed) };
  }
  return out;
};
window.gltfReady = true;
