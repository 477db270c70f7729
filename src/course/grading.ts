import { compare, distinctColours, type Difference, type Picture } from './compare';
import type { ShaderPair } from './format';
import { finish, type CompileFailure, type Graded, type Grader, type Steps } from './grader';
import { guardStudentCode } from './guardHook';
import { brokenRules, unsetUniforms } from './source';
import { judge, PASS_P99, type Verdict, type VerdictInput } from './verdict';

export type Outcome =
  | { kind: 'error'; failure: CompileFailure; warnings: string[] }
  /** The code was not run (the guard refused it), or the set's own target cannot be drawn. */
  | { kind: 'refused'; message: string }
  | { kind: 'verdict'; verdict: Verdict; pictures: Picture[]; diffs: Difference[] };

/** One colour over the whole object (two stripes' colours are not "flat"). */
const flatPictures = (pictures: Picture[]) => pictures.every((p) => distinctColours(p, 2) <= 1);

/** The target's pictures, or why the set's exercise cannot be graded (its solution does not compile). */
export type Target = { ok: true; pictures: Picture[] } | { ok: false; message: string };
export function targetOf(grader: Grader, g: Graded): Target {
  return finish(targetSteps(grader, g));
}

export function* targetSteps(grader: Grader, g: Graded): Steps<Target> {
  const t = yield* grader.targetSteps(g);
  if (t.ok) return t;
  if ('tooLong' in t) return { ok: false, message: `exercise ${g.ex.id}: its solution cannot be the target: ${t.tooLong}` };
  const d = t.failure.diagnostics[0];
  return { ok: false, message: `exercise ${g.ex.id}: its solution's ${t.failure.stage} shader does not compile${d ? ` (line ${d.line}: ${d.message})` : `: ${t.failure.log}`}, so it cannot be the target` };
}

/**
 * Grades code for an exercise: the set's rules on the source, then the code drawn in every
 * view against the target; when it fails, also against every known mistake's rendering, so
 * the verdict can name the mistake it is.
 */
export function grade(grader: Grader, g: Graded, submitted: ShaderPair): Outcome {
  return finish(gradeSteps(grader, g, submitted));
}

/** grade in steps (paced() runs them a task each on the page). */
export function* gradeSteps(grader: Grader, g: Graded, submitted: ShaderPair): Steps<Outcome> {
  const guarded = guardStudentCode(submitted);
  if (!guarded.ok) return { kind: 'refused', message: guarded.message };
  const code = guarded.code;
  const { ex } = g;
  const warnings = unsetUniforms(code, ex.views);
  const r = yield* grader.shaderSteps(ex, code);
  if (!r.ok) return 'tooLong' in r ? { kind: 'refused', message: r.tooLong } : { kind: 'error', failure: r.failure, warnings };
  yield;
  const targets = yield* targetSteps(grader, g);
  if (!targets.ok) return { kind: 'refused', message: targets.message };
  const diffs = r.pictures.map((p, i) => compare(p, targets.pictures[i]));
  const rules = brokenRules(ex.rules, code);
  const looksRight = diffs.every((d) => d.p99 <= PASS_P99);
  // the mistakes are drawn only when they can be named: a wrong picture, or a right one that breaks a rule
  const mistakes: VerdictInput['mistakes'][number][] = [];
  if (!looksRight || rules.length)
    for (const m of ex.mistakes) {
      yield;
      const known = yield* grader.knownSteps(g, `mistake:${m.id}`, m.code);
      if (known.ok) mistakes.push({ id: m.id, message: m.message, diffs: r.pictures.map((p, i) => compare(p, known.pictures[i])) });
    }
  const verdict = judge({ labels: ex.views.map((v) => v.label), target: diffs, mistakes, flat: flatPictures(r.pictures) && !flatPictures(targets.pictures), rules, warnings });
  return { kind: 'verdict', verdict, pictures: r.pictures, diffs };
}
