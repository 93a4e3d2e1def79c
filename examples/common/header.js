// What every page's header says the same way (the gallery, the Notes page and the demos): the
// link back to the gallery, the link to the API reference and the language button.

/** The link from a page back to the gallery. */
export const BACK_TEXT = { en: '← all demos', zh: '← 全部演示' };

/** The link to the API reference, where the header has room for it (a demo's says "API"). */
export const API_TEXT = { en: 'API reference', zh: 'API 参考' };

/**
 * Labels the language button of a page shown in `lang`: the button names the other language,
 * and its accessible name says that it switches to it.
 * @param {HTMLElement} button
 * @param {'en' | 'zh'} lang the page's language now
 */
export function labelLangButton(button, lang) {
  button.textContent = lang === 'en' ? '中文' : 'English';
  button.setAttribute('aria-label', lang === 'en' ? '切换到中文' : 'Switch to English');
}
