// Runs a student's code in a Web Worker made for this one Run or Check (a classic worker from
// a blob: URL holding harness.js's script: no eval, in the page or in the worker), and stops
// it when it has not answered within the time limit. The page's own thread never runs the
// student's code, so it stays responsive throughout, and what comes back is only data: the
// messages are checked against the nonce and the expected shape before anything reads them.
import { workerSource } from './harness.js';

/** The time limit of one Run or Check, ms (the issue allows at most 5 s). */
export const LIMIT_MS = 3000;
const MAX_MESSAGE = 500;

/**
 * @typedef {{ message: string, line?: number, column?: number }} CodeError
 * @typedef {{ kind: 'done', outcomes: any[], foreign: boolean } | { kind: 'missing', foreign: boolean }
 *   | { kind: 'error', error: CodeError, uncaught?: boolean } | { kind: 'timeout', seconds: number }} RunResult
 *   `uncaught`: the worker's own error event (a syntax error, or an error outside the harness)
 */

const position = (n) => (Number.isInteger(n) && n > 0 && n < 1e6 ? n : undefined);

/** A clean copy of an error the worker described (its fields are the student's). */
function cleanError(e) {
  const message = typeof e?.message === 'string' ? e.message.slice(0, MAX_MESSAGE) : 'an error';
  const line = position(e?.line);
  const column = line === undefined ? undefined : position(e?.column);
  return { message, ...(line === undefined ? {} : { line }), ...(column === undefined ? {} : { column }) };
}

/** The harness's outcomes, checked: one { value } or { error } per case, at most `n`. */
function cleanOutcomes(outcomes, n) {
  if (!Array.isArray(outcomes) || outcomes.length > n) return null;
  return outcomes.map((o) => (o && typeof o === 'object' && 'error' in o ? { error: cleanError(o.error) } : { value: o?.value }));
}

function nonce() {
  const bytes = crypto.getRandomValues(new Uint8Array(16));
  return Array.from(bytes, (b) => b.toString(16).padStart(2, '0')).join('');
}

/**
 * Runs `code`, which must define `name`, on `cases` in a fresh worker.
 * @param {{ name: string, code: string, cases: any[][], limitMs?: number }} o
 * @returns {Promise<RunResult>}
 */
export function runInWorker({ name, code, cases, limitMs = LIMIT_MS }) {
  const tag = nonce();
  const { source, offset } = workerSource({ name, code, cases, nonce: tag });
  const url = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
  return new Promise((resolve) => {
    let foreign = false;
    let worker;
    const finish = (result) => {
      clearTimeout(timer);
      worker?.terminate();
      URL.revokeObjectURL(url);
      resolve(result);
    };
    const timer = setTimeout(() => finish({ kind: 'timeout', seconds: limitMs / 1000 }), limitMs);
    try {
      worker = new Worker(url);
    } catch (err) {
      finish({ kind: 'error', error: { message: `the code could not be started: ${err instanceof Error ? err.message : String(err)}` } });
      return;
    }
    worker.addEventListener('message', (e) => {
      const m = e.data;
      if (!m || typeof m !== 'object' || m.nonce !== tag) {
        foreign = true; // the student's own postMessage: never read further
        return;
      }
      if (m.missing === true) finish({ kind: 'missing', foreign });
      else if (m.error) finish({ kind: 'error', error: cleanError(m.error) });
      else {
        const outcomes = cleanOutcomes(m.outcomes, cases.length);
        finish(outcomes ? { kind: 'done', outcomes, foreign } : { kind: 'error', error: { message: 'the worker sent a malformed answer' } });
      }
    });
    // A syntax error (or an error thrown later, outside the harness): the browser gives the
    // line of the worker's script, which is the editor's line plus the wrapper's offset.
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      const line = position(e.lineno - offset);
      finish({
        kind: 'error',
        uncaught: true,
        error: cleanError({ message: e.message || 'the code could not run (a syntax error?)', line, column: line === undefined ? undefined : e.colno }),
      });
    });
    worker.addEventListener('messageerror', () => {
      foreign = true;
    });
  });
}
