import type { Schema } from '../../../params/schema';
import { BUILT_IN } from '../../../course/sets';
import { SHARE_MAX_LENGTH } from './shareLink';

/** The Exercises page's URL state: which exercise, a teacher's set to fetch, and (in a shared link) the code. */
export const EXERCISES_SCHEMA = {
  ex: { type: 'text', default: BUILT_IN.exercises[0].id, maxLength: 64, doc: "The exercise shown (its id, in the built-in course or in the set loaded)." },
  set: { type: 'text', default: '', maxLength: 2000, doc: "A teacher's exercise set to fetch and show: a URL, relative to the lab or absolute (docs/exercises.md)." },
  code: {
    type: 'text',
    default: '',
    maxLength: SHARE_MAX_LENGTH,
    doc: "A shared student's code for that exercise (written by the page's Share button: a version, then the compressed shaders).",
  },
} as const satisfies Schema;
