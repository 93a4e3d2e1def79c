// The reader's language ('en' or 'zh'): the page's ?lang= when it has one (an embedded page,
// a shared link), else the one remembered across pages in localStorage, else the browser's.
const LANG_KEY = 'gyrogl.lang';

/**
 * @param {{ remembered?: boolean }} [options] remembered: false skips localStorage (an
 *   embedded page follows its link and the browser, not what the site remembered)
 * @returns {'en' | 'zh'}
 */
export function readLang({ remembered = true } = {}) {
  const asked = new URLSearchParams(location.search).get('lang');
  if (asked === 'en' || asked === 'zh') return asked;
  if (remembered) return rememberedLang() ?? browserLang();
  return browserLang();
}

const browserLang = () => ((navigator.language || '').toLowerCase().startsWith('zh') ? 'zh' : 'en');

/** @returns {'en' | 'zh' | null} */
function rememberedLang() {
  try {
    const saved = localStorage.getItem(LANG_KEY);
    if (saved === 'en' || saved === 'zh') return saved;
  } catch {
    /* no storage: fall through to the browser's language */
  }
  return null;
}

/** @param {'en' | 'zh'} lang */
export function saveLang(lang) {
  try {
    localStorage.setItem(LANG_KEY, lang);
  } catch {
    /* storage may be disabled; the toggle still works for this page */
  }
}

/** @typedef {{ en: string, zh: string }} Text */

/**
 * The page's texts in the current language: every node bound here is rewritten when the
 * language changes. A text is a string (the same in both languages), a { en, zh } pair, or a
 * function returning one (read again on every refresh, e.g. a label that names the state).
 * @param {'en' | 'zh'} initial
 */
export function createTexts(initial) {
  /** @type {Array<[Node, any]>} */
  const bound = [];
  const texts = {
    lang: initial,
    /** @param {string | Text} text */
    t: (text) => (typeof text === 'string' ? text : text[texts.lang] ?? text.en),
    /** Binds `node`'s text to `text` and writes it now; returns the binding for unbind(). */
    bind(node, text) {
      const entry = /** @type {[Node, any]} */ ([node, text]);
      bound.push(entry);
      node.textContent = texts.resolve(text);
      return entry;
    },
    unbind(entry) {
      const i = bound.indexOf(entry);
      if (i >= 0) bound.splice(i, 1);
    },
    resolve: (text) => texts.t(typeof text === 'function' ? text() : text),
    /** Rewrites every bound node; `onlyComputed` limits it to the function texts. */
    refresh(onlyComputed = false) {
      for (const [node, text] of bound) if (!onlyComputed || typeof text === 'function') node.textContent = texts.resolve(text);
    },
  };
  return texts;
}
