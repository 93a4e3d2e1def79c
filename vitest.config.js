import { defineConfig } from 'vitest/config';

// Browser tests bound their work (pages, poses, meshes), not their time; the timeouts only
// catch a hang, with room for a loaded 2-core machine where one demo page takes ~40 s.
const BROWSER_TIMEOUT = 240_000;

// The page tests that also run in Firefox: every demo page loaded, driven, its readouts and
// pictures checked against the math, no console errors, no CSP violations, the lesson's
// programs, accessibility, the code exercises' worker. Chromium-only: goldens (rasterisers differ), DevTools-based
// checks (fonts), the library's GL internals (core-*, extras-*, lifetime, context loss).
const FIREFOX = [
  'test/browser/demos.test.js',
  'test/browser/demo-*.test.js',
  'test/browser/csp.test.js',
  'test/browser/lesson.test.js',
  'test/browser/a11y.test.js',
  'test/browser/exercises.test.js',
];

const browserProject = (name, include, globalSetup) => ({
  test: {
    name,
    include,
    environment: 'node',
    globalSetup: [globalSetup],
    setupFiles: ['test/browser/setup/connection.js'],
    testTimeout: BROWSER_TIMEOUT,
    hookTimeout: BROWSER_TIMEOUT,
    // One browser for the whole run; files share it, so keep them in one worker.
    fileParallelism: false,
  },
});

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: ['test/unit/**/*.test.js'],
          environment: 'node',
          // Property tests run 10^3-10^5 cases; a loaded 2-core CI machine needs headroom.
          testTimeout: 60_000,
        },
      },
      browserProject('browser', ['test/browser/**/*.test.js'], 'test/browser/setup/global.js'),
      browserProject('firefox', FIREFOX, 'test/browser/setup/global-firefox.js'),
    ],
  },
});
