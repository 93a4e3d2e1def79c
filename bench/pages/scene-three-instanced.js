// three.js: InstancedMesh with setMatrixAt, three.js's own way; each frame every matrix is
// recomputed (Euler → quaternion → compose) and uploaded.
import * as THREE from '/node_modules/three/build/three.module.js';
import { VERTEX_INSTANCED_MATRIX_BODY, FRAGMENT, TILT, rate } from './common.js';
import { threeStage } from './stage.js';

export function setup(options) {
  const { n } = options;
  const { renderer, gl, camera, scene, geometry, texture, positions } = threeStage(THREE, options);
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
