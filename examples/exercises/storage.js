// The student's code of each exercise and the exercises solved, kept in localStorage across
// reloads; and the "share my code" link, which carries the code in the URL hash. Storage may
// be missing, disabled (access throws) or full (setItem throws): then the code lasts for this
// visit only, the page says so once (onProblem), and nothing else changes.
const CODE_KEY = (id) => `gyrogl.exercises.code.${id}`;
const SOLVED_KEY = 'gyrogl.exercises.solved';

/** The longest code a link or the storage carries, in characters. */
export const MAX_CODE = 4000;

/**
 * The code as a link can carry it, or null: a string of at most MAX_CODE characters with no
 * control characters but tab, newline and carriage return.
 * @param {unknown} text
 * @returns {string | null}
 */
export function validCode(text) {
  if (typeof text !== 'string' || text.length === 0 || text.length > MAX_CODE) return null;
  // eslint-disable-next-line no-control-regex
  return /[\u0000-\u0008\u000b\u000c\u000e-\u001f\u007f]/.test(text) ? null : text;
}

/**
 * @param {(kind: 'read' | 'write') => void} onProblem called at the first failure only
 */
export function createStore(onProblem) {
  let said = false;
  const problem = (kind) => {
    if (!said) onProblem(kind);
    said = true;
  };
  const memory = new Map();
  const get = (key) => {
    try {
      return localStorage.getItem(key);
    } catch {
      problem('read');
      return null;
    }
  };
  const put = (key, value) => {
    try {
      localStorage.setItem(key, value);
    } catch {
      problem('write');
    }
  };
  let solved = new Set();
  try {
    const list = JSON.parse(get(SOLVED_KEY) ?? '[]');
    if (Array.isArray(list)) solved = new Set(list.filter((id) => typeof id === 'string' && id.length < 80).slice(0, 100));
  } catch {
    /* damaged: start afresh */
  }
  return {
    /** The saved code of exercise `id`, or null. */
    code(id) {
      return memory.get(id) ?? validCode(get(CODE_KEY(id)));
    },
    saveCode(id, text) {
      memory.set(id, text);
      put(CODE_KEY(id), text);
    },
    forget(id) {
      memory.delete(id);
      try {
        localStorage.removeItem(CODE_KEY(id));
      } catch {
        problem('write');
      }
    },
    isSolved: (id) => solved.has(id),
    solve(id) {
      if (solved.has(id)) return;
      solved.add(id);
      put(SOLVED_KEY, JSON.stringify([...solved]));
    },
  };
}
