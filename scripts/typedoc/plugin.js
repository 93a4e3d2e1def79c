// TypeDoc plugin for the API reference (dist/api/, part of the built site):
// - a typedef's description written before its @typedef tag (the project's JSDoc style, which
//   TypeScript's hover shows) is given to TypeDoc, which reads only the tag's own line;
// - members whose name starts with '_' are internal by the project's convention: left out;
// - a doc comment's `docs/lesson.md#anchor` or `docs/rotations.md#anchor` (the notes the code
//   cites) becomes a link to that section of the site's Notes page (examples/notes/, which
//   shows both documents with their anchors);
// - links to the rest of the site (SITE below, in typedoc.json and the index page) are made
//   relative to each page, so the site works under any base path, as the Vite build does;
// - a section heading that opens and closes its section (inside a <summary>) loses its
//   permalink icon: a link inside a summary is an interactive control inside another, which
//   screen readers cannot reach (axe-core's nested-interactive). The heading keeps its id;
// - no favicon request, as on the site's other pages (an empty data: icon).
import ts from 'typescript';
import { Comment, Converter, PageEvent, ReflectionKind } from 'typedoc';

/** The prefix that typedoc.json and scripts/typedoc/index.md give links into the rest of the site. */
export const SITE = 'https://site.gyrogl.invalid/';

/** A note citation in comment text: the document and the optional anchor. */
const CITATION = /\bdocs\/(lesson|rotations)(?:\.zh)?\.md(?:#([\w-]+))?/g;

/**
 * Where the Notes page shows a cited section: its anchor, or the document's own anchor.
 * @param {string} doc 'lesson' or 'rotations'
 * @param {string | undefined} anchor
 */
export function notesHref(doc, anchor) {
  return `notes/index.html#${anchor ?? `notes-${doc}`}`;
}

/**
 * The page's HTML with citations linked and site links made relative. Only text between tags
 * is searched for citations (never attribute values), and text already inside a link is left.
 * @param {string} html
 * @param {string} url the page's path inside dist/api/, e.g. 'classes/Quat.html'
 */
export function rewritePage(html, url) {
  const up = '../'.repeat(url.split('/').length); // to dist/ from dist/api/<url>
  let inLink = 0;
  const withoutNested = html.replace(/<summary\b[^>]*>[\s\S]*?<\/summary>/g, (summary) =>
    summary.replace(/<a href="#[^"]*" aria-label="Permalink" class="tsd-anchor-icon">[\s\S]*?<\/a>/g, ''),
  );
  const withIcon = withoutNested.includes('rel="icon"')
    ? withoutNested
    : withoutNested.replace('</head>', '<link rel="icon" href="data:,"></head>');
  const out = withIcon.replace(/(<[^>]*>)|([^<]+)/g, (all, tag, text) => {
    if (tag) {
      if (/^<a[\s>]/i.test(tag)) inLink++;
      else if (/^<\/a>/i.test(tag)) inLink = Math.max(0, inLink - 1);
      return tag.replaceAll(`href="${SITE}`, `href="${up}`);
    }
    if (inLink) return text;
    return text.replace(
      CITATION,
      (cite, doc, anchor) => `<a href="${up}${notesHref(doc, anchor)}">${cite}</a>`,
    );
  });
  return out;
}

/**
 * The comment parts of a JSDoc block's text before its tags: text, and {@link} as inline tags.
 * @param {string | ts.NodeArray<ts.JSDocComment> | undefined} comment
 * @returns {import('typedoc').CommentDisplayPart[]}
 */
function displayParts(comment) {
  if (!comment) return [];
  if (typeof comment === 'string') return [{ kind: 'text', text: comment }];
  return comment.map((node) => {
    if (ts.isJSDocLink(node) || ts.isJSDocLinkCode(node) || ts.isJSDocLinkPlain(node)) {
      const name = node.name ? node.name.getText() : '';
      const label = node.text.replace(/^\s*\|\s*/, '').trim();
      return { kind: 'inline-tag', tag: '@link', text: label ? `${name} | ${label}` : name };
    }
    return { kind: 'text', text: node.text };
  });
}

/** @param {import('typedoc').Application} app */
export function load(app) {
  app.converter.on(Converter.EVENT_CREATE_DECLARATION, (context, reflection) => {
    if (!reflection.kindOf(ReflectionKind.Interface | ReflectionKind.TypeAlias)) return;
    if (reflection.comment?.summary.some((p) => p.kind !== 'text' || p.text.trim())) return;
    const declaration = context.getSymbolFromReflection(reflection)?.declarations?.find(ts.isJSDocTypedefTag);
    const parts = displayParts(declaration?.parent?.comment);
    if (!parts.some((p) => p.kind !== 'text' || p.text.trim())) return;
    if (reflection.comment) reflection.comment.summary = parts;
    else reflection.comment = new Comment(parts);
  });
  app.converter.on(Converter.EVENT_RESOLVE_BEGIN, (context) => {
    const project = context.project;
    for (const reflection of project.getReflectionsByKind(ReflectionKind.ClassMember)) {
      if (reflection.name.startsWith('_')) project.removeReflection(reflection);
    }
  });
  app.renderer.on(PageEvent.END, (page) => {
    if (page.contents) page.contents = rewritePage(page.contents, page.url);
  });
}
