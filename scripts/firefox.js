// Launching Firefox for the tests: Firefox has WebGL on a machine without a GPU only when it
// is not headless, so it runs on a private X server (Xvfb, Mesa's llvmpipe) with a fresh
// profile, driven by puppeteer over WebDriver BiDi. Both stop with stop().
import puppeteer from 'puppeteer';
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const FIREFOXES = [process.env.FIREFOX_PATH, '/usr/bin/firefox-esr', '/usr/bin/firefox'].filter(Boolean);

/** The Firefox executable, or a clear Error saying how to get one. */
export function firefoxPath() {
  const path = FIREFOXES.find((p) => existsSync(p));
  if (!path) {
    throw new Error(
      `no Firefox found (looked at ${FIREFOXES.join(', ')}). ` +
        'Install it (Debian: apt-get install -y firefox-esr xvfb libgl1-mesa-dri) or set FIREFOX_PATH.',
    );
  }
  return path;
}

/**
 * Starts Xvfb on a display it picks itself (-displayfd), so runs side by side never collide.
 * @returns {Promise<{ display: string, stop: () => Promise<void> }>}
 */
export function startXvfb() {
  return new Promise((resolve, reject) => {
    let xvfb;
    try {
      xvfb = spawn('Xvfb', ['-displayfd', '1', '-screen', '0', '1600x1200x24', '-nolisten', 'tcp', '-noreset'], {
        stdio: ['ignore', 'pipe', 'pipe'],
      });
    } catch (err) {
      reject(err);
      return;
    }
    let out = '';
    let errText = '';
    xvfb.stderr.on('data', (d) => (errText += d));
    xvfb.on('error', (err) =>
      reject(new Error(`Xvfb could not start (${err.message}); Debian: apt-get install -y xvfb`, { cause: err })),
    );
    xvfb.on('exit', (code) => reject(new Error(`Xvfb exited with code ${code} before it was ready: ${errText.trim()}`)));
    xvfb.stdout.on('data', (d) => {
      out += d;
      const m = /^(\d+)\n/.exec(out);
      if (!m) return;
      xvfb.removeAllListeners('exit');
      const stop = () =>
        new Promise((done) => {
          if (xvfb.exitCode !== null) return done();
          xvfb.once('exit', () => done());
          xvfb.kill('SIGTERM');
        });
      resolve({ display: `:${m[1]}`, stop });
    });
  });
}

/**
 * Launches Firefox (not headless) on a fresh Xvfb display with a fresh profile.
 * @returns {Promise<{ browser: import('puppeteer').Browser, stop: () => Promise<void> }>}
 */
export async function launchFirefox() {
  const executablePath = firefoxPath();
  const xvfb = await startXvfb();
  const userDataDir = mkdtempSync(join(tmpdir(), 'gyrogl-firefox-'));
  let browser;
  try {
    browser = await puppeteer.launch({
      browser: 'firefox',
      executablePath,
      headless: false,
      userDataDir,
      env: { ...process.env, DISPLAY: xvfb.display, MOZ_CRASHREPORTER_DISABLE: '1' },
      extraPrefsFirefox: {
        // No updates, telemetry or first-run pages; WebGL on the software rasteriser.
        'app.update.enabled': false,
        'datareporting.policy.dataSubmissionEnabled': false,
        'toolkit.telemetry.enabled': false,
        'browser.shell.checkDefaultBrowser': false,
        'webgl.force-enabled': true,
        'webgl.disable-fail-if-major-performance-caveat': true,
        'intl.accept_languages': 'en-US',
      },
    });
  } catch (err) {
    await xvfb.stop();
    rmSync(userDataDir, { recursive: true, force: true });
    throw err;
  }
  const proc = browser.process();
  const stop = async () => {
    if (browser.connected) await browser.close().catch(() => {});
    // A browser the launcher disconnected from (so that test files can each connect) is ended
    // by its process.
    if (proc && proc.exitCode === null) {
      await new Promise((done) => {
        proc.once('exit', done);
        proc.kill('SIGTERM');
      });
    }
    await xvfb.stop();
    rmSync(userDataDir, { recursive: true, force: true, maxRetries: 5, retryDelay: 100 });
  };
  return { browser, stop };
}
