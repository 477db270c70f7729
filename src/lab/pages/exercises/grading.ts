import { compare, distinctColours, type Difference, type Picture } from './compare';
import type { CompileFailure, Grader } from './grader';
import type { Exercise, ShaderPair } from './types';
import { judge, PASS_P99, type Verdict } from './verdict';

export type Outcome = { kind: 'error'; failure: CompileFailure } | { kind: 'verdict'; verdict: Verdict; pictures: Picture[]; diffs: Difference[] };

const flatPictures = (pictures: Picture[]) => pictures.every((p) => distinctColours(p, 3) <= 2);

/**
 * Grades code for an exercise: drawn in every view against the target; when it fails, also
 * against every known mistake's rendering, so the verdict can name the mistake it is.
 */
export function grade(grader: Grader, ex: Exercise, code: ShaderPair): Outcome {
  const r = grader.shaderPictures(ex, code);
  if (!r.ok) return { kind: 'error', failure: r.failure };
  const targets = grader.targetPictures(ex);
  const diffs = r.pictures.map((p, i) => compare(p, targets[i]));
  const pass = diffs.every((d) => d.p99 <= PASS_P99);
  const mistakes = pass
    ? []
    : ex.mistakes.map((m) => {
        const pictures = grader.mistakePictures(ex, m.id, m.code)!;
        return { id: m.id, message: m.message, diffs: r.pictures.map((p, i) => compare(p, pictures[i])) };
      });
  const verdict = judge({ labels: ex.views.map((v) => v.label), target: diffs, mistakes, flat: flatPictures(r.pictures) && !flatPictures(targets) });
  return { kind: 'verdict', verdict, pictures: r.pictures, diffs };
}
