import type { PageContext } from '../../core/page';
import type { PageState } from '../../core/pageState';
import type { ShaderPair } from '../../../course/format';
import { Grader, type Graded } from '../../../course/grader';
import type { Loaded } from '../../../course/load';
import { loadProgress, saveProgress, setOf, withAttempt, withDraft, withPassed, type Progress } from '../../../course/progress';
import { buildResults, RESULTS_FILE_NAME } from '../../../course/results';
import { BUILT_IN_KEY } from '../../../course/sets';
import { createCatalog } from './catalog';
import { createChecker, type Checker } from './checker';
import { createExerciseList, type ExerciseList } from './list';
import { createResults } from './resultsView';
import { createSetControls } from './setLoader';
import { admitSet, startSession, type Catalog } from './sessionStart';
import { encodeShare } from './shareLink';
import { createWorkspace, type Workspace, type WorkspaceActions } from './workspace';

const AUTO_CHECK_MS = 800;

const storage = (): Storage | null => {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
};

export interface SessionDeps {
  ctx: PageContext;
  state: PageState;
  /** The URL's problems; the link's and the set's, if refused, are added. */
  problems: string[];
  page: HTMLElement;
  work: HTMLElement;
  side: HTMLElement;
  shown(): void;
}

/** Puts the exercise and the editors' code in the URL, copies the link and shows it (or says why not). */
async function shareCode(id: string, ws: Workspace, saveUrl: (code: string) => void, gone: () => boolean): Promise<void> {
  const encoded = await encodeShare({ exercise: id, ...ws.code() });
  if (gone()) return;
  if (!encoded.ok) return ws.shareResult(encoded.message, null);
  saveUrl(encoded.text);
  const link = location.href;
  const copied = await navigator.clipboard?.writeText(link).then(() => true, () => false);
  ws.shareResult(copied ? 'Link copied: it opens this exercise with your code.' : 'Copy this link: it opens this exercise with your code.', link);
}

