// Losing and restoring a WebGL context on purpose (WEBGL_lose_context), for the tests that
// check a page or a program draws the same picture after a restore.

/**
 * Loses the context `getGL` returns in the page, waits for the loss event, then restores it
 * and waits for the restore event.
 * @param {import('puppeteer').Page} page
 * @param {() => WebGLRenderingContext | WebGL2RenderingContext} getGL  runs in the page
 * @returns {Promise<{ lostNow: boolean, lostAfter: boolean }>}
 */
export async function loseAndRestore(page, getGL) {
  const handle = await page.evaluateHandle(getGL);
  return page.evaluate(async (gl) => {
    const ext = gl.getExtension('WEBGL_lose_context');
    const lost = new Promise((r) => gl.canvas.addEventListener('webglcontextlost', r, { once: true }));
    ext.loseContext();
    await lost;
    const lostNow = gl.isContextLost();
    // The browser allows a restore only once the loss event has been dispatched to every
    // listener (one of which prevents its default): a later task, not this microtask.
    await new Promise((r) => setTimeout(r, 0));
    const restored = new Promise((r) => gl.canvas.addEventListener('webglcontextrestored', r, { once: true }));
    ext.restoreContext();
    await restored;
    return { lostNow, lostAfter: gl.isContextLost() };
  }, handle);
}
