// Draws the same Polyline with gyrogl and with OGL 1.0.11 into two canvases of the same size
// and hands the read-back pixels to the test (test/browser/extras-polyline.test.js).
import { Renderer } from '/src/core/Renderer.js';
import { Camera } from '/src/core/Camera.js';
import { Transform } from '/src/core/Transform.js';
import { Polyline } from '/src/extras/Polyline.js';
import { Vec3 } from '/src/math/Vec3.js';
import { Color } from '/src/math/Color.js';
import * as OGL from '/node_modules/ogl/src/index.js';
import { readBase64, glErrors } from './gl-read.js';

const libs = {
  ours: { Renderer, Camera, Transform, Polyline, Vec3, Color },
  ogl: OGL,
};

const sessions = {};

/**
 * Builds (once per library) a renderer and a Polyline through `points`, draws, and returns
 * pixels and GL errors. Later calls with the same key move the points and use
 * updateGeometry(), or resize via setSize + resize().
 */
function draw(which, opts) {
  const L = libs[which];
  const {
    points,
    thickness = 3,
    color = '#f00',
    width = 400,
    height = 300,
    dpr = 1,
    cameraPosition = [0, 0, 10],
    fov = 35,
    miter,
    reuse = false,
  } = opts;
  let s = sessions[which];
  if (!s) {
    // One renderer per canvas for the whole page: a second Renderer on the same context
    // would start with a state cache that does not match the context.
    const canvas = document.getElementById(which);
    const renderer = new L.Renderer({ canvas, width, height, dpr });
    renderer.gl.clearColor(1, 1, 1, 1);
    s = sessions[which] = {
      renderer,
      gl: renderer.gl,
      camera: new L.Camera(renderer.gl, { fov }),
      scene: null,
    };
  }
  if (s.renderer.dpr !== dpr || s.renderer.width !== width || s.renderer.height !== height) {
    s.renderer.dpr = dpr;
    s.renderer.setSize(width, height);
    if (reuse) s.line.resize();
  }
  if (!reuse || !s.line) {
    const gl = s.gl;
    s.scene = new L.Transform();
    s.pts = points.map((p) => new L.Vec3(p[0], p[1], p[2]));
    const uniforms = { uColor: { value: new L.Color(color) }, uThickness: { value: thickness } };
    if (miter !== undefined) uniforms.uMiter = { value: miter };
    s.line = new L.Polyline(gl, { points: s.pts, uniforms });
    s.line.mesh.setParent(s.scene);
  } else {
    // Same line object: move its points in place.
    points.forEach((p, i) => s.pts[i].set(p[0], p[1], p[2]));
    s.line.updateGeometry();
  }
  s.camera.fov = fov;
  const { renderer, gl, camera, scene } = s;
  camera.perspective({ aspect: gl.canvas.width / gl.canvas.height });
  camera.position.set(cameraPosition[0], cameraPosition[1], cameraPosition[2]);
  camera.lookAt([0, 0, 0]);
  renderer.render({ scene, camera });
  return { ...readBase64(gl), errors: glErrors(gl) };
}

window.extras = {
  draw: (opts) => ({ ours: draw('ours', opts), ogl: draw('ogl', opts) }),
  /** Properties of our Polyline that OGL also has, for the API test. */
  api: () => {
    const s = sessions.ours;
    const l = s.line;
    return {
      count: l.count,
      position: l.position.length,
      prev: l.prev.length,
      next: l.next.length,
      hasMesh: l.mesh && typeof l.mesh.setParent === 'function',
      program: !!l.program,
      geometry: !!l.geometry,
      attributes: Object.keys(l.geometry.attributes).sort(),
      resolution: l.resolution ? Array.from(l.resolution.value) : null,
      dpr: l.dpr ? l.dpr.value : null,
      thicknessOwn: l.thickness === undefined,
      colorOwn: l.color === undefined,
    };
  },
  badPoints: () => {
    const canvas = document.createElement('canvas');
    const gl = new Renderer({ canvas, width: 4, height: 4 }).gl;
    const out = [];
    for (const points of [undefined, [], [new Vec3()]]) {
      try {
        new Polyline(gl, { points });
        out.push('no error');
      } catch (err) {
        out.push(`${err.name}: ${err.message}`);
      }
    }
    const line = new Polyline(gl, { points: [new Vec3(), new Vec3(1, 0, 0)] });
    line.points.push(new Vec3(2, 0, 0));
    try {
      line.updateGeometry();
      out.push('no error');
    } catch (err) {
      out.push(err.message);
    }
    return out;
  },
};
window.extrasReady = true;
