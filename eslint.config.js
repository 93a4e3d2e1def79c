import js from '@eslint/js';
import globals from 'globals';

// Data must never become code or markup: these are the sinks the project bans everywhere.
const noCodeFromData = {
  'no-eval': 'error',
  'no-implied-eval': 'error',
  'no-new-func': 'error',
  'no-script-url': 'error',
  'no-restricted-properties': [
    'error',
    { property: 'innerHTML', message: 'Build DOM nodes or use textContent instead of innerHTML.' },
    { property: 'outerHTML', message: 'Build DOM nodes instead of outerHTML.' },
    { property: 'insertAdjacentHTML', message: 'Build DOM nodes instead of insertAdjacentHTML.' },
    { object: 'document', property: 'writeln', message: 'document.writeln is banned.' },
    { property: 'srcdoc', message: 'srcdoc parses HTML; build DOM nodes instead.' },
    { property: 'createContextualFragment', message: 'createContextualFragment parses HTML; build DOM nodes instead.' },
    { property: 'setHTMLUnsafe', message: 'setHTMLUnsafe parses HTML; build DOM nodes instead.' },
    { property: 'parseHTMLUnsafe', message: 'parseHTMLUnsafe parses HTML; build DOM nodes instead.' },
  ],
  'no-restricted-syntax': [
    'error',
    {
      selector: "AssignmentExpression[left.property.name='innerHTML']",
      message: 'Assigning innerHTML is banned; use textContent or DOM nodes.',
    },
    {
      selector: "AssignmentExpression[left.property.name='outerHTML']",
      message: 'Assigning outerHTML is banned.',
    },
    { selector: "CallExpression[callee.property.name='write'][callee.object.name='document']", message: 'document.write is banned.' },
    {
      selector: "CallExpression[callee.property.name='setAttribute'][arguments.0.value=/^on/i]",
      message: 'Inline event-handler attributes are banned; use addEventListener.',
    },
  ],
};

export default [
  { ignores: ['node_modules/', 'dist/', 'types/', 'build/', 'coverage/', 'test/.results/'] },
  js.configs.recommended,
  {
    languageOptions: {
      ecmaVersion: 2024,
      sourceType: 'module',
      globals: { ...globals.browser, ...globals.node },
    },
    rules: {
      ...noCodeFromData,
      'no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    files: ['**/*.cjs'],
    languageOptions: { sourceType: 'commonjs' },
  },
];
