// Rendering benchmark in headless Chrome (SwiftShader): N turning textured airplanes drawn by
// gyrogl, OGL, three.js and a raw WebGL loop, plus one instanced draw of many airplanes.
//
// Pages stay open for each N, three per library for N = 100 and 1,000 and one for 10,000;
// rounds alternate between the libraries (the order rotated every round), each round timing
// a batch of frames on every page. JS time = update + render of one frame (performance.now()
// around it, 5 µs resolution: the pages are cross-origin isolated); frame time runs until the
// GPU is done (gl.finish plus a 1-pixel readPixels: Chrome's gl.finish alone does not wait for
// SwiftShader), fps = 1000 / median frame time.
//
// SwiftShader needs about 0.7 s of CPU for the vertex work of 1,000 full airplanes (5,160
// vertices each) on this machine, the same for every library, so 200-frame medians of full
// airplanes would take hours. The TIMED frames therefore draw the first RANGE vertices of the
// airplane (setDrawRange, a public API in every library: the same JS and WebGL calls, 1/143 of
// the vertex work). The full airplane is drawn in the checking pass, which counts draw calls
// (a separate page load, so the counting wrappers never slow the timed runs), checks
// gl.getError() and a non-empty picture, saves a screenshot to bench/.out/ and times a few
// full frames for the "fps, full airplane" column.
import { mkdirSync } from 'node:fs';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChrome } from '../scripts/chrome.js';
import { median } from './median.js';
import { startViteServer } from '../scripts/vite-server.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
// floor: the raw loop plus the per-mesh math of a scene graph (bench/pages/scene-floor.js).
export const RENDER_LIBS = ['gyrogl', 'ogl', 'three', 'raw', 'floor'];
export const INSTANCED_LIBS = ['gyrogl', 'ogl', 'three'];
export const RANGE = 36;
// Pages per library for N = 100 and 1,000 (see benchScene).
export const PAGES_PER_LIB = 3;


/** Starts the Vite dev server (project root) and Chromium. */
export async function startBrowser() {
  // Cross-origin isolation: performance.now() is then precise to 5 µs instead of 100 µs.
  const server = await startViteServer({
    headers: { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' },
  });
  const browser = await launchChrome();
  const version = await browser.version();
  return {
    baseURL: server.url,
    browser,
    version,
    async close() {
      await browser.close().catch(() => {});
      await server.close();
    },
  };
}

async function openBenchPage(env, { lib, n, mode, count = false, range = 0 }) {
  const page = await env.browser.newPage();
  const problems = [];
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warn') problems.push(`console.${msg.type()}: ${msg.text()}`);
  });
  await page.setViewport({ width: 360, height: 280 });
  const url = `${env.baseURL}/bench/pages/render.html?lib=${lib}&n=${n}&mode=${mode}${count ? '&count=1' : ''}${range ? `&range=${range}` : ''}`;
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.benchReady || window.benchError, { timeout: 120_000, polling: 100 });
  const error = await page.evaluate(() => window.benchError);
  if (error) throw new Error(`bench page ${lib} n=${n} ${mode}: ${error}`);
  return { page, problems };
}

/**
 * Benchmarks one scene kind (meshes or instanced) for one N across libraries.
 * @returns {Promise<Record<string, any>>} per library: js and frame medians (ms), fps, draws, ...
 */
