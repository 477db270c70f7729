import type { PageContext } from '../../core/page';
import type { PageState } from '../../core/pageState';
import type { ShaderPair } from '../../../course/format';
import { Grader, type Graded } from '../../../course/grader';
import { fromUrl, type Loaded } from '../../../course/load';
import { solutionFaults } from '../../../course/solutions';
import { loadProgress, saveProgress, setOf, withAttempt, withDraft, withPassed, type Progress } from '../../../course/progress';
import { buildResults, RESULTS_FILE_NAME } from '../../../course/results';
import { BUILT_IN_KEY } from '../../../course/sets';
import { createCatalog } from './catalog';
import { createChecker } from './checker';
import { createExerciseList } from './list';
import { createResults } from './resultsView';
import { createSetControls } from './setLoader';
import { decodeShare, encodeShare } from './shareLink';
import { createWorkspace, type Workspace } from './workspace';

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

type Catalog = ReturnType<typeof createCatalog>;

/** A loaded set checked (its solutions compile) and added to the catalog, or why not, in words. */
function admitSet(given: Loaded, grader: Grader, catalog: Catalog): { ok: true; said: string; first: Graded } | { ok: false; head: string; errors: string[] } {
  const key = /^https?:/.test(given.source) ? given.source : `file:${given.source}`;
  const errors = given.ok ? solutionFaults(grader, given.set, key) : given.errors;
  if (!given.ok || errors.length) return { ok: false, head: `The exercise set ${given.source} was refused; the exercises already here keep working.`, errors };
  const { set } = given;
  catalog.add({ key, set, source: given.source });
  return { ok: true, said: `Loaded “${set.title}”: ${set.exercises.length} exercise${set.exercises.length === 1 ? '' : 's'} from ${given.source}.`, first: { setKey: key, ex: set.exercises[0] } };
}

interface StartDeps {
  ctx: PageContext;
  state: PageState;
  problems: string[];
  catalog: Catalog;
  accept(l: Loaded, openIt: boolean): boolean;
  open(g: Graded, code: ShaderPair): void;
  draftOf(g: Graded): ShaderPair;
  saveUrl(code: string): void;
  gone(): boolean;
}

/** The URL's set (fetched first), its exercise, with the link's shared code (checked first) or the student's own. */
async function startSession(linkCode: string, { ctx, state, problems, catalog, accept, open, draftOf, saveUrl, gone }: StartDeps): Promise<void> {
  const wanted = state.values.ex as string;
  const setUrl = state.values.set as string;
  if (setUrl) {
    const l = await fromUrl(setUrl, location.href);
    if (gone()) return;
    accept(l, false);
  }
  const found = catalog.find(wanted);
  const fromState = found ?? catalog.first();
  if (!found) problems.push(`ex=${JSON.stringify(wanted)}: no exercise of that id in the sets shown; the first one is shown instead.`);
  ctx.report(problems);
  if (!linkCode) return open(fromState, draftOf(fromState));
  const decoded = await decodeShare(linkCode);
  if (gone()) return;
  const shared = decoded.ok ? catalog.find(decoded.value.exercise, fromState.setKey) : null;
  if (decoded.ok && shared) return open(shared, decoded.value);
  problems.push(decoded.ok ? `This link names an exercise this lab does not have ("${decoded.value.exercise}"): its code was not loaded.` : decoded.message);
  ctx.report(problems);
  saveUrl('');
  open(fromState, draftOf(fromState));
}

