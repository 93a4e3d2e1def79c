// OGL 1.0.11: its InstancedMesh with an instanceMatrix (mat4) attribute, OGL's own way;
// each frame every matrix is recomputed (Euler → quaternion → compose) and uploaded.
import { Renderer, Camera, Transform, Geometry, Program, Texture, Quat, Euler, Mat4, Vec3, InstancedMesh } from '/node_modules/ogl/src/index.js';
import { DECLARATIONS, VERTEX_INSTANCED_MATRIX_BODY, FRAGMENT, TILT, rate } from './common.js';
import { oglStage } from './stage.js';

export function setup(options) {
  const { n } = options;
  const matrices = new Float32Array(n * 16);
  // The matrices change every frame (the constant is the same on every context).
  const instanceMatrix = { instanced: 1, size: 16, data: matrices, usage: WebGLRenderingContext.DYNAMIC_DRAW };
  const { renderer, gl, camera, scene, geometry, texture, positions } = oglStage({ Renderer, Camera, Transform, Geometry, Texture }, options, { instanceMatrix });
  const program = new Program(gl, {
    vertex: DECLARATIONS + 'attribute mat4 instanceMatrix;\n' + VERTEX_INSTANCED_MATRIX_BODY,
    fragment: FRAGMENT,
    uniforms: { tMap: { value: texture } },
  });
  const mesh = new InstancedMesh(gl, { geometry, program });
  mesh.setParent(scene);
  const pos = [];
  for (let i = 0; i < n; i++) pos.push(new Vec3(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]));
  const one = new Vec3(1, 1, 1);
  const euler = new Euler(TILT, 0, 0, 'YXZ');
  const q = new Quat();
  const m = new Mat4();
  const attr = geometry.attributes.instanceMatrix;
  return {
    gl,
    frame(t) {
      for (let i = 0; i < n; i++) {
        euler.set(TILT, t * rate(i), 0);
        q.fromEuler(euler);
        m.compose(q, pos[i], one);
        m.toArray(matrices, i * 16);
      }
      attr.needsUpdate = true;
      renderer.render({ scene, camera });
    },
  };
}
