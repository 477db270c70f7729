import type { Schema } from '../../../params/schema';
import { EXERCISES } from './data';
import { SHARE_MAX_LENGTH } from './shareLink';

/** The Exercises page's URL state: which exercise, and (in a shared link) the code. */
export const EXERCISES_SCHEMA = {
  ex: { type: 'enum', values: EXERCISES.map((e) => e.id), default: EXERCISES[0].id, doc: 'The exercise shown.' },
  code: {
    type: 'text',
    default: '',
    maxLength: SHARE_MAX_LENGTH,
    doc: "A shared student's code for that exercise (written by the page's Share button: a version, then the compressed shaders).",
  },
} as const satisfies Schema;
