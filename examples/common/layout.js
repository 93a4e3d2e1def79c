// The demo frame's page skeleton, built with nodes (never innerHTML): a header (back link,
// title, links to the Notes and the API reference, "Embed" button, language button; hidden in an
// embedded page), the stage (canvas, messages, notices, hint) on the left and the
// panel (lead, controls, actions, readouts, formula, explanation) on the right. Styles are
// in demo.css; texts are bound through the page's texts (see lang.js).
import { appRoot, el } from './dom.js';
import { buildEmbedButton, isEmbedded } from './embed.js';
import { BACK_TEXT } from './header.js';

/**
 * @param {any} def the page's definition (see demo.js)
 * @param {ReturnType<typeof import('./lang.js').createTexts>} texts
 */
export function buildLayout(def, texts) {
  const app = appRoot();
  app.classList.add('demo');
  // An embedded page (?embed): the picture and its controls only (demo.css, .embed).
  if (isEmbedded()) document.documentElement.classList.add('embed');
  const header = buildHeader(app, def, texts);
  const main = app.appendChild(el('main', { className: 'demo-main' }));
  return { app, ...header, ...buildStage(main, texts), ...buildPanel(main, def, texts) };
}

function buildHeader(app, def, texts) {
  const header = app.appendChild(el('header', { className: 'demo-header' }));
  texts.bind(header.appendChild(el('a', { href: '../index.html', className: 'back' })), BACK_TEXT);
  texts.bind(header.appendChild(el('h1')), { en: def.text.en.title, zh: def.text.zh.title });
  texts.bind(header.appendChild(el('a', { href: '../notes/index.html', className: 'notes' })), { en: 'Notes', zh: '讲义' });
  texts.bind(header.appendChild(el('a', { href: '../api/index.html', className: 'api' })), { en: 'API', zh: 'API 参考' });
  const embed = buildEmbedButton(header, header, texts, () => texts.t({ en: def.text.en.title, zh: def.text.zh.title }));
  const langButton = header.appendChild(el('button', { type: 'button', className: 'lang' }));
  return { header, langButton, embed };
}

function buildStage(main, texts) {
  const stage = main.appendChild(el('div', { className: 'stage' }));
  const canvas = stage.appendChild(el('canvas', { className: 'view' }));
  canvas.setAttribute('role', 'img');
  const message = stage.appendChild(el('div', { className: 'message', hidden: true }));
  message.setAttribute('role', 'alert');
  // Non-blocking notes (a fallback was used, ...): a strip along the top of the picture.
  const notices = stage.appendChild(el('div', { className: 'notices' }));
  notices.setAttribute('role', 'status');
  notices.setAttribute('aria-live', 'polite');
  texts.bind(stage.appendChild(el('p', { className: 'stage-hint' })), { en: 'Drag to orbit · wheel or pinch to zoom', zh: '拖动旋转视角 · 滚轮或双指缩放' });
  // The pose in words, for screen readers (visually hidden; see pose.js).
  const pose = stage.appendChild(el('p', { className: 'pose-text visually-hidden' }));
  pose.setAttribute('aria-live', 'polite');
  pose.dataset.pose = '';
  return { stage, canvas, message, notices, pose };
}

function buildPanel(main, def, texts) {
  const panel = main.appendChild(el('aside', { className: 'panel' }));
  texts.bind(panel.appendChild(el('p', { className: 'lead' })), { en: def.text.en.lead, zh: def.text.zh.lead });
  const guiBox = panel.appendChild(el('section', { className: 'controls' }));
  guiBox.setAttribute('aria-label', 'controls');
  const actionsBox = panel.appendChild(el('div', { className: 'actions' }));
  const readoutBox = panel.appendChild(el('section', { className: 'readouts' }));
  readoutBox.setAttribute('aria-live', 'polite');
  const formulaBox = panel.appendChild(el('section', { className: 'formula' }));
  // A wide formula scrolls sideways in a narrow panel (a phone, an embedded frame): the
  // keyboard must reach it to scroll it.
  formulaBox.tabIndex = 0;
  formulaBox.setAttribute('aria-label', 'formulas');
  const explain = panel.appendChild(el('section', { className: 'explain' }));
  explainList(explain, texts, { en: 'Try this', zh: '试一试' }, def.text.en.try, def.text.zh.try);
  if (def.text.en.see) explainList(explain, texts, { en: 'What you see', zh: '你会看到' }, def.text.en.see, def.text.zh.see);
  return { panel, guiBox, actionsBox, readoutBox, formulaBox };
}

/** A heading and a bulleted list, line i in English next to line i in Chinese. */
function explainList(parent, texts, title, en, zh) {
  texts.bind(parent.appendChild(el('h2')), title);
  const ul = parent.appendChild(el('ul'));
  en.forEach((line, i) => texts.bind(ul.appendChild(el('li')), { en: line, zh: zh[i] ?? line }));
}
