// vitest globalSetup of the `firefox` project: the same Vite dev server as the `browser`
// project, and Firefox on a private Xvfb display (scripts/firefox.js). All stop at the end.
import { launchFirefox } from '../../../scripts/firefox.js';
import { startServer } from './server.js';

export default async function setup({ provide }) {
  const server = await startServer();
  let firefox;
  try {
    firefox = await launchFirefox();
  } catch (err) {
    await server.close();
    throw err;
  }
  provide('baseURL', server.url);
  provide('wsEndpoint', firefox.browser.wsEndpoint());
  // Firefox takes one WebDriver BiDi session at a time: each test file opens its own
  // (setup/connection.js closes it after the file).
  await firefox.browser.disconnect();
  provide('browserName', 'firefox');
  return async () => {
    await firefox.stop();
    await server.close();
  };
}
