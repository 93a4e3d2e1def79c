// gyrogl: one InstancedMesh of n airplanes, placed by instancePosition and turned by
// instanceQuaternion; each frame every quaternion is recomputed from Euler angles.
import { Renderer, Camera, Transform, Geometry, Program, Texture, Quat, Euler } from '/src/index.js';
import { InstancedMesh } from '/src/extras/InstancedMesh.js';
import { DECLARATIONS, VERTEX_INSTANCED_QUAT_BODY, FRAGMENT, TILT, rate } from './common.js';
import { oglStage } from './stage.js';

export function setup(options) {
  const { n } = options;
  const { renderer, gl, camera, scene, geometry, texture, positions } = oglStage({ Renderer, Camera, Transform, Geometry, Texture }, options);
  const program = new Program(gl, {
    vertex: DECLARATIONS + InstancedMesh.ROTATE_GLSL + VERTEX_INSTANCED_QUAT_BODY,
    fragment: FRAGMENT,
    uniforms: { tMap: { value: texture } },
  });
  const mesh = new InstancedMesh(gl, { geometry, program, count: n });
  const p = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    p[0] = positions[i * 3];
    p[1] = positions[i * 3 + 1];
    p[2] = positions[i * 3 + 2];
    mesh.setPositionAt(i, p);
  }
  mesh.setParent(scene);
  const euler = new Euler(TILT, 0, 0, 'YXZ');
  const q = new Quat();
  return {
    gl,
    frame(t) {
      for (let i = 0; i < n; i++) {
        euler.set(TILT, t * rate(i), 0);
        mesh.setQuaternionAt(i, q.fromEuler(euler));
      }
      renderer.render({ scene, camera });
    },
  };
}
