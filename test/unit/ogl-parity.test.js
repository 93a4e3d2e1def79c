// docs/differences-from-ogl.md's table of OGL 1.0.11's exports against gyrogl's: it lists
// exactly OGL's exports (read from node_modules/ogl/src/index.js), in OGL's order; what it
// calls same or different is exported by gyrogl and what it calls absent is not; its counts,
// its intro and the README's claim say the same numbers; and every difference it cites by
// number is in the doc's tables of deliberate differences.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import * as gyrogl from '../../src/index.js';

const require = createRequire(import.meta.url);
const oglIndex = readFileSync(require.resolve('ogl/src/index.js'), 'utf8');
const OGL_EXPORTS = [...oglIndex.matchAll(/^export \{ (\w+) \} from /gm)].map((m) => m[1]);
const doc = readFileSync(new URL('../../docs/differences-from-ogl.md', import.meta.url), 'utf8');
const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');

const section = doc.slice(doc.indexOf("## OGL's exports in gyrogl"), doc.indexOf('# Deliberate differences'));
const rows = [...section.matchAll(/^\| (\w+) \| ([^|]*?) \|(.*)\|$/gm)]
  .filter((m) => m[1] !== 'OGL')
  .map(([, name, status, how]) => ({ name, status, how: how.trim() }));
const count = (status) => rows.filter((r) => r.status === status).length;

describe("the table of OGL's exports", () => {
  it('lists exactly the exports of OGL 1.0.11, in its order', () => {
    expect(OGL_EXPORTS.length).toBe(50);
    expect(rows.map((r) => r.name)).toEqual(OGL_EXPORTS);
  });

  it('marks each row same, different (saying how) or absent', () => {
    for (const r of rows) {
      expect(['same', 'different', 'absent'], r.name).toContain(r.status);
      if (r.status === 'different') expect(r.how.length, `${r.name} says how`).toBeGreaterThan(20);
    }
  });

  it('calls same or different only what gyrogl exports, and absent only what it does not', () => {
    for (const r of rows) {
      const exported = typeof gyrogl[r.name] === 'function';
      expect(exported, `${r.name} is ${r.status}`).toBe(r.status !== 'absent');
    }
  });

  it('gives the counts that the rows add up to, in the doc and in the README', () => {
    const [same, different, absent] = [count('same'), count('different'), count('absent')];
    expect(same + different + absent).toBe(OGL_EXPORTS.length);
    expect(doc).toContain(
      `Counts: **${same} same**, **${different} different**, **${absent} absent** (of ${OGL_EXPORTS.length}).`,
    );
    expect(doc).toContain(`${absent} of OGL's ${OGL_EXPORTS.length} exports are not in gyrogl`);
    const claim = readme.replace(/\s+/g, ' ');
    expect(claim).toContain(
      `${same + different} of OGL's ${OGL_EXPORTS.length} exports are in gyrogl (${same} the same, ${different} with deliberate, tested differences) and ${absent} are not`,
    );
    expect(claim).toContain(
      `OGL code that uses only the ${same + different} runs with its import line changed`,
    );
  });

  it('cites only differences that the doc lists', () => {
    const listed = new Set([...doc.matchAll(/^\| (\d+) \|/gm)].map((m) => Number(m[1])));
    const cited = rows
      .flatMap((r) => [...r.how.matchAll(/#(\d+)(?:–#(\d+))?/g)])
      .flatMap((m) => {
        const from = Number(m[1]);
        const to = m[2] ? Number(m[2]) : from;
        return Array.from({ length: to - from + 1 }, (_, k) => from + k);
      });
    expect(cited.length).toBeGreaterThan(10);
    expect(cited.filter((n) => !listed.has(n))).toEqual([]);
    // Every row marked different cites at least one numbered difference, or says what differs.
    for (const r of rows.filter((row) => row.status === 'different'))
      expect(r.how, r.name).toMatch(/#\d+|instead of|adds/);
  });
});
