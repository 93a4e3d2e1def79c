// The site's fonts (fonts.css) from script: the font list for text drawn into 2D canvases,
// and a promise that every face has loaded, so nothing is drawn or measured with a fallback.

/** The CSS font list of the pages' text, for CanvasRenderingContext2D.font (no var() there). */
export const SANS = "'gyrogl Sans', 'gyrogl Symbols', 'gyrogl Mono', sans-serif";

/**
 * Loads every face of the site's own families (not only those the first layout needed: a
 * canvas label or a later bold readout may need another) and waits for document.fonts.ready.
 * A face that fails to load is a page problem, said once on the console; the page goes on
 * with the fallback fonts.
 * @returns {Promise<void>}
 */
export async function fontsLoaded() {
  const ours = [...document.fonts].filter((face) => /^["']?gyrogl /.test(face.family));
  if (ours.length === 0) console.warn('gyrogl fonts: no @font-face of fonts.css found; is the stylesheet loaded?');
  const results = await Promise.allSettled(ours.map((face) => face.load()));
  const failed = results.flatMap((r, i) => (r.status === 'rejected' ? [`${ours[i].family} ${ours[i].weight}`] : []));
  if (failed.length) console.warn(`gyrogl fonts: could not load ${failed.join(', ')}; text uses fallback fonts`);
  await document.fonts.ready;
}
