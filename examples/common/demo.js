// The shared frame of every demo page: canvas + orbit camera + axes helper on the left,
// explanation, sliders (lil-gui), readouts and the key formula (KaTeX) on the right; the
// state lives in the URL hash; English and Chinese text with a remembered toggle; the pose
// in words for screen readers; and the test hook window.demo. A page describes itself with
// a definition object (see startDemo); the frame is composed of:
//   layout.js     the DOM skeleton          controls.js   lil-gui and the action buttons
//   url-state.js  URL hash and demo.set     viewport.js   WebGL, camera, size, frame loop
//   panel.js      readouts and formulas     notices.js    notes over the picture
//   pose.js       the pose in words         motion.js     prefers-reduced-motion
//   axis-labels.js  x, y, z on the axes helper
import './demo.css';
import { readLang, saveLang, createTexts } from './lang.js';
import { buildLayout } from './layout.js';
import { labelLangButton } from './header.js';
import { createNotices } from './notices.js';
import { buildControls, buildActions } from './controls.js';
import { initialState, checkPartial, writableDefaults, syncHash } from './url-state.js';
import { createViewport, watchSize } from './viewport.js';
import { createPanel } from './panel.js';
import { describePose, createPoseAnnouncer } from './pose.js';
import { holdMotion } from './motion.js';
import { createAxisLabels } from './axis-labels.js';
import { fontsLoaded } from './fonts.js';
import { isEmbedded } from './embed.js';

/** @typedef {{ en: string, zh: string }} Text */

/**
 * @typedef {object} DemoDefinition
 * @property {string} name                      page id, e.g. 'euler'
 * @property {{ en: any, zh: any }} text         { title, lead, try: string[], see: string[] } per language
 * @property {Record<string, any>} params        schema (see state.js) + `label: Text` (or a function of the state),
 *   optional `hint: Text`, optional `visible: (state) => boolean` (the control is shown only when true);
 *   a boolean with `motion: true` (e.g. playing) starts false when the reader asks for reduced motion
 * @property {{ position?: number[], target?: number[], fov?: number, minAspect?: number, axesSize?: number, axesQuaternion?: number[] }} [view]
 * @property {(ctx: any) => Promise<{ mesh: any }> | { mesh: any }} init  builds the scene
 * @property {(state: any, ctx: any) => void} apply   moves the scene to the state (may set read-only params)
 * @property {(state: any, ctx: any) => Array<any>} [readouts]
 * @property {(state: any, lang: string) => string | string[]} [formula]  LaTeX
 * @property {Array<{ id: string, label: Text | ((state: any, ctx: any) => Text), run: (ctx: any) => void }>} [actions]
 * @property {(partial: any, state: any) => void} [beforeSet]  adjust a partial before it is applied
 * @property {(dt: number, state: any, ctx: any) => boolean} [tick]  per frame; true = state changed
 * @property {(w: number, h: number, ctx: any) => void} [resize]  after the stage changed size (CSS px)
 * @property {(state: any, ctx: any) => Text} [poseText]  the pose in words for screen readers
 *   (default: the mesh's nose and wings, pose.js)
 */

const AXES_PARAM = { type: 'boolean', default: true, label: { en: 'axes helper', zh: '坐标轴' } };

/**
 * Builds the page and starts the demo.
 * @param {DemoDefinition} def
 * @returns {any} the test hook window.demo: { ready, state, schema, set, error, notices, ... }
 */
