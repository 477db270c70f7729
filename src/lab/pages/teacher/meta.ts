import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'teacher',
  title: 'Teacher',
  order: 10,
  description:
    "A teacher's view of the class: load the result files the students exported from the Exercises page and see, exercise by exercise, who passed, who failed and who has not tried, with the number of attempts.",
};
