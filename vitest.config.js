import { defineConfig } from 'vitest/config';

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
      {
        test: {
          name: 'browser',
          include: ['test/browser/**/*.test.js'],
          environment: 'node',
          globalSetup: ['test/browser/setup/global.js'],
          testTimeout: 60_000,
          hookTimeout: 60_000,
          // One Chromium for the whole run; files share it, so keep them in one worker.
          fileParallelism: false,
        },
      },
    ],
  },
});
