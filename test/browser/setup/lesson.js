// The page that runs the lesson's two programs (test/browser/pages/lesson/index.html) on OGL or
// on gyrogl: opening it, and moving the program's sliders as a user would, then reading the
// frame back. Used by lesson.test.js (the same picture as OGL) and context-loss.test.js.
import { openPage } from './page.js';

/**
 * Opens program 'euler' or 'axis' on library 'ogl' or 'gyrogl' in a 512x512 page and waits until
 * the program has drawn its first frame. Returns openPage's handle.
 * @param {'euler' | 'axis'} program
 * @param {'ogl' | 'gyrogl'} lib
 */
export async function openLesson(program, lib) {
  const handle = await openPage(`/test/browser/pages/lesson/index.html?program=${program}&lib=${lib}`, {
    width: 512,
    height: 512,
    waitFor: () => window.lesson,
  });
  await handle.page.evaluate(() => window.lesson.then(() => true));
  return handle;
}

/**
 * Sets the program's lil-gui sliders (setValue fires onChange, which renders), then reads the
 * frame back in the same task, before the buffer is presented.
 * @param {import('puppeteer').Page} page
 * @param {Record<string, number>} values  slider name to value
 * @returns {Promise<{ width: number, height: number, data: Buffer, error: number, handler: any }>}
 *   the RGBA pixels, gl.getError() after the read, and the renderer's onContextRestored
 */
export async function poseAndRead(page, values) {
  const r = await page.evaluate(async (values) => {
    const { gui, gl } = await window.lesson;
    for (const c of gui.controllers) if (c.property in values) c.setValue(values[c.property]);
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let bin = '';
    for (let i = 0; i < px.length; i += 0x8000) bin += String.fromCharCode.apply(null, px.subarray(i, i + 0x8000));
    return { width: w, height: h, data: btoa(bin), error: gl.getError(), handler: gl.renderer?.onContextRestored ?? null };
  }, values);
  return { ...r, data: Buffer.from(r.data, 'base64') };
}
