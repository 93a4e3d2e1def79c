// Prints, over the vitest JSON reports given as arguments (test/.results/*.json):
// one line "N passed, N failed[, N skipped]" summed over them, then per report its tests and
// wall time, then the ten slowest test files of all, so that a slow test is seen when it is added.
import { readFileSync, existsSync } from 'node:fs';
import { basename, relative } from 'node:path';

let passed = 0;
let failed = 0;
let skipped = 0;
const perReport = [];
const files = [];
for (const file of process.argv.slice(2)) {
  if (!existsSync(file)) continue;
  const report = JSON.parse(readFileSync(file, 'utf8'));
  const project = basename(file, '.json');
  passed += report.numPassedTests ?? 0;
  failed += (report.numFailedTests ?? 0) + (report.numRuntimeErrorTestSuites ?? 0);
  skipped += (report.numPendingTests ?? 0) + (report.numTodoTests ?? 0);
  let first = Infinity;
  let last = -Infinity;
  for (const r of report.testResults ?? []) {
    if (!(r.endTime >= r.startTime)) continue;
    first = Math.min(first, r.startTime);
    last = Math.max(last, r.endTime);
    files.push({ project, name: relative(process.cwd(), r.name), seconds: (r.endTime - r.startTime) / 1000, tests: r.assertionResults?.length ?? 0 });
  }
  const span = last > first ? ` in ${((last - first) / 1000).toFixed(0)} s` : '';
  perReport.push(`${project}: ${report.numPassedTests ?? 0} passed, ${report.numFailedTests ?? 0} failed${span}`);
}
console.log(`${passed} passed, ${failed} failed` + (skipped ? `, ${skipped} skipped` : ''));
for (const line of perReport) console.log(`  ${line}`);
files.sort((a, b) => b.seconds - a.seconds);
if (files.length) console.log('the ten slowest test files:');
for (const f of files.slice(0, 10)) console.log(`  ${f.seconds.toFixed(1).padStart(6)} s  ${f.project}  ${f.name} (${f.tests} tests)`);