/** One student at one exercise of one set: the editors, the checks, hints, solution, sets, progress, export and sharing. */
export function createSession({ ctx, state, problems, page, work, side, shown }: SessionDeps) {
  const grader = new Grader();
  const catalog = createCatalog();
  const loadedProgress = loadProgress(storage(), BUILT_IN_KEY);
  if (loadedProgress.problem) problems.push(loadedProgress.problem);
  let progress: Progress = loadedProgress.progress;
  let g: Graded = catalog.first();
  let hintsShown = 0;
  let solutionShown = false;
  let mine: ShaderPair | null = null;
  let timer = 0;
  let disposed = false;

  const keep = (next: Progress) => {
    progress = next;
    saveProgress(storage(), progress);
    list.render(catalog.sets(), progress, g);
  };
  const saveUrl = (code: string) => {
    state.set('ex', g.ex.id);
    state.set('code', code);
    state.save();
  };
  const setSolutionShown = (on: boolean) => {
    solutionShown = on;
    ws.setSolutionShown(on);
  };
  const check = (reveal: boolean) => {
    window.clearTimeout(timer);
    checker.run(reveal);
  };
  const draftOf = (x: Graded) => setOf(progress, x.setKey).drafts[x.ex.id] ?? x.ex.starter;

  const ws = createWorkspace(work, {
    check: () => check(true),
    edited: () => {
      delete document.body.dataset.graded; // the verdict shown is for the code before this edit
      keep(withDraft(progress, g.setKey, g.ex.id, ws.code()));
      if (state.values.code) saveUrl(''); // the link's code is no longer what is shown
      window.clearTimeout(timer);
      timer = window.setTimeout(() => check(false), AUTO_CHECK_MS);
    },
    hint: () => {
      hintsShown = Math.min(g.ex.hints.length, hintsShown + 1);
      ws.showHints(g.ex.hints.slice(0, hintsShown), g.ex.hints.length);
    },
    solution: () => {
      if (!solutionShown) mine = ws.code();
      ws.setCode(solutionShown && mine ? mine : g.ex.solution);
      setSolutionShown(!solutionShown);
      check(false);
    },
    reset: () => {
      ws.setCode(g.ex.starter);
      setSolutionShown(false);
      keep(withDraft(progress, g.setKey, g.ex.id, null));
      check(false);
    },
    share: () => void shareCode(g.ex.id, ws, saveUrl, () => disposed),
  });
  const results = createResults(side);
  const checker = createChecker({
    ctx,
    grader,
    results,
    ws,
    problems,
    current: () => ({ g, solutionShown }),
    attempted: (x, code, passed) => {
      const next = withAttempt(progress, x.setKey, x.ex.id, code);
      keep(passed ? withPassed(next, x.setKey, x.ex.id) : next);
    },
    shown,
    store: storage(),
  });
  const controls = createSetControls(ctx.panel, page, {
    loaded: (l) => void accept(l, true),
    exportResults: () => download(RESULTS_FILE_NAME, `${JSON.stringify(buildResults(catalog.sets(), progress), null, 2)}\n`),
  });
  const list = createExerciseList(ctx.panel, (setKey, id) => {
    const next = catalog.find(id, setKey);
    if (!next) return;
    g = next;
    saveUrl('');
    open(next, draftOf(next));
  });

  const open = (next: Graded, code: ShaderPair) => {
    g = next;
    hintsShown = 0;
    mine = null;
    const pos = catalog.position(g);
    ws.setExercise(g.ex, pos.index, pos.count, pos.title);
    ws.showHints([], g.ex.hints.length);
    setSolutionShown(false);
    ws.setCode(code);
    list.render(catalog.sets(), progress, g);
    // code that was being checked when the page last stopped is shown, not run
    if (!checker.held(g, code)) check(false);
  };

  /** A set loaded (URL, file, drop): shown in the list (and opened at its first exercise when `openIt`), or refused in words. */
  const accept = (given: Loaded, openIt: boolean): boolean => {
    if (disposed) return false;
    const r = admitSet(given, grader, catalog);
    if (!r.ok) {
      controls.say(r.head, r.errors, true);
      problems.push(`${r.head} ${r.errors[0]}${r.errors.length > 1 ? ` (and ${r.errors.length - 1} more, listed in the panel)` : ''}`);
      ctx.report(problems);
      return false;
    }
    controls.say(r.said);
    if (!openIt) return true;
    g = r.first;
    saveUrl('');
    open(r.first, draftOf(r.first));
    return true;
  };

  return {
    start: (linkCode: string) => startSession(linkCode, { ctx, state, problems, catalog, accept, open, draftOf, saveUrl, gone: () => disposed }),
    dispose() {
      disposed = true;
      window.clearTimeout(timer);
      checker.dispose();
      ws.destroy();
      grader.dispose();
    },
  };
}
