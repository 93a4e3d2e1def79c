// three.js: N meshes sharing one BufferGeometry and one ShaderMaterial (the same GLSL as the
// other pages); each frame sets rotation.y of every mesh and renders.
import * as THREE from '/node_modules/three/build/three.module.js';
import { VERTEX_BODY, FRAGMENT, TILT, rate } from './common.js';
import { threeStage } from './stage.js';

export function setup(options) {
  const { n } = options;
  const { renderer, gl, camera, scene, geometry, texture, positions } = threeStage(THREE, options);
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
