// Data must never become code or markup. Three checks:
// 1. the project's ESLint config (eslint.config.js) fires on snippets that use each banned
//    sink (innerHTML, outerHTML, insertAdjacentHTML, eval in its forms, new Function,
//    string timers, document.write), so the rule is real;
// 2. linting src/ and examples/ with that config reports none of those rules;
// 3. an independent grep over the code tokens (comments excluded) of every .js file in src/
//    and examples/, and over the HTML pages, for those sinks and a few the lint config does
//    not cover (writeln, srcdoc, createContextualFragment, setHTMLUnsafe, on* attributes,
//    javascript: URLs, inline scripts and handlers, which the CSP would also block).
import { describe, it, expect } from 'vitest';
import { ESLint, Linter } from 'eslint';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const eslint = new ESLint({ cwd: ROOT });
const SINK_RULES = new Set([
  'no-eval',
  'no-implied-eval',
  'no-new-func',
  'no-restricted-properties',
  'no-restricted-syntax',
]);

/** Rule ids the project config reports for `code`, linted as if it were a file in src/. */
async function firing(code, file = 'src/extras/snippet.js') {
  const [result] = await eslint.lintText(code, { filePath: join(ROOT, file) });
  expect(result.fatalErrorCount, JSON.stringify(result.messages)).toBe(0);
  return result.messages.map((m) => m.ruleId);
}

/** Every file under `dir` (relative to the project) whose name ends with one of `exts`. */
function walk(dir, exts) {
  const out = [];
  for (const name of readdirSync(join(ROOT, dir))) {
    const path = join(ROOT, dir, name);
    if (statSync(path).isDirectory()) out.push(...walk(relative(ROOT, path), exts));
    else if (exts.some((e) => name.endsWith(e))) out.push(relative(ROOT, path));
  }
  return out;
}

describe('the lint rule fires on every banned sink', () => {
  const snippets = [
    [
      'assigning innerHTML',
      'const box = document.body;\nbox.innerHTML = location.hash;\n',
      'no-restricted-properties',
    ],
    ['appending to innerHTML', 'document.body.innerHTML += location.hash;\n', 'no-restricted-syntax'],
    [
      'innerHTML by a computed name',
      "document.body['innerHTML'] = location.hash;\n",
      'no-restricted-properties',
    ],
    [
      'innerHTML destructured',
      'const { innerHTML } = document.body;\nconsole.log(innerHTML);\n',
      'no-restricted-properties',
    ],
    ['assigning outerHTML', 'document.body.outerHTML = location.hash;\n', 'no-restricted-properties'],
    [
      'insertAdjacentHTML',
      "document.body.insertAdjacentHTML('beforeend', location.hash);\n",
      'no-restricted-properties',
    ],
    ['eval', 'eval(location.hash);\n', 'no-eval'],
    ['window.eval', 'window.eval(location.hash);\n', 'no-eval'],
    ['globalThis.eval', 'globalThis.eval(location.hash);\n', 'no-eval'],
    ['indirect eval', '(0, eval)(location.hash);\n', 'no-eval'],
    ['new Function', "const f = new Function('a', 'return a');\nf(1);\n", 'no-new-func'],
    ['Function called without new', "Function('return 1')();\n", 'no-new-func'],
    ['setTimeout with a string', "setTimeout('console.log(1)', 10);\n", 'no-implied-eval'],
    ['document.write', 'document.write(location.hash);\n', 'no-restricted-syntax'],
  ];
  for (const [what, code, rule] of snippets) {
    it(what, async () => {
      const rules = await firing(code);
      expect(rules).toContain(rule);
    });
  }

  it('applies to examples/ and test pages too, not only src/', async () => {
    for (const file of [
      'examples/euler/snippet.js',
      'examples/common/snippet.js',
      'test/browser/pages/snippet.js',
    ]) {
      expect(await firing('document.body.innerHTML = location.hash;\n', file), file).toContain(
        'no-restricted-properties',
      );
      expect(await firing('eval(location.hash);\n', file), file).toContain('no-eval');
    }
  });

  it('does not fire on the safe equivalents', async () => {
    const safe = [
      "const p = document.createElement('p');",
      'p.textContent = location.hash;',
      'document.body.replaceChildren(p);',
      "setTimeout(() => console.log('later'), 10);",
      "const fn = (a) => a + 1;\nconsole.log(fn(1), JSON.parse('[1]'));",
    ].join('\n');
    const rules = await firing(safe + '\n');
    expect(rules.filter((r) => SINK_RULES.has(r))).toEqual([]);
  });
});

