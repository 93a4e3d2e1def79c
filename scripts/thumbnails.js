// Takes the gallery thumbnails from the real pages: node scripts/thumbnails.js [name ...]
// Writes examples/thumbs/<name>.png (committed).
import { createServer } from 'vite';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { mkdirSync } from 'node:fs';
import { launchChrome } from './chrome.js';
import { PAGES } from '../examples/common/pages.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const only = process.argv.slice(2);

const server = await createServer({
  configFile: resolve(root, 'vite.config.js'),
  logLevel: 'warn',
  server: { host: '127.0.0.1', port: 0, open: false, hmr: false },
});
await server.listen();
const { port } = server.httpServer.address();
const browser = await launchChrome();
mkdirSync(resolve(root, 'examples/thumbs'), { recursive: true });
try {
  for (const { name, thumbState, thumbSelector = '.stage' } of PAGES) {
    if (only.length && !only.includes(name)) continue;
    const page = await browser.newPage();
    await page.setViewport({ width: 1040, height: 560 });
    await page.evaluateOnNewDocument(() => localStorage.setItem('gyrogl.lang', 'en'));
    await page.goto(`http://127.0.0.1:${port}/${name}/index.html`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.demo && window.demo.ready, { timeout: 30_000 });
    const ready = await page.evaluate(() => window.demo.ready);
    if (!ready.ok) throw new Error(`${name}: the page did not start: ${ready.error}`);
    if (thumbState) await page.evaluate((s) => window.demo.set(s), thumbState);
    const stage = await page.$(thumbSelector);
    const box = await stage.boundingBox();
    // A 16:10 crop from the middle of the stage; of another part of the page, from its top.
    const h = Math.min(box.height, box.width / 1.6);
    const w = h * 1.6;
    const y = thumbSelector === '.stage' ? box.y + (box.height - h) / 2 : box.y;
    await page.screenshot({
      path: resolve(root, `examples/thumbs/${name}.png`),
      clip: { x: box.x + (box.width - w) / 2, y, width: w, height: h },
    });
    console.log(`thumbnail: examples/thumbs/${name}.png`);
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
