// The demos' small 2D drawings (the interpolation page's speed chart, the double-cover
// page's inset): a canvas whose drawing buffer follows its CSS box, sharp on HiDPI screens.

/**
 * Sizes `canvas`'s drawing buffer to its CSS box times devicePixelRatio (at most 2), and
 * returns its 2D context cleared and scaled so that the caller draws in CSS pixels.
 * @param {HTMLCanvasElement} canvas
 * @returns {{ g: CanvasRenderingContext2D, width: number, height: number } | null} the
 *   context and the CSS size (at least 1 × 1), or null where there is no 2D context
 */
export function prepareCanvas2D(canvas) {
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  const width = Math.max(1, canvas.clientWidth);
  const height = Math.max(1, canvas.clientHeight);
  const w = Math.round(width * dpr);
  const h = Math.round(height * dpr);
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  const g = canvas.getContext('2d');
  if (!g) return null;
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, width, height);
  return { g, width, height };
}
