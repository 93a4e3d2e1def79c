// The code editor: CodeMirror 6 with JavaScript highlighting, line numbers, bracket matching,
// undo, Tab to indent (basicSetup's pieces, without completions popping up while a student
// types: they would catch Enter and Escape), and CodeMirror's documented way out for a keyboard user:
// Escape, then Tab (or Shift-Tab) moves the focus on. An error from the worker is marked in
// the editor at its line and column (a lint diagnostic, with a marker in the gutter).
import { EditorView } from 'codemirror';
import { keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter, highlightSpecialChars, drawSelection } from '@codemirror/view';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { bracketMatching, indentOnInput, syntaxHighlighting, defaultHighlightStyle } from '@codemirror/language';
import { closeBrackets, closeBracketsKeymap } from '@codemirror/autocomplete';
import { javascript } from '@codemirror/lang-javascript';
import { setDiagnostics, lintGutter } from '@codemirror/lint';

/**
 * @param {HTMLElement} parent
 * @param {{ label: () => string, onChange: (text: string) => void }} o
 */
export function createEditor(parent, { label, onChange }) {
  const view = new EditorView({
    parent,
    extensions: [
      lineNumbers(),
      highlightActiveLineGutter(),
      highlightSpecialChars(),
      history(),
      drawSelection(),
      indentOnInput(),
      syntaxHighlighting(defaultHighlightStyle, { fallback: true }),
      bracketMatching(),
      closeBrackets(),
      highlightActiveLine(),
      // Long lines wrap: the editor never scrolls sideways (a scrolling region must be reachable by keyboard).
      EditorView.lineWrapping,
      keymap.of([...closeBracketsKeymap, ...defaultKeymap, ...historyKeymap, indentWithTab]),
      javascript(),
      lintGutter(),
      EditorView.updateListener.of((u) => {
        if (u.docChanged) {
          view.dispatch(setDiagnostics(u.state, []));
          onChange(u.state.doc.toString());
        }
      }),
      EditorView.contentAttributes.of(() => ({ 'aria-label': label() })),
    ],
  });
  return {
    view,
    get text() {
      return view.state.doc.toString();
    },
    /** Replaces the whole text (one undoable change). */
    set(text) {
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    },
    /** Marks an error at `line` (1-based) and `column` (1-based, optional); null clears. */
    mark(error) {
      const doc = view.state.doc;
      if (!error || !error.line || error.line > doc.lines) {
        view.dispatch(setDiagnostics(view.state, []));
        return;
      }
      const line = doc.line(error.line);
      const from = Math.min(line.to, line.from + Math.max(0, (error.column ?? 1) - 1));
      const to = error.column ? Math.min(line.to, from + 1) : line.to;
      view.dispatch(setDiagnostics(view.state, [{ from, to: Math.max(to, from), severity: 'error', message: error.message }]));
    },
    /** Tells CodeMirror that the label changed (the language switched). */
    relabel() {
      view.dispatch({});
    },
  };
}
