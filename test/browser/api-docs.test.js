// The API reference as a reader meets it: built here by TypeDoc (typedoc.json, into a folder
// of this test's own) and served as the static files it is, under /api/ as in the built site.
// axe-core finds no WCAG 2.1 A/AA violation on its index page nor on a class page; its links
// to the rest of the site and to the Notes page's sections resolve where those pages are.
// (That the gallery, the Notes page and every demo page link to it: test/browser/notes.test.js.)
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createServer } from 'node:http';
import { mkdtempSync, readFileSync, rmSync, existsSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, normalize, extname } from 'node:path';
import { createRequire } from 'node:module';
import { buildApi } from '../../scripts/typedoc/api.js';
import { openPage } from './setup/page.js';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml' };

let dir;
let server;
let origin;
beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'gyrogl-api-'));
  const { warnings } = await buildApi({ out: dir });
  expect(warnings).toEqual([]);
  server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname));
    const file = path.startsWith('/api/') ? join(dir, path.slice('/api/'.length)) : null;
    if (!file || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
    res.end(readFileSync(file));
  });
  await new Promise((done) => server.listen(0, '127.0.0.1', done));
  origin = `http://127.0.0.1:${server.address().port}`;
}, 180_000);
afterAll(async () => {
  await new Promise((done) => (server ? server.close(done) : done()));
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/** axe-core's WCAG 2.1 A/AA violations on the page, one line per failing node. */
async function violations(page) {
  await page.evaluate(`${AXE};true`);
  const result = await page.evaluate(
    (tags) =>
      window.axe.run(document, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] }),
    TAGS,
  );
  return result.violations.flatMap((v) => v.nodes.map((n) => `${v.id}: ${v.help} | ${n.target.join(' ')}`));
}

/** The absolute targets of the page's links whose text matches `text`. */
const linksTo = (page, text) =>
  page.$$eval(
    'a[href]',
    (as, source) => as.filter((a) => new RegExp(source).test(a.textContent.trim())).map((a) => a.href),
    text.source,
  );

describe('the API reference (dist/api/)', () => {
  it('index page: no axe violations; links to the demos, the Notes and both modules', async () => {
    const h = await openPage(`${origin}/api/index.html`, { width: 1000, height: 700, httpErrors: true });
    try {
      expect(await violations(h.page)).toEqual([]);
      expect(await linksTo(h.page, /^Demos$/)).toContain(`${origin}/index.html`);
      expect(await linksTo(h.page, /^Notes$/)).toContain(`${origin}/notes/index.html`);
      const modules = await linksTo(h.page, /^gyrogl(\/math)?$/);
      expect(modules).toEqual(
        expect.arrayContaining([
          `${origin}/api/modules/gyrogl.html`,
          `${origin}/api/modules/gyrogl_math.html`,
        ]),
      );
      expect(h.problems).toEqual([]);
    } finally {
      await h.close();
    }
  });

  it("a class page (Quat): no axe violations; its citations of the notes link to the Notes page's sections", async () => {
    const h = await openPage(`${origin}/api/classes/gyrogl_math.Quat.html`, {
      width: 1000,
      height: 700,
      httpErrors: true,
    });
    try {
      expect(await violations(h.page)).toEqual([]);
      const cited = await linksTo(h.page, /^docs\/(lesson|rotations)\.md/);
      expect(cited.length).toBeGreaterThan(5);
      expect(cited).toContain(`${origin}/notes/index.html#quaternions`);
      for (const href of cited) expect(href).toMatch(new RegExp(`^${origin}/notes/index\\.html#[\\w-]+$`));
      expect(await linksTo(h.page, /^Demos$/)).toContain(`${origin}/index.html`);
      expect(h.problems).toEqual([]);
    } finally {
      await h.close();
    }
  });
});