async function benchScene(env, { n, mode, libs, rounds, framesPerRound, warmup, fullFrames, separateCheck = true, pagesPerLib = 1, log, outDir }) {
  const result = {};
  const shot = (page, lib) => page.screenshot({ path: resolve(outDir, `${mode}-${lib}-${n}.png`), clip: { x: 0, y: 0, width: 320, height: 240 } });
  // Checking pass, full airplanes: draw calls, GL errors, a non-empty picture, a screenshot,
  // and a few full frames for the fps of the real model. (--quick folds the check into the
  // timing pages, whose counting wrappers then cost each draw call one extra JS call.)
  if (separateCheck) {
    for (const lib of libs) {
      const { page, problems } = await openBenchPage(env, { lib, n, mode, count: true });
      await page.evaluate(() => window.bench.run(1, 0));
      const check = await page.evaluate(() => window.bench.check(1));
      await shot(page, lib);
      const full = fullFrames ? await page.evaluate((f) => window.bench.run(f, 2), fullFrames) : null;
      await page.close();
      result[lib] = { check, full, problems: [...problems] };
    }
  }
  // Timing pass: all pages open, rounds alternate. With pagesPerLib > 1 each library has that
  // many pages of the same scene, and its time is the median of their medians: one page's
  // code layout alone can move its JS time by ±15%.
  const pages = {};
  for (const lib of libs) {
    pages[lib] = [];
    for (let k = 0; k < pagesPerLib; k++) {
      const opened = await openBenchPage(env, { lib, n, mode, range: RANGE, count: !separateCheck });
      if (!separateCheck && k === 0) {
        const check = await opened.page.evaluate(() => window.bench.check(1));
        if (n <= 1000) await shot(opened.page, lib);
        result[lib] = { check, full: null, problems: [] };
      }
      await opened.page.evaluate((w) => window.bench.run(w, 0), warmup);
      pages[lib].push({ ...opened, js: [], frame: [] });
    }
  }
  let frameNo = warmup;
  for (let r = 0; r < rounds; r++) {
    for (let j = 0; j < libs.length; j++) {
      const lib = libs[(r + j) % libs.length];
      for (let k = 0; k < pagesPerLib; k++) {
        const timed = pages[lib][(r + k) % pagesPerLib];
        // The page being timed is the foreground tab, as a user's page would be.
        await timed.page.bringToFront();
        const { js, total } = await timed.page.evaluate((f, first) => window.bench.run(f, first), framesPerRound, frameNo);
        timed.js.push(...js);
        timed.frame.push(...total);
      }
    }
    frameNo += framesPerRound;
  }
  for (const lib of libs) {
    const jsPages = [];
    const framePages = [];
    let frames = 0;
    for (const timed of pages[lib]) {
      result[lib].problems.push(...timed.problems);
      await timed.page.close();
      jsPages.push(median(timed.js));
      framePages.push(median(timed.frame));
      frames += timed.js.length;
    }
    const full = result[lib].full;
    const fullFrameMs = full ? median(full.total) : null;
    const frame = median(framePages);
    result[lib] = {
      jsMs: median(jsPages),
      jsMsPages: jsPages,
      frameMs: frame,
      fps: 1000 / frame,
      frames,
      fullFrameMs,
      fullFps: fullFrameMs ? 1000 / fullFrameMs : null,
      fullFrames: full ? full.total.length : 0,
      draws: result[lib].check.draws,
      glError: result[lib].check.error,
      lit: result[lib].check.lit,
      problems: result[lib].problems,
    };
  }
  log(`  ${mode} n=${n}: ${libs.map((l) => `${l} js ${result[l].jsMs.toFixed(2)} ms (${result[l].fps.toFixed(1)} fps)`).join(', ')}`);
  return result;
}

/**
 * Runs the rendering benchmark.
 * @param {{quick?: boolean, log?: (s: string) => void, env?: any}} [options]
 */
export async function runRender({ quick = false, log = () => {} } = {}) {
  const outDir = resolve(root, 'bench/.out');
  mkdirSync(outDir, { recursive: true });
  const env = await startBrowser();
  try {
    const sizes = [100, 1000, 10000];
    const meshes = {};
    for (const n of sizes) {
      const big = n >= 10000;
      meshes[n] = await benchScene(env, {
        n,
        mode: 'meshes',
        libs: RENDER_LIBS,
        rounds: quick ? (big ? 2 : 3) : big ? 4 : 5,
        framesPerRound: quick ? (big ? 4 : 10) : big ? 50 : 48,
        warmup: quick ? (big ? 2 : 10) : big ? 10 : 40,
        fullFrames: quick ? 0 : n === 100 ? 10 : n === 1000 ? 4 : 1,
        separateCheck: !quick,
        // Several pages per library where it is cheap (15 WebGL contexts: Chrome keeps 16).
        pagesPerLib: quick || big ? 1 : PAGES_PER_LIB,
        log,
        outDir,
      });
    }
    const instancedN = 10000;
    const instanced = await benchScene(env, {
      n: instancedN,
      mode: 'instanced',
      libs: INSTANCED_LIBS,
      rounds: quick ? 2 : 4,
      framesPerRound: quick ? 5 : 50,
      warmup: quick ? 3 : 20,
      fullFrames: quick ? 0 : 1,
      separateCheck: !quick,
      log,
      outDir,
    });
    return { chrome: env.version, range: RANGE, meshes, instanced: { n: instancedN, libs: instanced } };
  } finally {
    await env.close();
  }
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const quick = process.argv.includes('--quick');
  const r = await runRender({ quick, log: (s) => console.log(s) });
  console.log(JSON.stringify(r, null, 1));
}
