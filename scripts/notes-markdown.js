// Markdown with TeX to HTML for the Notes page, run at build and dev time by the Vite plugin in
// vite.config.js (nothing of it reaches the browser). It knows the subset the notes in docs/
// are written in: headings, paragraphs, lists, tables, code, emphasis, links, an explicit
// anchor line `<a id="..."></a>` before a heading, and formulas in $...$ / $$...$$ (checked
// with KaTeX here, typeset by the page). A heading takes the explicit anchor above it, or else a slug of its text.
import katex from 'katex';

/**
 * @typedef {object} NotesHeading
 * @property {number} level  2 or 3 (h1 is the document title, below h3 is not listed)
 * @property {string} id     the anchor
 * @property {string} html   the heading's inner HTML
 */

/**
 * @typedef {object} NotesDocument
 * @property {string} title    the h1's text, HTML-escaped
 * @property {string} html     the body, without the h1
 * @property {NotesHeading[]} toc
 * @property {string[]} ids    every id in the body, in order
 * @property {string[]} problems  formulas KaTeX cannot typeset (shown in red on the page)
 *   and anchors used twice, each with file and line
 */

const ESCAPES = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };
const escapeHtml = (text) => text.replace(/[&<>"]/g, (c) => ESCAPES[c]);

/**
 * Lower-case words joined by '-', as GitHub makes heading anchors (letters of any script kept).
 * @param {string} text
 */
export function slug(text) {
  return text
    .toLowerCase()
    .replace(/<[^>]*>/g, '')
    .replace(/[^\p{L}\p{N}\s_-]/gu, '')
    .trim()
    .replace(/\s+/g, '-');
}

/**
 * @param {string} source  Markdown
 * @param {{ file: string, link?: (href: string) => string | null }} options  file names the
 *   document in warnings; link rewrites a link target (e.g. 'rotations.md#pow' to '#pow'), null
 *   keeps only the link's text
 * @returns {NotesDocument}
 */
export function renderNotes(source, { file, link = (href) => href }) {
  const errors = [];
  // A formula stays TeX in an element the page typesets with KaTeX (typeset HTML would be
  // ~30 times larger); it is tried here, so that a formula KaTeX cannot read is reported now.
  const tex = (latex, displayMode, line) => {
    try {
      katex.renderToString(latex, { displayMode, throwOnError: true, strict: 'ignore' });
    } catch (err) {
      errors.push(`${file}:${line}: KaTeX cannot typeset ${JSON.stringify(latex)}: ${err.message}`);
    }
    const tag = displayMode ? 'div' : 'span';
    return `<${tag} class="tex${displayMode ? ' math-display' : ''}">${escapeHtml(latex)}</${tag}>`;
  };

  // Inline text: code spans and formulas first (their content is not Markdown), then the rest.
  const inline = (text, line) => {
    const held = [];
    // Held pieces are replaced by a private-use character and their index.
    const hold = (html) => `\uE000${held.push(html) - 1}\uE000`;
    let out = text
      .replace(/`([^`]+)`/g, (_, code) => hold(`<code>${escapeHtml(code)}</code>`))
      .replace(/\$([^$\n]+?)\$/g, (_, latex) => hold(tex(latex, false, line)));
    out = escapeHtml(out)
      .replace(/\[([^\]]+)\]\(([^)\s]+)\)/g, (_, label, href) => {
        const target = link(href.replace(/&amp;/g, '&'));
        return target === null ? label : `<a href="${escapeHtml(target)}">${label}</a>`;
      })
      .replace(/\*\*([^*]+)\*\*/g, '<strong>$1</strong>')
      .replace(/(^|[^*\w])\*([^*\s][^*]*)\*(?!\w)/g, '$1<em>$2</em>');
    return out.replace(/\uE000(\d+)\uE000/g, (_, i) => held[Number(i)]);
  };

  const lines = source.replace(/\r\n?/g, '\n').split('\n');
  const body = [];
  const toc = [];
  const ids = [];
  let title = '';
  let anchor = null;
  const useId = (id, line) => {
    if (ids.includes(id)) errors.push(`${file}:${line}: the anchor #${id} is used twice`);
    ids.push(id);
    return id;
  };

  let i = 0;
  const blank = (s) => s.trim() === '';
  while (i < lines.length) {
    const line = lines[i];
    const n = i + 1;
    let m;
    if (blank(line)) {
      i++;
    } else if ((m = /^\s*<a id="([^"]+)"><\/a>\s*$/.exec(line))) {
      anchor = useId(m[1], n);
      i++;
    } else if ((m = /^(#{1,6})\s+(.*?)\s*#*\s*$/.exec(line))) {
      const level = m[1].length;
      const html = inline(m[2], n);
      if (level === 1 && !title) {
        title = html;
      } else {
        const id = anchor ?? useId(uniqueSlug(slug(m[2]), ids), n);
        body.push(`<h${level} id="${id}">${html}</h${level}>`);
        if (level <= 3) toc.push({ level, id, html });
      }
      anchor = null;
      i++;
    } else if (/^\s*```/.test(line)) {
      const fence = [];
      for (i++; i < lines.length && !/^\s*```/.test(lines[i]); i++) fence.push(lines[i]);
      i++;
      body.push(`<pre><code>${escapeHtml(fence.join('\n'))}</code></pre>`);
    } else if (/^\s*\$\$/.test(line)) {
      const [latex, next] = displayMath(lines, i);
      body.push(tex(latex, true, n));
      i = next;
    } else if (/^\s*\|/.test(line) && i + 1 < lines.length && /^\s*\|?\s*:?-+/.test(lines[i + 1])) {
      const rows = [];
      for (; i < lines.length && /^\s*\|/.test(lines[i]); i++) rows.push(cells(lines[i]));
      const [head, , ...rest] = rows;
      const tr = (cellsOf, tag) => `<tr>${cellsOf.map((c) => `<${tag}>${inline(c, n)}</${tag}>`).join('')}</tr>`;
      body.push(`<table><thead>${tr(head, 'th')}</thead><tbody>${rest.map((r) => tr(r, 'td')).join('')}</tbody></table>`);
    } else if (/^\s*([-*]|\d+\.)\s+/.test(line)) {
      const ordered = /^\s*\d+\./.test(line);
      const items = [];
      while (i < lines.length && !blank(lines[i]) && (m = /^\s*([-*]|\d+\.)\s+(.*)$/.exec(lines[i]))) {
        const item = [m[2]];
        const itemLine = i + 1;
        // Continuation lines are indented; an indented $$ block or a blank line inside an item
        // followed by indented text belongs to the item too.
        for (i++; i < lines.length; i++) {
          if (/^\s+\S/.test(lines[i]) && !/^\s*([-*]|\d+\.)\s+/.test(lines[i])) item.push(lines[i].trim());
          else if (blank(lines[i]) && i + 1 < lines.length && /^\s{2,}\S/.test(lines[i + 1]) && !/^\s*([-*]|\d+\.)\s+/.test(lines[i + 1])) item.push('');
          else break;
        }
        items.push(`<li>${blocksInItem(item, itemLine)}</li>`);
        if (i < lines.length && blank(lines[i]) && i + 1 < lines.length && /^\s*([-*]|\d+\.)\s+/.test(lines[i + 1])) i++;
      }
      body.push(ordered ? `<ol>${items.join('')}</ol>` : `<ul>${items.join('')}</ul>`);
    } else if (/^\s*</.test(line)) {
      // Other raw HTML is not part of the notes' subset: shown as text, never executed.
      body.push(`<p>${escapeHtml(line.trim())}</p>`);
      i++;
    } else {
      const para = [];
      for (; i < lines.length && !blank(lines[i]) && !startsBlock(lines[i]); i++) para.push(lines[i].trim());
      body.push(`<p>${inline(para.join(' '), n)}</p>`);
    }
  }

  function blocksInItem(itemLines, line) {
    const parts = [];
    let text = [];
    const flush = () => {
      if (text.length) parts.push(inline(text.join(' '), line));
      text = [];
    };
    for (let k = 0; k < itemLines.length; k++) {
      if (itemLines[k].startsWith('$$')) {
        flush();
        const [latex, next] = displayMath(itemLines, k);
        parts.push(tex(latex, true, line));
        k = next - 1;
      } else if (itemLines[k] === '') flush();
      else text.push(itemLines[k]);
    }
    flush();
    return parts.join('');
  }

  return { title, html: body.join('\n'), toc, ids, problems: errors };
}

/** The TeX of a $$ block starting at line `start`, and the index of the line after it. */
function displayMath(lines, start) {
  const first = lines[start].trim().slice(2);
  if (first.includes('$$')) return [first.slice(0, first.indexOf('$$')), start + 1];
  const parts = [first];
  let k = start + 1;
  for (; k < lines.length && !lines[k].includes('$$'); k++) parts.push(lines[k]);
  if (k < lines.length) parts.push(lines[k].slice(0, lines[k].indexOf('$$')));
  return [parts.join('\n').trim(), k + 1];
}

function cells(row) {
  return row
    .trim()
    .replace(/^\|/, '')
    .replace(/\|$/, '')
    .split('|')
    .map((c) => c.trim());
}

function startsBlock(line) {
  return /^(#{1,6}\s|\s*```|\s*\$\$|\s*([-*]|\d+\.)\s+|\s*<a id=|\s*\|)/.test(line);
}

function uniqueSlug(base, ids) {
  let id = base || 'section';
  for (let k = 2; ids.includes(id); k++) id = `${base}-${k}`;
  return id;
}
