import type { ExerciseSet, ShaderPair } from './format';
import { setOf, type Progress } from './progress';

// The file a student hands in: `shading-lab-results.json`. Its shape is the contract with the
// teacher's view (docs/exercises.md, "Results"); keep it exactly.

export const RESULTS_FORMAT = 'shading-lab-results/1';
export const RESULTS_FILE_NAME = 'shading-lab-results.json';

export type ResultStatus = 'pass' | 'fail' | 'untried';
export interface ResultEntry {
  /** The set's key: "built-in", the URL it was fetched from, or "file:<name>". */
  set: string;
  id: string;
  status: ResultStatus;
  /** The code of each attempt graded, oldest first. */
  attempts: ShaderPair[];
}
export interface ResultsFile {
  format: typeof RESULTS_FORMAT;
  exercises: ResultEntry[];
}

/** Every exercise of every set shown, with its status and attempts. */
export function buildResults(sets: readonly { key: string; set: ExerciseSet }[], progress: Progress): ResultsFile {
  const exercises = sets.flatMap(({ key, set }) => {
    const p = setOf(progress, key);
    return set.exercises.map((ex): ResultEntry => {
      const attempts = p.attempts[ex.id] ?? [];
      const status: ResultStatus = p.passed.includes(ex.id) ? 'pass' : attempts.length ? 'fail' : 'untried';
      return { set: key, id: ex.id, status, attempts };
    });
  });
  return { format: RESULTS_FORMAT, exercises };
}
