// What the lesson's two programs share, as the course wrote it for OGL: a 512x512 white canvas,
// a camera 10 units back looking at the origin, and the airplane model drawn with its texture
// by the simplest textured shader. The library (OGL's module or gyrogl's) is passed in.
import { TEXTURED_VERTEX, TEXTURED_FRAGMENT } from '../textured.js';

/** @param {any} lib  a module with OGL's API */
export function airplaneStage({ Renderer, Camera, Transform, Geometry, Program, Mesh, Texture }) {
  const canvas = document.querySelector('canvas');
  const renderer = new Renderer({ canvas, width: 512, height: 512 });
  const gl = renderer.gl;
  gl.clearColor(1, 1, 1, 1);
  const camera = new Camera(gl, { fov: 35 });
  camera.position.set(0, 0, 10);
  camera.lookAt([0, 0, 0]);

  const scene = new Transform();

  const vertex = TEXTURED_VERTEX;
  const fragment = TEXTURED_FRAGMENT;

  function loadModel(src) {
    return fetch(src)
      .then((res) => res.json())
      .then((data) => {
        const position = new Float32Array(data.position);
        const uv = new Float32Array(data.uv);
        const normal = new Float32Array(data.normal);
        const geometry = new Geometry(gl, {
          position: { size: 3, data: position },
          uv: { size: 2, data: uv },
          normal: { size: 3, data: normal },
        });
        return geometry;
      });
  }

  function loadTexture(src) {
    const texture = new Texture(gl);
    return new Promise((resolve) => {
      const img = new Image();
      img.onload = () => {
        texture.image = img;
        resolve(texture);
      };
      img.src = src;
    });
  }

  /** Loads the airplane, adds it to the scene and draws the first frame; resolves to its mesh. */
  async function addAirplane() {
    const geometry = await loadModel('/assets/airplane.json');
    const texture = await loadTexture('/assets/airplane.png');
    const program = new Program(gl, {
      vertex,
      fragment,
      uniforms: {
        tMap: { value: texture },
      },
    });
    const mesh = new Mesh(gl, { geometry, program });
    mesh.setParent(scene);
    renderer.render({ scene, camera });
    return mesh;
  }

  return { renderer, gl, camera, scene, addAirplane };
}
