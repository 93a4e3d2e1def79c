// The demo pages' state logic under fuzz, in Node: every page of the gallery
// (examples/common/pages.js) is imported with the demo frame replaced by a stub that keeps the
// page's definition, so its own schema and `beforeSet` run here exactly as the page runs them
// (demo.js: checkPartial, then beforeSet, then the state takes the partial). Per page:
// - STATES random demo.set partials drawn from the schema (in range, at its ends, on and off
//   the step, out of range so that they must be clamped, huge values where there is no
//   maximum, hostile strings for text parameters): nothing throws for a value of the right
//   type, and every parameter stays of its type, finite and in its range;
// - after each step the state goes through the URL (formatHash, then parseHash) and comes
//   back equal, with nothing rejected;
// - HASHES random hostile URL hashes (junk keys, read-only keys, junk values, huge numbers,
//   percent-escapes, prototype names): parseHash never throws, rejects exactly what a reader
//   of state.js's contract would reject, and what it keeps is in range;
// - demo.set with unknown or read-only names, prototype names included, throws an Error
//   naming the parameter.
// The browser side (test/browser/demos.test.js) then drives each loaded page with fewer,
// chosen states and real mouse drags, checking the picture and the matrices.
// A failure names the page, the step and the seed; change SEED to explore other sequences.
import { describe, it, expect, vi } from 'vitest';
import { PAGES } from '../../examples/common/pages.js';
import { checkPartial } from '../../examples/common/url-state.js';
import { defaults, parseHash, formatHash } from '../../examples/common/state.js';
import { rng } from '../rng.js';

const STATES = 5000;
const HASHES = 3000;
const SEED = 0x6a09e667;

const captured = vi.hoisted(() => ({ def: null }));
vi.mock('../../examples/common/demo.js', () => ({
  startDemo: (def) => {
    captured.def = def;
    return {};
  },
  showNotice: () => {},
}));

/** The page's definition, as its main.js hands it to startDemo. */
async function definitionOf(name) {
  captured.def = null;
  vi.resetModules();
  try {
    await import(`../../examples/${name}/main.js`);
  } catch (err) {
    // A page that builds more of its DOM after startDemo (the exercises page) has handed over
    // its definition by then; there is no document in Node for the rest.
    if (!captured.def || !(err instanceof ReferenceError && /\bdocument\b/.test(err.message))) throw err;
  }
  if (!captured.def) throw new Error(`examples/${name}/main.js did not call startDemo`);
  return captured.def;
}

const HOSTILE_TEXT = ['', 'x', '[]', 'null', '[{"q":[0,0,0,1]}]', '{"__proto__":{"polluted":1}}', '[{"q":[0,0,0,0]}]', '['.repeat(5000), 'ǅ\u0000\u{1F600}'];

/** A value of the parameter's type, anywhere a slider, a link or a script could put it. */
function valueFor(spec, rand) {
  const pick = (list) => list[Math.floor(rand() * list.length)];
  if (spec.type === 'boolean') return rand() < 0.5;
  if (spec.type === 'select') return pick(spec.options);
  if (spec.type === 'text') return pick(HOSTILE_TEXT);
  const lo = spec.min ?? -1e3;
  const hi = spec.max ?? lo + 1e4;
  const step = spec.step ?? 1;
  const r = rand();
  if (r < 0.4) return lo + rand() * (hi - lo);
  if (r < 0.5) return lo;
  if (r < 0.6) return hi;
  if (r < 0.7) return lo + Math.round((rand() * (hi - lo)) / step) * step;
  if (r < 0.78) return pick([-90, 90, 180, -180, 0, -0, 45, 1e-9, -1e-300, 5e-324]);
  if (r < 0.84) return spec.max === undefined ? pick([1e6, 1e9, 1e12, 1e300]) : hi + pick([1e-9, 1, 1e6, 1e300]);
  if (r < 0.9) return lo - pick([1e-9, 1, 1e6, 1e300]);
  if (r < 0.95) return String(lo + rand() * (hi - lo)); // a number as text, as a slider box gives it
  return pick([0.5, 1.5, -0.5]) * step + lo;
}

/** Every parameter of the state is of its type and inside its range; returns what is not. */
function outOfSchema(schema, state) {
  const bad = [];
  for (const [k, spec] of Object.entries(schema)) {
    const v = state[k];
    if (spec.type === 'number') {
      if (!(typeof v === 'number' && Number.isFinite(v) && v >= (spec.min ?? -Infinity) && v <= (spec.max ?? Infinity)))
        bad.push(`${k} = ${v}`);
    } else if (spec.type === 'boolean') {
      if (typeof v !== 'boolean') bad.push(`${k} = ${v}`);
    } else if (spec.type === 'select') {
      if (!spec.options.includes(v)) bad.push(`${k} = ${v}`);
    } else if (spec.type === 'text') {
      if (typeof v !== 'string' || v.length > (spec.maxLength ?? Infinity)) bad.push(`${k} = ${String(v).slice(0, 40)}`);
    }
  }
  return bad;
}

/** What the URL keeps of a number: state.js writes six decimals. */
const closeForUrl = (a, b) => Math.abs(a - b) <= 5e-7 * Math.max(1, Math.abs(b) * 1e-9);

/**
 * state.js's contract for one raw hash value, written out here: a number parameter takes any
 * non-blank text that reads as a finite number (then clamped); a boolean takes true/false/1/0;
 * a select one of its options; a text parameter any string up to its maximum length.
 */
