// gyrogl and OGL 1.0.11 (the same API): N meshes sharing one geometry, program and texture;
// each frame sets rotation.y of every mesh (the lesson's way: Euler angles) and renders.
// scene-gyrogl.js and scene-ogl.js pass their library's module in; one page loads one.
import { VERTEX, FRAGMENT, TILT, FOV, rate, layout } from './common.js';

/**
 * The bench scene's setup for a library with OGL's API.
 * @param {any} lib the module: Renderer, Camera, Transform, Geometry, Program, Mesh, Texture
 */
export const meshScene = ({ Renderer, Camera, Transform, Geometry, Program, Mesh, Texture }) =>
  function setup({ canvas, width, height, n, model, image, range }) {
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
    });
    if (range) geometry.setDrawRange(0, range);
    const texture = new Texture(gl, { image });
    const program = new Program(gl, {
      vertex: VERTEX,
      fragment: FRAGMENT,
      uniforms: { tMap: { value: texture } },
    });
    const meshes = [];
    for (let i = 0; i < n; i++) {
      const mesh = new Mesh(gl, { geometry, program });
      mesh.position.set(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
      mesh.rotation.x = TILT;
      mesh.setParent(scene);
      meshes.push(mesh);
    }
    return {
      gl,
      frame(t) {
        for (let i = 0; i < n; i++) meshes[i].rotation.y = t * rate(i);
        renderer.render({ scene, camera });
      },
    };
  };
