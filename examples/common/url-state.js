// The demo's parameters where they enter from outside: the URL hash (read at start, kept up
// to date, followed when the reader edits it) and demo.set (checked, with errors that name
// the parameter). The pure hash <-> state conversion is state.js.
import { defaults, coerce, parseHash, formatHash } from './state.js';

/**
 * The state a page starts in: the defaults, then what the URL hash sets. A shared link
 * goes through the same adjustment as any other change (`beforeSet`, e.g. time pauses).
 * @param {Record<string, any>} schema
 * @param {((partial: any, state: any) => void) | undefined} beforeSet
 * @returns {{ state: Record<string, any>, rejected: string[] }}
 */
export function initialState(schema, beforeSet) {
  const state = defaults(schema);
  const { values, rejected } = parseHash(schema, location.hash);
  beforeSet?.(values, state);
  Object.assign(state, values);
  return { state, rejected };
}

/**
 * Checks a partial state given to demo.set: known, writable parameters with usable values.
 * @param {Record<string, any>} schema
 * @param {Record<string, any> | null | undefined} partial
 * @returns {Record<string, any>} the values coerced to their types and ranges
 */
export function checkPartial(schema, partial) {
  const clean = {};
  for (const [key, value] of Object.entries(partial || {})) {
    // Own parameters only: "constructor" or "__proto__" are names of every object, not parameters.
    const spec = Object.prototype.hasOwnProperty.call(schema, key) ? schema[key] : undefined;
    if (!spec) throw new Error(`demo.set: unknown parameter "${key}"; known: ${Object.keys(schema).join(', ')}`);
    if (spec.readonly) throw new Error(`demo.set: parameter "${key}" is read-only`);
    const v = coerce(spec, value);
    if (v === undefined) throw new Error(`demo.set: bad value ${JSON.stringify(value)} for "${key}"`);
    clean[key] = v;
  }
  return clean;
}

/** The writable parameters at their defaults ("reset all"). */
export function writableDefaults(schema) {
  const d = {};
  for (const [key, spec] of Object.entries(schema)) if (!spec.readonly) d[key] = spec.default;
  return d;
}

/**
 * Keeps the URL hash equal to the state (replaceState, no history entry per slider step)
 * and hands a hash the reader typed to `onEdit`.
 * @param {Record<string, any>} schema
 * @param {Record<string, any>} state
 * @param {(values: Record<string, any>) => void} onEdit
 * @returns {{ write: () => void }}
 */
export function syncHash(schema, state, onEdit) {
  let lastHash = '';
  window.addEventListener('hashchange', () => {
    if (location.hash === lastHash) return;
    onEdit(parseHash(schema, location.hash).values);
    lastHash = location.hash;
  });
  return {
    write() {
      const h = formatHash(schema, state);
      if (h === lastHash) return;
      lastHash = h;
      history.replaceState(null, '', h);
    },
  };
}
