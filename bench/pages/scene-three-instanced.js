// three.js: InstancedMesh with setMatrixAt, three.js's own way; each frame every matrix is
// recomputed (Euler → quaternion → compose) and uploaded.
import * as THREE from '/node_modules/three/build/three.module.js';
import { VERTEX_INSTANCED_MATRIX_BODY, FRAGMENT, TILT, FOV, rate, layout } from './common.js';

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
  const material = new THREE.ShaderMaterial({ vertexShader: VERTEX_INSTANCED_MATRIX_BODY, fragmentShader: FRAGMENT, uniforms: { tMap: { value: texture } } });
  const mesh = new THREE.InstancedMesh(geometry, material, n);
  mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
  scene.add(mesh);
  const pos = [];
  for (let i = 0; i < n; i++) pos.push(new THREE.Vector3(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]));
  const one = new THREE.Vector3(1, 1, 1);
  const euler = new THREE.Euler(TILT, 0, 0, 'YXZ');
  const q = new THREE.Quaternion();
  const m = new THREE.Matrix4();
  return {
    gl,
    frame(t) {
      for (let i = 0; i < n; i++) {
        euler.set(TILT, t * rate(i), 0, 'YXZ');
        q.setFromEuler(euler);
        m.compose(pos[i], q, one);
        mesh.setMatrixAt(i, m);
      }
      mesh.instanceMatrix.needsUpdate = true;
      renderer.render(scene, camera);
    },
  };
}
