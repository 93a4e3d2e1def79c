// Embedded demos (examples/common/embed.js): a course page on another origin (a tiny node:http
// server on 127.0.0.1, another port than the site's) embeds three demo pages with the <iframe>
// the "Embed" button gives, at 480×360 and 800×600. Each frame works as the page does on its
// own: ready, drawing, the pose from the hash, the language from ?lang= or the browser, keys
// move a slider, no console errors; the site's header, gallery and notes links are gone and the
// picture takes at least half of the frame. Nothing in the site forbids framing.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createServer } from 'node:http';
import { openPage, baseURL, browserName } from './setup/page.js';
import { shot, coverage } from './setup/pixels.js';
import { embedSnippet } from '../../examples/common/embed.js';
import viteConfig from '../../vite.config.js';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

const FRAMES = [
  { name: 'euler', hash: '#alpha=30&beta=90&gamma=0&order=YXZ', lang: 'en', width: 480, height: 360, expect: { beta: 90 } },
  { name: 'phone', hash: '#alpha=120&beta=60&gamma=-30', lang: 'zh', width: 800, height: 600, expect: { alpha: 120, beta: 60 } },
  { name: 'axis-angle', hash: '#alpha=60', lang: 'en', width: 480, height: 360, expect: { alpha: 60 } },
];

// A teacher's own <iframe> without the snippet's `allow`: the phone page may not hear the
// sensor there, says so, and Chrome's permissions-policy errors never come (no listener is added).
const BARE = { name: 'phone', hash: '#beta=90', width: 480, height: 360 };

let host;
let hostURL;
let h;

/** The course page: a heading, a button to start tabbing from, and the three frames. */
function coursePage() {
  const frames = FRAMES.map((f) =>
    embedSnippet({ href: `${baseURL()}/examples/${f.name}/index.html${f.hash}`, title: `${f.name} demo`, lang: f.lang })
      .replace(/width="\d+"/, `width="${f.width}"`)
      .replace(/height="\d+"/, `height="${f.height}"`)
      .replace(' loading="lazy"', '')
      .replace('<iframe ', `<iframe id="frame-${f.name}" `),
  );
  const bare = `<iframe id="bare" src="${baseURL()}/examples/${BARE.name}/index.html?embed${BARE.hash}" width="${BARE.width}" height="${BARE.height}" title="phone demo, no allow"></iframe>`;
  return `<!doctype html><html lang="en"><meta charset="utf-8"><title>A course page</title><h1>Week 3: rotations</h1><button id="start">start</button>${frames.join('<br>')}<br>${bare}`;
}

