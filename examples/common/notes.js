// Links from a demo page to the Notes page (examples/notes/, built from docs/*.md): one line
// under the formulas, e.g. "Notes: the double cover →". Readout labels link with `notes`.
import { el } from './dom.js';
import './notes.css';

/**
 * Adds (once) a paragraph of links below the formula section of the demo frame, and returns a
 * function that writes the link texts in the current language (call it from readouts(), which
 * the frame runs on every language switch).
 * @param {Array<{ anchor: string, label: { en: string, zh: string } }>} links
 * @returns {(t: (text: { en: string, zh: string }) => string) => void}
 */
export function notesLinks(links) {
  const formula = document.querySelector('.panel .formula');
  const p = el('p', { className: 'notes-links' });
  formula.after(p);
  const prefix = p.appendChild(el('span'));
  const anchors = links.map(({ anchor }, i) => {
    if (i > 0) p.appendChild(document.createTextNode(' · '));
    return p.appendChild(el('a', { href: `../notes/#${anchor}` }));
  });
  return (t) => {
    prefix.textContent = t({ en: 'Notes: ', zh: '讲义：' });
    links.forEach(({ label }, i) => (anchors[i].textContent = t(label)));
  };
}
