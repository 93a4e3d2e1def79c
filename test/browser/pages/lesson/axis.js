// The lesson's second program (docs/lesson.md#axis-angle), as the course wrote it for OGL,
// written once: the page (index.html) passes in the library, OGL's module or gyrogl's, where
// the course has its import line; the stage it shares with the first program is in stage.js.
// Returns a promise of { gui, mesh, gl } for the test.
import GUI from 'lil-gui';
import { airplaneStage } from './stage.js';

/** @param {any} lib  a module with OGL's API */
export function lesson(lib) {
  const { Polyline, Vec3, Quat, Color, Orbit } = lib;
  const { renderer, gl, camera, scene, addAirplane } = airplaneStage(lib);
  new Orbit(camera);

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
    const mesh = await addAirplane();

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
