import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'exercises',
  title: 'Exercises',
  order: 8,
  description:
    'Write the lecture’s shaders yourself, or a teacher’s set of exercises loaded from a file: each is graded over several views, with a heat map of where yours differs and what the mistake looks like, and your results can be exported.',
};
