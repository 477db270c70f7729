import type { ShaderPair } from './format';

// THE integration point for src/course/guard/ (loop guards and source size limits for the
// student's shaders, written on its own branch): every piece of student code passes through
// here before the grader compiles it. Until the guard is merged it passes the code through
// unchanged; merging it means calling the guard here, and nowhere else.

export type Guarded = { ok: true; code: ShaderPair } | { ok: false; message: string };

export function guardStudentCode(code: ShaderPair): Guarded {
  return { ok: true, code };
}
