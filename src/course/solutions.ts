import type { ExerciseSet } from './format';
import type { Grader } from './grader';

/**
 * Each exercise's solution that does not compile, as a fault of the file (path, line,
 * message): a set with one is refused on loading, before a student meets it.
 */
export function solutionFaults(grader: Grader, set: ExerciseSet, setKey: string): string[] {
  return set.exercises.flatMap((_, i) => solutionFault(grader, set, setKey, i));
}

/** solutionFaults with a pause between exercises (a task each), so that a long set keeps the page answering while it is checked. */
export async function solutionFaultsPaced(grader: Grader, set: ExerciseSet, setKey: string, pause = () => new Promise<void>((r) => setTimeout(r, 0))): Promise<string[]> {
  const faults: string[] = [];
  for (let i = 0; i < set.exercises.length; i++) {
    if (i > 0) await pause();
    faults.push(...solutionFault(grader, set, setKey, i));
  }
  return faults;
}

function solutionFault(grader: Grader, set: ExerciseSet, setKey: string, i: number): string[] {
  const ex = set.exercises[i];
  const r = grader.knownPictures({ setKey, ex }, 'solution', ex.solution);
  if (r.ok) return [];
  if ('tooLong' in r) return [`exercises[${i}].solution was not run to the end: ${r.tooLong}`];
  const d = r.failure.diagnostics[0];
  const where = r.failure.stage === 'link' ? 'does not link' : `.${r.failure.stage} does not compile`;
  return [`exercises[${i}].solution${where}${d ? ` (line ${d.line}: ${d.message})` : `: ${r.failure.log}`}`];
}
