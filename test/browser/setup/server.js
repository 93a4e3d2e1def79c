// The Vite dev server of the browser tests: 127.0.0.1 and a free port, root = the project (so
// /examples/... and /test/browser/pages/... are both served), the pages' modules transformed
// up front so the first test of a run does not pay for it.
import { createServer } from 'vite';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../../..');

/** @returns {Promise<{ url: string, close: () => Promise<void> }>} */
export async function startServer() {
  const server = await createServer({
    configFile: resolve(root, 'vite.config.js'),
    root,
    logLevel: 'warn',
    server: {
      host: '127.0.0.1',
      port: 0,
      strictPort: false,
      open: false,
      hmr: false,
      warmup: { clientFiles: ['./examples/gallery.js', './examples/*/main.js'] },
    },
  });
  await server.listen();
  const { port } = server.httpServer.address();
  return { url: `http://127.0.0.1:${port}`, close: () => server.close() };
}
