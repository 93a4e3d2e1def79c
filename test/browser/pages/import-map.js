// A page that uses gyrogl as an unbundled site would, through the import map of
// import-map.html: a red box turned by a quaternion from 'gyrogl/math', drawn on white.
// window.result holds the pixels, the GL errors and the scripts the page loaded.
import { Renderer, Camera, Transform, Box, Program, Mesh, Color } from 'gyrogl';
import { Quat, Euler } from 'gyrogl/math';
import { glErrors, toBase64 } from './gl-read.js';

const SIZE = 64;
const vertex = /* glsl */ `
  attribute vec3 position;
  uniform mat4 modelViewMatrix;
  uniform mat4 projectionMatrix;
  void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }
`;
const fragment = /* glsl */ `
  precision highp float;
  uniform vec3 uColor;
  void main() { gl_FragColor = vec4(uColor, 1.0); }
`;

try {
  const renderer = new Renderer({ width: SIZE, height: SIZE });
  const gl = renderer.gl;
  document.body.appendChild(gl.canvas);
  gl.clearColor(1, 1, 1, 1);
  const camera = new Camera(gl, { fov: 35 });
  camera.position.set(0, 0, 5);
  const scene = new Transform();
  const program = new Program(gl, {
    vertex,
    fragment,
    uniforms: { uColor: { value: new Color('#ff0000') } },
  });
  const box = new Mesh(gl, { geometry: new Box(gl), program });
  box.quaternion.copy(new Quat().fromEuler(new Euler(0.4, 0.6, 0)));
  box.setParent(scene);
  renderer.render({ scene, camera });
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  window.result = {
    size: SIZE,
    pixels: toBase64(px),
    errors: glErrors(gl),
    scripts: performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname),
  };
} catch (err) {
  window.result = { failure: String(err && err.stack ? err.stack : err) };
}
