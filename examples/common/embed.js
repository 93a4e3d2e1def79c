// A demo page inside someone else's page (a course page, a slide): `?embed` in the link shows
// the picture and its controls without the site's header, gallery link or notes links
// (demo.css, `.embed`), and the "Embed" button of the header hands a teacher the <iframe>
// that shows the pose on screen. Nothing in the site forbids framing: no X-Frame-Options,
// no frame-ancestors in any policy (test/browser/demo-embed.test.js).
import { el } from './dom.js';

/** The iframe's size in CSS pixels: the two-column layout, the picture larger than the panel. */
export const EMBED_SIZE = Object.freeze({ width: 800, height: 600 });

/** The Permissions Policy features of the orientation events (Chrome asks for them in a frame). */
export const SENSORS = 'accelerometer; gyroscope; magnetometer';

/** True when the page was opened as an embedded demo (`?embed` in its link). */
export function isEmbedded() {
  return new URLSearchParams(location.search).has('embed');
}

/** `text` safe inside a double-quoted HTML attribute. */
const attribute = (text) => String(text).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/**
 * The <iframe> that shows this page embedded, at the pose on screen (the URL hash) and in the
 * reader's language.
 * @param {{ href: string, title: string, lang: 'en' | 'zh' }} o  href: the page's address now
 *   (location.href); title: the frame's accessible name
 * @returns {string} one line of HTML
 */
export function embedSnippet({ href, title, lang }) {
  const url = new URL(href);
  const params = new URLSearchParams(url.search);
  params.delete('embed');
  params.delete('lang');
  const rest = params.toString();
  // `embed` first and bare, as the docs write it: page/?embed&lang=zh#alpha=30
  url.search = `?embed${lang === 'zh' ? '&lang=zh' : ''}${rest ? `&${rest}` : ''}`;
  const { width, height } = EMBED_SIZE;
  // `allow`: a frame of another origin hears the phone's sensor only when its page lets it.
  return `<iframe src="${attribute(url.href)}" width="${width}" height="${height}" title="${attribute(title)}" allow="${SENSORS}" style="border: 0; max-width: 100%" loading="lazy" allowfullscreen></iframe>`;
}

const TEXT = {
  button: { en: 'Embed', zh: '嵌入' },
  buttonLabel: { en: 'Embed this demo in your own page: copy an iframe', zh: '把本演示嵌入你的网页：复制 iframe 代码' },
  heading: { en: 'Embed this pose in a course page', zh: '把这个姿态嵌入课程网页' },
  copied: { en: 'Copied to the clipboard. Paste it into your page’s HTML.', zh: '已复制到剪贴板，粘贴到你的网页 HTML 中即可。' },
  manual: { en: 'Select the text and copy it (Ctrl+C or ⌘C); the browser did not let the page copy it.', zh: '请选中文字并复制（Ctrl+C 或 ⌘C）；浏览器不允许页面直接复制。' },
  close: { en: 'Close', zh: '关闭' },
};

/**
 * The header's "Embed" button and the box it opens: the snippet in a read-only text field,
 * selected, and copied to the clipboard where the browser allows it (else the box says how).
 * @param {HTMLElement} header
 * @param {HTMLElement} after  the box is placed after this element (the header)
 * @param {ReturnType<typeof import('./lang.js').createTexts>} texts
 * @param {() => string} title  the page's title in the current language
 */
export function buildEmbedButton(header, after, texts, title) {
  const button = header.appendChild(el('button', { type: 'button', className: 'embed-button' }));
  texts.bind(button, TEXT.button);
  const box = el('section', { className: 'embed-box', hidden: true });
  after.after(box);
  const heading = box.appendChild(el('h2', { id: 'embed-heading' }));
  texts.bind(heading, TEXT.heading);
  box.setAttribute('aria-labelledby', heading.id);
  const field = box.appendChild(el('textarea', { className: 'embed-code', readOnly: true, rows: 3, spellcheck: false }));
  field.setAttribute('aria-labelledby', heading.id);
  const status = box.appendChild(el('p', { className: 'embed-status' }));
  status.setAttribute('role', 'status');
  const close = box.appendChild(el('button', { type: 'button', className: 'embed-close' }));
  texts.bind(close, TEXT.close);
  close.addEventListener('click', () => {
    box.hidden = true;
    button.setAttribute('aria-expanded', 'false');
    button.focus();
  });
  button.setAttribute('aria-expanded', 'false');
  const relabel = () => button.setAttribute('aria-label', texts.t(TEXT.buttonLabel));
  relabel();

  button.addEventListener('click', async () => {
    field.value = embedSnippet({ href: location.href, title: title(), lang: texts.lang });
    box.hidden = false;
    button.setAttribute('aria-expanded', 'true');
    field.focus();
    field.select();
    status.textContent = '';
    let copied = false;
    try {
      await navigator.clipboard.writeText(field.value);
      copied = true;
    } catch {
      /* no clipboard here (insecure context, refused): the selected text is the fallback */
    }
    status.textContent = texts.t(copied ? TEXT.copied : TEXT.manual);
  });
  return { button, box, relabel };
}
