import type { PageContext } from '../../core/page';
import type { Graded, Grader } from '../../../course/grader';
import { gradeSteps, targetSteps, type Outcome } from '../../../course/grading';
import { paced } from '../../../course/grader';
import type { Results } from './resultsView';
import type { Workspace } from './workspace';
import type { ShaderPair } from '../../../course/format';
import { inFlight, type MarkStore } from '../../../course/guard/inFlight';

/** The prefix of the "being checked" marks in localStorage (src/course/guard/inFlight.ts). */
export const IN_FLIGHT_PREFIX = 'shading-lab.exercises';
/** The performance mark at the start of each check's task. */
export const CHECK_MARK = 'shading-lab:exercises-check';
const flightKey = (g: Graded) => `${g.setKey}/${g.ex.id}`;
const flightCode = (code: ShaderPair) => `${code.vertex}\n//--- fragment ---\n${code.fragment}`;

export interface CheckerDeps {
  ctx: PageContext;
  grader: Grader;
  results: Results;
  ws: Workspace;
  /** Problems of the page itself (the URL's, a set refused), kept in the status line beside a compile error. */
  problems: readonly string[];
  /** The exercise shown, and whether the solution was put in the editors. */
  current(): { g: Graded; solutionShown: boolean };
  /** Graded: an attempt to keep; `passed` when written yourself and passed. */
  attempted(g: Graded, code: ShaderPair, passed: boolean): void;
  /** After every verdict (the page's rendered signal). */
  shown(): void;
  /** Where the marks are kept (localStorage; null when the browser gives none). */
  store: MarkStore | null;
}

export interface Checker {
  run(reveal: boolean): void;
  /**
   * When `code` was being checked as the page last stopped (it froze or crashed in the
   * check), shows it as held, with the message and a button to check it, and says true;
   * else false (check it as usual).
   */
  held(g: Graded, code: ShaderPair): boolean;
  dispose(): void;
}

/** Shows a check's outcome (verdict, compile errors, refusal), keeps the attempt; says pass, fail or error. */
function showOutcome(d: CheckerDeps, g: Graded, solutionShown: boolean, reveal: boolean, code: ShaderPair, outcome: Outcome): string {
  const { ex } = g;
  const starter = code.vertex === ex.starter.vertex && code.fragment === ex.starter.fragment;
  const copied = solutionShown && code.vertex === ex.solution.vertex && code.fragment === ex.solution.fragment;
  if (outcome.kind === 'refused') {
    d.results.showRefused(outcome.message);
    d.ctx.report([...d.problems, outcome.message]);
    return 'error';
  }
  if (outcome.kind === 'error') {
    d.ws.showDiagnostics(outcome.failure, reveal);
    d.results.showCompileError(outcome.failure, outcome.warnings);
    d.ctx.report([...d.problems, `${ex.title}: the ${outcome.failure.stage} shader does not compile — ${outcome.failure.diagnostics[0]?.message ?? outcome.failure.log}`]);
    if (!starter && !copied) d.attempted(g, code, false);
    return 'error';
  }
  d.ws.showDiagnostics(null, false);
  d.results.showVerdict(outcome.verdict, outcome.pictures, outcome.diffs);
  d.results.note(copied ? 'This is the solution you were shown: it is not marked as done until you write it yourself.' : '');
  if (!starter && !copied) d.attempted(g, code, outcome.verdict.pass);
  d.ctx.report([...d.problems]);
  return outcome.verdict.pass ? 'pass' : 'fail';
}

/**
 * Checks the editors' code: "Checking…" first, then the grading a step a task (each draw its
 * own, so that the page answers meanwhile: src/course/grader.ts paced()), then the verdict or
 * the compile errors. A newer check makes an older one stop at its next step; one runs at a
 * time (the grader's renderer has one shader-error hook). document.body.dataset.graded says
 * '<exercise>:pass|fail|error' once a verdict is shown, and is cleared while one is pending.
 */
export function createChecker(d: CheckerDeps): Checker {
  const noStore: MarkStore = { getItem: () => null, setItem: () => {}, removeItem: () => {} };
  const flight = inFlight(d.store ?? noStore, IN_FLIGHT_PREFIX);
  let token = 0;
  let shownTargets = '';
  let disposed = false;
  let running: Promise<void> = Promise.resolve();

  /** One check, its steps paced; it stops (nothing shown) once a newer check or the page's end makes it stale. */
  const check = async (mine: number, reveal: boolean) => {
    const stale = () => disposed || mine !== token;
    if (stale()) return;
    const { g, solutionShown } = d.current();
    const code = d.ws.code();
    const key = flightKey(g);
    performance.mark(CHECK_MARK); // where a check's task starts, for the page's timings (tests, bench)
    // marked while it runs: if the page dies in the check, the next load holds this code back
    flight.begin(key, flightCode(code));
    try {
      const exKey = `${g.setKey}/${g.ex.id}`;
      if (shownTargets !== exKey) {
        const t = await paced(targetSteps(d.grader, g), stale);
        if (t === null) return;
        d.results.setExercise(g.ex, t.ok ? t.pictures : null);
        shownTargets = exKey;
      }
      const outcome = await paced(gradeSteps(d.grader, g, code), stale);
      if (outcome === null) return;
      document.body.dataset.graded = `${g.ex.id}:${showOutcome(d, g, solutionShown, reveal, code, outcome)}`;
      d.shown();
    } finally {
      flight.end(key); // checks run one at a time: a newer one marks its code after this ends
    }
  };

  const run = (reveal: boolean) => {
    delete document.body.dataset.graded;
    d.results.checking();
    const mine = ++token;
    // after the check before it has stopped; and let the page paint "Checking…" first
    const before = running;
    running = before.then(() => new Promise<void>((r) => window.setTimeout(r, 0))).then(() => check(mine, reveal)).catch((e: unknown) => {
      if (!disposed) d.ctx.report([...d.problems, `The check failed: ${(e as Error).message}`]);
    });
  };

  return {
    run,
    held(g, code) {
      const message = flight.left(flightKey(g), flightCode(code));
      if (message === null) return false;
      ++token; // a check already queued is for the code before
      if (shownTargets !== `${g.setKey}/${g.ex.id}`) {
        d.results.setExercise(g.ex, null);
        shownTargets = '';
      }
      d.results.showHeld(message, () => run(true));
      d.ctx.report([...d.problems, `${g.ex.title}: ${message}`]);
      document.body.dataset.graded = `${g.ex.id}:held`;
      d.shown();
      return true;
    },
    dispose() {
      disposed = true;
      delete document.body.dataset.graded;
    },
  };
}