export function startDemo(def) {
  const schema = { ...def.params, axes: AXES_PARAM };
  const { state, rejected } = initialState(schema, def.beforeSet);
  const motion = holdMotion(schema, state);
  // An embedded page takes its language from its link or the browser, and remembers nothing.
  const embedded = isEmbedded();
  const texts = createTexts(readLang({ remembered: !embedded }));
  const { t } = texts;
  const dom = buildLayout(def, texts);

  let started = false;
  let resolveReady;
  /** @type {any} */
  const demo = { ready: new Promise((r) => (resolveReady = r)), state, schema, set: (partial) => set(partial, 'demo'), error: null, notices: [] };
  // @ts-ignore — the test hook
  window.demo = demo;
  /** @type {any} */
  // ctx.set(p, { hash: false }) for changes that come many times a second (a sensor): the
  // page writes the URL itself, now and then, with ctx.writeHash().
  const ctx = {
    state, canvas: dom.canvas, t, demo, get lang() { return texts.lang; }, render: () => viewport.render(),
    set: (p, options) => set(p, options?.hash === false ? 'stream' : 'code'), writeHash: () => hash.write(), motion,
  };
  ctx.notice = createNotices(dom.notices, texts, demo);
  activeNotice = ctx.notice;

  const controls = buildControls(dom.guiBox, { schema, state, t, commit: (p, source) => commit(p, source), reset: () => set(writableDefaults(schema), 'reset') });
  buildActions(dom.actionsBox, def.actions ?? [], { state, ctx, texts });
  const updatePanel = createPanel(dom, t);
  const hash = syncHash(schema, state, (values) => commit(values, 'hash'));
  const pose = createPoseAnnouncer(dom.pose, () => t(poseText()));
  const poseText = () => def.poseText?.(state, ctx) ?? (demo.mesh ? describePose(worldMatrixOf(demo.mesh)) : '');
  dom.langButton.addEventListener('click', () => setLang(texts.lang === 'en' ? 'zh' : 'en'));
  setLang(texts.lang);

  let viewport;
  try {
    viewport = createViewport(dom.canvas, def.view);
  } catch (err) {
    fail({ en: 'This page needs WebGL, which is not available here: ', zh: '此页面需要 WebGL，但当前浏览器不可用：' }, err);
    return demo;
  }
  const { gl, renderer, camera, scene, orbit } = viewport;
  Object.assign(ctx, { gl, renderer, camera, scene, orbit });
  Object.assign(demo, { scene, camera, renderer });
  const placeAxisLabels = createAxisLabels(dom.stage, def.view?.axesSize ?? 3);
  viewport.afterRender = () =>
    placeAxisLabels(camera, viewport.axes.visible && viewport.axes.parent != null, def.view?.axesQuaternion ? viewport.axes.worldMatrix : undefined);

  function fail(prefix, err) {
    demo.error = err;
    dom.message.hidden = false;
    dom.message.textContent = t(prefix) + (err && err.message ? err.message : String(err));
    console.info(err);
    resolveReady({ ok: false, error: String(err && err.message) });
  }

  function setLang(next) {
    texts.lang = next;
    if (!embedded) saveLang(next);
    document.documentElement.lang = next === 'zh' ? 'zh-CN' : 'en';
    labelLangButton(dom.langButton, next);
    dom.embed.relabel();
    texts.refresh();
    document.title = `${t({ en: def.text.en.title, zh: def.text.zh.title })} — gyrogl`;
    controls.relabel();
    dom.canvas.setAttribute('aria-label', t({ en: def.text.en.canvasLabel ?? def.text.en.title, zh: def.text.zh.canvasLabel ?? def.text.zh.title }));
    if (started) {
      refreshPanel();
      pose.changed();
    }
  }

  // ---- state changes ----
  function set(partial, source) {
    return commit(checkPartial(schema, partial), source);
  }

  function commit(partial, source) {
    def.beforeSet?.(partial, state);
    motion.saw(partial);
    Object.assign(state, partial);
    if (!started) return { ...state };
    applyState();
    controls.updateDisplay();
    if (source !== 'hash' && source !== 'stream') hash.write();
    viewport.render();
    return { ...state };
  }

  function applyState() {
    viewport.axes.visible = !!state.axes;
    def.apply(state, ctx);
    controls.relabel();
    texts.refresh(true);
    refreshPanel();
    viewport.invalidate();
    pose.changed();
  }

  const refreshPanel = () => updatePanel(def.readouts?.(state, ctx) ?? [], def.formula?.(state, texts.lang));

  // ---- size and frame loop ----
  const fit = () => {
    const [w, h] = viewport.fit(dom.stage);
    def.resize?.(w, h, ctx);
  };
  watchSize(dom.stage, () => {
    fit();
    if (started) viewport.render();
  });

  function step(dt) {
    if (def.tick && def.tick(dt, state, ctx)) {
      applyState();
      controls.updateDisplay();
    }
  }

  // The site's fonts first: canvas labels drawn in init or apply, and every test that waits
  // for demo.ready, see the shipped fonts and the layout they give.
  fontsLoaded()
    .then(() => def.init(ctx))
    .then((result) => {
      demo.mesh = result && result.mesh;
      ctx.mesh = demo.mesh;
      fit();
      started = true;
      applyState();
      // apply may have set read-only parameters (e.g. dof): show them from the first frame.
      controls.updateDisplay();
      hash.write();
      viewport.render();
      if (rejected.length) console.info(`gyrogl demo: ignored URL parameters: ${rejected.join(', ')}`);
      viewport.loop(step);
      resolveReady({ ok: true });
    })
    .catch((err) => fail({ en: 'The demo could not start: ', zh: '演示无法启动：' }, err));

  return demo;
}

/** The mesh's world matrix, brought up to date (a state change is drawn on the next frame). */
function worldMatrixOf(mesh) {
  mesh.updateMatrixWorld?.(true);
  return mesh.worldMatrix;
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
