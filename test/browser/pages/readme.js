// The library as the README's examples import it ('gyrogl' is src/index.js), for
// test/browser/readme-render.test.js, which runs the README's code here. window.lib is set
// when the module has loaded.
import * as gyrogl from '/src/index.js';

window.lib = gyrogl;
