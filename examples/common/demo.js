// The shared frame of every demo page: canvas + orbit camera + axes helper on the left,
// explanation, sliders (lil-gui), readouts and the key formula (KaTeX) on the right; the
// state lives in the URL hash; English and Chinese text with a remembered toggle; and the
// test hook window.demo. A page describes itself with a definition object (see startDemo).
import GUI from 'lil-gui';
// lil-gui's package exports no CSS entry, hence the path (the same version as the 'lil-gui' import).
import guiStyles from '../../node_modules/lil-gui/dist/lil-gui.css?inline';
import katex from 'katex';
import 'katex/dist/katex.min.css';
import './demo.css';
import { Renderer, Camera, Transform, Orbit, AxesHelper, Vec3 } from '../../src/index.js';
import { defaults, coerce, parseHash, formatHash } from './state.js';
import { matrixRows, fmt } from './format.js';
import { el } from './dom.js';
import { readLang, saveLang } from './lang.js';
import { fontsLoaded } from './fonts.js';

/** @typedef {{ en: string, zh: string }} Text */

/**
 * @typedef {object} DemoDefinition
 * @property {string} name                      page id, e.g. 'euler'
 * @property {{ en: any, zh: any }} text         { title, lead, try: string[], see: string[] } per language
 * @property {Record<string, any>} params        schema (see state.js) + `label: Text`, optional `hint: Text`
 * @property {{ position?: number[], target?: number[], fov?: number }} [view]
 * @property {(ctx: any) => Promise<{ mesh: any }> | { mesh: any }} init  builds the scene
 * @property {(state: any, ctx: any) => void} apply   moves the scene to the state (may set read-only params)
 * @property {(state: any, ctx: any) => Array<any>} [readouts]
 * @property {(state: any, lang: string) => string | string[]} [formula]  LaTeX
 * @property {Array<{ id: string, label: Text, run: (ctx: any) => void }>} [actions]
 * @property {(partial: any, state: any) => void} [beforeSet]  adjust a partial before it is applied
 * @property {(dt: number, state: any, ctx: any) => boolean} [tick]  per frame; true = state changed
 */

/**
 * Builds the page and starts the demo.
 * @param {DemoDefinition} def
 */
