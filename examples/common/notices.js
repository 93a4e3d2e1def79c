// Non-blocking notes over the top of the picture (a fallback was used, ...), each with a
// button that dismisses it. Styles in demo.css (.notices, .notice).
import { el } from './dom.js';

/**
 * @param {HTMLElement} strip the .notices box of the stage
 * @param {ReturnType<typeof import('./lang.js').createTexts>} texts
 * @param {{ notices: any[] }} demo the test hook: every note is listed in demo.notices
 * @returns {(text: string | { en: string, zh: string }) => HTMLElement} shows a note
 */
export function createNotices(strip, texts, demo) {
  return function notice(text) {
    const box = strip.appendChild(el('div', { className: 'notice' }));
    const binding = texts.bind(box.appendChild(el('span')), text);
    const close = box.appendChild(el('button', { type: 'button', className: 'notice-close', textContent: '×' }));
    close.setAttribute('aria-label', texts.t({ en: 'dismiss this note', zh: '关闭此提示' }));
    close.addEventListener('click', () => {
      box.remove();
      texts.unbind(binding);
    });
    demo.notices.push({ text, get shown() { return box.isConnected; } });
    return box;
  };
}
