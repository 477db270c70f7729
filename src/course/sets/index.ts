import type { Exercise, ExerciseSet } from '../format';
import { validateExercise, validateSet } from '../validate';
import lecture from './lecture.json';
import { inLectureOrder } from './sections';

// The built-in course: lecture.json, and every exercise file of extra/ (one exercise object
// per file), checked by the same validation as a teacher's file and put in the lecture's
// order. A fault in these files is the repository's: it throws, naming the field.

const extraFiles = import.meta.glob('./extra/*.json', { eager: true, import: 'default' }) as Record<string, unknown>;

function builtIn(): ExerciseSet {
  const base = validateSet(lecture);
  if (!base.ok) throw new Error(`src/course/sets/lecture.json: ${base.errors.join('; ')}`);
  const extra: Exercise[] = Object.keys(extraFiles)
    .sort()
    .map((file) => validateExercise(extraFiles[file], `src/course/sets/${file.slice(2)}`));
  const all = inLectureOrder([...base.value.exercises, ...extra]);
  const seen = new Set<string>();
  for (const e of all) {
    if (seen.has(e.id)) throw new Error(`built-in course: two exercises have the id "${e.id}"`);
    seen.add(e.id);
  }
  return { ...base.value, exercises: all };
}

/** The built-in set's key in progress, results and the grader's cache. */
export const BUILT_IN_KEY = 'built-in';
export const BUILT_IN: ExerciseSet = builtIn();
