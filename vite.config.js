import { defineConfig } from 'vite';
import { readdirSync, existsSync, readFileSync } from 'node:fs';
import { resolve, dirname, extname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { renderNotes } from './scripts/notes-markdown.js';

const here = dirname(fileURLToPath(import.meta.url));
const examples = resolve(here, 'examples');

// Every examples/<name>/index.html is a page of the site, plus the gallery itself.
function pages() {
  const input = { index: resolve(examples, 'index.html') };
  for (const entry of readdirSync(examples, { withFileTypes: true })) {
    const html = resolve(examples, entry.name, 'index.html');
    if (entry.isDirectory() && existsSync(html)) input[entry.name] = html;
  }
  return input;
}

// The Notes page (examples/notes/) imports 'virtual:gyrogl-notes': the documents of docs/
// converted to HTML here, at build and dev time, so the page needs no Markdown or TeX code
// at run time. rotations.md is listed when it exists; a missing .zh.md falls back to English.
const NOTES = 'virtual:gyrogl-notes';
const NOTES_DOCUMENTS = ['lesson', 'rotations'];

/** A link in a note: to another note, an anchor on the Notes page; to any other file, none. */
function notesLink(href) {
  const m = /^(?:\.{0,2}\/)*(?:docs\/)?([\w-]+)(?:\.zh)?\.md(#[\w-]+)?$/.exec(href);
  if (m) return m[2] ?? `#notes-${m[1]}`;
  return /^(https?:|#)/.test(href) ? href : null;
}

function notesPlugin() {
  return {
    name: 'gyrogl-notes',
    resolveId: (id) => (id === NOTES ? `\0${NOTES}` : undefined),
    load(id) {
      if (id !== `\0${NOTES}`) return undefined;
      const documents = [];
      for (const name of NOTES_DOCUMENTS) {
        const doc = { name };
        for (const [lang, suffix] of [['en', ''], ['zh', '.zh']]) {
          const file = resolve(here, 'docs', `${name}${suffix}.md`);
          if (!existsSync(file)) continue;
          this.addWatchFile(file);
          const notes = renderNotes(readFileSync(file, 'utf8'), { file: `docs/${name}${suffix}.md`, link: notesLink });
          for (const problem of notes.problems) this.warn(problem);
          doc[lang] = notes;
        }
        if (doc.en) documents.push(doc);
      }
      return `export default ${JSON.stringify(documents)};`;
    },
  };
}

// The API reference (TypeDoc, `npm run api`) is written into dist/api/ after the site's build;
// the dev server serves what was last built there under /api/, so the pages' API links work.
const API = resolve(here, 'dist/api');
const API_TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml', '.json': 'application/json' };

function apiPlugin() {
  return {
    name: 'gyrogl-api',
    configureServer(server) {
      server.middlewares.use('/api', (req, res, next) => {
        const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
        const file = resolve(API, `.${path.endsWith('/') ? `${path}index.html` : path}`);
        if (!file.startsWith(API + '/') || !existsSync(file)) {
          if (existsSync(API)) return next();
          res.statusCode = 404;
          res.setHeader('content-type', 'text/plain; charset=utf-8');
          res.end('The API reference is not built yet: run `npm run api` (or `npm run build`).\n');
          return undefined;
        }
        res.setHeader('content-type', API_TYPES[extname(file)] ?? 'application/octet-stream');
        res.end(readFileSync(file));
        return undefined;
      });
    },
  };
}

// What every page's <head> starts with, written once here; each index.html holds only its own
// title and script. A page that already declares one of these keeps its own.
const HEAD_TAGS = [
  { test: /<meta\s+charset/i, tag: { tag: 'meta', attrs: { charset: 'utf-8' } } },
  { test: /<meta\s+name="viewport"/i, tag: { tag: 'meta', attrs: { name: 'viewport', content: 'width=device-width, initial-scale=1' } } },
  // No favicon request: the pages work offline and the CSP stays quiet.
  { test: /<link\s+rel="icon"/i, tag: { tag: 'link', attrs: { rel: 'icon', href: 'data:,' } } },
];

function headPlugin() {
  return {
    name: 'gyrogl-head',
    transformIndexHtml: {
      order: 'post',
      handler: (html) =>
        HEAD_TAGS.filter(({ test }) => !test.test(html)).map(({ tag }) => ({ ...tag, injectTo: 'head-prepend' })),
    },
  };
}

// A phone on the local network (`npm run dev -- --host`) gets the orientation sensor only over
// https: GYROGL_HTTPS_CERT and GYROGL_HTTPS_KEY name a certificate and its key in PEM files
// (README, "On a phone"). Without them the servers speak plain http, as before.
function https() {
  const { GYROGL_HTTPS_CERT: cert, GYROGL_HTTPS_KEY: key } = process.env;
  if (!cert && !key) return undefined;
  if (!cert || !key) throw new Error('vite.config.js: set both GYROGL_HTTPS_CERT and GYROGL_HTTPS_KEY (PEM files), or neither');
  return { cert: readFileSync(cert), key: readFileSync(key) };
}

export default defineConfig({
  root: examples,
  plugins: [headPlugin(), notesPlugin(), apiPlugin()],
  // Relative base: the built site works under any path it is served from.
  base: './',
  publicDir: false,
  // Pre-bundle the demos' dependencies up front, so the dev server never discovers one
  // mid-session and reloads the page (which would also break a running browser test).
  optimizeDeps: { include: ['lil-gui', 'katex', 'codemirror', '@codemirror/view', '@codemirror/commands', '@codemirror/lang-javascript', '@codemirror/lint', '@codemirror/language', '@codemirror/autocomplete'] },
  server: {
    host: '127.0.0.1',
    https: https(),
    fs: { allow: [here] },
  },
  preview: { host: '127.0.0.1', https: https() },
  build: {
    outDir: resolve(here, 'dist'),
    emptyOutDir: true,
    target: 'es2022',
    // Fonts stay files: the strict CSP (font-src 'self') refuses data: URLs for fonts.
    assetsInlineLimit: (file) => (/\.(woff2?|ttf|otf|eot)$/.test(file) ? false : undefined),
    rollupOptions: { input: pages() },
  },
});
