// The Notes page (examples/notes/): docs/lesson.md, and docs/rotations.md when the project has
// it, converted by the notes plugin of vite.config.js. It loads under the site's strict
// Content-Security-Policy with no console errors, in English and in Chinese; every anchor the
// code and the demos cite exists exactly once; the table of contents leads to existing
// sections (each demo page's links to notes/#<anchor>: setup/every-page.js).
import { describe, it, expect, beforeAll } from 'vitest';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage } from './setup/page.js';
import { notesAnchors } from './setup/notes-anchors.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const CSP = "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'";
const NOTES = '/examples/notes/index.html';
const SLOW = 180_000; // a loaded 2-core machine takes tens of seconds to serve and typeset it

// The anchors the project cites, fixed once for all (docs/lesson.md, docs/rotations.md).
const LESSON_ANCHORS = [
  'affine-transforms', 'elementary-rotations', 'euler-angles', 'euler-conventions', 'yxz-matrix',
  'euler-demo', 'gimbal-lock', 'quaternions', 'quaternion-matrix', 'axis-angle', 'spinning-top',
  'proper-and-tait-bryan', 'conversions', 'interpolation',
];
const ROTATIONS_ANCHORS = [
  'rotation-vectors', 'shortest-arc', 'look-rotation', 'angle-between', 'rotate-towards', 'pow',
  'integrate', 'swing-twist', 'mean', 'align-vectors', 'random-rotations', 'keyframe-slerp',
  'rotation-spline', 'double-cover',
];
const HAS_ROTATIONS = existsSync(join(ROOT, 'docs/rotations.md'));
const ANCHORS = HAS_ROTATIONS ? [...LESSON_ANCHORS, ...ROTATIONS_ANCHORS] : LESSON_ANCHORS;

/**
 * Opens the Notes page with the site's CSP header added to the document (the dev server sends
 * none); openPage records violations, page errors, console errors and failed requests.
 */
function openNotes(hash = '', { lang = 'en', width = 1100, height = 800 } = {}) {
  return openPage(`${NOTES}${hash}`, {
    width,
    height,
    lang,
    csp: CSP,
    httpErrors: true,
    waitFor: () => window.notes?.ready,
    waitTimeout: SLOW,
  });
}

/** What the page shows: ids and how often each occurs, formulas, headings, TOC links. */
function survey(page) {
  return page.evaluate(() => {
    const count = {};
    for (const node of document.querySelectorAll('[id]')) count[node.id] = (count[node.id] ?? 0) + 1;
    const tex = [...document.querySelectorAll('.notes-body .tex')];
    return {
      lang: document.documentElement.lang,
      title: document.querySelector('h1').textContent,
      count,
      csp: window.__csp,
      formulas: tex.length,
      typeset: tex.filter((t) => t.querySelector('.katex')).length,
      katexErrors: document.querySelectorAll('.katex-error').length,
      documents: [...document.querySelectorAll('.notes-document')].map((s) => ({ id: s.id, lang: s.lang })),
      headings: [...document.querySelectorAll('.notes-document h2, .notes-document h3')].map((h) => ({ id: h.id, text: h.textContent })),
      tocTargets: [...document.querySelectorAll('.notes-toc a')].map((a) => a.getAttribute('href')),
      apiLink: document.querySelector('header a.api')?.getAttribute('href'),
    };
  });
}

function expectAnchors(s) {
  for (const id of ANCHORS) expect(s.count[id], `#${id} (${s.lang})`).toBe(1);
  for (const [id, n] of Object.entries(s.count)) expect(n, `id ${id} used ${n} times (${s.lang})`).toBe(1);
  for (const href of s.tocTargets) expect(s.count[href.slice(1)], `table of contents ${href}`).toBe(1);
  expect(s.tocTargets.length).toBeGreaterThanOrEqual(ANCHORS.length);
}

// The English page as first loaded, surveyed once for all tests of this file.
let english;
beforeAll(async () => {
  const { page, problems, close } = await openNotes();
  english = await survey(page);
  english.problems = problems;
  await close();
}, SLOW);

