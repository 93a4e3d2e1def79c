// Screenshots assets/airplane.json + assets/airplane.png, rendered by OGL, from several
// sides: node scripts/preview-airplane.js [outDir] [--write-preview]
// Writes <outDir>/airplane-<view>.png (default outDir: the system temp folder); with
// --write-preview also assets/airplane-preview.png (the three-quarter view, for the README).
import { createServer } from 'vite';
import { resolve, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { copyFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { launchChrome } from './chrome.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const writePreview = args.includes('--write-preview');
const outDir = resolve(args.find((a) => !a.startsWith('--')) || join(tmpdir(), 'gyrogl-airplane'));

/** Model orientations Rx(tilt) · Ry(yaw) in degrees; the camera is on +z at `distance`. */
export const VIEWS = {
  threeQuarter: { tilt: 20, yaw: -36, distance: 4.3 },
  front: { tilt: 8, yaw: 0 },
  side: { tilt: 0, yaw: -90 },
  otherSide: { tilt: 0, yaw: 90 },
  back: { tilt: 12, yaw: 180 },
  top: { tilt: 90, yaw: 0 },
  below: { tilt: -90, yaw: 0 },
  belowQuarter: { tilt: -28, yaw: 140 },
};

mkdirSync(outDir, { recursive: true });
const server = await createServer({
  configFile: false,
  root,
  logLevel: 'warn',
  server: { host: '127.0.0.1', port: 0, open: false, hmr: false, fs: { allow: [root] } },
});
await server.listen();
const { port } = server.httpServer.address();
const browser = await launchChrome();
try {
  await run();
} catch (err) {
  console.error(err);
  process.exitCode = 1;
} finally {
  await browser.close();
  await server.close();
}

async function run() {
  for (const [name, { tilt, yaw, distance = 5.6 }] of Object.entries(VIEWS)) {
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (e) => problems.push(e.message));
    page.on('console', (m) => (m.type() === 'error' || m.type() === 'warning') && problems.push(m.text()));
    await page.setViewport({ width: 800, height: 600 });
    await page.goto(
      `http://127.0.0.1:${port}/scripts/preview-airplane.html?tilt=${tilt}&yaw=${yaw}&distance=${distance}`,
      {
        waitUntil: 'load',
      },
    );
    await page.waitForFunction(() => window.rendered === true, { timeout: 30_000 });
    if (problems.length) throw new Error(`${name}: ${problems.join('; ')}`);
    const file = join(outDir, `airplane-${name}.png`);
    await page.screenshot({ path: file, clip: { x: 0, y: 0, width: 800, height: 600 } });
    console.log(file);
    if (writePreview && name === 'threeQuarter')
      copyFileSync(file, resolve(root, 'assets/airplane-preview.png'));
    await page.close();
  }
}
