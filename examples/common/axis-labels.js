// The letters x, y and z at the ends of the axes helper, so that the axes are told apart by
// name and not only by colour (red, green, blue). DOM labels over the canvas: the picture
// itself is unchanged. Styles in demo.css (.axis-label).
import { Vec3 } from '../../src/math/index.js';
import { el } from './dom.js';

const AXES = ['x', 'y', 'z'];
const tip = /* @__PURE__ */ new Vec3();
const origin = /* @__PURE__ */ new Vec3();
// Room for a letter at the picture's edge, in pixels.
const MARGIN = 10;

/**
 * @param {HTMLElement} stage the picture's box (position: relative)
 * @param {number} size the axes helper's length (world units)
 * @returns {(camera: any, visible: boolean, frame?: ArrayLike<number>) => void} places the labels for
 *   the camera; `frame` is the axes helper's world matrix when it is turned (column-major 4x4)
 */
export function createAxisLabels(stage, size) {
  const labels = AXES.map((name) => {
    const label = stage.appendChild(el('span', { className: `axis-label axis-label-${name}`, textContent: name }));
    label.setAttribute('aria-hidden', 'true');
    return label;
  });
  return function place(camera, visible, frame) {
    const w = stage.clientWidth;
    const h = stage.clientHeight;
    // The box the letters stay in, in normalized device coordinates.
    const ex = 1 - (2 * MARGIN) / w;
    const ey = 1 - (2 * MARGIN) / h;
    origin.set(0, 0, 0);
    if (frame) origin.applyMatrix4(frame);
    camera.project(origin);
    const originShown = Math.abs(origin[0]) <= ex && Math.abs(origin[1]) <= ey && origin[2] > -1 && origin[2] < 1;
    labels.forEach((label, i) => {
      // A little beyond the end of the axis, in normalized device coordinates.
      tip.set(0, 0, 0);
      tip[i] = size * 1.08;
      if (frame) tip.applyMatrix4(frame);
      camera.project(tip);
      const shown = visible && originShown && tip[2] > -1 && tip[2] < 1;
      label.hidden = !shown;
      if (!shown) return;
      // An axis that leaves the picture is labelled where it crosses the edge (a straight line
      // projects to a straight line), not beyond it, over the panel.
      const s = Math.min(1, reach(origin[0], tip[0], ex), reach(origin[1], tip[1], ey));
      const nx = origin[0] + s * (tip[0] - origin[0]);
      const ny = origin[1] + s * (tip[1] - origin[1]);
      const x = ((nx + 1) / 2) * w;
      const y = ((1 - ny) / 2) * h;
      label.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px) translate(-50%, -50%)`;
    });
  };
}

/**
 * How far along from a (inside [-e, e]) towards b a coordinate stays inside [-e, e].
 * @param {number} a
 * @param {number} b
 * @param {number} e
 * @returns {number} the largest s ≤ 1 with |a + s·(b − a)| ≤ e
 */
function reach(a, b, e) {
  if (b > e) return (e - a) / (b - a);
  if (b < -e) return (-e - a) / (b - a);
  return 1;
}
