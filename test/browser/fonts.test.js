// The site's own fonts (assets/fonts/, scripts/make-fonts.py, examples/common/fonts.css):
// 1. every character of the pages' sources is in a shipped font, read from the fonts' own
//    character maps, so a new Chinese string with a new character fails here until the
//    fonts are made again (`python3 scripts/make-fonts.py`);
// 2. on the gallery and the Notes, in both languages, every piece of text is drawn with a web
//    font, never a system one (setup/fonts.js; each demo page is checked on its own test
//    file's page, by setup/every-page.js), so the layout and the golden pictures do not
//    depend on the machine's fonts.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync, existsSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PAGES } from '../../examples/common/pages.js';
import { openPage } from './setup/page.js';
import { expectShippedFonts } from './setup/fonts.js';
import { woff2CodePoints } from './setup/woff2.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const FONTS = join(ROOT, 'assets/fonts');
const points = (file) => woff2CodePoints(readFileSync(join(FONTS, file)), file);

/** Text files under `dir` (recursively), skipping dependencies, builds and pictures. */
function textFiles(dir) {
  if (!existsSync(dir)) return [];
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return ['node_modules', 'thumbs', 'dist'].includes(name) ? [] : textFiles(path);
    return /\.(html|js|mjs|css|md|json)$/.test(name) ? [path] : [];
  });
}

/** Characters that are drawn (not controls, joiners, variation selectors or a BOM). */
const NOT_DRAWN = [[0xad, 0xad], [0x200b, 0x200f], [0x2028, 0x202e], [0x2060, 0x206f], [0xfe00, 0xfe0f], [0xfeff, 0xfeff]];
const drawn = (c) => !NOT_DRAWN.some(([a, b]) => c.codePointAt(0) >= a && c.codePointAt(0) <= b);

describe('the shipped fonts hold every character of the pages', () => {
  // The page font list is Sans, Symbols, Mono (fonts.css): a character is drawn with a
  // shipped font if one of the three maps it, in each weight.
  const regular = new Set([...points('gyrogl-sans-400.woff2'), ...points('gyrogl-symbols-400.woff2'), ...points('gyrogl-mono-400.woff2')]);
  const bold = new Set([...points('gyrogl-sans-700.woff2'), ...points('gyrogl-symbols-700.woff2'), ...points('gyrogl-mono-400.woff2')]);

  const sources = [
    ...textFiles(join(ROOT, 'examples')),
    ...textFiles(join(ROOT, 'src')),
    ...(existsSync(join(ROOT, 'docs')) ? readdirSync(join(ROOT, 'docs')).filter((n) => n.endsWith('.md')).map((n) => join(ROOT, 'docs', n)) : []),
  ];

  it('sources: examples/** (both languages, the gallery), src/** and docs/*.md', () => {
    expect(sources.some((p) => p.endsWith('examples/common/pages.js'))).toBe(true);
    const missing = [];
    for (const path of sources) {
      for (const c of new Set(readFileSync(path, 'utf8'))) {
        const cp = c.codePointAt(0);
        if (cp < 0xa0 || !drawn(c)) continue;
        if (!regular.has(cp) || !bold.has(cp)) missing.push(`U+${cp.toString(16).toUpperCase().padStart(4, '0')} ${c} (${path.slice(ROOT.length)})`);
      }
    }
    expect(missing, 'characters without a shipped glyph: run python3 scripts/make-fonts.py').toEqual([]);
  });

  it('printable ASCII and the icons lil-gui draws with CSS content', () => {
    const css = readFileSync(join(ROOT, 'node_modules/lil-gui/dist/lil-gui.css'), 'utf8');
    const icons = [...css.matchAll(/content:\s*"([^"]*)"/g)].map((m) => m[1]).join('');
    expect(icons.length).toBeGreaterThan(0);
    const wanted = [...Array.from({ length: 0x7f - 0x20 }, (_, i) => String.fromCharCode(0x20 + i)), ...icons];
    expect(wanted.filter((c) => !regular.has(c.codePointAt(0)))).toEqual([]);
  });

  it('the Chinese face holds the Chinese text, the mono face the digits of the readouts', () => {
    const sans = points('gyrogl-sans-400.woff2');
    const mono = points('gyrogl-mono-400.woff2');
    for (const p of PAGES) for (const c of p.title.zh + p.line.zh) if (drawn(c) && c !== ' ') expect(sans.has(c.codePointAt(0)), c).toBe(true);
    for (const c of '0123456789.-−xyzw ') expect(mono.has(c.codePointAt(0)), c).toBe(true);
  });
});

// The gallery and every examples/<name>/index.html that is not a demo page (the Notes); each
// demo page of pages.js is checked on its own test file's page (setup/every-page.js).
const EXAMPLES = join(ROOT, 'examples');
const OTHERS = readdirSync(EXAMPLES).filter((n) => existsSync(join(EXAMPLES, n, 'index.html')) && !PAGES.some((p) => p.name === n));

describe.each([
  ['the gallery', '/examples/index.html'],
  ...OTHERS.map((n) => [n, `/examples/${n}/index.html`]),
])('%s', (name, path) => {
  it('draws all its text with the shipped fonts, in English and in Chinese', async () => {
    const { page, problems, close } = await openPage(path, {
      width: 1100,
      height: 800,
      lang: 'en',
      waitFor: () => document.querySelector('h1')?.textContent,
    });
    await expectShippedFonts(page);
    expect(problems).toEqual([]);
    await close();
  });
});
