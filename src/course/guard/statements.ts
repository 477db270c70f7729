import type { Token } from './tokens';

/** A statement the guard cannot find the end of: the loop it belongs to is left as written. */
export class GuardParseError extends Error {
  constructor(
    message: string,
    readonly line: number,
  ) {
    super(message);
  }
}

const OPEN: Record<string, string> = { '(': ')', '{': '}', '[': ']' };

/** Index of the token that closes the bracket at `open`. */
export function matching(tokens: Token[], open: number): number {
  const stack: string[] = [];
  for (let i = open; i < tokens.length; i++) {
    const t = tokens[i].text;
    if (t in OPEN) stack.push(OPEN[t]);
    else if (t === ')' || t === '}' || t === ']') {
      if (stack.pop() !== t) throw new GuardParseError(`an unmatched '${t}'`, tokens[i].line);
      if (stack.length === 0) return i;
    }
  }
  throw new GuardParseError(`a '${tokens[open].text}' that is never closed`, tokens[open].line);
}

const expect = (tokens: Token[], i: number, text: string): number => {
  if (tokens[i]?.text !== text) throw new GuardParseError(`'${text}' expected`, tokens[Math.min(i, tokens.length - 1)]?.line ?? 1);
  return i;
};

/**
 * Index of the last token of the statement that starts at token `i` (GLSL ES 3.00: a
 * compound statement, a loop, an if/else, a switch, or anything up to its `;` outside
 * brackets, which covers declarations and a struct declared in a function).
 */
export function statementEnd(tokens: Token[], i: number): number {
  const t = tokens[i];
  if (!t) throw new GuardParseError('a statement expected', tokens[tokens.length - 1]?.line ?? 1);
  switch (t.text) {
    case '{':
      return matching(tokens, i);
    case 'for':
    case 'while':
      return statementEnd(tokens, matching(tokens, expect(tokens, i + 1, '(')) + 1);
    case 'do': {
      const body = statementEnd(tokens, i + 1);
      const close = matching(tokens, expect(tokens, expect(tokens, body + 1, 'while') + 1, '('));
      return expect(tokens, close + 1, ';');
    }
    case 'if': {
      const then = statementEnd(tokens, matching(tokens, expect(tokens, i + 1, '(')) + 1);
      return tokens[then + 1]?.text === 'else' ? statementEnd(tokens, then + 2) : then;
    }
    case 'switch':
      return matching(tokens, expect(tokens, matching(tokens, expect(tokens, i + 1, '(')) + 1, '{'));
    default:
      for (let k = i; k < tokens.length; k++) {
        const x = tokens[k].text;
        if (x === ';') return k;
        if (x in OPEN) k = matching(tokens, k);
        else if (x === '}' || x === ')' || x === ']') throw new GuardParseError(`an unexpected '${x}'`, tokens[k].line);
      }
      throw new GuardParseError("a statement without its ';'", t.line);
  }
}
