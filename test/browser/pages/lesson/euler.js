// The lesson's first program (docs/lesson.md#euler-demo), as the course wrote it for OGL,
// written once: the page (index.html) passes in the library, OGL's module or gyrogl's, where
// the course has its import line; the stage it shares with the second program is in stage.js.
// Returns a promise of { gui, mesh, gl } for the test.
import GUI from 'lil-gui';
import { airplaneStage } from './stage.js';

/** @param {any} lib  a module with OGL's API */
export function lesson(lib) {
  const { renderer, gl, camera, scene, addAirplane } = airplaneStage(lib);

  return (async function () {
    const mesh = await addAirplane();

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