describe('the Notes page', () => {

  it('loads under the CSP with no errors; every formula is typeset', () => {
    expect(english.problems).toEqual([]);
    expect(english.csp).toEqual([]);
    expect(english.lang).toBe('en');
    expect(english.title).toBe('Notes');
    expect(english.katexErrors).toBe(0);
    expect(english.formulas).toBeGreaterThan(100);
    expect(english.typeset).toBe(english.formulas);
  });

  it(`has every anchor of docs/lesson.md${HAS_ROTATIONS ? ' and docs/rotations.md' : ''} once, and a table of contents that points at them`, () => {
    expectAnchors(english);
    // The anchors every-page.js checks the demo pages' links against, known from docs/ alone.
    for (const id of notesAnchors()) expect(english.count[id], `#${id}`).toBe(1);
    expect(english.documents.map((d) => d.id)).toEqual(HAS_ROTATIONS ? ['notes-lesson', 'notes-rotations'] : ['notes-lesson']);
  });

  it('links to the API reference from its header', () => {
    expect(english.apiLink).toBe('../api/index.html');
  });

  it('speaks Chinese after the language button, with the same anchors and the lesson and the toolkit fully translated', async () => {
    const { page, problems, close } = await openNotes();
    try {
      await page.click('button.lang');
      await page.waitForFunction(() => document.documentElement.lang === 'zh-CN');
      const zh = await survey(page);
      expect(zh.title).toBe('讲义');
      expectAnchors(zh);
      expect(zh.documents[0]).toEqual({ id: 'notes-lesson', lang: 'zh-CN' });
      // Every heading of the lesson in Chinese (docs/lesson.zh.md), not the English text again.
      const lessonHeadings = zh.headings.filter((h) => LESSON_ANCHORS.includes(h.id));
      expect(lessonHeadings).toHaveLength(LESSON_ANCHORS.length);
      for (const h of lessonHeadings) expect(h.text, h.id).toMatch(/[\u4e00-\u9fff]/);
      // The rotation toolkit too (docs/rotations.zh.md): Chinese headings, no "untranslated" note.
      if (HAS_ROTATIONS) {
        expect(zh.documents[1]).toEqual({ id: 'notes-rotations', lang: 'zh-CN' });
        const toolkit = zh.headings.filter((h) => ROTATIONS_ANCHORS.includes(h.id));
        expect(toolkit).toHaveLength(ROTATIONS_ANCHORS.length);
        for (const h of toolkit) expect(h.text, h.id).toMatch(/[\u4e00-\u9fff]/);
        expect(await page.$$('.untranslated')).toHaveLength(0);
      }
      expect(zh.katexErrors).toBe(0);
      expect(zh.typeset).toBe(zh.formulas);
      expect(zh.csp).toEqual([]);
      expect(problems).toEqual([]);
    } finally {
      await close();
    }
  }, SLOW);

  it('opens at the section its URL names', async () => {
    const { page, problems, response, close } = await openNotes('#quaternion-matrix', { lang: 'zh' });
    try {
      expect(response?.headers()['content-security-policy']).toBe(CSP);
      const top = await page.evaluate(() => document.getElementById('quaternion-matrix').getBoundingClientRect().top);
      expect(top).toBeGreaterThanOrEqual(-1);
      expect(top).toBeLessThan(60);
      expect(problems).toEqual([]);
    } finally {
      await close();
    }
  }, SLOW);
});

/** Every `notes: { anchor: '...' }` and 'notes/#...' written in the demo pages' sources. */
function anchorsInSources() {
  const found = [];
  const walk = (dir) => {
    for (const entry of readdirSync(dir, { withFileTypes: true })) {
      const path = join(dir, entry.name);
      if (entry.isDirectory()) walk(path);
      else if (entry.name.endsWith('.js')) {
        const text = readFileSync(path, 'utf8');
        for (const m of text.matchAll(/notes:\s*\{\s*anchor:\s*'([^']+)'/g)) found.push({ path, anchor: m[1] });
        for (const m of text.matchAll(/notes\/(?:index\.html)?#([\w-]+)/g)) found.push({ path, anchor: m[1] });
      }
    }
  };
  walk(join(ROOT, 'examples'));
  return found;
}

describe('links to the Notes page', () => {
  it('every anchor the demo sources cite exists on the page', () => {
    const cited = anchorsInSources();
    expect(cited.length).toBeGreaterThan(0);
    for (const { path, anchor } of cited) expect(english.count[anchor], `${path} cites notes/#${anchor}`).toBe(1);
  });

  // Each demo page's links to the Notes and the API reference are checked on its own test
  // file's page (setup/every-page.js), against the anchors above.
  it('the gallery links to it and to the API reference', async () => {
    const gallery = await openPage('/examples/index.html');
    try {
      const hrefs = await gallery.page.$$eval('a', (as) => as.map((a) => a.getAttribute('href')));
      expect(hrefs).toContain('./notes/index.html');
      expect(hrefs).toContain('./api/index.html');
      expect(gallery.problems).toEqual([]);
    } finally {
      await gallery.close();
    }
  });
});
