import './exercises.css';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { EXERCISES } from './data';
import { Grader } from './grader';
import { createExerciseList } from './list';
import { loadProgress, saveProgress, withDraft, withPassed } from './progress';
import { createResults } from './results';
import { grade } from './grading';
import { decodeShare, encodeShare, SHARE_MAX_LENGTH } from './shareLink';
import { EXERCISES_SCHEMA } from './state';
import type { Exercise, ShaderPair } from './types';
import { el } from './ui';
import { createWorkspace } from './workspace';

/** The page's signals: document.body.dataset.rendered = 'exercises' once a verdict is shown; dataset.graded = '<exercise>:pass|fail|error' after each check. */
export const RENDERED_SIGNAL = 'exercises';
const AUTO_CHECK_MS = 800;

const storage = (): Storage | null => {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
};

function mount(ctx: PageContext): () => void {
  const signal = renderedSignal(RENDERED_SIGNAL);
  delete document.body.dataset.graded;
  // A link too long for the schema is refused by decodeShare in words; keep it out of the state.
  const query = new URLSearchParams(ctx.query);
  const linkCode = query.get('code') ?? '';
  if (linkCode.length > SHARE_MAX_LENGTH) query.delete('code');
  const state = createPageState({ ...ctx, query }, 'Exercises page', EXERCISES_SCHEMA);
  const problems = [...state.problems];
  ctx.report(problems);

  const page = el('div', 'ex-page');
  const work = el('div', 'ex-work');
  const side = el('div', 'ex-results');
  side.tabIndex = 0; // it scrolls: reachable from the keyboard (axe: scrollable-region-focusable)
  page.append(work, side);
  ctx.viewport.append(page);

  const grader = new Grader();
  let progress = loadProgress(storage());
  let ex: Exercise = EXERCISES[0];
  let hintsShown = 0;
  let solutionShown = false;
  let mine: ShaderPair | null = null;
  let timer = 0;
  let token = 0;
  let shownTargets = '';
  let disposed = false;

  const keep = (next: typeof progress) => {
    progress = next;
    saveProgress(storage(), progress);
    list.update(progress.passed, ex.id);
  };

  const check = (reveal: boolean) => {
    window.clearTimeout(timer);
    delete document.body.dataset.graded;
    results.checking();
    const mineToken = ++token;
    // Let the page paint "Checking…" first: grading draws every view, synchronously.
    window.setTimeout(() => {
      if (disposed || mineToken !== token) return;
      if (shownTargets !== ex.id) {
        results.setExercise(ex, grader.targetPictures(ex));
        shownTargets = ex.id;
      }
      const code = ws.code();
      const outcome = grade(grader, ex, code);
      if (outcome.kind === 'error') {
        ws.showDiagnostics(outcome.failure, reveal);
        results.showCompileError(outcome.failure);
        ctx.report([...problems, `${ex.title}: the ${outcome.failure.stage} shader does not compile — ${outcome.failure.diagnostics[0]?.message ?? outcome.failure.log}`]);
      } else {
        ws.showDiagnostics(null, false);
        results.showVerdict(outcome.verdict, outcome.pictures, outcome.diffs);
        const copied = solutionShown && code.vertex === ex.solution.vertex && code.fragment === ex.solution.fragment;
        results.note(copied ? 'This is the solution you were shown: it is not marked as done until you write it yourself.' : '');
        if (outcome.verdict.pass && !copied) keep(withPassed(progress, ex.id));
        ctx.report(problems);
      }
      document.body.dataset.graded = `${ex.id}:${outcome.kind === 'error' ? 'error' : outcome.verdict.pass ? 'pass' : 'fail'}`;
      signal.raise();
    }, 0);
  };

  const load = (id: string, code: ShaderPair) => {
    ex = EXERCISES.find((e) => e.id === id) ?? EXERCISES[0];
    hintsShown = 0;
    solutionShown = false;
    mine = null;
    ws.setExercise(ex, EXERCISES.indexOf(ex), EXERCISES.length);
    ws.showHints([], ex.hints.length);
    ws.setSolutionShown(false);
    ws.setCode(code);
    list.update(progress.passed, ex.id);
    check(false);
  };

  const saveUrl = (code: string) => {
    state.set('ex', ex.id);
    state.set('code', code);
    state.save();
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
      solutionShown = !solutionShown;
      ws.setSolutionShown(solutionShown);
      check(false);
    },
    reset: () => {
      ws.setCode(ex.starter);
      solutionShown = false;
      ws.setSolutionShown(false);
      keep(withDraft(progress, ex.id, null));
      check(false);
    },
    share: () => void share(),
  });
  const results = createResults(side);
  const list = createExerciseList(ctx.panel, EXERCISES, (id) => {
    ex = EXERCISES.find((e) => e.id === id) ?? ex;
    saveUrl('');
    load(id, progress.drafts[id] ?? ex.starter);
  });

  const share = async () => {
    const encoded = await encodeShare({ exercise: ex.id, ...ws.code() });
    if (disposed) return;
    if (!encoded.ok) return ws.shareResult(encoded.message, null);
    saveUrl(encoded.text);
    const link = location.href;
    const copied = await navigator.clipboard?.writeText(link).then(() => true, () => false);
    ws.shareResult(copied ? 'Link copied: it opens this exercise with your code.' : 'Copy this link: it opens this exercise with your code.', link);
  };

  const start = async () => {
    const fromState = state.values.ex as string;
    if (!linkCode) return load(fromState, progress.drafts[fromState] ?? EXERCISES.find((e) => e.id === fromState)!.starter);
    const decoded = await decodeShare(linkCode);
    if (disposed) return;
    const shared = decoded.ok ? EXERCISES.find((e) => e.id === decoded.value.exercise) : undefined;
    if (decoded.ok && shared) return load(shared.id, decoded.value);
    problems.push(decoded.ok ? `This link names an exercise this lab does not have ("${decoded.value.exercise}"): its code was not loaded.` : decoded.message);
    ctx.report(problems);
    saveUrl('');
    load(fromState, progress.drafts[fromState] ?? EXERCISES.find((e) => e.id === fromState)!.starter);
  };
  void start();

  return () => {
    disposed = true;
    window.clearTimeout(timer);
    ws.destroy();
    grader.dispose();
    page.remove();
    delete document.body.dataset.graded;
    signal.clear();
  };
}

export const page: LabPage = {
  id: 'exercises',
  title: 'Exercises',
  order: 8,
  description: 'Write the lecture’s shaders yourself: each exercise is graded against the library’s own material, over two views, with a heat map of where yours differs and what the mistake looks like.',
  schemas: [{ owner: 'Exercises page', prefix: '', schema: EXERCISES_SCHEMA }],
  mount,
};
