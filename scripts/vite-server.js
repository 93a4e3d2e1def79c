// The Vite dev server that the browser tests and the rendering bench both drive: root = the
// project (so /examples/..., /test/browser/pages/... and /bench/pages/... are all served),
// 127.0.0.1 on a free port, no HMR.
import { createServer } from 'vite';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

/**
 * Starts the dev server.
 * @param {object} [server] more `server` options (headers, warmup)
 * @returns {Promise<{ url: string, close: () => Promise<void> }>}
 */
export async function startViteServer(server = {}) {
  const vite = await createServer({
    configFile: resolve(root, 'vite.config.js'),
    root,
    logLevel: 'warn',
    server: { host: '127.0.0.1', port: 0, strictPort: false, open: false, hmr: false, ...server },
  });
  await vite.listen();
  const { port } = vite.httpServer.address();
  return { url: `http://127.0.0.1:${port}`, close: () => vite.close() };
}
