// "Use my own model": a file input (and dropping files on the picture) that replaces the
// airplane with a model of the reader's own: a .glb, a .gltf with its .bin and image files,
// or the lesson's JSON format. The files are read in the browser, never sent anywhere: the
// loader's fetch is answered from the chosen files. The model is centred, scaled to the
// airplane's size and turned so that the chosen nose direction points along +z; a bad file
// shows the loader's message and the airplane stays. Every mesh that drew the airplane's
// geometry (ghosts, copies) draws the new one. The test hook is window.demo.ownModel.
import './own-model.css';
import { Geometry, Texture, GLTFLoader, parseModel, ModelError } from '../../src/index.js';
import { el } from './dom.js';
import { bakeAttributes, bakeGLTF, boundsOf, placeModel, NOSE_ROTATIONS } from './own-model-bake.js';

const TEXT = {
  title: { en: 'Use my own model', zh: '使用我自己的模型' },
  choose: { en: 'Choose files…', zh: '选择文件…' },
  nose: { en: 'its nose points along', zh: '模型的机头朝向' },
  reset: { en: 'Back to the airplane', zh: '换回飞机' },
  hint: {
    en: 'A .glb, a .gltf with its .bin and image files, or the lesson’s .json. You can also drop the files on the picture. They are read on this computer and never uploaded.',
    zh: '一个 .glb 文件、一个 .gltf 文件连同它的 .bin 和图片文件，或讲义的 .json 格式。也可以把文件拖到画面上。文件只在本机读取，不会上传。',
  },
  loading: { en: 'Reading', zh: '正在读取' },
  loaded: {
    en: (name, n, skipped) => `Showing ${name}: ${n} triangles${skipped ? `; ${skipped} primitives of points or lines are not drawn` : ''}.`,
    zh: (name, n, skipped) => `正在显示 ${name}：${n} 个三角形${skipped ? `；${skipped} 个点或线图元未绘制` : ''}。`,
  },
  failed: { en: 'The model could not be used; the airplane stays:', zh: '无法使用该模型，仍显示飞机：' },
  failedKept: { en: 'The model could not be used; the model shown stays:', zh: '无法使用该模型，仍显示当前的模型：' },
  none: { en: 'none of the files is a .glb, .gltf or .json:', zh: '这些文件中没有 .glb、.gltf 或 .json：' },
};
const ACCEPT = '.glb,.gltf,.json,.bin,.png,.jpg,.jpeg,.webp,.gif';

/** The language the demo frame shows now (it sets the document's lang). */
const lang = () => (document.documentElement.lang.startsWith('zh') ? 'zh' : 'en');
const t = (text) => text[lang()];

/**
 * A fetch over the chosen files: a URL is answered by the file of that relative path or,
 * failing that, of that name; nothing goes to the network.
 * @param {File[]} files
 */
function localFetch(files) {
  return async (url) => {
    const path = decodeURIComponent(String(url));
    const name = path.slice(path.lastIndexOf('/') + 1);
    const file = files.find((f) => (f.webkitRelativePath || f.name) === path) ?? files.find((f) => f.name === name);
    if (!file) return new Response(null, { status: 404, statusText: `not among the chosen files (${files.map((f) => f.name).join(', ')})` });
    return new Response(file);
  };
}

/** The chosen files into a baked model (own-model-bake.js), or a ModelError. */
async function readFiles(gl, files) {
  const main = files.find((f) => /\.glb$/i.test(f.name)) ?? files.find((f) => /\.gltf$/i.test(f.name)) ?? files.find((f) => /\.json$/i.test(f.name));
  if (!main) {
    const names = files.map((f) => f.name).join(', ');
    throw new ModelError(`${t(TEXT.none)} ${names}`, { url: names });
  }
  if (/\.json$/i.test(main.name)) return { name: main.name, model: bakeAttributes(parseModel(await main.text(), { url: main.name })) };
  const gltf = await GLTFLoader.load(gl, main.name, { fetch: localFetch(files) });
  const model = bakeGLTF(gltf);
  // Only the baked copy is drawn: the loader's own GL objects go.
  for (const m of gltf.meshes) {
    for (const p of m.primitives) {
      p.geometry.remove();
      p.program.uniforms.tMap.value.remove();
      p.program.remove();
    }
  }
  if (model.triangles === 0) throw new ModelError(`${main.name}: the model has no triangles to draw`, { url: main.name });
  return { name: main.name, model };
}

/**
 * Adds the "Use my own model" control to the page's panel, for `airplane` (loadAirplane's
 * mesh). Pages without a demo frame (no .panel) get nothing.
 * @param {any} gl
 * @param {any} airplane
 */
