import type { PageMeta } from './page';

/**
 * The navigation's entries for the Exercises and Teacher pages, whose folders (the course's
 * work) have no meta.ts yet: copied from their index.ts, and test/browser/mount.test.ts fails
 * when the two differ. Once src/lab/pages/<id>/meta.ts exists, its entry here goes.
 */
export const COURSE_PAGES: readonly PageMeta[] = [
  {
    id: 'exercises',
    title: 'Exercises',
    order: 8,
    description:
      'Write the lecture’s shaders yourself, or a teacher’s set of exercises loaded from a file: each is graded over several views, with a heat map of where yours differs and what the mistake looks like, and your results can be exported.',
  },
  {
    id: 'teacher',
    title: 'Teacher',
    order: 10,
    description:
      "A teacher's view of the class: load the result files the students exported from the Exercises page and see, exercise by exercise, who passed, who failed and who has not tried, with the number of attempts.",
  },
];
