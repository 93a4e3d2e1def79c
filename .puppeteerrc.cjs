// Puppeteer configuration: prefer a browser that is already on the machine.
// Puppeteer's own Chrome download cannot work on closed networks, so when a system
// Chrome or Chromium exists we point puppeteer at it and skip the download.
const fs = require('node:fs');

const candidates = [
  process.env.PUPPETEER_EXECUTABLE_PATH,
  process.env.CHROME_PATH,
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
].filter(Boolean);

const executablePath = candidates.find((p) => {
  try {
    fs.accessSync(p, fs.constants.X_OK);
    return true;
  } catch {
    return false;
  }
});

/** @type {import('puppeteer').Configuration} */
module.exports = executablePath
  ? { executablePath, skipDownload: true, chrome: { skipDownload: true } }
  : {};