export function startDemo(def) {
  const schema = { ...def.params, axes: { type: 'boolean', default: true, label: { en: 'axes helper', zh: '坐标轴' } } };
  const state = defaults(schema);
  const fromHash = parseHash(schema, location.hash);
  // A shared link goes through the same adjustment as any other change (e.g. time pauses).
  def.beforeSet?.(fromHash.values, state);
  Object.assign(state, fromHash.values);

  let lang = readLang();
  const title = { en: def.text.en.title, zh: def.text.zh.title };
  const canvasLabel = { en: def.text.en.canvasLabel ?? title.en, zh: def.text.zh.canvasLabel ?? title.zh };
  const i18n = []; // [element-or-fn, Text]
  const t = (text) => (typeof text === 'string' ? text : text[lang] ?? text.en);

  // ---- DOM skeleton (built with nodes, never innerHTML) ----
  const app = document.getElementById('app') || document.body.appendChild(el('div', { id: 'app' }));
  app.classList.add('demo');
  const header = app.appendChild(el('header', { className: 'demo-header' }));
  const back = header.appendChild(el('a', { href: '../index.html', className: 'back' }));
  i18n.push([back, { en: '← all demos', zh: '← 全部演示' }]);
  const h1 = header.appendChild(el('h1'));
  i18n.push([h1, { en: def.text.en.title, zh: def.text.zh.title }]);
  const langButton = header.appendChild(el('button', { type: 'button', className: 'lang' }));
  langButton.addEventListener('click', () => setLang(lang === 'en' ? 'zh' : 'en'));

  const main = app.appendChild(el('main', { className: 'demo-main' }));
  const stage = main.appendChild(el('div', { className: 'stage' }));
  const canvas = stage.appendChild(el('canvas', { className: 'view' }));
  canvas.setAttribute('role', 'img');
  const message = stage.appendChild(el('div', { className: 'message', hidden: true }));
  message.setAttribute('role', 'alert');
  // Non-blocking notes (a fallback was used, ...): a strip along the top of the picture.
  const notices = stage.appendChild(el('div', { className: 'notices' }));
  notices.setAttribute('role', 'status');
  notices.setAttribute('aria-live', 'polite');
  Object.assign(notices.style, {
    position: 'absolute', top: '8px', left: '8px', right: '8px', zIndex: '1',
    display: 'flex', flexDirection: 'column', gap: '4px', pointerEvents: 'none',
  });
  const hint = stage.appendChild(el('p', { className: 'stage-hint' }));
  i18n.push([hint, { en: 'Drag to orbit · wheel or pinch to zoom', zh: '拖动旋转视角 · 滚轮或双指缩放' }]);

  const panel = main.appendChild(el('aside', { className: 'panel' }));
  const lead = panel.appendChild(el('p', { className: 'lead' }));
  i18n.push([lead, { en: def.text.en.lead, zh: def.text.zh.lead }]);
  const guiBox = panel.appendChild(el('section', { className: 'controls' }));
  guiBox.setAttribute('aria-label', 'controls');
  const actionsBox = panel.appendChild(el('div', { className: 'actions' }));
  const readoutBox = panel.appendChild(el('section', { className: 'readouts' }));
  readoutBox.setAttribute('aria-live', 'polite');
  const formulaBox = panel.appendChild(el('section', { className: 'formula' }));
  const explain = panel.appendChild(el('section', { className: 'explain' }));
  const tryTitle = explain.appendChild(el('h2'));
  i18n.push([tryTitle, { en: 'Try this', zh: '试一试' }]);
  const tryList = explain.appendChild(el('ul'));
  listTexts(tryList, def.text.en.try, def.text.zh.try);
  if (def.text.en.see) {
    const seeTitle = explain.appendChild(el('h2'));
    i18n.push([seeTitle, { en: 'What you see', zh: '你会看到' }]);
    const seeList = explain.appendChild(el('ul'));
    listTexts(seeList, def.text.en.see, def.text.zh.see);
  }

  function listTexts(ul, en, zh) {
    en.forEach((line, i) => {
      const li = ul.appendChild(el('li'));
      i18n.push([li, { en: line, zh: zh[i] ?? line }]);
    });
  }

  // ---- GUI ----
  injectGuiStyles();
  const gui = new GUI({ container: guiBox, title: t({ en: 'Parameters', zh: '参数' }), injectStyles: false });
  const controllers = {};
  for (const [key, spec] of Object.entries(schema)) {
    let c;
    // gui: false keeps a parameter in the state, the URL and set() but off the panel (a page
    // may edit it with its own inputs).
    if (spec.gui === false) continue;
    // slider: false keeps a plain number box even when the value has a range (e.g. a clock).
    if (spec.type === 'number') c = spec.slider === false ? gui.add(state, key).min(spec.min).step(spec.step ?? 1) : gui.add(state, key, spec.min, spec.max, spec.step ?? 1);
    else if (spec.type === 'boolean') c = gui.add(state, key);
    else if (spec.type === 'select') c = gui.add(state, key, spec.options);
    else continue;
    if (spec.readonly) c.disable();
    if (spec.decimals !== undefined) c.decimals(spec.decimals);
    // lil-gui has already written the value; passing it on lets beforeSet see what moved.
    // A typed value goes through the same range check as the URL and demo.set.
    c.onChange((v) => {
      const clean = coerce(spec, v);
      commit({ [key]: clean === undefined ? spec.default : clean }, 'gui');
      if (clean !== v) c.updateDisplay();
    });
    controllers[key] = c;
    makeSliderKeyboard(c, spec);
  }
  const resetControl = { reset: () => set(defaultsWritable(), 'reset') };
  const resetButton = gui.add(resetControl, 'reset');
  const i18nGui = () => {
    gui.title(t({ en: 'Parameters', zh: '参数' }));
    for (const [key, c] of Object.entries(controllers)) {
      const label = schema[key].label ?? { en: key, zh: key };
      c.name(t(typeof label === 'function' ? label(state) : label));
    }
    resetButton.name(t({ en: 'reset all', zh: '全部重置' }));
  };

  function defaultsWritable() {
    const d = {};
    for (const [key, spec] of Object.entries(schema)) if (!spec.readonly) d[key] = spec.default;
    return d;
  }

  const actionButtons = [];
  for (const action of def.actions ?? []) {
    const b = actionsBox.appendChild(el('button', { type: 'button', className: 'action' }));
    b.dataset.action = action.id;
    i18n.push([b, typeof action.label === 'function' ? () => action.label(state) : action.label]);
    b.addEventListener('click', () => action.run(ctx));
    actionButtons.push(b);
  }

  // ---- WebGL ----
  /** @type {any} */
  const ctx = { state, canvas, t, get lang() { return lang; }, render: () => renderNow(), set: (p) => set(p, 'code') };
  let renderer, camera, scene, orbit, axes;
  let dirty = true;
  let started = false;
  let resolveReady;
  const ready = new Promise((r) => (resolveReady = r));
  /** @type {any} */
  const demo = { ready, state, schema, set: (partial) => set(partial, 'demo'), error: null, notices: [] };
  ctx.demo = demo;
  ctx.notice = (text) => notice(text);
  activeNotice = ctx.notice;
  // @ts-ignore — the test hook
  window.demo = demo;

  function showMessage(text) {
    message.hidden = false;
    message.textContent = text;
  }

  /** Shows a dismissible note over the top of the picture; `text` is a string or { en, zh }. */
  function notice(text) {
    const box = notices.appendChild(el('div', { className: 'notice' }));
    Object.assign(box.style, {
      pointerEvents: 'auto', display: 'flex', gap: '8px', alignItems: 'flex-start', padding: '6px 10px',
      background: 'rgba(255, 247, 230, 0.95)', border: '1px solid var(--warn)', borderRadius: '8px',
      color: 'var(--ink)', fontSize: '13px', lineHeight: '1.4',
    });
    const line = box.appendChild(el('span'));
    const close = box.appendChild(el('button', { type: 'button', textContent: '×' }));
    Object.assign(close.style, {
      marginLeft: 'auto', border: '0', background: 'none', cursor: 'pointer', fontSize: '16px',
    });
    const entry = [line, text];
    i18n.push(entry);
    const item = { text, get shown() { return box.isConnected; } };
    demo.notices.push(item);
    close.addEventListener('click', () => {
      box.remove();
      i18n.splice(i18n.indexOf(entry), 1);
    });
    close.setAttribute('aria-label', t({ en: 'dismiss this note', zh: '关闭此提示' }));
    line.textContent = t(text);
    return box;
  }

  try {
    renderer = new Renderer({ canvas, dpr: Math.min(window.devicePixelRatio || 1, 2), antialias: true });
  } catch (err) {
    fail({ en: 'This page needs WebGL, which is not available here: ', zh: '此页面需要 WebGL，但当前浏览器不可用：' }, err);
    return demo;
  }
  const gl = renderer.gl;
  const setClearColor = () => gl.clearColor(0.97, 0.97, 0.98, 1);
  setClearColor();
  // After a lost WebGL context the renderer rebuilds its GL objects by itself; the clear colour
  // (set on the context directly) is ours to set again, and the picture must be drawn anew.
  renderer.onContextRestored = () => {
    setClearColor();
    dirty = true;
  };
  const view = def.view ?? {};
  camera = new Camera(gl, { fov: view.fov ?? 35 });
  camera.position.set(...(view.position ?? [0, 0, 10]));
  scene = new Transform();
  orbit = new Orbit(camera, { element: canvas, target: new Vec3(...(view.target ?? [0, 0, 0])) });
  axes = new AxesHelper(gl, { size: view.axesSize ?? 3 });
  axes.setParent(scene);
  Object.assign(ctx, { gl, renderer, camera, scene, orbit });
  Object.assign(demo, { scene, camera, renderer });

  function fail(prefix, err) {
    demo.error = err;
    showMessage(t(prefix) + (err && err.message ? err.message : String(err)));
    console.info(err);
    resolveReady({ ok: false, error: String(err && err.message) });
  }

  function setLang(next) {
    lang = next;
    saveLang(lang);
    document.documentElement.lang = lang === 'zh' ? 'zh-CN' : 'en';
    langButton.textContent = lang === 'en' ? '中文' : 'English';
    langButton.setAttribute('aria-label', lang === 'en' ? '切换到中文' : 'Switch to English');
    for (const [node, text] of i18n) node.textContent = typeof text === 'function' ? t(text()) : t(text);
    document.title = `${t(title)} — gyrogl`;
    i18nGui();
    canvas.setAttribute('aria-label', t(canvasLabel));
    if (started) updatePanel();
  }

  // ---- state changes ----
  function set(partial, source) {
    const clean = {};
    for (const [key, value] of Object.entries(partial || {})) {
      const spec = schema[key];
      if (!spec) throw new Error(`demo.set: unknown parameter "${key}"; known: ${Object.keys(schema).join(', ')}`);
      if (spec.readonly) throw new Error(`demo.set: parameter "${key}" is read-only`);
      const v = coerce(spec, value);
      if (v === undefined) throw new Error(`demo.set: bad value ${JSON.stringify(value)} for "${key}"`);
      clean[key] = v;
    }
    return commit(clean, source);
  }

  function commit(partial, source) {
    def.beforeSet?.(partial, state);
    Object.assign(state, partial);
    if (!started) return { ...state };
    applyState();
    for (const c of Object.values(controllers)) c.updateDisplay();
    if (source !== 'hash') writeHash();
    renderNow();
    return { ...state };
  }

  let lastHash = '';
  function writeHash() {
    const h = formatHash(schema, state);
    if (h === lastHash) return;
    lastHash = h;
    history.replaceState(null, '', h);
  }

  window.addEventListener('hashchange', () => {
    if (location.hash === lastHash) return;
    const { values } = parseHash(schema, location.hash);
    commit(values, 'hash');
    lastHash = location.hash;
  });

  function applyState() {
    axes.visible = !!state.axes;
    def.apply(state, ctx);
    i18nGui();
    for (const [node, text] of i18n) if (typeof text === 'function') node.textContent = t(text());
    updatePanel();
    dirty = true;
  }

  // ---- readouts and formula ----
  let lastFormula = null;
  function updatePanel() {
    readoutBox.replaceChildren();
    for (const r of def.readouts?.(state, ctx) ?? []) readoutBox.appendChild(renderReadout(r));
    const f = def.formula?.(state, lang);
    const list = f ? (Array.isArray(f) ? f : [f]) : [];
    // Animated pages update the panel every frame; typeset only when the LaTeX changed.
    const key = list.join('\n');
    if (key === lastFormula) return;
    lastFormula = key;
    formulaBox.replaceChildren();
    for (const latex of list) {
      const div = formulaBox.appendChild(el('div', { className: 'katex-block' }));
      katex.render(latex, div, { displayMode: true, throwOnError: false, output: 'htmlAndMathml' });
    }
  }

  function renderReadout(r) {
    const box = el('div', { className: `readout readout-${r.kind ?? 'text'}` });
    if (r.id) box.dataset.readout = r.id;
    if (r.wide) box.classList.add('readout-wide'); // spans both columns of the readout grid
    const label = box.appendChild(el('div', { className: 'readout-label' }));
    label.textContent = t(r.label);
    if (r.kind === 'matrix') {
      const n = r.size ?? 4;
      const table = box.appendChild(el('table', { className: 'matrix' }));
      for (const row of matrixRows(r.value, n, r.digits ?? 3)) {
        const tr = table.appendChild(el('tr'));
        for (const cell of row) tr.appendChild(el('td')).textContent = cell;
      }
    } else if (r.kind === 'vector') {
      const names = r.names ?? ['x', 'y', 'z', 'w'];
      const line = box.appendChild(el('div', { className: 'vector' }));
      line.textContent = Array.from(r.value, (v, i) => `${names[i]} ${fmt(v, r.digits ?? 3)}`).join('   ');
    } else {
      const line = box.appendChild(el('div', { className: r.className ?? 'value' }));
      line.textContent = typeof r.value === 'string' ? r.value : t(r.value);
    }
    return box;
  }

  // ---- size and frame loop ----
  function resize() {
    const rect = stage.getBoundingClientRect();
    const w = Math.max(1, Math.floor(rect.width));
    const h = Math.max(1, Math.floor(rect.height));
    renderer.dpr = Math.min(window.devicePixelRatio || 1, 2);
    renderer.setSize(w, h);
    camera.perspective({ aspect: w / h });
    def.resize?.(w, h, ctx);
    dirty = true;
  }
  const onResize = () => {
    resize();
    if (started) renderNow();
  };
  new ResizeObserver(onResize).observe(stage);
  // Moving the window to a screen with another pixel ratio (or zooming) changes
  // devicePixelRatio without resizing the stage: watch for it explicitly.
  const watchDpr = () => {
    const query = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    query.addEventListener('change', () => {
      onResize();
      watchDpr();
    }, { once: true });
  };
  watchDpr();

  const lastView = new Float64Array(16);
  function renderNow() {
    orbit.update();
    renderer.render({ scene, camera });
    lastView.set(camera.worldMatrix);
    dirty = false;
  }

  function viewChanged() {
    const m = camera.worldMatrix;
    for (let i = 0; i < 16; i++) if (m[i] !== lastView[i]) return true;
    return false;
  }

  let lastTime = performance.now();
  function frame(now) {
    const dt = Math.min(0.1, (now - lastTime) / 1000);
    lastTime = now;
    if (def.tick && def.tick(dt, state, ctx)) {
      applyState();
      for (const c of Object.values(controllers)) c.updateDisplay();
    }
    orbit.update();
    if (dirty || viewChanged()) renderNow();
    requestAnimationFrame(frame);
  }

  setLang(lang);

  // The site's fonts first: canvas labels drawn in init or apply, and every test that waits
  // for demo.ready, see the shipped fonts and the layout they give.
  fontsLoaded()
    .then(() => def.init(ctx))
    .then((result) => {
      demo.mesh = result && result.mesh;
      ctx.mesh = demo.mesh;
      resize();
      started = true;
      applyState();
      // apply may have set read-only parameters (e.g. dof): show them from the first frame.
      for (const c of Object.values(controllers)) c.updateDisplay();
      writeHash();
      renderNow();
      if (fromHash.rejected.length) {
        console.info(`gyrogl demo: ignored URL parameters: ${fromHash.rejected.join(', ')}`);
      }
      requestAnimationFrame(frame);
      resolveReady({ ok: true });
    })
    .catch((err) => fail({ en: 'The demo could not start: ', zh: '演示无法启动：' }, err));

  return demo;
}

