import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { ExerciseSet } from '../../src/course/format';
import { inLectureOrder } from '../../src/course/sets/sections';
import { parseSet, validateExercise, type Validated } from '../../src/course/validate';
import { REPO_ROOT } from '../browser/server';

// The built-in course as the lab assembles it (src/course/sets/index.ts, which Node cannot
// load: it uses Vite's import.meta.glob): lecture.json, then each exercise file of extra/,
// in the lecture's order. `npm run cli -- exercises check built-in` checks it whole.

export function builtInSet(): Validated<ExerciseSet> {
  const dir = join(REPO_ROOT, 'src/course/sets');
  const base = parseSet(readFileSync(join(dir, 'lecture.json'), 'utf8'));
  if (!base.ok) return { ok: false, errors: base.errors.map((e) => `lecture.json: ${e}`) };
  const extraDir = join(dir, 'extra');
  const files = existsSync(extraDir) ? readdirSync(extraDir).filter((f) => f.endsWith('.json')).sort() : [];
  const errors: string[] = [];
  const extra = files.flatMap((f) => {
    try {
      return [validateExercise(JSON.parse(readFileSync(join(extraDir, f), 'utf8')), `extra/${f}`)];
    } catch (e) {
      errors.push(e instanceof SyntaxError ? `extra/${f}: not valid JSON: ${e.message}` : (e as Error).message);
      return [];
    }
  });
  if (errors.length) return { ok: false, errors };
  return { ok: true, value: { ...base.value, exercises: inLectureOrder([...base.value.exercises, ...extra]) } };
}
