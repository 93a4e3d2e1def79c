// The script of the worker that runs a student's code: no eval anywhere. The page writes one
// script text per Run or Check,
//   "use strict";
//   (harness)(nonce, name, cases, offset, function () {
//   <the student's code, unchanged>
//   ;return typeof <name> === "function" ? <name> : undefined;
//   });
// and starts it as a classic worker from a blob: URL (runner.js). The student's code thus runs
// in a function of its own at the top of an empty worker scope: the page defines no names in
// it, and the harness's variables are out of its reach. The harness runs first, keeps the
// built-ins it needs before the student's code can change them, calls the function on every
// case (each with a fresh copy of its arguments) and posts back plain copies of the values,
// tagged with the page's nonce; it never judges them (verdict.js does, in the page).
// `offset` is the number of lines before the student's first line, so that an error's line
// number is the line in the editor.

/**
 * Runs in the worker (its source text is written into the worker's script): calls `student()`
 * to define the function, then the function on each case, and posts
 * `{ nonce, outcomes: [{ value } | { error }] }`, `{ nonce, missing: true }` or `{ nonce, error }`.
 * Self-contained: it refers to nothing outside itself but the worker's globals.
 * @param {string} nonce
 * @param {string} name  the function the student writes
 * @param {string} casesJson  the argument lists, as JSON
 * @param {number} offset  lines before the student's code
 * @param {() => any} student  defines the function and returns it
 */
export function harness(nonce, name, casesJson, offset, student) {
  const post = self.postMessage.bind(self);
  const parse = JSON.parse;
  const isArray = Array.isArray;
  const isView = ArrayBuffer.isView;
  const from = Array.from;
  const toText = String;
  const file = typeof location === 'undefined' ? '' : toText(location.href);
  const MAX_LENGTH = 64;

  function snapshot(v, depth) {
    if (typeof v === 'number') return v;
    if (isArray(v) || (isView(v) && !(v instanceof DataView))) {
      if (v.length > MAX_LENGTH) return { kind: 'huge', length: v.length };
      if (depth > 1) return { kind: 'deep' };
      return from(v, (x) => snapshot(x, depth + 1));
    }
    return { kind: v === null ? 'null' : typeof v };
  }

  // The line and column of the first stack frame in the student's code, in editor lines.
  function where(err) {
    let stack = '';
    try {
      stack = toText(err.stack);
    } catch {
      return {};
    }
    for (const frame of stack.split('\n')) {
      if (file && frame.indexOf(file) < 0) continue;
      const m = /:(\d+):(\d+)\)?\s*$/.exec(frame);
      if (m && Number(m[1]) > offset) return { line: Number(m[1]) - offset, column: Number(m[2]) };
    }
    return {};
  }

  function describe(err) {
    if (err instanceof Error) {
      let message = 'an error';
      try {
        message = `${toText(err.name)}: ${toText(err.message)}`;
      } catch {
        /* an Error with a hostile name or message */
      }
      return { message, ...where(err) };
    }
    let text = 'a value';
    try {
      text = typeof err === 'string' ? JSON.stringify(err) : toText(err);
    } catch {
      /* keep 'a value' */
    }
    return { message: `threw ${text.slice(0, 200)}, which is not an Error`, thrown: true };
  }

  let fn;
  try {
    fn = student();
  } catch (err) {
    post({ nonce, error: describe(err) });
    return;
  }
  if (typeof fn !== 'function') {
    post({ nonce, missing: true });
    return;
  }
  const outcomes = [];
  for (const args of parse(casesJson)) {
    try {
      outcomes.push({ value: snapshot(fn(...args), 0) });
    } catch (err) {
      outcomes.push({ error: describe(err) });
      break;
    }
  }
  post({ nonce, name, outcomes });
}

/**
 * The worker script for `code` (the student's text) defining `name`, run on `cases`.
 * @param {{ name: string, code: string, cases: any[][], nonce: string }} o
 * @returns {{ source: string, offset: number }}
 */
export function workerSource({ name, code, cases, nonce }) {
  if (!/^[A-Za-z_$][\w$]*$/.test(name)) throw new TypeError(`workerSource: name ${JSON.stringify(name)} is not an identifier`);
  const head = (offset) => `"use strict";\n(${harness.toString()})(${JSON.stringify(nonce)}, ${JSON.stringify(name)}, ${JSON.stringify(JSON.stringify(cases))}, ${offset}, function () {\n`;
  const offset = head(0).split('\n').length - 1;
  const tail = `\n;return typeof ${name} === "function" ? ${name} : undefined;\n});\n`;
  return { source: head(offset) + code + tail, offset };
}
