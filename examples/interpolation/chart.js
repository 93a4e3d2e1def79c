// A small line chart drawn with the canvas 2D API: angular speed of each interpolation
// method against t, with a cursor at the current t. No DOM strings, no library.
import { prepareCanvas2D } from '../common/canvas2d.js';
import { SANS } from '../common/fonts.js';

/**
 * Draws the chart into `canvas`, sized to its CSS box times devicePixelRatio.
 * @param {HTMLCanvasElement} canvas
 * @param {object} o
 * @param {Record<string, ArrayLike<number>>} o.curves  per method, samples on t = 0 … 1: evenly
 *   spaced, or at the times `o.times` (where a time may appear twice, to draw a jump)
 * @param {ArrayLike<number>} [o.times]  the t of every sample, the same for all curves
 * @param {ArrayLike<number>} [o.marks]  times marked by a vertical line (the interior keys)
 * @param {string} [o.markLabel]  written at the top of each mark, followed by its number (2, 3, …)
 * @param {number} o.t  current t, drawn as a vertical line
 * @param {Record<string, string>} o.colors  CSS colour per method
 * @param {Record<string, number[]>} [o.dashes]  line dash per method (canvas setLineDash), so
 *   that the curves differ by more than their colour
 * @param {ReadonlyArray<string>} o.methods  drawing order (the last one on top)
 * @param {number} [o.constant=0]  a speed the y axis reaches at least (slerp's constant speed)
 * @param {string} o.xLabel
 * @param {string} o.yLabel
 */
export function drawSpeedChart(canvas, { curves, times, marks = [], markLabel = '', t, colors, dashes = {}, methods, constant = 0, xLabel, yLabel }) {
  const surface = prepareCanvas2D(canvas);
  if (!surface) return;
  const { g, width: cssW, height: cssH } = surface;

  const left = 40;
  const right = 10;
  const top = 18;
  const bottom = 22;
  const pw = cssW - left - right;
  const ph = cssH - top - bottom;

  let max = constant;
  for (const m of methods) for (const v of /** @type {any} */ (curves[m])) if (Number.isFinite(v) && v > max) max = v;
  const step = niceStep((max * 1.05 || 1) / 4);
  const ticks = Math.ceil((max * 1.05 || 1) / step);
  const yMax = step * ticks;
  const X = (u) => left + u * pw;
  const Y = (v) => top + ph - (Math.min(v, yMax) / yMax) * ph;

  // Grid and axes.
  g.font = `11px ${SANS}`;
  g.fillStyle = '#5b6475';
  g.strokeStyle = '#e3e6ec';
  g.lineWidth = 1;
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  for (let i = 0; i <= ticks; i++) {
    const v = step * i;
    g.beginPath();
    g.moveTo(left, Y(v) + 0.5);
    g.lineTo(left + pw, Y(v) + 0.5);
    g.stroke();
    g.fillText(String(Math.round(v)), left - 4, Y(v));
  }
  g.textAlign = 'center';
  g.textBaseline = 'top';
  for (let i = 0; i <= 4; i++) g.fillText(String(i / 4), X(i / 4), top + ph + 4);
  g.fillText(xLabel, X(0.875), top + ph + 4);
  g.textAlign = 'left';
  g.textBaseline = 'top';
  g.fillText(yLabel, 4, 2);

  // Marked times (the keys), under the curves.
  g.strokeStyle = '#9aa1ad';
  g.setLineDash([]);
  g.textAlign = 'center';
  g.textBaseline = 'bottom';
  Array.from(marks).forEach((u, i) => {
    g.beginPath();
    g.moveTo(Math.round(X(u)) + 0.5, top);
    g.lineTo(Math.round(X(u)) + 0.5, top + ph);
    g.stroke();
    if (markLabel) g.fillText(`${markLabel} ${i + 2}`, X(u), top - 2);
  });

  // Curves.
  g.lineWidth = 2;
  g.lineJoin = 'round';
  for (const m of methods) {
    const c = curves[m];
    const n = c.length - 1;
    g.strokeStyle = colors[m];
    g.setLineDash(dashes[m] ?? []);
    g.beginPath();
    for (let i = 0; i <= n; i++) {
      const x = X(times ? times[i] : i / n);
      const y = Y(c[i]);
      if (i === 0) g.moveTo(x, y);
      else g.lineTo(x, y);
    }
    g.stroke();
  }
  g.setLineDash([]);

  // Cursor at t.
  g.strokeStyle = '#1d2330';
  g.lineWidth = 1;
  g.setLineDash([4, 3]);
  g.beginPath();
  g.moveTo(X(t) + 0.5, top);
  g.lineTo(X(t) + 0.5, top + ph);
  g.stroke();
  g.setLineDash([]);
}

/** The smallest of 1, 2, 5 times a power of ten that is at least v: a readable tick step. */
function niceStep(v) {
  const p = 10 ** Math.floor(Math.log10(v));
  for (const k of [1, 2, 5, 10]) if (k * p >= v) return k * p;
  return 10 * p;
}
