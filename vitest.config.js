import { defineConfig } from 'vitest/config';

// Browser tests bound their work (pages, poses, meshes), not their time; the timeouts only
// catch a hang, with room for a loaded 2-core machine where one demo page takes ~40 s.
const BROWSER_TIMEOUT = 240_000;

// What runs in Firefox, and why only this: Firefox is here to catch what differs between
// browsers on the site a student opens, not to repeat the library's GL internals (one engine
// per GL call is enough: core-*, extras-*, lifetime, context loss) or Chromium-only tools
// (goldens: rasterisers differ; DevTools-based font checks). So: every demo page and the
// gallery open, draw, follow set() and stay silent in the console (smoke.test.js), and the
// lesson's two programs draw the same pixels as on OGL (lesson.test.js). Besides, what reads
// files the student gives the page (own-model.test.js: the file chooser and drop differ most
// between browsers), the code exercises (exercises.test.js: the student's code runs in a
// worker, whose errors and limits each browser reports its own way), the phone's sensor
// (phone.test.js: each browser delivers DeviceOrientation its own way) and pages embedded in
// another site's frame (demo-embed.test.js: framing, focus and permissions policies differ).
// The full per-page checks, fuzz, CSP and axe run once, in Chromium.
const FIREFOX = [
  'test/browser/smoke.test.js',
  'test/browser/lesson.test.js',
  'test/browser/own-model.test.js',
  'test/browser/exercises.test.js',
  'test/browser/phone.test.js',
  'test/browser/demo-embed.test.js',
];

// Chromium's files run two at a time, each in its own worker connected to the one browser.
// On 2 cores that gains little, because the pages' rendering (SwiftShader) keeps both cores
// busy: the whole browser project took 715 s with two workers and 765 s with one; with three
// (620 s against 638 s, the cores 97 % busy throughout) it gained nothing more.
const CHROMIUM_WORKERS = 2;

const browserProject = (name, include, globalSetup, { exclude = [], workers = 1 } = {}) => ({
  test: {
    name,
    include,
    exclude,
    environment: 'node',
    globalSetup: [globalSetup],
    setupFiles: ['test/browser/setup/connection.js'],
    testTimeout: BROWSER_TIMEOUT,
    hookTimeout: BROWSER_TIMEOUT,
    // One browser for the whole run, shared by the files; Firefox takes one WebDriver BiDi
    // session at a time, so its files run one after another.
    fileParallelism: workers > 1,
    maxWorkers: workers,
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
          // Worker threads, two at a time: vitest's default on 2 cores is one worker (cores − 1),
          // which ran the 50 files one after another (62 s); two threads took 38 s.
          pool: 'threads',
          maxWorkers: 2,
        },
      },
      // smoke.test.js is the Firefox project's and `npm run test:quick`'s; in Chromium,
      // demos.test.js checks every page more closely.
      browserProject('browser', ['test/browser/**/*.test.js'], 'test/browser/setup/global.js', {
        exclude: ['test/browser/smoke.test.js'],
        workers: CHROMIUM_WORKERS,
      }),
      browserProject('firefox', FIREFOX, 'test/browser/setup/global-firefox.js'),
      browserProject('smoke', ['test/browser/smoke.test.js'], 'test/browser/setup/global.js'),
    ],
  },
});
