// The letters x, y and z at the ends of the axes helper, so that the axes are told apart by
// name and not only by colour (red, green, blue). DOM labels over the canvas: the picture
// itself is unchanged. Styles in demo.css (.axis-label).
import { Vec3 } from '../../src/math/index.js';
import { el } from './dom.js';

const AXES = ['x', 'y', 'z'];
const tip = /* @__PURE__ */ new Vec3();

/**
 * @param {HTMLElement} stage the picture's box (position: relative)
 * @param {number} size the axes helper's length (world units)
 * @returns {(camera: any, visible: boolean) => void} places the labels for the camera
 */
export function createAxisLabels(stage, size) {
  const labels = AXES.map((name) => {
    const label = stage.appendChild(el('span', { className: `axis-label axis-label-${name}`, textContent: name }));
    label.setAttribute('aria-hidden', 'true');
    return label;
  });
  return function place(camera, visible) {
    const w = stage.clientWidth;
    const h = stage.clientHeight;
    labels.forEach((label, i) => {
      // A little beyond the end of the axis, in normalized device coordinates.
      tip.set(0, 0, 0);
      tip[i] = size * 1.08;
      camera.project(tip);
      const shown = visible && tip[2] > -1 && tip[2] < 1;
      label.hidden = !shown;
      if (!shown) return;
      const x = ((tip[0] + 1) / 2) * w;
      const y = ((1 - tip[1]) / 2) * h;
      label.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px) translate(-50%, -50%)`;
    });
  };
}
