// The reader's language ('en' or 'zh'), remembered across pages in localStorage.
const LANG_KEY = 'gyrogl.lang';

/** @returns {'en' | 'zh'} */
export function readLang() {
  try {
    const saved = localStorage.getItem(LANG_KEY);
    if (saved === 'en' || saved === 'zh') return saved;
  } catch {
    /* no storage: fall through to the browser's language */
  }
  return (navigator.language || '').toLowerCase().startsWith('zh') ? 'zh' : 'en';
}

/** @param {'en' | 'zh'} lang */
export function saveLang(lang) {
  try {
    localStorage.setItem(LANG_KEY, lang);
  } catch {
    /* storage may be disabled; the toggle still works for this page */
  }
}
