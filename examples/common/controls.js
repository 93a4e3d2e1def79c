// The demo panel's controls: one lil-gui controller per parameter of the schema (sliders
// reachable by keyboard), a "reset all" button, and the page's action buttons.
import GUI from 'lil-gui';
// lil-gui's package exports no CSS entry, hence the path (the same version as the 'lil-gui' import).
import guiStyles from '../../node_modules/lil-gui/dist/lil-gui.css?inline';
import { coerce } from './state.js';
import { el } from './dom.js';

const TITLE = { en: 'Parameters', zh: '参数' };
const RESET = { en: 'reset all', zh: '全部重置' };

/**
 * Builds the lil-gui panel for `schema` in `box`. A change goes through `commit(partial,
 * 'gui')` after the same range check as the URL and demo.set; "reset all" calls `reset()`.
 * @param {HTMLElement} box
 * @param {{ schema: Record<string, any>, state: Record<string, any>, t: (text: any) => string,
 *   commit: (partial: any, source: string) => void, reset: () => void }} options
 * @returns {{ updateDisplay: () => void, relabel: () => void }}
 */
export function buildControls(box, { schema, state, t, commit, reset }) {
  injectGuiStyles();
  const gui = new GUI({ container: box, title: t(TITLE), injectStyles: false });
  const controllers = {};
  for (const [key, spec] of Object.entries(schema)) {
    const c = addController(gui, state, key, spec);
    if (!c) continue;
    // lil-gui has already written the value; passing it on lets beforeSet see what moved.
    c.onChange((v) => {
      const clean = coerce(spec, v);
      commit({ [key]: clean === undefined ? spec.default : clean }, 'gui');
      if (clean !== v) c.updateDisplay();
    });
    controllers[key] = c;
    makeSliderKeyboard(c, spec);
  }
  const resetButton = gui.add({ reset }, 'reset');
  return {
    updateDisplay() {
      for (const c of Object.values(controllers)) c.updateDisplay();
    },
    relabel() {
      gui.title(t(TITLE));
      for (const [key, c] of Object.entries(controllers)) {
        const label = schema[key].label ?? { en: key, zh: key };
        c.name(t(typeof label === 'function' ? label(state) : label));
        // visible(state): a parameter that only some states use is shown only then.
        if (schema[key].visible) c.show(!!schema[key].visible(state));
      }
      resetButton.name(t(RESET));
    },
  };
}

/** The lil-gui controller of one parameter, or null for one kept off the panel. */
function addController(gui, state, key, spec) {
  // gui: false keeps a parameter in the state, the URL and set() but off the panel (a page
  // may edit it with its own inputs).
  if (spec.gui === false) return null;
  let c;
  // slider: false keeps a plain number box even when the value has a range (e.g. a clock).
  if (spec.type === 'number') c = spec.slider === false ? gui.add(state, key).min(spec.min).step(spec.step ?? 1) : gui.add(state, key, spec.min, spec.max, spec.step ?? 1);
  else if (spec.type === 'boolean') c = gui.add(state, key);
  else if (spec.type === 'select') c = gui.add(state, key, spec.options);
  else return null;
  // Read-only (computed by the page, e.g. dof): shown at full contrast (demo.css), not editable.
  if (spec.readonly) c.disable();
  if (spec.decimals !== undefined) c.decimals(spec.decimals);
  return c;
}

/**
 * The buttons of the page's actions; a label may be a function of the state (rewritten on
 * every change through `texts`).
 * @param {HTMLElement} box
 * @param {Array<{ id: string, label: any, run: (ctx: any) => void }>} actions
 * @param {{ state: any, ctx: any, texts: any }} options
 */
export function buildActions(box, actions, { state, ctx, texts }) {
  for (const action of actions) {
    const b = box.appendChild(el('button', { type: 'button', className: 'action' }));
    b.dataset.action = action.id;
    texts.bind(b, typeof action.label === 'function' ? () => action.label(state, ctx) : action.label);
    b.addEventListener('click', () => action.run(ctx));
  }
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
