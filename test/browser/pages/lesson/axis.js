// The lesson's second program (docs/lesson.md#axis-angle), as the course wrote it for OGL,
// written once: the page (index.html) passes in the library, OGL's module or gyrogl's, where
// the course has its import line. Returns a promise of { gui, mesh, gl } for the test.
import GUI from 'lil-gui';

/** @param {any} lib  a module with OGL's API */
export function lesson({ Renderer, Camera, Transform, Geometry, Program, Mesh, Texture, Polyline, Vec3, Quat, Color, Orbit }) {
  const canvas = document.querySelector('canvas');
  const renderer = new Renderer({ canvas, width: 512, height: 512 });
  const gl = renderer.gl;
  gl.clearColor(1, 1, 1, 1);
  const camera = new Camera(gl, { fov: 35 });
  camera.position.set(0, 0, 10);
  camera.lookAt([0, 0, 0]);
  new Orbit(camera);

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

  const points = [new Vec3(0, 0, 0), new Vec3(0, 0, 0)];
  const axis = new Polyline(gl, {
    points,
    uniforms: {
      uColor: { value: new Color('#f00') },
      uThickness: { value: 3 },
    },
  });
  axis.mesh.setParent(scene);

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
    const palette = { x: 0, y: 0, z: 0, alpha: 0 };

    function updateAxis() {
      const { x, y, z } = palette;
      const v = new Vec3(x, y, z);
      v.normalize();
      points[1].copy(v).multiply(10);
      axis.updateGeometry();
      renderer.render({ scene, camera });
    }

    function updateQuaternion(val) {
      const { x, y, z } = palette;
      const v = new Vec3(x, y, z);
      v.normalize();
      const q = new Quat();
      q.fromAxisAngle(v, (val / 180) * Math.PI);
      mesh.quaternion = q;
      renderer.render({ scene, camera });
    }

    gui.add(palette, 'x', -10, 10).onChange(updateAxis);
    gui.add(palette, 'y', -10, 10).onChange(updateAxis);
    gui.add(palette, 'z', -10, 10).onChange(updateAxis);
    gui.add(palette, 'alpha', -180, 180).onChange(updateQuaternion);
    return { gui, mesh, gl };
  })();
}
