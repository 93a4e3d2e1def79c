/**
 * document.createElement with properties assigned (no HTML strings anywhere).
 * @param {string} tag
 * @param {Record<string, any>} [props]
 */
export function el(tag, props = {}) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) node[k] = v;
  return node;
}

/** The page's root element: the `#app` div, created in the body (index.html holds only a title and a script). */
export function appRoot() {
  return document.getElementById('app') ?? document.body.appendChild(el('div', { id: 'app' }));
}