function download(name: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  window.setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** What one student's session holds: the exercise shown, their progress, and the page's parts (made once the session is). */
interface Core {
  deps: SessionDeps;
  grader: Grader;
  catalog: Catalog;
  g: Graded;
  progress: Progress;
  hintsShown: number;
  solutionShown: boolean;
  /** The student's code while the solution is in the editors. */
  mine: ShaderPair | null;
  timer: number;
  disposed: boolean;
  ws: Workspace;
  checker: Checker;
  list: ExerciseList;
  controls: ReturnType<typeof createSetControls>;
}

/** The session's moves, over its core: keeping progress and the URL, checking, opening an exercise, taking a set. */
function sessionOps(c: Core) {
  const keep = (next: Progress) => {
    c.progress = next;
    saveProgress(storage(), c.progress);
    c.list.render(c.catalog.sets(), c.progress, c.g);
  };
  const saveUrl = (code: string) => {
    c.deps.state.set('ex', c.g.ex.id);
    c.deps.state.set('code', code);
    c.deps.state.save();
  };
  const setSolutionShown = (on: boolean) => {
    c.solutionShown = on;
    c.ws.setSolutionShown(on);
  };
  const check = (reveal: boolean) => {
    window.clearTimeout(c.timer);
    c.checker.run(reveal);
  };
  const draftOf = (x: Graded) => setOf(c.progress, x.setKey).drafts[x.ex.id] ?? x.ex.starter;
  const open = (next: Graded, code: ShaderPair) => {
    c.g = next;
    c.hintsShown = 0;
    c.mine = null;
    const pos = c.catalog.position(next);
    c.ws.setExercise(next.ex, pos.index, pos.count, pos.title);
    c.ws.showHints([], next.ex.hints.length);
    setSolutionShown(false);
    c.ws.setCode(code);
    c.list.render(c.catalog.sets(), c.progress, next);
    // code that was being checked when the page last stopped is shown, not run
    if (!c.checker.held(next, code)) check(false);
  };
  /** A set loaded (URL, file, drop): shown in the list (and opened at its first exercise when `openIt`), or refused in words. */
  const accept = async (given: Loaded, openIt: boolean): Promise<boolean> => {
    if (c.disposed) return false;
    const r = await admitSet(given, c.grader, c.catalog);
    if (c.disposed) return false;
    const { ctx, problems } = c.deps;
    if (!r.ok) {
      c.controls.say(r.head, r.errors, true);
      problems.push(`${r.head} ${r.errors[0]}${r.errors.length > 1 ? ` (and ${r.errors.length - 1} more, listed in the panel)` : ''}`);
      ctx.report(problems);
      return false;
    }
    c.controls.say(r.said);
    if (!openIt) return true;
    c.g = r.first;
    saveUrl('');
    open(r.first, draftOf(r.first));
    return true;
  };
  return { keep, saveUrl, setSolutionShown, check, draftOf, open, accept };
}
type Ops = ReturnType<typeof sessionOps>;

/** The workspace's buttons and edits: check, hints, the solution and back, start over, share. */
function workspaceActions(c: Core, ops: Ops): WorkspaceActions {
  return {
    check: () => ops.check(true),
    edited: () => {
      delete document.body.dataset.graded; // the verdict shown is for the code before this edit
      ops.keep(withDraft(c.progress, c.g.setKey, c.g.ex.id, c.ws.code()));
      if (c.deps.state.values.code) ops.saveUrl(''); // the link's code is no longer what is shown
      window.clearTimeout(c.timer);
      c.timer = window.setTimeout(() => ops.check(false), AUTO_CHECK_MS);
    },
    hint: () => {
      c.hintsShown = Math.min(c.g.ex.hints.length, c.hintsShown + 1);
      c.ws.showHints(c.g.ex.hints.slice(0, c.hintsShown), c.g.ex.hints.length);
    },
    solution: () => {
      if (!c.solutionShown) c.mine = c.ws.code();
      c.ws.setCode(c.solutionShown && c.mine ? c.mine : c.g.ex.solution);
      ops.setSolutionShown(!c.solutionShown);
      ops.check(false);
    },
    reset: () => {
      c.ws.setCode(c.g.ex.starter);
      ops.setSolutionShown(false);
      ops.keep(withDraft(c.progress, c.g.setKey, c.g.ex.id, null));
      ops.check(false);
    },
    share: () => void shareCode(c.g.ex.id, c.ws, ops.saveUrl, () => c.disposed),
  };
}

/** The page's parts (workspace, results and checker, set controls, list), made and wired to the core. */
function makeParts(c: Core, ops: Ops): void {
  const { ctx, problems, page, work, side, shown } = c.deps;
  c.ws = createWorkspace(work, workspaceActions(c, ops));
  c.checker = createChecker({
    ctx,
    grader: c.grader,
    results: createResults(side),
    ws: c.ws,
    problems,
    current: () => ({ g: c.g, solutionShown: c.solutionShown }),
    attempted: (x, code, passed) => {
      const next = withAttempt(c.progress, x.setKey, x.ex.id, code);
      ops.keep(passed ? withPassed(next, x.setKey, x.ex.id) : next);
    },
    shown,
    store: storage(),
  });
  c.controls = createSetControls(ctx.panel, page, {
    loaded: (l) => void ops.accept(l, true),
    exportResults: () => download(RESULTS_FILE_NAME, `${JSON.stringify(buildResults(c.catalog.sets(), c.progress), null, 2)}\n`),
  });
  c.list = createExerciseList(ctx.panel, (setKey, id) => {
    const next = c.catalog.find(id, setKey);
    if (!next) return;
    c.g = next;
    ops.saveUrl('');
    ops.open(next, ops.draftOf(next));
  });
}

/** One student at one exercise of one set: the editors, the checks, hints, solution, sets, progress, export and sharing. */
export function createSession(deps: SessionDeps) {
  const catalog = createCatalog();
  const loaded = loadProgress(storage(), BUILT_IN_KEY);
  if (loaded.problem) deps.problems.push(loaded.problem);
  // the parts are made by makeParts, right below, before anything uses them
  const c = { deps, grader: new Grader(), catalog, g: catalog.first(), progress: loaded.progress, hintsShown: 0, solutionShown: false, mine: null, timer: 0, disposed: false } as Core;
  const ops = sessionOps(c);
  makeParts(c, ops);
  const { ctx, state, problems } = deps;
  return {
    start: (linkCode: string) =>
      startSession(linkCode, { ctx, state, problems, catalog, accept: ops.accept, open: ops.open, draftOf: ops.draftOf, saveUrl: ops.saveUrl, gone: () => c.disposed }),
    dispose() {
      c.disposed = true;
      window.clearTimeout(c.timer);
      c.checker.dispose();
      c.ws.destroy();
      c.grader.dispose();
    },
  };
}
