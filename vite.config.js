import { defineConfig } from 'vite';
import { readdirSync, existsSync } from 'node:fs';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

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

export default defineConfig({
  root: examples,
  // Relative base: the built site works under any path it is served from.
  base: './',
  publicDir: false,
  // Pre-bundle the demos' dependencies up front, so the dev server never discovers one
  // mid-session and reloads the page (which would also break a running browser test).
  optimizeDeps: { include: ['lil-gui', 'katex'] },
  server: {
    host: '127.0.0.1',
    fs: { allow: [here] },
  },
  preview: { host: '127.0.0.1' },
  build: {
    outDir: resolve(here, 'dist'),
    emptyOutDir: true,
    target: 'es2022',
    // Fonts stay files: the strict CSP (font-src 'self') refuses data: URLs for fonts.
    assetsInlineLimit: (file) => (/\.(woff2?|ttf|otf|eot)$/.test(file) ? false : undefined),
    rollupOptions: { input: pages() },
  },
});
