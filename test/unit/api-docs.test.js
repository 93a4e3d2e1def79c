// The API reference (TypeDoc over the JSDoc, typedoc.json; built into dist/api/ by
// `npm run build`): converted and validated here as `npm run api` does, without writing HTML.
// It must cover every export of 'gyrogl' and 'gyrogl/math', each with documentation (TypeDoc's
// notDocumented validation, shown to catch an undocumented export on a fixture), and its
// citations of the notes must become links to sections that exist on the Notes page.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ReflectionKind } from 'typedoc';
import { buildApi } from '../../scripts/typedoc/api.js';
import { rewritePage, notesHref } from '../../scripts/typedoc/plugin.js';
import { renderNotes } from '../../scripts/notes-markdown.js';
import * as gyrogl from '../../src/index.js';
import * as gyroglMath from '../../src/math/index.js';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
// The exports that exist only as types (JSDoc typedefs re-exported by src/index.js).
const MATH_TYPE_EXPORTS = ['EulerSequence'];
const TYPE_EXPORTS = ['GLContext', 'MeshOptions', 'ProgramOptions', 'RendererOptions', 'RaycastHit', ...MATH_TYPE_EXPORTS];

let api;
beforeAll(async () => {
  api = await buildApi();
}, 120_000);

const moduleNamed = (name) => api.project.children.find((m) => m.name === name);

describe('the API reference', () => {
  it('converts and validates without a warning: every export documented, every link resolved', () => {
    expect(api.project).toBeDefined();
    expect(api.warnings).toEqual([]);
  });

  it('has the two entries, gyrogl/math and gyrogl, each with exactly the package exports', () => {
    expect(api.project.children.map((m) => m.name).sort()).toEqual(['gyrogl', 'gyrogl/math']);
    const names = (m) => m.children.map((c) => c.name).sort();
    expect(names(moduleNamed('gyrogl/math'))).toEqual([...Object.keys(gyroglMath), ...MATH_TYPE_EXPORTS].sort());
    expect(names(moduleNamed('gyrogl'))).toEqual([...Object.keys(gyrogl), ...TYPE_EXPORTS].sort());
  });

  it("documents every class's methods, and leaves out the internal _ members", () => {
    const classes = api.project.getReflectionsByKind(ReflectionKind.Class);
    expect(classes.length).toBeGreaterThan(30);
    for (const cls of classes) {
      expect(cls.comment?.summary.length, `${cls.name} has an introduction`).toBeGreaterThan(0);
      // src/core and src/extras: a sentence for every method; src/math: a comment (some have
      // only their @returns line).
      const sentences = /^src\/(core|extras)\//.test(cls.sources?.[0]?.fileName ?? '');
      for (const member of cls.children ?? []) {
        expect(member.name.startsWith('_'), `${cls.name}.${member.name}`).toBe(false);
        if (!member.kindOf(ReflectionKind.Method)) continue;
        for (const signature of member.signatures ?? []) {
          const what = `${cls.name}.${member.name} has documentation`;
          expect(signature.comment, what).toBeDefined();
          if (sentences) expect(signature.comment.summary.length, what).toBeGreaterThan(0);
        }
      }
    }
  });

  it('describes every property of the classes and option types of src/core and src/extras', () => {
    const kinds = ReflectionKind.Property | ReflectionKind.Accessor;
    const bare = api.project
      .getReflectionsByKind(kinds)
      .filter((r) => /^src\/(core|extras)\//.test(r.sources?.[0]?.fileName ?? ''))
      .filter((r) => !r.parent?.kindOf(ReflectionKind.TypeLiteral))
      .filter((r) => {
        const comment = r.comment ?? r.getSignature?.comment ?? r.setSignature?.comment;
        return !comment?.summary.some((p) => p.kind !== 'text' || p.text.trim());
      })
      .map((r) => `${r.parent.name}.${r.name} (${r.sources[0].fileName}:${r.sources[0].line})`);
    expect([...new Set(bare)]).toEqual([]);
  });

  it('gives every class of src/core and src/extras an example', () => {
    const ours = api.project
      .getReflectionsByKind(ReflectionKind.Class)
      .filter((c) => /^src\/(core|extras)\//.test(c.sources?.[0]?.fileName ?? ''));
    expect(ours.map((c) => c.name)).toEqual(
      expect.arrayContaining(['Renderer', 'Mesh', 'Raycast', 'Orbit', 'Polyline']),
    );
    const withoutExample = ours.filter((c) => {
      const constructor = c.children?.find((m) => m.kindOf(ReflectionKind.Constructor))?.signatures?.[0];
      return !c.comment?.getTag('@example') && !constructor?.comment?.getTag('@example');
    });
    expect(withoutExample.map((c) => c.name)).toEqual([]);
    for (const name of ['loadModel', 'loadTexture', 'parseModel']) {
      const fn = moduleNamed('gyrogl').getChildByName(name);
      expect(fn.signatures[0].comment.getTag('@example'), name).toBeDefined();
    }
  });
});

describe("TypeDoc's validation", () => {
  it('fails on an export without documentation (the fixture test/fixtures/typedoc/)', async () => {
    // Its typedoc.json extends the project's, with only the entry point and tsconfig changed.
    const { warnings } = await buildApi({ config: join(root, 'test/fixtures/typedoc/typedoc.json') });
    expect(warnings.filter((w) => /does not have any documentation/.test(w))).toEqual([
      expect.stringMatching(
        /^bare \((Function|CallSignature)\), defined in .*undocumented\.js, does not have any documentation$/,
      ),
    ]);
  }, 120_000);
});

describe('citations of the notes', () => {
  it('link to the Notes page from any depth of dist/api/, in text only', () => {
    const html =
      '<p>Rotation (docs/lesson.md#quaternion-matrix), see docs/rotations.md.</p>' +
      '<a href="https://site.gyrogl.invalid/notes/index.html" title="docs/lesson.md#x">Notes</a>' +
      '<a href="#q">docs/lesson.md#axis-angle</a>';
    const out = rewritePage(html, 'classes/gyrogl_math.Quat.html');
    expect(out).toBe(
      '<p>Rotation (<a href="../../notes/index.html#quaternion-matrix">docs/lesson.md#quaternion-matrix</a>), ' +
        'see <a href="../../notes/index.html#notes-rotations">docs/rotations.md</a>.</p>' +
        '<a href="../../notes/index.html" title="docs/lesson.md#x">Notes</a>' +
        '<a href="#q">docs/lesson.md#axis-angle</a>',
    );
    expect(rewritePage('<p>docs/lesson.md#gimbal-lock</p>', 'index.html')).toBe(
      '<p><a href="../notes/index.html#gimbal-lock">docs/lesson.md#gimbal-lock</a></p>',
    );
    expect(notesHref('lesson', undefined)).toBe('notes/index.html#notes-lesson');
  });

  it('name sections that exist on the Notes page (every one cited in src/)', () => {
    const ids = new Set(
      ['lesson', 'rotations'].flatMap(
        (doc) => renderNotes(readFileSync(join(root, `docs/${doc}.md`), 'utf8'), { file: doc }).ids,
      ),
    );
    const files = readdirSync(join(root, 'src'), { recursive: true }).filter((f) => f.endsWith('.js'));
    const cited = new Set();
    for (const file of files)
      for (const m of readFileSync(join(root, 'src', file), 'utf8').matchAll(
        /docs\/(?:lesson|rotations)\.md#([\w-]+)/g,
      ))
        cited.add(m[1]);
    expect(cited.size).toBeGreaterThan(15);
    expect([...cited].filter((id) => !ids.has(id))).toEqual([]);
  });
});