export function offerOwnModel(gl, airplane) {
  const panel = document.querySelector('.panel');
  if (!panel) return;
  const original = { geometry: airplane.geometry, texture: airplane.program.uniforms.tMap.value };
  const { radius } = boundsOf(original.geometry.attributes.position.data);
  let current = original;
  /** @type {{ name: string, model: import('./own-model-bake.js').BakedModel } | null} */
  let loaded = null;

  /** @type {any} */
  const hook = { state: 'airplane', name: null, message: '', nose: '+z', triangles: 0, radius, error: null };
  const box = el('section', { className: 'own-model' });
  box.dataset.state = 'airplane';
  const heading = box.appendChild(el('h2'));
  heading.id = 'own-model-title';
  box.setAttribute('aria-labelledby', heading.id);
  const row = box.appendChild(el('div', { className: 'own-model-row' }));
  const input = el('input', { type: 'file', multiple: true, accept: ACCEPT, className: 'visually-hidden', id: 'own-model-files' });
  const pick = row.appendChild(el('label', { className: 'own-model-pick', htmlFor: input.id }));
  row.appendChild(input);
  const noseLabel = row.appendChild(el('label', { className: 'own-model-nose' }));
  const noseText = noseLabel.appendChild(el('span'));
  const select = noseLabel.appendChild(el('select'));
  for (const key of Object.keys(NOSE_ROTATIONS)) select.appendChild(el('option', { value: key, textContent: key.replace('-', '−') }));
  const reset = row.appendChild(el('button', { type: 'button', className: 'own-model-reset', hidden: true }));
  const hint = box.appendChild(el('p', { className: 'own-model-hint' }));
  const status = box.appendChild(el('p', { className: 'own-model-status' }));
  status.setAttribute('role', 'status');
  const actions = panel.querySelector('.actions');
  panel.insertBefore(box, actions ? actions.nextSibling : null);

  const say = (kind, text) => {
    status.className = `own-model-status ${kind}`;
    status.textContent = text;
    hook.message = text;
  };
  const describeError = () => `${t(current === original ? TEXT.failed : TEXT.failedKept)} ${hook.error instanceof Error ? hook.error.message : String(hook.error)}`;
  const describeLoaded = () => (loaded ? t(TEXT.loaded)(loaded.name, loaded.model.triangles, loaded.model.skipped) : '');
  const relabel = () => {
    heading.textContent = t(TEXT.title);
    pick.textContent = t(TEXT.choose);
    noseText.textContent = `${t(TEXT.nose)} `;
    reset.textContent = t(TEXT.reset);
    hint.textContent = t(TEXT.hint);
    if (hook.state === 'model') say('ok', describeLoaded());
    if (hook.state === 'error') say('error', describeError());
  };
  relabel();
  new MutationObserver(relabel).observe(document.documentElement, { attributes: true, attributeFilter: ['lang'] });

  /** Every mesh under the scene root that drew `from` draws `to`; every tMap that held the old texture holds the new one. */
  function swap(to) {
    let root = airplane;
    while (root.parent) root = root.parent;
    root.traverse((node) => {
      if (node.geometry === current.geometry) node.geometry = to.geometry;
      const tMap = node.program?.uniforms?.tMap;
      if (tMap && tMap.value === current.texture) tMap.value = to.texture;
    });
    if (current !== original) {
      current.geometry.remove();
      current.texture.remove();
    }
    current = to;
    window.demo?.set?.({}); // draws the next frame
  }

  function show() {
    if (!loaded) return;
    const { position, normal } = placeModel(loaded.model, radius, /** @type {any} */ (select.value));
    const geometry = new Geometry(gl, {
      position: { size: 3, data: position },
      normal: { size: 3, data: normal },
      uv: { size: 2, data: loaded.model.uv },
    });
    const texture = new Texture(gl, { image: loaded.model.atlas, flipY: false, generateMipmaps: false, minFilter: gl.LINEAR });
    swap({ geometry, texture });
    hook.nose = select.value;
  }

  async function use(files) {
    if (files.length === 0) return;
    hook.state = 'loading';
    box.dataset.state = 'loading';
    say('', `${t(TEXT.loading)} ${files.map((f) => f.name).join(', ')}…`);
    try {
      loaded = await readFiles(gl, files);
      show();
      Object.assign(hook, { state: 'model', name: loaded.name, triangles: loaded.model.triangles });
      reset.hidden = false;
      say('ok', describeLoaded());
    } catch (err) {
      // The airplane (or the model shown before) stays.
      Object.assign(hook, { state: 'error', error: err });
      say('error', describeError());
      console.info(err);
    }
    box.dataset.state = hook.state;
    input.value = '';
  }

  input.addEventListener('change', () => use([...(input.files ?? [])]));
  select.addEventListener('change', () => {
    if (loaded) show();
    hook.nose = select.value;
  });
  reset.addEventListener('click', () => {
    loaded = null;
    swap(original);
    Object.assign(hook, { state: 'airplane', name: null, triangles: 0 });
    box.dataset.state = 'airplane';
    reset.hidden = true;
    say('', '');
  });

  const stage = document.querySelector('.stage');
  stage?.addEventListener('dragover', (e) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    stage.classList.add('own-model-drop');
  });
  stage?.addEventListener('dragleave', () => stage.classList.remove('own-model-drop'));
  stage?.addEventListener('drop', (e) => {
    stage.classList.remove('own-model-drop');
    if (!e.dataTransfer?.files.length) return;
    e.preventDefault();
    use([...e.dataTransfer.files]);
  });

  if (window.demo) window.demo.ownModel = hook;
}
