// Where a JSON text goes wrong, for error messages that name the line and column: JSON.parse
// says what is wrong, but not every engine says where.

/**
 * Line and column (both 1-based) of character offset `pos` in `text`.
 * @param {string} text
 * @param {number} pos
 * @returns {{ line: number, column: number }}
 */
export function lineColumn(text, pos) {
  let line = 1;
  let lineStart = 0;
  const end = Math.min(pos, text.length);
  for (let i = 0; i < end; i++) {
    if (text.charCodeAt(i) === 10) {
      line++;
      lineStart = i + 1;
    }
  }
  return { line, column: end - lineStart + 1 };
}

/**
 * Offset of the first JSON syntax error in `s` (s.length when the text ends too early), or
 * -1 when there is none. Engines word their messages differently and not all give a
 * position, so the location is found here. Iterative, so deep nesting cannot overflow.
 * @param {string} s
 * @returns {number}
 */
export function syntaxErrorOffset(s) {
  const n = s.length;
  let i = 0;
  const stack = [];
  const skipSpace = () => {
    for (; i < n; i++) {
      const c = s.charCodeAt(i);
      if (c !== 32 && c !== 9 && c !== 10 && c !== 13) break;
    }
  };
  const isDigit = (k) => k < n && s.charCodeAt(k) >= 48 && s.charCodeAt(k) <= 57;
  // Each reader advances i past a valid token and returns true, or leaves i at the error.
  const readString = () => {
    if (s[i] !== '"') return false;
    for (i++; i < n; i++) {
      const c = s.charCodeAt(i);
      if (c === 34) {
        i++;
        return true;
      }
      if (c < 0x20) return false;
      if (c === 92) {
        i++;
        if (i >= n) return false;
        if (s[i] === 'u') {
          for (let k = 0; k < 4; k++) {
            i++;
            if (!/[0-9a-fA-F]/.test(s[i] ?? '')) return false;
          }
        } else if (!'"\\/bfnrt'.includes(s[i])) return false;
      }
    }
    return false;
  };
  const readNumber = () => {
    if (s[i] === '-') i++;
    if (s[i] === '0') i++;
    else if (isDigit(i)) while (isDigit(i)) i++;
    else return false;
    if (s[i] === '.') {
      i++;
      if (!isDigit(i)) return false;
      while (isDigit(i)) i++;
    }
    if (s[i] === 'e' || s[i] === 'E') {
      i++;
      if (s[i] === '+' || s[i] === '-') i++;
      if (!isDigit(i)) return false;
      while (isDigit(i)) i++;
    }
    return true;
  };
  const readKey = () => {
    skipSpace();
    if (!readString()) return false;
    skipSpace();
    if (s[i] !== ':') return false;
    i++;
    return true;
  };
  for (;;) {
    // A value is expected at i.
    skipSpace();
    if (i >= n) return n;
    const c = s[i];
    if (c === '{' || c === '[') {
      i++;
      skipSpace();
      if (s[i] === (c === '{' ? '}' : ']')) {
        i++;
      } else {
        stack.push(c);
        if (c === '{' && !readKey()) return i;
        continue;
      }
    } else if (c === '"') {
      if (!readString()) return i;
    } else if (c === '-' || isDigit(i)) {
      if (!readNumber()) return i;
    } else {
      const word = ['true', 'false', 'null'].find((w) => s.startsWith(w, i));
      if (!word) {
        // A literal cut short by the end of the text counts as truncation.
        const rest = s.slice(i);
        return ['true', 'false', 'null'].some((w) => w.startsWith(rest)) ? n : i;
      }
      i += word.length;
    }
    // After a value: separators and closing brackets.
    for (;;) {
      skipSpace();
      if (stack.length === 0) return i < n ? i : -1;
      if (i >= n) return n;
      const top = stack[stack.length - 1];
      if (s[i] === ',') {
        i++;
        if (top === '{' && !readKey()) return i;
        break;
      }
      if (s[i] !== (top === '{' ? '}' : ']')) return i;
      i++;
      stack.pop();
    }
  }
}

/**
 * Where JSON.parse fails on `text`, as words for an error message: " at line L, column C
 * (offset O)", " at the end of the text (…; is the file truncated?)", or '' when no position
 * is found.
 * @param {string} text
 * @returns {string}
 */
export function whereJsonFails(text) {
  const pos = syntaxErrorOffset(text);
  if (pos >= text.length) {
    const { line, column } = lineColumn(text, text.length);
    return ` at the end of the text (line ${line}, column ${column}; is the file truncated?)`;
  }
  if (pos < 0) return '';
  const { line, column } = lineColumn(text, pos);
  return ` at line ${line}, column ${column} (offset ${pos})`;
}
