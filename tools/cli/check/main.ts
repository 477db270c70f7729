// The browser half of `npm run cli -- exercises check`: grades a validated set with the
// course's own grader (src/course), the one the Exercises page uses, and hands back a report.
import { checkSet } from '../../../src/course/checkSet';
import type { ExerciseSet } from '../../../src/course/format';

declare global {
  interface Window {
    checkExerciseSet(set: ExerciseSet): ReturnType<typeof checkSet>;
  }
}

window.checkExerciseSet = (set) => checkSet(set);
document.body.dataset.ready = 'check';