describe('the code base has none of the sinks', () => {
  // Lints the whole code base: a minute or more on a loaded 2-core machine.
  it(
    'linting src/ and examples/ with the project config reports no sink rule',
    { timeout: 300_000 },
    async () => {
      const results = await eslint.lintFiles(['src', 'examples']);
      expect(results.length).toBeGreaterThan(20);
      const hits = results.flatMap((r) =>
        r.messages
          .filter((m) => SINK_RULES.has(m.ruleId ?? ''))
          .map((m) => `${relative(ROOT, r.filePath)}:${m.line}: ${m.ruleId}: ${m.message}`),
      );
      expect(hits).toEqual([]);
    },
  );

  // Names that turn strings into code or markup. Matched against identifier and string tokens
  // only, so the comments that say "never innerHTML" do not count.
  const SINK_NAMES = new Set([
    'innerHTML',
    'outerHTML',
    'insertAdjacentHTML',
    'eval',
    'Function',
    'write',
    'writeln',
    'srcdoc',
    'createContextualFragment',
    'setHTMLUnsafe',
    'parseHTMLUnsafe',
  ]);
  const linter = new Linter({ configType: 'flat' });

  /** Sink uses among the code tokens of JavaScript `text` (named `file` in the findings). */
  function sinksIn(file, text = readFileSync(join(ROOT, file), 'utf8')) {
    const messages = linter.verify(text, {
      languageOptions: { ecmaVersion: 'latest', sourceType: 'module' },
    });
    expect(
      messages.filter((m) => m.fatal),
      file,
    ).toEqual([]);
    const tokens = linter.getSourceCode().ast.tokens;
    const found = [];
    tokens.forEach((tok, i) => {
      const prev = tokens[i - 1];
      const next = tokens[i + 1];
      const where = `${file}:${tok.loc.start.line}`;
      if (tok.type === 'Identifier' && SINK_NAMES.has(tok.value)) {
        // `write` is only a sink as document.write; `Function` only when called or constructed.
        if (tok.value === 'write' || tok.value === 'writeln') {
          const obj = tokens[i - 2];
          if (!(prev?.value === '.' && obj?.value === 'document')) return;
        }
        if (tok.value === 'Function' && next?.value !== '(') return;
        found.push(`${where}: ${tok.value}`);
      }
      if (tok.type === 'String' || tok.type === 'Template') {
        const s = tok.value;
        if (/\b(innerHTML|outerHTML|insertAdjacentHTML|srcdoc)\b/.test(s)) found.push(`${where}: ${s}`);
        if (/^['"`]\s*javascript:/i.test(s)) found.push(`${where}: javascript: URL ${s}`);
        // setAttribute('onclick', ...) makes an inline handler from a string.
        if (
          /^['"`]on[a-z]+['"`]$/i.test(s) &&
          prev?.value === '(' &&
          tokens[i - 2]?.value === 'setAttribute'
        ) {
          found.push(`${where}: setAttribute(${s})`);
        }
      }
    });
    return found;
  }

  it('the grep finds each sink in a known-bad text, and ignores comments', () => {
    const bad = [
      '// innerHTML, eval(x) and document.write in a comment are fine',
      'const a = document.body;',
      'a.innerHTML = "x";',
      'document.writeln("y");',
      'a.setAttribute("onclick", "go()");',
      'const f = Function("return 1");',
      'a.href = "javascript:void 0";',
      "a['srcdoc'] = '<b>';",
      'document.createRange().createContextualFragment("<i>");',
      'const write = (s) => s; write("fine: not document.write");',
    ].join('\n');
    expect(sinksIn('bad.js', bad)).toEqual([
      'bad.js:3: innerHTML',
      'bad.js:4: writeln',
      'bad.js:5: setAttribute("onclick")',
      'bad.js:6: Function',
      'bad.js:7: javascript: URL "javascript:void 0"',
      "bad.js:8: 'srcdoc'",
      'bad.js:9: createContextualFragment',
    ]);
  });

  const jsFiles = [...walk('src', ['.js']), ...walk('examples', ['.js'])];

  it('every .js file of src/ and examples/ is free of sinks (token grep)', () => {
    expect(jsFiles.length).toBeGreaterThan(20);
    const found = jsFiles.flatMap((file) => sinksIn(file));
    expect(found).toEqual([]);
  });

  it('the HTML pages have no inline scripts, inline handlers or javascript: URLs', () => {
    const pages = walk('examples', ['.html']);
    expect(pages.length).toBeGreaterThanOrEqual(8);
    for (const file of pages) {
      const html = readFileSync(join(ROOT, file), 'utf8');
      for (const tag of html.match(/<script\b[^>]*>/gi) ?? []) {
        // Only module scripts loaded from a file: the CSP (script-src 'self') allows nothing else.
        expect(tag, file).toMatch(/\bsrc=/);
      }
      expect(html, file).not.toMatch(/<script\b[^>]*>(?!\s*<\/script>)/i);
      expect(html, file).not.toMatch(/\son[a-z]+\s*=/i);
      expect(html, file).not.toMatch(/javascript:/i);
    }
  });
});
