// `npm test`: the parts one after another (lint, typecheck, the published types, unit, Chromium, Firefox), stopping at
// the first that fails, as `a && b && c` would, and a line per part with its wall time, so a
// part that grew slow is seen. Each vitest part writes its JSON report to test/.results/
// (scripts/ci-count.js reads them: the count line and the slowest files).
import { spawnSync } from 'node:child_process';

const PARTS = [
  ['lint', 'npm run lint'],
  ['typecheck', 'npm run typecheck'],
  ['types for users', 'npm run test:types'],
  ['unit', 'npm run test:unit'],
  ['browser (Chromium)', 'npm run test:browser'],
  ['firefox', 'npm run test:firefox'],
];

const times = [];
let status = 0;
for (const [name, command] of PARTS) {
  const start = Date.now();
  const r = spawnSync(command, { shell: true, stdio: 'inherit' });
  const seconds = (Date.now() - start) / 1000;
  times.push(`${name} ${seconds.toFixed(0)} s${r.status === 0 ? '' : ' (failed)'}`);
  if (r.status !== 0) {
    status = r.status ?? 1;
    break;
  }
}
console.log(`test: ${times.join(', ')}`);
process.exit(status);
