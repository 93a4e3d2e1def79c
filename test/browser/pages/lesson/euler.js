// The lesson's first program (docs/lesson.md#euler-demo), as the course wrote it for OGL,
// written once: the page (index.html) passes in the library, OGL's module or gyrogl's, where
// the course has its import line. Returns a promise of { gui, mesh, gl } for the test.
import GUI from 'lil-gui';

/** @param {any} lib  a module with OGL's API */
export function lesson({ Renderer, Camera, Transform, Geometry, Program, Mesh, Texture }) {
  const canvas = document.querySelector('canvas');
  const renderer = new Renderer({ canvas, width: 512, height: 512 });
  const gl = renderer.gl;
  gl.clearColor(1, 1, 1, 1);
  const camera = new Camera(gl, { fov: 35 });
  camera.position.set(0, 0, 10);
  camera.lookAt([0, 0, 0]);

  const scene = new Transform();

  const vertex = /* glsl */ `
    precision highp float;
    attribute vec3 position;
    attribute vec3 normal;
    attribute vec2 uv;
    uniform mat4 modelViewMatrix;
    uniform mat4 projectionMatrix;
    varying vec2 vUv;
    void main() {
      vUv = uv;
      gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    }
  `;
  const fragment = /* glsl */ `
    precision highp float;
    uniform sampler2D tMap;
    varying vec2 vUv;
    void main() {
      gl_FragColor = texture2D(tMap, vUv);
    }
  `;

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

  return (async function () {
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

    const gui = new GUI();
    const palette = { alpha: 0, beta: 0, gamma: 0 };
    gui.add(palette, 'alpha', -180, 180).onChange((val) => {
      mesh.rotation.y = (val / 180) * Math.PI;
      renderer.render({ scene, camera });
    });
    gui.add(palette, 'beta', -180, 180).onChange((val) => {
      mesh.rotation.x = (val / 180) * Math.PI;
      renderer.render({ scene, camera });
    });
    gui.add(palette, 'gamma', -180, 180).onChange((val) => {
      mesh.rotation.z = (val / 180) * Math.PI;
      renderer.render({ scene, camera });
    });
    return { gui, mesh, gl };
  })();
}
