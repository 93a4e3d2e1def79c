// The Vite dev server of the browser tests (scripts/vite-server.js), the pages' modules
// transformed up front so the first test of a run does not pay for it.
import { startViteServer } from '../../../scripts/vite-server.js';

/** @returns {Promise<{ url: string, close: () => Promise<void> }>} */
export function startServer() {
  return startViteServer({ warmup: { clientFiles: ['./examples/gallery.js', './examples/*/main.js'] } });
}
