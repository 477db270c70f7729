// A GLSL token scanner for the loop guard: just enough of the language to find loops and
// the extent of statements. Comments and preprocessor lines are skipped as whitespace (the
// guard leaves them alone), but two kinds of directive are remembered: three's
// `#pragma unroll_loop_start` (the `for` after it is unrolled by three's regex, which a
// rewritten loop would no longer match) and a `#define` whose body holds a loop keyword (a
// loop the guard cannot reach).

export interface Token {
  text: string;
  /** Offsets in the source: [start, end). */
  start: number;
  end: number;
  /** 1-based line of the token's start. */
  line: number;
  /** The token follows `#pragma unroll_loop_start` (three unrolls the loop it opens). */
  unrolled?: boolean;
}

export interface Scan {
  tokens: Token[];
  /** Lines of `#define`s whose body holds `for`, `while` or `do`. */
  loopMacros: number[];
}

const LOOP_WORD = /\b(?:for|while|do)\b/;
const WORD = /[A-Za-z_][A-Za-z0-9_]*/y;
const NUMBER = /0[xX][0-9a-fA-F]+[uU]?|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[uUfF]?/y;

/** The tokens of `source`, with each token's line. Never throws: an unknown character is its own token. */
export function scan(source: string): Scan {
  const tokens: Token[] = [];
  const loopMacros: number[] = [];
  let i = 0;
  let line = 1;
  let lineStart = true; // only whitespace since the last newline: a `#` here opens a directive
  let unrollNext = false;
  const n = source.length;
  while (i < n) {
    const c = source[i];
    if (c === '\n') {
      line++;
      lineStart = true;
      i++;
    } else if (c === ' ' || c === '\t' || c === '\r' || c === '\f' || c === '\v') i++;
    else if (c === '/' && source[i + 1] === '/') {
      while (i < n && source[i] !== '\n') i++;
    } else if (c === '/' && source[i + 1] === '*') {
      const close = source.indexOf('*/', i + 2);
      const stop = close < 0 ? n : close + 2;
      for (let k = i; k < stop; k++) if (source[k] === '\n') line++;
      i = stop;
    } else if (c === '#' && lineStart) {
      // A directive runs to the end of the line, continued by a backslash.
      const first = line;
      let j = i;
      while (j < n && !(source[j] === '\n' && source[j - 1] !== '\\')) {
        if (source[j] === '\n') line++;
        j++;
      }
      const directive = source.slice(i, j);
      if (/^#\s*pragma\s+unroll_loop_start/.test(directive)) unrollNext = true;
      if (/^#\s*define\b/.test(directive) && LOOP_WORD.test(directive.replace(/\/\/.*$|\/\*[\s\S]*?\*\//gm, ''))) loopMacros.push(first);
      i = j;
    } else {
      lineStart = false;
      WORD.lastIndex = i;
      NUMBER.lastIndex = i;
      const m = /[0-9.]/.test(c) && NUMBER.exec(source) ? NUMBER : WORD.exec(source) ? WORD : null;
      const end = m ? m.lastIndex : i + 1;
      const t: Token = { text: source.slice(i, end), start: i, end, line };
      if (unrollNext && t.text === 'for') t.unrolled = true;
      unrollNext = false;
      tokens.push(t);
      i = end;
    }
  }
  return { tokens, loopMacros };
}
