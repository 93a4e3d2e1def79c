// three.js: N meshes sharing one BufferGeometry and one ShaderMaterial (the same GLSL as the
// other pages); each frame sets rotation.y of every mesh and renders.
import * as THREE from '/node_modules/three/build/three.module.js';
import { VERTEX_BODY, FRAGMENT, TILT, FOV, rate, layout } from './common.js';

export function setup({ canvas, width, height, n, model, image, range }) {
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
  const material = new THREE.ShaderMaterial({ vertexShader: VERTEX_BODY, fragmentShader: FRAGMENT, uniforms: { tMap: { value: texture } } });
  const meshes = [];
  for (let i = 0; i < n; i++) {
    const mesh = new THREE.Mesh(geometry, material);
    mesh.position.set(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
    mesh.rotation.order = 'YXZ';
    mesh.rotation.x = TILT;
    scene.add(mesh);
    meshes.push(mesh);
  }
  return {
    gl,
    frame(t) {
      for (let i = 0; i < n; i++) meshes[i].rotation.y = t * rate(i);
      renderer.render(scene, camera);
    },
  };
}