function acceptable(spec, raw) {
  if (spec.type === 'number') return raw.trim() !== '' && Number.isFinite(Number(raw));
  if (spec.type === 'boolean') return ['true', 'false', '1', '0'].includes(raw);
  if (spec.type === 'select') return spec.options.includes(raw);
  if (spec.type === 'text') return raw.length <= (spec.maxLength ?? Infinity);
  return false;
}

const JUNK_KEYS = ['__proto__', 'constructor', 'toString', 'hasOwnProperty', 'x', '', 'ALPHA', 'alpha ', '%E4%B8%AD'];
const JUNK_VALUES = ['', ' ', 'NaN', 'Infinity', '-Infinity', '1e309', '-1e309', '1e308', '0x10', '1_000', '  12  ', '%zz', '%', '中', 'true', 'false', '1', '0', 'maybe', '[]', '-0', '.5', '5.', '1e-400'];

describe.each(PAGES.map((p, i) => [p.name, i]))('demo page %s: state logic under fuzz', (name, pageIndex) => {
  it(`${STATES} random demo.set partials stay in range and survive the URL`, async () => {
    const def = await definitionOf(name);
    const schema = def.params;
    const writable = Object.keys(schema).filter((k) => !schema[k].readonly);
    expect(writable.length).toBeGreaterThan(0);
    const seed = SEED + pageIndex;
    const rand = rng(seed);
    const state = defaults(schema);
    expect(outOfSchema(schema, state), 'defaults').toEqual([]);
    for (let i = 0; i < STATES; i++) {
      const raw = {};
      for (const k of writable) if (rand() < 0.4) raw[k] = valueFor(schema[k], rand);
      const where = `${name}, seed ${seed}, step ${i}: set(${JSON.stringify(raw).slice(0, 200)})`;
      let partial;
      try {
        partial = checkPartial(schema, raw);
      } catch (err) {
        throw new Error(`${where} threw: ${err.message}`);
      }
      def.beforeSet?.(partial, state);
      Object.assign(state, partial);
      const bad = outOfSchema(schema, state);
      if (bad.length) throw new Error(`${where} left ${bad.join(', ')}`);
      // The link of this state brings the same state back.
      const { values, rejected } = parseHash(schema, formatHash(schema, state));
      if (rejected.length) throw new Error(`${where}: its link was rejected in ${rejected.join(', ')}`);
      for (const k of writable) {
        const same = typeof state[k] === 'number' ? closeForUrl(values[k], state[k]) : values[k] === state[k];
        if (!same) throw new Error(`${where}: ${k} = ${state[k]} came back from its link as ${values[k]}`);
      }
    }
  });

  it(`${HASHES} hostile URL hashes: nothing throws, exactly the bad parts are rejected`, async () => {
    const def = await definitionOf(name);
    const schema = def.params;
    const keys = Object.keys(schema);
    const seed = SEED ^ ((pageIndex + 1) * 0x9e3779b9);
    const rand = rng(seed);
    const pick = (list) => list[Math.floor(rand() * list.length)];
    for (let i = 0; i < HASHES; i++) {
      const pairs = [];
      const n = 1 + Math.floor(rand() * 5);
      for (let j = 0; j < n; j++) {
        const key = rand() < 0.7 ? pick(keys) : pick(JUNK_KEYS);
        const spec = schema[key];
        let value;
        if (spec && rand() < 0.5) value = String(valueFor(spec, rand));
        else value = pick(JUNK_VALUES);
        pairs.push([key, value]);
      }
      const hash = '#' + pairs.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join('&');
      const where = `${name}, seed ${seed}, hash ${i}: ${hash.slice(0, 200)}`;
      let parsed;
      try {
        parsed = parseHash(schema, hash);
      } catch (err) {
        throw new Error(`${where} threw: ${err.message}`);
      }
      // The last value of a key is the one that counts (URLSearchParams order, later wins).
      const wantRejected = [];
      const wantKept = new Set();
      for (const [k, v] of pairs) {
        const spec = Object.prototype.hasOwnProperty.call(schema, k) ? schema[k] : undefined;
        if (!spec || spec.readonly || !acceptable(spec, v)) wantRejected.push(k);
        else wantKept.add(k);
      }
      expect(parsed.rejected, where).toEqual(wantRejected);
      for (const k of Object.keys(parsed.values)) expect(wantKept.has(k), `${where}: kept ${k}`).toBe(true);
      expect(Object.getPrototypeOf(parsed.values), where).toBe(Object.prototype);
      const bad = outOfSchema(
        Object.fromEntries(Object.keys(parsed.values).map((k) => [k, schema[k]])),
        parsed.values,
      );
      if (bad.length) throw new Error(`${where} kept ${bad.join(', ')}`);
    }
    expect({}.polluted).toBeUndefined();
  });

  it('demo.set names an unknown or read-only parameter in its Error', async () => {
    const def = await definitionOf(name);
    const schema = def.params;
    for (const key of ['__proto__', 'constructor', 'toString', 'hasOwnProperty', 'nope']) {
      const partial = JSON.parse(`{${JSON.stringify(key)}: 1}`);
      expect(() => checkPartial(schema, partial), key).toThrow(new RegExp(`unknown parameter "${key}"`));
    }
    for (const [key, spec] of Object.entries(schema)) {
      if (spec.readonly) expect(() => checkPartial(schema, { [key]: spec.default })).toThrow(new RegExp(`"${key}" is read-only`));
      else if (spec.type === 'number') expect(() => checkPartial(schema, { [key]: 'abc' })).toThrow(new RegExp(`"${key}"`));
    }
  });
});
