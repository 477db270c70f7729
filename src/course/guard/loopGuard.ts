import { GuardParseError, matching, statementEnd } from './statements';
import { scan, type Token } from './tokens';

/** The statement put first in every loop body: one counter per shader invocation, shared by all its loops. */
export const GUARD_STEP = 'if (++sl_guardN > SL_GUARD_BUDGET) break;';
/** What `discard;` becomes: while the check draws, the invocation goes on to report its counter. */
export const GUARD_DISCARD = '{ if (!slGuardCheck) discard; }';

export interface Unguarded {
  line: number;
  /** In words: which loop and why the guard could not rewrite it. */
  reason: string;
}

export interface LoopRewrite {
  /** The source with every loop guarded: the same lines, each line's text longer. */
  text: string;
  /** Loops guarded (already guarded ones included). */
  loops: number;
  /** The line of each guarded loop's keyword, in order. */
  lines: number[];
  /** Loops left as written (a body whose end was not found, a loop in a macro); empty when all are bounded. */
  unguarded: Unguarded[];
  /** `main` was renamed `sl_main` (a definition at file scope was found). */
  mainRenamed: boolean;
}

interface Edit {
  pos: number;
  text: string;
  /** The edit replaces the source from pos to here (else it inserts at pos). */
  to?: number;
  /** Closing braces at one position: the inner loop's (later body start) first. */
  close?: number;
}

const LOOPS = new Set(['for', 'while', 'do']);

/** The edits that guard the loop whose keyword is token `i`; throws GuardParseError. */
function guardLoop(source: string, tokens: Token[], i: number, tails: Set<number>): Edit[] {
  const kind = tokens[i].text;
  if (kind !== 'do' && tokens[i + 1]?.text !== '(') throw new GuardParseError(`'(' expected after '${kind}'`, tokens[i].line);
  const bodyStart = kind === 'do' ? i + 1 : matching(tokens, i + 1) + 1;
  const bodyEnd = statementEnd(tokens, bodyStart);
  if (kind === 'do') {
    statementEnd(tokens, i); // the tail `while (…);` is there
    tails.add(bodyEnd + 1);
  }
  const body = tokens[bodyStart];
  if (body.text === '{') {
    const next = tokens[bodyStart + 1];
    return next && source.startsWith(GUARD_STEP, next.start) ? [] : [{ pos: body.end, text: ` ${GUARD_STEP}` }];
  }
  return [
    { pos: body.start, text: `{ ${GUARD_STEP} ` },
    { pos: tokens[bodyEnd].end, text: ' }', close: bodyStart },
  ];
}

const isGuardedDiscard = (tokens: Token[], i: number) => tokens[i - 1]?.text === ')' && tokens[i - 2]?.text === 'slGuardCheck';

/** The edits that rename the file-scope `void main(` to `sl_main`. */
function renameMain(tokens: Token[]): Edit[] {
  let depth = 0;
  const found: Token[] = [];
  tokens.forEach((t, i) => {
    if (t.text === '{') depth++;
    else if (t.text === '}') depth--;
    else if (depth === 0 && t.text === 'main' && tokens[i - 1]?.text === 'void' && tokens[i + 1]?.text === '(') found.push(t);
  });
  return found.length === 1 ? [{ pos: found[0].start, text: 'sl_' }] : [];
}

/**
 * Puts GUARD_STEP first in the body of every `for`, `while` and `do … while` of `source`
 * (a body without braces gets them), makes `discard;` GUARD_DISCARD and renames `main`.
 * Every insertion is inside a line, so each line keeps its number: the driver's errors stay
 * at the user's lines. Comments and preprocessor lines are left alone; so is the `for` after
 * `#pragma unroll_loop_start` (three unrolls it into straight code with a constant count).
 * Running it on its own output changes nothing.
 */
export function guardLoops(source: string): LoopRewrite {
  const { tokens, loopMacros } = scan(source);
  const edits: Edit[] = [];
  const unguarded: Unguarded[] = loopMacros.map((line) => ({ line, reason: `line ${line}: a #define holds a loop, which the loop guard cannot reach; write the loop in the code itself` }));
  const tails = new Set<number>();
  const lines: number[] = [];
  tokens.forEach((t, i) => {
    if (t.text === 'discard' && tokens[i + 1]?.text === ';' && !isGuardedDiscard(tokens, i)) {
      edits.push({ pos: t.start, to: tokens[i + 1].end, text: GUARD_DISCARD });
      return;
    }
    if (!LOOPS.has(t.text) || tails.has(i) || t.unrolled) return;
    try {
      edits.push(...guardLoop(source, tokens, i, tails));
      lines.push(t.line);
    } catch (e) {
      if (!(e instanceof GuardParseError)) throw e;
      unguarded.push({ line: t.line, reason: `line ${t.line}: the ${t.text} loop was not guarded (${e.message} at line ${e.line})` });
    }
  });
  const main = renameMain(tokens);
  return { text: applyEdits(source, [...edits, ...main]), loops: lines.length, lines, unguarded, mainRenamed: main.length > 0 };
}

/** The source with the edits made; at one position: closing braces (inner first), then insertions, then a replacement. */
function applyEdits(source: string, edits: Edit[]): string {
  const rank = (e: Edit) => (e.close !== undefined ? 0 : e.to === undefined ? 1 : 2);
  const sorted = edits
    .map((e, k) => ({ ...e, k }))
    .sort((a, b) => a.pos - b.pos || rank(a) - rank(b) || (b.close ?? 0) - (a.close ?? 0) || a.k - b.k);
  let out = '';
  let at = 0;
  for (const e of sorted) {
    out += source.slice(at, e.pos) + e.text;
    at = e.to ?? e.pos;
  }
  return out + source.slice(at);
}
