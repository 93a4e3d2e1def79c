// The Notes page: docs/lesson.md (and docs/rotations.md when the project has it) as HTML, in
// English or Chinese, with a table of contents. The Markdown was converted when the site was
// built (the notes plugin in vite.config.js); this page places it and typesets the formulas.
// Every section keeps the anchor the code and the demos cite, e.g. notes/#quaternion-matrix.
import katex from 'katex';
import 'katex/dist/katex.min.css';
import '../common/gallery.css';
import './notes.css';
import documents from 'virtual:gyrogl-notes';
import { appRoot, el } from '../common/dom.js';
import { readLang, saveLang } from '../common/lang.js';
import { BACK_TEXT, API_TEXT, labelLangButton } from '../common/header.js';

const TEXT = {
  title: { en: 'Notes', zh: '讲义' },
  exercises: { en: 'Write the code →', zh: '动手写代码 →' },
  contents: { en: 'Contents', zh: '目录' },
  // For a document without a '# title' line.
  untitled: {
    lesson: { en: 'The lesson', zh: '课程讲义' },
    rotations: { en: 'The rotation toolkit', zh: '旋转工具箱' },
  },
  untranslated: {
    en: '',
    zh: '这一部分还没有中文译文，下面是英文原文。',
  },
};

let lang = readLang();
const app = appRoot();
app.classList.add('notes-page');
const header = app.appendChild(el('header', { className: 'gallery-header' }));
const back = header.appendChild(el('a', { href: '../index.html', className: 'back' }));
const h1 = header.appendChild(el('h1'));
// The exercises page: the notes' formulas, written by the student and checked.
const exercisesLink = header.appendChild(el('a', { href: '../exercises/index.html', className: 'exercises-link' }));
const apiLink = header.appendChild(el('a', { href: '../api/index.html', className: 'api' }));
const langButton = header.appendChild(el('button', { type: 'button', className: 'lang' }));
const layout = app.appendChild(el('div', { className: 'notes-layout' }));
const nav = layout.appendChild(el('nav', { className: 'notes-toc' }));
const article = layout.appendChild(el('main', { className: 'notes-body' }));

/** Nodes of trusted, build-time HTML (parsed, so no script in it can run). */
function parse(html) {
  return [...new DOMParser().parseFromString(html, 'text/html').body.childNodes];
}

function render() {
  document.documentElement.lang = lang === 'zh' ? 'zh-CN' : 'en';
  document.title = `${TEXT.title[lang]} — gyrogl`;
  h1.textContent = TEXT.title[lang];
  back.textContent = BACK_TEXT[lang];
  exercisesLink.textContent = TEXT.exercises[lang];
  apiLink.textContent = API_TEXT[lang];
  labelLangButton(langButton, lang);
  nav.setAttribute('aria-label', TEXT.contents[lang]);

  const tocTitle = el('h2');
  tocTitle.textContent = TEXT.contents[lang];
  const tocList = el('ol');
  const sections = [];
  for (const doc of documents) {
    const notes = doc[lang] ?? doc.en;
    const title = () => (notes.title ? parse(notes.title) : [document.createTextNode(TEXT.untitled[doc.name]?.[lang] ?? doc.name)]);
    const section = el('section', { id: `notes-${doc.name}`, className: 'notes-document' });
    section.lang = notes === doc.en ? 'en' : 'zh-CN';
    section.appendChild(el('h1')).append(...title());
    if (notes !== doc[lang]) section.appendChild(el('p', { className: 'untranslated', textContent: TEXT.untranslated[lang] }));
    section.append(...parse(notes.html));
    typeset(section);
    sections.push(section);

    const item = tocList.appendChild(el('li'));
    item.appendChild(link(`#notes-${doc.name}`, title()));
    // Sections (h2) under the document, subsections (h3) under their section.
    const sectionList = item.appendChild(el('ol'));
    let parent = null;
    let subList = null;
    for (const heading of notes.toc) {
      const list = heading.level === 3 && parent ? (subList ??= parent.appendChild(el('ol'))) : sectionList;
      const li = list.appendChild(el('li'));
      li.appendChild(link(`#${heading.id}`, parse(heading.html)));
      if (list === sectionList) [parent, subList] = [li, null];
    }
  }
  nav.replaceChildren(tocTitle, tocList);
  article.replaceChildren(...sections);
}

function link(href, nodes) {
  const a = el('a', { href });
  a.append(...nodes);
  typeset(a);
  return a;
}

/** Every formula under `root` (an element .tex holding TeX), typeset in place. */
function typeset(root) {
  for (const node of root.querySelectorAll('.tex')) {
    katex.render(node.textContent, node, {
      displayMode: node.classList.contains('math-display'),
      throwOnError: false,
      output: 'htmlAndMathml',
    });
    // A wide display formula scrolls sideways: focusable, so the keyboard can scroll it too.
    if (node.classList.contains('math-display')) node.tabIndex = 0;
  }
}

/** The section the URL names; the content came after the load, so scroll there ourselves. */
function showHash() {
  const id = decodeURIComponent(location.hash.slice(1));
  if (id) document.getElementById(id)?.scrollIntoView();
}

langButton.addEventListener('click', () => {
  lang = lang === 'en' ? 'zh' : 'en';
  saveLang(lang);
  render();
  showHash();
});

render();
showHash();
// For the tests: the page is built.
window.notes = { ready: true, lang: () => lang };