beforeAll(async () => {
  host = createServer((req, res) => res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' }).end(coursePage()));
  await new Promise((r) => host.listen(0, '127.0.0.1', r));
  // It stops with the file, and by itself should the file not get that far.
  setTimeout(() => host.close(), 600_000).unref();
  hostURL = `http://127.0.0.1:${host.address().port}/`;
  h = await openPage(hostURL, { width: 1320, height: 1400 });
});

afterAll(async () => {
  await h?.close();
  host?.closeAllConnections?.();
  await new Promise((r) => (host ? host.close(r) : r()));
});

/** The frame of the <iframe> with this id. */
async function frameById(id) {
  for (const frame of h.page.frames()) {
    const element = await frame.frameElement();
    if (element && (await element.evaluate((e) => e.id)) === id) return frame;
  }
  throw new Error(`no frame #${id}`);
}

describe('three demo pages embedded in a page of another origin', () => {
  it('the course page is another origin than the site', () => {
    expect(new URL(hostURL).origin).not.toBe(new URL(baseURL()).origin);
  });

  it('nothing forbids framing: no X-Frame-Options, no frame-ancestors, in the dev server or the config', async () => {
    const res = await fetch(`${baseURL()}/examples/euler/index.html?embed`);
    expect(res.status).toBe(200);
    expect(res.headers.get('x-frame-options')).toBeNull();
    expect(res.headers.get('content-security-policy') ?? '').not.toMatch(/frame-ancestors/);
    expect(JSON.stringify([viteConfig.server?.headers, viteConfig.preview?.headers])).not.toMatch(/frame-ancestors|x-frame-options/i);
  });

  it.each(FRAMES)('$name at $width×$height: ready, drawing, the pose and the language of its link, no site navigation', async (f) => {
    const frame = await frameById(`frame-${f.name}`);
    await frame.waitForFunction(() => window.demo && window.demo.ready, { timeout: 120_000 });
    expect(await frame.evaluate(() => window.demo.ready)).toEqual({ ok: true });
    const r = await frame.evaluate(() => {
      const visible = (e) => e && e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
      const stage = document.querySelector('.stage').getBoundingClientRect();
      return {
        size: [innerWidth, innerHeight],
        share: (stage.width * stage.height) / (innerWidth * innerHeight),
        header: visible(document.querySelector('.demo-header')),
        links: [...document.querySelectorAll('a[href]')].filter(visible).map((a) => a.getAttribute('href')),
        lang: document.documentElement.lang,
        state: { ...window.demo.state },
        controls: visible(document.querySelector('.controls .lil-gui')),
      };
    });
    expect(r.size).toEqual([f.width, f.height]);
    expect(r.share, 'the picture’s share of the frame').toBeGreaterThanOrEqual(0.5);
    expect(r.header).toBe(false);
    expect(r.links.filter((href) => /index\.html|notes/.test(href))).toEqual([]);
    expect(r.controls).toBe(true);
    expect(r.lang).toBe(f.lang === 'zh' ? 'zh-CN' : 'en');
    for (const [k, v] of Object.entries(f.expect)) expect(r.state[k], k).toBe(v);
    expect(coverage(await shot(frame))).toBeGreaterThan(0.02);
    expect(await frame.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
    // The embedded page is as accessible as the page itself (axe-core, WCAG 2.1 A and AA).
    await frame.evaluate(`${AXE};true`);
    const axe = await frame.evaluate(() =>
      window.axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] }, resultTypes: ['violations'] }).then((r) => r.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)),
    );
    expect(axe).toEqual([]);
    expect(h.problems).toEqual([]);
  });

  it('a frame that does not allow the sensor: the phone page says so (Chrome) or finds no sensor (Firefox), with no console error', async () => {
    const frame = await frameById('bare');
    await frame.waitForFunction(() => window.demo && window.demo.ready, { timeout: 120_000 });
    expect(await frame.evaluate(() => window.demo.ready)).toEqual({ ok: true });
    await frame.waitForFunction(() => window.demo.notices.some((n) => n.shown));
    const r = await frame.evaluate(() => ({ sensor: window.demo.sensor, beta: window.demo.state.beta, notes: window.demo.notices.filter((n) => n.shown).map((n) => n.text.en) }));
    expect(r.sensor).toBe('none');
    expect(r.beta).toBe(90);
    // Chrome tells the page (document.featurePolicy); Firefox, which has no such API, sends no event.
    expect(r.notes.join(' ')).toMatch(browserName() === 'firefox' ? /No orientation sensor answered/ : /frame that may not read the motion sensor/);
    expect(h.problems).toEqual([]);
  });

  it('the keyboard reaches a slider in each frame from the course page, and the arrow keys move it', async () => {
    await h.page.focus('#start');
    const moved = new Set();
    // Bounded by the focusable things of the page and its frames, not by time.
    for (let i = 0; i < 200 && moved.size < FRAMES.length; i++) {
      await h.page.keyboard.press('Tab');
      for (const f of FRAMES) {
        if (moved.has(f.name)) continue;
        const frame = await frameById(`frame-${f.name}`);
        const at = await frame.evaluate(() => {
          const e = document.activeElement;
          return document.hasFocus() && e?.getAttribute('role') === 'slider' ? { now: Number(e.getAttribute('aria-valuenow')), max: Number(e.getAttribute('aria-valuemax')) } : null;
        });
        if (at === null) continue;
        const before = await frame.evaluate(() => JSON.stringify(window.demo.state));
        await h.page.keyboard.press(at.now < at.max ? 'ArrowRight' : 'ArrowLeft');
        const after = await frame.evaluate(() => JSON.stringify(window.demo.state));
        expect(after, f.name).not.toBe(before);
        moved.add(f.name);
      }
    }
    expect([...moved].sort()).toEqual(FRAMES.map((f) => f.name).sort());
    expect(h.problems).toEqual([]);
  });
});
