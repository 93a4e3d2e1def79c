// The challenges solved, kept in localStorage across reloads. Storage may be missing, disabled
// (it throws on access) or full (setItem throws): then progress lasts for this visit only, the
// page says so once, and nothing else changes.
const KEY = 'gyrogl.challenges.solved';
/** A stored list longer than this, or an id longer than this, is not ours: ignored. */
const MAX_IDS = 1000;
const MAX_ID_LENGTH = 80;

/**
 * @param {(problem: 'read' | 'write') => void} onProblem called at the first failure only
 * @returns {{ has: (id: string) => boolean, add: (id: string) => void, ids: () => string[] }}
 */
export function createProgress(onProblem) {
  let said = false;
  const problem = (kind) => {
    if (said) return;
    said = true;
    onProblem(kind);
  };
  const solved = new Set(read(problem));
  return {
    has: (id) => solved.has(id),
    add(id) {
      if (solved.has(id)) return;
      solved.add(id);
      try {
        localStorage.setItem(KEY, JSON.stringify([...solved].slice(-MAX_IDS)));
      } catch {
        problem('write');
      }
    },
    ids: () => [...solved],
  };
}

function read(problem) {
  let text;
  try {
    text = localStorage.getItem(KEY);
  } catch {
    problem('read');
    return [];
  }
  if (text === null) return [];
  try {
    const list = JSON.parse(text);
    if (!Array.isArray(list) || list.length > MAX_IDS) return [];
    return list.filter((id) => typeof id === 'string' && id.length <= MAX_ID_LENGTH);
  } catch {
    return []; // not ours, or damaged: start afresh (the next solve overwrites it)
  }
}
