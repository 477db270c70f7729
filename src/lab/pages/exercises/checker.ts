import type { PageContext } from '../../core/page';
import type { Grader } from './grader';
import { grade } from './grading';
import type { Results } from './results';
import type { Exercise } from './types';
import type { Workspace } from './workspace';

export interface CheckerDeps {
  ctx: PageContext;
  grader: Grader;
  results: Results;
  ws: Workspace;
  /** Problems of the page itself (the URL's), kept in the status line beside a compile error. */
  problems: readonly string[];
  /** The exercise shown, and whether the solution was put in the editors. */
  current(): { ex: Exercise; solutionShown: boolean };
  /** Written yourself and passed: mark it done. */
  passed(id: string): void;
  /** After every verdict (the page's rendered signal). */
  shown(): void;
}

/**
 * Checks the editors' code: "Checking…" first, then (next task, as grading draws every view
 * synchronously) the verdict or the compile errors. document.body.dataset.graded says
 * '<exercise>:pass|fail|error' once a verdict is shown, and is cleared while one is pending.
 */
export function createChecker(d: CheckerDeps): { run(reveal: boolean): void; dispose(): void } {
  let token = 0;
  let shownTargets = '';
  let disposed = false;

  const verdictFor = (ex: Exercise, solutionShown: boolean, reveal: boolean): string => {
    if (shownTargets !== ex.id) {
      d.results.setExercise(ex, d.grader.targetPictures(ex));
      shownTargets = ex.id;
    }
    const code = d.ws.code();
    const outcome = grade(d.grader, ex, code);
    if (outcome.kind === 'error') {
      d.ws.showDiagnostics(outcome.failure, reveal);
      d.results.showCompileError(outcome.failure);
      d.ctx.report([...d.problems, `${ex.title}: the ${outcome.failure.stage} shader does not compile — ${outcome.failure.diagnostics[0]?.message ?? outcome.failure.log}`]);
      return 'error';
    }
    d.ws.showDiagnostics(null, false);
    d.results.showVerdict(outcome.verdict, outcome.pictures, outcome.diffs);
    const copied = solutionShown && code.vertex === ex.solution.vertex && code.fragment === ex.solution.fragment;
    d.results.note(copied ? 'This is the solution you were shown: it is not marked as done until you write it yourself.' : '');
    if (outcome.verdict.pass && !copied) d.passed(ex.id);
    d.ctx.report([...d.problems]);
    return outcome.verdict.pass ? 'pass' : 'fail';
  };

  return {
    run(reveal) {
      delete document.body.dataset.graded;
      d.results.checking();
      const mine = ++token;
      // Let the page paint "Checking…" first.
      window.setTimeout(() => {
        if (disposed || mine !== token) return;
        const { ex, solutionShown } = d.current();
        document.body.dataset.graded = `${ex.id}:${verdictFor(ex, solutionShown, reveal)}`;
        d.shown();
      }, 0);
    },
    dispose() {
      disposed = true;
      delete document.body.dataset.graded;
    },
  };
}
