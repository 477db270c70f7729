import type { PageContext } from '../../core/page';
import type { PageState } from '../../core/pageState';
import { createChecker } from './checker';
import { EXERCISES } from './data';
import { Grader } from './grader';
import { createExerciseList } from './list';
import { loadProgress, saveProgress, withDraft, withPassed, type Progress } from './progress';
import { createResults } from './results';
import { decodeShare, encodeShare } from './shareLink';
import type { Exercise, ShaderPair } from './types';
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
  /** The URL's problems; the link's, if refused, are added. */
  problems: string[];
  work: HTMLElement;
  side: HTMLElement;
  shown(): void;
}

/** Puts the exercise and the editors' code in the URL, copies the link and shows it (or says why not). */
async function shareCode(ex: Exercise, ws: Workspace, saveUrl: (code: string) => void, gone: () => boolean): Promise<void> {
  const encoded = await encodeShare({ exercise: ex.id, ...ws.code() });
  if (gone()) return;
  if (!encoded.ok) return ws.shareResult(encoded.message, null);
  saveUrl(encoded.text);
  const link = location.href;
  const copied = await navigator.clipboard?.writeText(link).then(() => true, () => false);
  ws.shareResult(copied ? 'Link copied: it opens this exercise with your code.' : 'Copy this link: it opens this exercise with your code.', link);
}

interface StartDeps {
  ctx: PageContext;
  state: PageState;
  problems: string[];
  load(id: string, code: ShaderPair): void;
  loadSaved(id: string): void;
  saveUrl(code: string): void;
  gone(): boolean;
}

/** Opens the link's exercise with its shared code, or — refused in words — the URL's exercise with the student's own. */
async function startFromLink(linkCode: string, { ctx, state, problems, load, loadSaved, saveUrl, gone }: StartDeps): Promise<void> {
  const fromState = state.values.ex as string;
  if (!linkCode) return loadSaved(fromState);
  const decoded = await decodeShare(linkCode);
  if (gone()) return;
  const shared = decoded.ok ? EXERCISES.find((e) => e.id === decoded.value.exercise) : undefined;
  if (decoded.ok && shared) return load(shared.id, decoded.value);
  problems.push(decoded.ok ? `This link names an exercise this lab does not have ("${decoded.value.exercise}"): its code was not loaded.` : decoded.message);
  ctx.report(problems);
  saveUrl('');
  loadSaved(fromState);
}

/** One student at one exercise: the editors, the checks, hints, solution, progress and sharing. */
export function createSession({ ctx, state, problems, work, side, shown }: SessionDeps) {
  const grader = new Grader();
  let progress: Progress = loadProgress(storage());
  let ex: Exercise = EXERCISES[0];
  let hintsShown = 0;
  let solutionShown = false;
  let mine: ShaderPair | null = null;
  let timer = 0;
  let disposed = false;

  const keep = (next: Progress) => {
    progress = next;
    saveProgress(storage(), progress);
    list.update(progress.passed, ex.id);
  };
  const saveUrl = (code: string) => {
    state.set('ex', ex.id);
    state.set('code', code);
    state.save();
  };
  const setSolutionShown = (shown: boolean) => {
    solutionShown = shown;
    ws.setSolutionShown(shown);
  };
  const check = (reveal: boolean) => {
    window.clearTimeout(timer);
    checker.run(reveal);
  };

  const ws = createWorkspace(work, {
    check: () => check(true),
    edited: () => {
      delete document.body.dataset.graded; // the verdict shown is for the code before this edit
      keep(withDraft(progress, ex.id, ws.code()));
      if (state.values.code) saveUrl(''); // the link's code is no longer what is shown
      window.clearTimeout(timer);
      timer = window.setTimeout(() => check(false), AUTO_CHECK_MS);
    },
    hint: () => {
      hintsShown = Math.min(ex.hints.length, hintsShown + 1);
      ws.showHints(ex.hints.slice(0, hintsShown), ex.hints.length);
    },
    solution: () => {
      if (!solutionShown) mine = ws.code();
      ws.setCode(solutionShown && mine ? mine : ex.solution);
      setSolutionShown(!solutionShown);
      check(false);
    },
    reset: () => {
      ws.setCode(ex.starter);
      setSolutionShown(false);
      keep(withDraft(progress, ex.id, null));
      check(false);
    },
    share: () => void shareCode(ex, ws, saveUrl, () => disposed),
  });
  const results = createResults(side);
  const checker = createChecker({ ctx, grader, results, ws, problems, current: () => ({ ex, solutionShown }), passed: (id) => keep(withPassed(progress, id)), shown });
  const list = createExerciseList(ctx.panel, EXERCISES, (id) => {
    ex = EXERCISES.find((e) => e.id === id) ?? ex;
    saveUrl('');
    load(id, progress.drafts[id] ?? ex.starter);
  });

  const load = (id: string, code: ShaderPair) => {
    ex = EXERCISES.find((e) => e.id === id) ?? EXERCISES[0];
    hintsShown = 0;
    mine = null;
    ws.setExercise(ex, EXERCISES.indexOf(ex), EXERCISES.length);
    ws.showHints([], ex.hints.length);
    setSolutionShown(false);
    ws.setCode(code);
    list.update(progress.passed, ex.id);
    check(false);
  };
  const loadSaved = (id: string) => load(id, progress.drafts[id] ?? (EXERCISES.find((e) => e.id === id) ?? EXERCISES[0]).starter);

  return {
    /** The URL's exercise, with the shared code of its link (checked first) or the student's own. */
    start: (linkCode: string) => startFromLink(linkCode, { ctx, state, problems, load, loadSaved, saveUrl, gone: () => disposed }),
    dispose() {
      disposed = true;
      window.clearTimeout(timer);
      checker.dispose();
      ws.destroy();
      grader.dispose();
    },
  };
}
