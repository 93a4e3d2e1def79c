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
