// Demo parameters <-> URL hash ("#alpha=30&beta=90&gamma=0"), pure and DOM-free so it is
// testable in Node. A schema describes every parameter:
//   { alpha: { type: 'number', min: -180, max: 180, step: 1, default: 0 },
//     order: { type: 'select', options: ['YXZ', ...], default: 'YXZ' },
//     playing: { type: 'boolean', default: true },
//     dof: { type: 'number', readonly: true, default: 3 },
//     set: { type: 'text', default: '' } }
// A text parameter has no lil-gui control; the page reads and checks it (e.g. a shared list).
// Read-only parameters are reported in the state but never read from the hash.

/**
 * The default state of a schema.
 * @param {Record<string, any>} schema
 * @returns {Record<string, any>}
 */
export function defaults(schema) {
  const out = {};
  for (const [key, spec] of Object.entries(schema)) out[key] = spec.default;
  return out;
}

/**
 * Coerces one value to its parameter's type and range. Returns undefined when the value
 * cannot be used (unknown option, non-number), so callers keep the previous value.
 * @param {any} spec
 * @param {any} value
 */
export function coerce(spec, value) {
  if (spec.type === 'number') {
    const n = typeof value === 'number' ? value : typeof value === 'string' && value.trim() !== '' ? Number(value) : NaN;
    if (!Number.isFinite(n)) return undefined;
    let v = n;
    if (spec.min !== undefined && v < spec.min) v = spec.min;
    if (spec.max !== undefined && v > spec.max) v = spec.max;
    return v;
  }
  if (spec.type === 'boolean') {
    if (value === true || value === 'true' || value === '1' || value === 1) return true;
    if (value === false || value === 'false' || value === '0' || value === 0) return false;
    return undefined;
  }
  if (spec.type === 'select') return spec.options.includes(value) ? value : undefined;
  if (spec.type === 'text') return typeof value === 'string' && value.length <= (spec.maxLength ?? Infinity) ? value : undefined;
  return undefined;
}

/**
 * Reads a URL hash into a partial state; unknown keys and bad values are dropped and
 * reported in `rejected` (so a page can say which part of a shared link was ignored).
 * @param {Record<string, any>} schema
 * @param {string} hash e.g. "#alpha=30&beta=90"
 * @returns {{ values: Record<string, any>, rejected: string[] }}
 */
export function parseHash(schema, hash) {
  const values = {};
  const rejected = [];
  const params = new URLSearchParams(String(hash || '').replace(/^#/, ''));
  for (const [key, raw] of params) {
    const spec = Object.prototype.hasOwnProperty.call(schema, key) ? schema[key] : undefined;
    if (!spec || spec.readonly) {
      rejected.push(key);
      continue;
    }
    const v = coerce(spec, raw);
    if (v === undefined) rejected.push(key);
    else values[key] = v;
  }
  return { values, rejected };
}

/**
 * Writes a state as a URL hash, writable parameters only, numbers without float noise.
 * @param {Record<string, any>} schema
 * @param {Record<string, any>} state
 * @returns {string} e.g. "#alpha=30&beta=90&gamma=0"
 */
export function formatHash(schema, state) {
  const parts = [];
  for (const [key, spec] of Object.entries(schema)) {
    if (spec.readonly) continue;
    let v = state[key];
    if (spec.type === 'number') v = roundForUrl(v);
    parts.push(`${encodeURIComponent(key)}=${encodeURIComponent(String(v))}`);
  }
  return '#' + parts.join('&');
}

function roundForUrl(v) {
  // Six significant decimals are far below a slider step and keep links short.
  const r = Math.round(v * 1e6) / 1e6;
  return Object.is(r, -0) ? 0 : r;
}
