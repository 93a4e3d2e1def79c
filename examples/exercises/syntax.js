// Where a syntax error is, found by CodeMirror's own JavaScript parser (Lezer): the page's
// fallback for a browser that reports a worker's syntax error without its line (Firefox
// gives the Worker's error event no position). DOM-free.
import { javascriptLanguage } from '@codemirror/lang-javascript';

/**
 * The line and column (1-based) of the first error node in the parse of `text`, or null.
 * @param {string} text
 * @returns {{ line: number, column: number } | null}
 */
export function firstSyntaxError(text) {
  const tree = javascriptLanguage.parser.parse(text);
  let at = -1;
  tree.iterate({
    enter(node) {
      if (at >= 0) return false;
      if (node.type.isError) at = node.from;
      return at < 0;
    },
  });
  if (at < 0) return null;
  const before = text.slice(0, at);
  return { line: before.split('\n').length, column: at - before.lastIndexOf('\n') };
}
