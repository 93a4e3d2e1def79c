// The gallery: a card per demo with its thumbnail and one line on what it teaches.
import './common/gallery.css';
import { PAGES } from './common/pages.js';
import { appRoot, el } from './common/dom.js';
import { readLang, saveLang } from './common/lang.js';
import { API_TEXT } from './common/header.js';

const TEXT = {
  title: { en: 'gyrogl — moving and rotating 3D objects', zh: 'gyrogl —— 三维物体的平移与旋转' },
  lead: {
    en: 'Interactive lessons on affine transforms, Euler angles, gimbal lock, quaternions and axis-angle. Drag the sliders, read the matrices, share a pose by its link.',
    zh: '关于仿射变换、欧拉角、万向节死锁、四元数和轴角的交互式课程。拖动滑块，查看矩阵，用链接分享一个姿态。',
  },
  switch: { en: '中文', zh: 'English' },
  notes: { en: 'Notes: the lesson’s formulas and derivations', zh: '讲义：本课的公式与推导' },
};

let lang = readLang();
const app = appRoot();
const header = app.appendChild(el('header', { className: 'gallery-header' }));
const h1 = header.appendChild(el('h1'));
const notesLink = header.appendChild(el('a', { href: './notes/index.html', className: 'notes' }));
const apiLink = header.appendChild(el('a', { href: './api/index.html', className: 'api' }));
const langButton = header.appendChild(el('button', { type: 'button', className: 'lang' }));
const lead = app.appendChild(el('p', { className: 'gallery-lead' }));
const grid = app.appendChild(el('ul', { className: 'cards' }));

const cards = PAGES.map((page) => {
  const li = grid.appendChild(el('li', { className: 'card' }));
  const a = li.appendChild(el('a', { href: `./${page.name}/index.html` }));
  a.dataset.page = page.name;
  const img = a.appendChild(el('img', { src: new URL(`./thumbs/${page.name}.png`, import.meta.url).href, width: 320, height: 200 }));
  img.loading = 'lazy';
  const h2 = a.appendChild(el('h2'));
  const p = a.appendChild(el('p'));
  return { page, img, h2, p };
});

function render() {
  document.documentElement.lang = lang === 'zh' ? 'zh-CN' : 'en';
  document.title = TEXT.title[lang];
  h1.textContent = TEXT.title[lang];
  lead.textContent = TEXT.lead[lang];
  notesLink.textContent = TEXT.notes[lang];
  apiLink.textContent = API_TEXT[lang];
  langButton.textContent = TEXT.switch[lang];
  for (const { page, img, h2, p } of cards) {
    h2.textContent = page.title[lang];
    p.textContent = page.line[lang];
    img.alt = page.title[lang];
  }
}

langButton.addEventListener('click', () => {
  lang = lang === 'en' ? 'zh' : 'en';
  saveLang(lang);
  render();
});
render();
