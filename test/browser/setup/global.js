// vitest globalSetup of the `browser` project: one Vite dev server (server.js) and one
// headless Chromium (scripts/chrome.js). Both stop at the end of the run.
import { launchChrome } from '../../../scripts/chrome.js';
import { startServer } from './server.js';

export default async function setup({ provide }) {
  const server = await startServer();
  const browser = await launchChrome();
  provide('baseURL', server.url);
  provide('wsEndpoint', browser.wsEndpoint());
  provide('browserName', 'chrome');
  return async () => {
    await browser.close().catch(() => {});
    await server.close();
  };
}
