// The part of every bench scene that is not being measured: the renderer, the camera that
// shows the grid of n airplanes, the shared airplane geometry and its texture. One function
// for the libraries with OGL's API (gyrogl, OGL), one for three.js; a scene page adds its
// meshes (or instances) and its frame.
import { FOV, layout } from './common.js';

/**
 * @param {any} lib the module: Renderer, Camera, Transform, Geometry, Texture (OGL's API)
 * @param {{ canvas: HTMLCanvasElement, width: number, height: number, n: number, model: any,
 *   image: any, range?: number }} options
 * @param {Record<string, any>} [attributes] more geometry attributes (e.g. per instance)
 */
export function oglStage({ Renderer, Camera, Transform, Geometry, Texture }, { canvas, width, height, n, model, image, range }, attributes = {}) {
  const renderer = new Renderer({ canvas, width, height, dpr: 1 });
  const gl = renderer.gl;
  gl.clearColor(0, 0, 0, 1);
  const { positions, distance, far } = layout(n);
  const camera = new Camera(gl, { fov: FOV, aspect: width / height, near: 0.5, far });
  camera.position.set(0, 0, distance);
  const scene = new Transform();
  const geometry = new Geometry(gl, {
    position: { size: 3, data: new Float32Array(model.position) },
    normal: { size: 3, data: new Float32Array(model.normal) },
    uv: { size: 2, data: new Float32Array(model.uv) },
    ...attributes,
  });
  if (range) geometry.setDrawRange(0, range);
  const texture = new Texture(gl, { image });
  return { renderer, gl, camera, scene, geometry, texture, positions };
}

/**
 * The same for three.js.
 * @param {any} THREE the three.js module
 * @param {{ canvas: HTMLCanvasElement, width: number, height: number, n: number, model: any,
 *   image: any, range?: number }} options
 */
export function threeStage(THREE, { canvas, width, height, n, model, image, range }) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.setClearColor(0x000000, 1);
  const gl = renderer.getContext();
  const { positions, distance, far } = layout(n);
  const camera = new THREE.PerspectiveCamera(FOV, width / height, 0.5, far);
  camera.position.set(0, 0, distance);
  const scene = new THREE.Scene();
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(model.position), 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(model.normal), 3));
  geometry.setAttribute('uv', new THREE.BufferAttribute(new Float32Array(model.uv), 2));
  if (range) geometry.setDrawRange(0, range);
  const texture = new THREE.Texture(image);
  texture.minFilter = THREE.NearestMipmapLinearFilter;
  texture.needsUpdate = true;
  return { renderer, gl, camera, scene, geometry, texture, positions };
}
