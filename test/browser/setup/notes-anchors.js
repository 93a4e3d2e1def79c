// The anchors of the Notes page, known without opening it: the ids of its documents'
// sections as the notes plugin of vite.config.js converts docs/<name>.md (renderNotes), and
// each document's own section, #notes-<name>. notes.test.js checks that the page has each of
// them exactly once; every-page.js checks each demo page's notes links against them.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { renderNotes } from '../../../scripts/notes-markdown.js';

const DOCS = fileURLToPath(new URL('../../../docs/', import.meta.url));

/** @returns {Set<string>} */
export function notesAnchors() {
  const ids = new Set();
  for (const name of ['lesson', 'rotations']) {
    const file = `${DOCS}${name}.md`;
    if (!existsSync(file)) continue;
    ids.add(`notes-${name}`);
    for (const id of renderNotes(readFileSync(file, 'utf8'), { file }).ids) ids.add(id);
  }
  return ids;
}
