import type { ShaderPair } from './format';
import { checkSourceSize, guardLoops } from './guard';

// Every piece of code the grader is given passes here first: what the loop guard cannot bound
// (a loop in a #define, a body whose end was not found) and a stage too long to compile
// quickly are refused in words, before anything is compiled. The loops of what passes are
// bounded by the grader itself (Grader.shaderPictures guards both stages).

export type Guarded = { ok: true; code: ShaderPair } | { ok: false; message: string };

export function guardStudentCode(code: ShaderPair): Guarded {
  for (const stage of ['vertex', 'fragment'] as const) {
    const tooLong = checkSourceSize(`The ${stage} shader`, code[stage]);
    if (tooLong) return { ok: false, message: `${tooLong} It was not run.` };
    const r = guardLoops(code[stage]);
    if (r.unguarded.length) return { ok: false, message: `The ${stage} shader was not run: ${r.unguarded.map((u) => u.reason).join('; ')}.` };
  }
  return { ok: true, code };
}
