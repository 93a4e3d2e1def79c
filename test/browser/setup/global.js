// vitest globalSetup for the browser tests: one Vite dev server on 127.0.0.1 and a free
// port (root = the project, so /examples/... and /test/browser/pages/... are both served),
// and one headless Chromium. Both stop at the end of the run.
import { createServer } from 'vite';
import puppeteer from 'puppeteer';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../../..');

export const CHROME_ARGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  '--ignore-gpu-blocklist',
];

export function browserPath() {
  let path;
  try {
    path = puppeteer.executablePath();
  } catch (err) {
    throw new Error(
      `test/browser/setup/global.js: no Chrome or Chromium found (${err.message}). ` +
        'Install one (Debian: apt-get install -y chromium) or set PUPPETEER_EXECUTABLE_PATH.',
      { cause: err },
    );
  }
  return path;
}

export default async function setup({ provide }) {
  const server = await createServer({
    configFile: resolve(root, 'vite.config.js'),
    root,
    logLevel: 'warn',
    server: { host: '127.0.0.1', port: 0, strictPort: false, open: false, hmr: false },
  });
  await server.listen();
  const address = server.httpServer.address();
  const baseURL = `http://127.0.0.1:${address.port}`;

  const userDataDir = mkdtempSync(join(tmpdir(), 'gyrogl-chrome-'));
  const browser = await puppeteer.launch({
    executablePath: browserPath(),
    headless: true,
    userDataDir,
    args: CHROME_ARGS,
  });

  provide('baseURL', baseURL);
  provide('wsEndpoint', browser.wsEndpoint());

  return async () => {
    await browser.close().catch(() => {});
    await server.close();
    rmSync(userDataDir, { recursive: true, force: true });
  };
}
