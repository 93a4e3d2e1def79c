// RenderTarget through the package entry (/src/index.js, as a user imports it): a scene drawn
// into a 32×32 target (a red left half, a green triangle on the right, on a blue clear
// colour), then the target's texture drawn on a quad that fills the canvas. window.result
// holds the target's own pixels (read from its framebuffer), the canvas pixels, and the GL
// errors; window.ready is true when it is set, or window.failure holds the error.
import { Renderer, Camera, Transform, Geometry, Program, Mesh, RenderTarget } from '/src/index.js';
import { glErrors, toBase64 } from './gl-read.js';
import { TEXTURED_FRAGMENT } from './textured.js';

const SIZE = 32;
const CANVAS = 64;

const FLAT_VERTEX = /* glsl */ `
  attribute vec2 position;
  attribute vec3 color;
  varying vec3 vColor;
  void main() { vColor = color; gl_Position = vec4(position, 0.0, 1.0); }
`;
const FLAT_FRAGMENT = /* glsl */ `
  precision highp float;
  varying vec3 vColor;
  void main() { gl_FragColor = vec4(vColor, 1.0); }
`;
const TEXTURED_VERTEX = /* glsl */ `
  attribute vec2 position;
  attribute vec2 uv;
  varying vec2 vUv;
  void main() { vUv = uv; gl_Position = vec4(position, 0.0, 1.0); }
`;

/** Two triangles in clip space covering x from x0 to x1 and y from -1 to 1, in one colour. */
function rect(x0, x1, rgb) {
  const position = [x0, -1, x1, -1, x1, 1, x0, -1, x1, 1, x0, 1];
  return { position, color: Array(6).fill(rgb).flat() };
}

function read(gl, width, height) {
  const px = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return toBase64(px);
}

try {
  const renderer = new Renderer({ width: CANVAS, height: CANVAS });
  const gl = renderer.gl;
  document.body.appendChild(gl.canvas);
  gl.clearColor(0, 0, 1, 1);

  // The scene of the target: the left half red, a green triangle with its apex at the top right.
  const left = rect(-1, 0, [1, 0, 0]);
  const triangle = { position: [0, -1, 1, -1, 1, 1], color: Array(3).fill([0, 1, 0]).flat() };
  const geometry = new Geometry(gl, {
    position: { size: 2, data: new Float32Array([...left.position, ...triangle.position]) },
    color: { size: 3, data: new Float32Array([...left.color, ...triangle.color]) },
  });
  const scene = new Transform();
  new Mesh(gl, {
    geometry,
    program: new Program(gl, { vertex: FLAT_VERTEX, fragment: FLAT_FRAGMENT, cullFace: false }),
  }).setParent(scene);
  const camera = new Camera(gl);

  const target = new RenderTarget(gl, {
    width: SIZE,
    height: SIZE,
    minFilter: gl.NEAREST,
    magFilter: gl.NEAREST,
  });
  renderer.render({ scene, camera, target });
  renderer.bindFramebuffer(target);
  const targetPixels = read(gl, SIZE, SIZE);
  renderer.bindFramebuffer();

  // The target's texture on a quad over the whole canvas.
  const quad = new Geometry(gl, {
    position: { size: 2, data: new Float32Array([-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1]) },
    uv: { size: 2, data: new Float32Array([0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1]) },
  });
  const screen = new Transform();
  const program = new Program(gl, {
    vertex: TEXTURED_VERTEX,
    fragment: TEXTURED_FRAGMENT,
    uniforms: { tMap: { value: target.texture } },
    cullFace: false,
  });
  new Mesh(gl, { geometry: quad, program }).setParent(screen);
  gl.clearColor(1, 1, 1, 1);
  renderer.render({ scene: screen, camera });
  window.result = {
    size: SIZE,
    canvas: CANVAS,
    textureIsTargets: target.textures[0] === target.texture,
    target: targetPixels,
    screen: read(gl, CANVAS, CANVAS),
    errors: glErrors(gl),
  };
  window.ready = true;
} catch (err) {
  window.failure = String(err && err.stack ? err.stack : err);
  window.ready = true;
}