let guiStylesInjected = false;

/**
 * lil-gui's stylesheet, injected by us: lil-gui embeds its icon font as a data: URL, which the
 * site's Content-Security-Policy (font-src 'self') refuses. Without that @font-face the
 * icons (▾, ✓) are drawn with the system fonts. First in <head>, as lil-gui does, so that
 * demo.css wins.
 */
function injectGuiStyles() {
  if (guiStylesInjected) return;
  guiStylesInjected = true;
  const style = document.createElement('style');
  style.textContent = guiStyles.replace(/@font-face\s*\{[^}]*\}/g, '');
  document.head.insertBefore(style, document.head.firstChild);
}

/** @type {((text: string | Text) => void) | null} the notice function of the frame started last */
let activeNotice = null;

/**
 * Shows a non-blocking note in the demo frame on this page (see ctx.notice); without a frame
 * the note goes to the console. For shared code that has no ctx, such as airplane.js.
 * @param {string | Text} text
 */
export function showNotice(text) {
  if (activeNotice) activeNotice(text);
  else console.info(typeof text === 'string' ? text : text.en);
}

/** Arrow keys on lil-gui's slider bar (which is not focusable by itself) step the value. */
function makeSliderKeyboard(controller, spec) {
  const slider = controller.$slider;
  if (!slider) return;
  slider.tabIndex = 0;
  slider.setAttribute('role', 'slider');
  slider.setAttribute('aria-labelledby', controller.$name.id);
  slider.setAttribute('aria-valuemin', String(spec.min));
  slider.setAttribute('aria-valuemax', String(spec.max));
  const sync = () => slider.setAttribute('aria-valuenow', String(controller.getValue()));
  sync();
  const update = controller.updateDisplay.bind(controller);
  controller.updateDisplay = () => {
    update();
    sync();
    return controller;
  };
  slider.addEventListener('keydown', (e) => {
    const step = spec.step ?? 1;
    const big = (spec.max - spec.min) / 10;
    const deltas = { ArrowRight: step, ArrowUp: step, ArrowLeft: -step, ArrowDown: -step, PageUp: big, PageDown: -big };
    let v;
    if (e.key in deltas) v = controller.getValue() + deltas[e.key] * (e.shiftKey ? 10 : 1);
    else if (e.key === 'Home') v = spec.min;
    else if (e.key === 'End') v = spec.max;
    else return;
    e.preventDefault();
    controller.setValue(Math.min(spec.max, Math.max(spec.min, v)));
  });
}
