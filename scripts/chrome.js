// Launching headless Chromium the way this project needs it: the system browser chosen by
// .puppeteerrc.cjs, SwiftShader WebGL, no background networking, a fresh profile.
import puppeteer from 'puppeteer';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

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

/** The browser executable, or a clear Error saying how to get one. */
export function browserPath() {
  let path;
  try {
    path = puppeteer.executablePath();
  } catch (err) {
    throw new Error(
      `no Chrome or Chromium found (${err.message}). ` +
        'Install one (Debian: apt-get install -y chromium) or set PUPPETEER_EXECUTABLE_PATH.',
      { cause: err },
    );
  }
  return path;
}

/**
 * Launches headless Chromium with a fresh user-data-dir that is removed on close.
 * @returns {Promise<import('puppeteer').Browser>}
 */
export async function launchChrome(extraArgs = []) {
  const userDataDir = mkdtempSync(join(tmpdir(), 'gyrogl-chrome-'));
  const browser = await puppeteer.launch({
    executablePath: browserPath(),
    headless: true,
    userDataDir,
    args: [...CHROME_ARGS, ...extraArgs],
  });
  browser.once('disconnected', () => {
    // Chrome may still be writing its profile as it goes; a leftover temp dir is harmless.
    try {
      rmSync(userDataDir, { recursive: true, force: true, maxRetries: 5, retryDelay: 100 });
    } catch {
      /* left for the OS to clean */
    }
  });
  return browser;
}
