import type { ExerciseSet } from './format';
import { Grader, type Graded } from './grader';
import { grade, targetOf } from './grading';

// A teacher's check of a whole set, as `npm run cli -- exercises check` runs it: per exercise
// the solution must pass, and the starter and every mistake must fail; each mistake must also
// be recognised as itself (its own message shown), or a student who makes it is told
// something else.

export interface CheckLine {
  exercise: string;
  /** "solution", "starter" or "mistake <id>". */
  what: string;
  ok: boolean;
  /** What grading said, in a line. */
  said: string;
}

export function checkSet(set: ExerciseSet, setKey = 'check'): CheckLine[] {
  const grader = new Grader();
  try {
    return set.exercises.flatMap((ex) => {
      const g: Graded = { setKey, ex };
      const t = targetOf(grader, g);
      if (!t.ok) return [{ exercise: ex.id, what: 'target', ok: false, said: t.message }];
      const line = (what: string, code: typeof ex.solution, wantPass: boolean, wantMessage?: string): CheckLine => {
        const o = grade(grader, g, code);
        if (o.kind === 'refused') return { exercise: ex.id, what, ok: false, said: o.message };
        if (o.kind === 'error') {
          const d = o.failure.diagnostics[0];
          return { exercise: ex.id, what, ok: false, said: `does not compile (${o.failure.stage}${d ? ` line ${d.line}: ${d.message}` : `: ${o.failure.log}`})` };
        }
        const v = o.verdict;
        const told = v.diagnosis.join(' / ') || '(no diagnosis)';
        if (wantPass) return { exercise: ex.id, what, ok: v.pass, said: v.pass ? `passes: ${v.summary}` : `FAILS but must pass: ${v.summary}; ${told}` };
        if (v.pass) return { exercise: ex.id, what, ok: false, said: `PASSES but must fail: ${v.summary} (no view tells it from the target)` };
        if (wantMessage !== undefined && !v.diagnosis.includes(wantMessage)) return { exercise: ex.id, what, ok: false, said: `fails, but the student is told something else: ${told}` };
        return { exercise: ex.id, what, ok: true, said: `fails: ${told}` };
      };
      return [line('solution', ex.solution, true), line('starter', ex.starter, false), ...ex.mistakes.map((m) => line(`mistake ${m.id}`, m.code, false, m.message))];
    });
  } finally {
    grader.dispose();
  }
}
