import type { WebGLRenderer } from 'three';
import type { EditorDiagnostic } from '../../core/codeEditor';
import { parseShaderLog, watchShaderErrors, type ShaderFailure } from '../../core/glslErrors';
import { unguardedProblem, type GuardProblem } from './guardCheck';
import type { Stage } from './state';

export type Sources = Record<Stage, string>;
export type CompileResult =
  | { ok: true }
  /** `guard`: it compiled, but its loops were too long (or could not be guarded); `failure.log` says so in words. */
  | { ok: false; failure: ShaderFailure; diagnostics: Record<Stage, EditorDiagnostic[]>; guard?: true };

const guardFailure = (p: GuardProblem): CompileResult => {
  const diagnostics: Record<Stage, EditorDiagnostic[]> = { vertex: [], fragment: [] };
  diagnostics[p.stage] = (p.lines.length ? p.lines : [1]).map((line) => ({ line, message: p.message, severity: 'error' as const }));
  return { ok: false, failure: { stage: p.stage, log: p.message }, diagnostics, guard: true };
};

/**
 * Compiles the user's sources on the page's own renderer, without holding the page: the
 * guard's check (guardCheck.ts) compiles the program in parallel and draws it small, and
 * three's onShaderError hook fires at that draw. Only a program that compiled and whose
 * loops stayed within the guard's budgets is drawn in the view. A failure puts the last good
 * sources back (their program is cached: no recompile), so the view never goes black.
 * The caller keeps the view from drawing while a compile is on (see session.ts).
 */
export function createCompiler(renderer: WebGLRenderer, apply: (s: Sources) => void, render: () => void, check: (s: Sources) => Promise<GuardProblem | null>) {
  let failure: ShaderFailure | null = null;
  const stop = watchShaderErrors(renderer, (f) => (failure ??= f));
  let lastGood: Sources | null = null;
  let disposed = false;
  const backToLastGood = () => {
    if (!lastGood) return;
    apply(lastGood);
    render();
  };
  return {
    lastGood: () => lastGood,
    /** `undo` (on failure, before the last good program draws again) puts back what was set for this compile. */
    async compile(sources: Sources, undo: () => void = () => {}): Promise<CompileResult> {
      failure = null;
      const unguarded = unguardedProblem(sources);
      if (unguarded) {
        undo();
        backToLastGood();
        return guardFailure(unguarded);
      }
      apply(sources);
      let tooLong: GuardProblem | null;
      try {
        tooLong = await check(sources);
      } catch (e) {
        tooLong = { stage: 'fragment', message: `The shader was not checked: ${(e as Error).message}.`, lines: [] };
      }
      if (disposed) return { ok: false, failure: { stage: 'fragment', log: 'the page was left' }, diagnostics: { vertex: [], fragment: [] }, guard: true };
      const failed = failure as ShaderFailure | null;
      if (!failed && !tooLong) {
        render();
        lastGood = { ...sources };
        return { ok: true };
      }
      undo();
      backToLastGood();
      if (!failed) return guardFailure(tooLong!);
      const lineCount = (s: Stage) => sources[s].split('\n').length;
      const diagnostics: Record<Stage, EditorDiagnostic[]> = { vertex: [], fragment: [] };
      if (failed.stage === 'link') diagnostics.fragment = [{ line: 1, message: `link: ${failed.log}`, severity: 'error' }];
      else diagnostics[failed.stage] = parseShaderLog(failed.log, { lineCount: lineCount(failed.stage) });
      if (failed.stage !== 'link' && diagnostics[failed.stage].length === 0) diagnostics[failed.stage] = [{ line: 1, message: failed.log, severity: 'error' }];
      return { ok: false, failure: failed, diagnostics };
    },
    /**
     * The check again, with the program as it is (new uniform values): the problem, if the
     * values make its loops too long, or null.
     */
    recheck: (sources: Sources): Promise<GuardProblem | null> => check(sources),
    /** Forgets the last good sources (another material or mode). */
    reset() {
      lastGood = null;
    },
    dispose() {
      disposed = true;
      stop();
    },
  };
}
