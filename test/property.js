// Property tests (fast-check) for gyrogl: a random seed on every run, and a failure that says
// how to re-run exactly the failing case.
//
// Usage, inside a vitest test:
//   import { property } from '../property.js';
//   property(fc.property(arbA, arbB, (a, b) => { expect(...) }), { numRuns: 1000 });
//
// Every run draws a fresh seed (so CI keeps exploring new cases). When a property fails, the
// error starts with a line such as
//   FC_SEED=-2065495344 FC_PATH=42:3:0 npx vitest run --project unit test/unit/vec3.test.js -t '^Vec3 transforms applyMatrix4$'
// Run that line: FC_SEED and FC_PATH are read here and handed to fast-check, which then replays
// the shrunk counterexample first and stops at the first failure. FC_SEED alone replays the whole
// random run. Both apply to every property of the tests selected by -t. FC_RUNS_SCALE=10 runs
// every property ten times as many cases (a soak test for rare failures).
import fc from 'fast-check';
import { expect } from 'vitest';

/** @param {string} s */
const regexEscape = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
/** @param {string} s */
const shellQuote = (s) => `'${s.replace(/'/g, `'\\''`)}'`;

/**
 * The parameters the environment asks for: FC_SEED (an integer) and FC_PATH (fast-check's
 * counterexample path), both optional.
 * @returns {{ seed?: number, path?: string, endOnFailure?: boolean }}
 */
export function replayParameters() {
  const { FC_SEED, FC_PATH } = process.env;
  /** @type {{ seed?: number, path?: string, endOnFailure?: boolean }} */
  const out = {};
  if (FC_SEED !== undefined && FC_SEED !== '') {
    const seed = Number(FC_SEED);
    if (!Number.isInteger(seed)) throw new Error(`test/property.js: FC_SEED must be an integer, got '${FC_SEED}'`);
    out.seed = seed;
  }
  if (FC_PATH !== undefined && FC_PATH !== '') {
    if (!/^\d+(:\d+)*$/.test(FC_PATH))
      throw new Error(`test/property.js: FC_PATH must look like 12:0:3, got '${FC_PATH}'`);
    out.path = FC_PATH;
    out.endOnFailure = true;
  }
  return out;
}

/**
 * The one-line shell command that re-runs a failed property case in the current vitest test.
 * @param {number} seed
 * @param {string | undefined} path
 * @returns {string}
 */
export function rerunCommand(seed, path) {
  const state = expect.getState();
  const file = state.testPath ? state.testPath.replace(/^.*?(?=test\/)/, '') : '<file>';
  const project = file.startsWith('test/browser/') ? 'browser' : 'unit';
  // vitest's -t matches the describe titles and the test title joined by single spaces.
  const name = (state.currentTestName ?? '').split(' > ').join(' ');
  const env = `FC_SEED=${seed}${path ? ` FC_PATH=${path}` : ''}`;
  return `${env} npx vitest run --project ${project} ${file} -t ${shellQuote(`^${regexEscape(name)}$`)}`;
}

/**
 * fc.assert with the seed and path taken from FC_SEED / FC_PATH when set, and a failure
 * message that starts with the command re-running exactly the failing case.
 * @template {unknown[]} Ts
 * @param {import('fast-check').IProperty<Ts>} prop a synchronous fc.property
 * @param {import('fast-check').Parameters<Ts>} [params] numRuns, examples, ... (not seed / path)
 */
export function property(prop, params = {}) {
  const scale = Number(process.env.FC_RUNS_SCALE ?? 1);
  const numRuns = Math.max(1, Math.round((params.numRuns ?? 100) * (scale > 0 ? scale : 1)));
  const details = fc.check(prop, { ...params, numRuns, ...replayParameters() });
  if (!details.failed) return;
  const report = fc.defaultReportMessage(details) ?? 'property failed';
  const line = rerunCommand(details.seed, details.counterexamplePath ?? undefined);
  throw new Error(`Re-run exactly this case:\n  ${line}\n\n${report}`, { cause: details.errorInstance });
}
