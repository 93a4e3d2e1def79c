// AxesHelper and GridHelper drawn by gyrogl and by OGL 1.0.11 with the same camera; the
// pixels go to test/browser/extras-helpers.test.js.
import { Renderer } from '/src/core/Renderer.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Mesh } from '/src/core/Mesh.js';
import { AxesHelper } from '/src/extras/AxesHelper.js';
import { GridHelper } from '/src/extras/GridHelper.js';
import * as OGL from '/node_modules/ogl/src/index.js';
import { readBase64, glErrors } from './gl-read.js';

const libs = { ours: { Renderer, Camera, Transform, Mesh, AxesHelper, GridHelper }, ogl: OGL };
const sessions = {};

/** Draws the requested helpers; returns pixels, GL errors and vertex counts. */
function draw(
  which,
  { axes = null, grid = null, cameraPosition = [4, 3, 5], fov = 35, width = 400, height = 300 },
) {
  const L = libs[which];
  let s = sessions[which];
  if (!s) {
    const renderer = new L.Renderer({ canvas: document.getElementById(which), width, height });
    renderer.gl.clearColor(1, 1, 1, 1);
    s = sessions[which] = { renderer, gl: renderer.gl, camera: new L.Camera(renderer.gl, { fov }) };
  }
  const { renderer, gl, camera } = s;
  if (renderer.width !== width || renderer.height !== height) renderer.setSize(width, height);
  const scene = new L.Transform();
  const counts = {};
  if (axes) {
    const helper = new L.AxesHelper(gl, axes);
    helper.setParent(scene);
    counts.axes = helper.geometry.attributes.position.data.length / 3;
    counts.axesMode = helper.mode;
  }
  if (grid) {
    const helper = new L.GridHelper(gl, grid);
    helper.setParent(scene);
    counts.grid = helper.geometry.attributes.position.data.length / 3;
    counts.gridMode = helper.mode;
  }
  camera.fov = fov;
  camera.perspective({ aspect: width / height });
  camera.position.set(cameraPosition[0], cameraPosition[1], cameraPosition[2]);
  camera.lookAt([0, 0, 0]);
  renderer.render({ scene, camera });
  return { ...readBase64(gl), errors: glErrors(gl), counts, isMesh: scene.children[0] instanceof L.Mesh };
}

window.extras = {
  // OGL 1.0.11's GridHelper sizes its buffer from `size`, not `divisions`, and throws when
  // divisions > size: `oursOnly` skips OGL for such cases.
  draw: (opts) => ({ ours: draw('ours', opts), ogl: opts.oursOnly ? null : draw('ogl', opts) }),
  badGrid: () => {
    const gl = sessions.ours.gl;
    const out = [];
    for (const options of [{ divisions: 0 }, { divisions: 2.5 }, { size: -1 }, { size: NaN }]) {
      try {
        new GridHelper(gl, options);
        out.push('no error');
      } catch (err) {
        out.push(`${err.name}: ${err.message}`);
      }
    }
    return out;
  },
};
window.extrasReady = true;
