/**
 * The results a student hands in: what the Exercises page's "Export results" writes and the
 * teacher's view reads. One file per student, per browser:
 *
 *   { "format": "shading-lab-results/1",
 *     "exercises": [ { "set", "id", "status": "pass" | "fail" | "untried",
 *                      "attempts": [ { "code": { "vertex", "fragment" }, "status": "pass" | "fail", "at"? } ] } ] }
 *
 * `set` names the exercise set (its title or URL), `id` the exercise in it; `at` is when the
 * attempt was graded (an ISO 8601 date). A file is refused whole, in words that name the
 * field, its value and what is allowed: a teacher must not read half a student's results as all.
 */

export const RESULTS_FORMAT = 'shading-lab-results/1';
/** The name the Exercises page downloads the file under. */
export const RESULTS_FILE_NAME = 'shading-lab-results.json';

export const EXERCISE_STATUSES = ['pass', 'fail', 'untried'] as const;
export const ATTEMPT_STATUSES = ['pass', 'fail'] as const;
export type ExerciseStatus = (typeof EXERCISE_STATUSES)[number];
export type AttemptStatus = (typeof ATTEMPT_STATUSES)[number];

export interface AttemptResult {
  code: { vertex: string; fragment: string };
  status: AttemptStatus;
  /** When it was graded: an ISO 8601 date. */
  at?: string;
}

export interface ExerciseResult {
  set: string;
  id: string;
  status: ExerciseStatus;
  attempts: AttemptResult[];
}

export interface ResultsFile {
  format: typeof RESULTS_FORMAT;
  exercises: ExerciseResult[];
}

/** A refused results file; `field` is the path of the field at fault ('exercises[2].status'), '' for the file itself. */
export class ResultsFormatError extends Error {
  constructor(
    readonly field: string,
    message: string,
  ) {
    super(field ? `${field}: ${message}` : message);
    this.name = 'ResultsFormatError';
  }
}

/** A value as an error message shows it: short, and always text. */
function shown(v: unknown): string {
  if (v === undefined) return 'nothing';
  const s = typeof v === 'string' ? JSON.stringify(v) : Array.isArray(v) ? 'a list' : v === null ? 'null' : typeof v === 'object' ? 'an object' : String(v);
  return s.length > 60 ? `${s.slice(0, 57)}…` : s;
}

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

function text(o: Record<string, unknown>, key: string, path: string, nonEmpty: boolean): string {
  const v = o[key];
  if (typeof v !== 'string') throw new ResultsFormatError(`${path}.${key}`, `got ${shown(v)}; allowed: a string`);
  if (nonEmpty && !v.trim()) throw new ResultsFormatError(`${path}.${key}`, 'got an empty string; allowed: a non-empty string');
  return v;
}

function oneOf<T extends string>(o: Record<string, unknown>, key: string, path: string, allowed: readonly T[]): T {
  const v = o[key];
  if (typeof v !== 'string' || !allowed.includes(v as T)) throw new ResultsFormatError(`${path}.${key}`, `got ${shown(v)}; allowed: one of ${allowed.map((a) => `"${a}"`).join(', ')}`);
  return v as T;
}

function attempt(v: unknown, path: string): AttemptResult {
  if (!isObject(v)) throw new ResultsFormatError(path, `got ${shown(v)}; allowed: an object { code, status, at? }`);
  const code = v.code;
  if (!isObject(code)) throw new ResultsFormatError(`${path}.code`, `got ${shown(code)}; allowed: an object { vertex, fragment }`);
  const out: AttemptResult = {
    code: { vertex: text(code, 'vertex', `${path}.code`, false), fragment: text(code, 'fragment', `${path}.code`, false) },
    status: oneOf(v, 'status', path, ATTEMPT_STATUSES),
  };
  if (v.at !== undefined) {
    const at = text(v, 'at', path, true);
    if (Number.isNaN(Date.parse(at))) throw new ResultsFormatError(`${path}.at`, `got ${shown(at)}; allowed: a date (ISO 8601, e.g. "2026-12-21T23:10:00Z")`);
    out.at = at;
  }
  return out;
}

function exercise(v: unknown, path: string): ExerciseResult {
  if (!isObject(v)) throw new ResultsFormatError(path, `got ${shown(v)}; allowed: an object { set, id, status, attempts }`);
  const status = oneOf(v, 'status', path, EXERCISE_STATUSES);
  if (!Array.isArray(v.attempts)) throw new ResultsFormatError(`${path}.attempts`, `got ${shown(v.attempts)}; allowed: a list of attempts (empty when untried)`);
  const attempts = v.attempts.map((a, i) => attempt(a, `${path}.attempts[${i}]`));
  if (status === 'untried' && attempts.length) throw new ResultsFormatError(`${path}.status`, `got "untried" with ${attempts.length} attempt(s); allowed: "untried" only with no attempts`);
  return { set: text(v, 'set', path, true), id: text(v, 'id', path, true), status, attempts };
}

/** Checks a parsed results file; throws ResultsFormatError naming the first field at fault. */
export function validateResults(v: unknown): ResultsFile {
  if (!isObject(v)) throw new ResultsFormatError('', `a results file is a JSON object; got ${shown(v)}`);
  if (v.format !== RESULTS_FORMAT) throw new ResultsFormatError('format', `got ${shown(v.format)}; allowed: "${RESULTS_FORMAT}"`);
  if (!Array.isArray(v.exercises)) throw new ResultsFormatError('exercises', `got ${shown(v.exercises)}; allowed: a list of exercise results`);
  const seen = new Map<string, number>();
  const exercises = v.exercises.map((e, i) => {
    const r = exercise(e, `exercises[${i}]`);
    const key = JSON.stringify([r.set, r.id]);
    const first = seen.get(key);
    if (first !== undefined) throw new ResultsFormatError(`exercises[${i}]`, `repeats set ${shown(r.set)}, id ${shown(r.id)} of exercises[${first}]; allowed: each exercise once`);
    seen.set(key, i);
    return r;
  });
  return { format: RESULTS_FORMAT, exercises };
}

/** Parses and checks the text of a results file. */
export function parseResults(json: string): ResultsFile {
  let v: unknown;
  try {
    v = JSON.parse(json);
  } catch (e) {
    throw new ResultsFormatError('', `not JSON (${(e as Error).message})`);
  }
  return validateResults(v);
}
