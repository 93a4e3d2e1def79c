// vitest globalSetup for the browser tests: one Vite dev server on 127.0.0.1 and a free
// port (root = the project, so /examples/... and /test/browser/pages/... are both served),
// and one headless Chromium. Both stop at the end of the run.
import { createServer } from 'vite';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChrome } from '../../../scripts/chrome.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../../..');

export default async function setup({ provide }) {
  const server = await createServer({
    configFile: resolve(root, 'vite.config.js'),
    root,
    logLevel: 'warn',
    server: { host: '127.0.0.1', port: 0, strictPort: false, open: false, hmr: false },
  });
  await server.listen();
  const { port } = server.httpServer.address();
  const browser = await launchChrome();

  provide('baseURL', `http://127.0.0.1:${port}`);
  provide('wsEndpoint', browser.wsEndpoint());

  return async () => {
    await browser.close().catch(() => {});
    await server.close();
  };
}
