// gyrogl and OGL 1.0.11 (the same API): N meshes sharing one geometry, program and texture;
// each frame sets rotation.y of every mesh (the lesson's way: Euler angles) and renders.
// scene-gyrogl.js and scene-ogl.js pass their library's module in; one page loads one.
import { VERTEX, FRAGMENT, TILT, rate } from './common.js';
import { oglStage } from './stage.js';

/**
 * The bench scene's setup for a library with OGL's API.
 * @param {any} lib the module: Renderer, Camera, Transform, Geometry, Program, Mesh, Texture
 */
export const meshScene = (lib) =>
  function setup(options) {
    const { Program, Mesh } = lib;
    const { n } = options;
    const { renderer, gl, camera, scene, geometry, texture, positions } = oglStage(lib, options);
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
