import type { WebGLRenderer } from 'three';
import type { EditorDiagnostic } from '../../core/codeEditor';
import { parseShaderLog, watchShaderErrors, type ShaderFailure } from '../../core/glslErrors';
import type { Stage } from './state';

export type Sources = Record<Stage, string>;
export type CompileResult = { ok: true } | { ok: false; failure: ShaderFailure; diagnostics: Record<Stage, EditorDiagnostic[]> };

/**
 * Compiles the user's sources on the page's own renderer, synchronously: three builds a
 * changed program inside render(), and its onShaderError hook fires there. A failure puts
 * the last good sources back (their program is cached: no recompile), so the view never
 * goes black.
 */
export function createCompiler(renderer: WebGLRenderer, apply: (s: Sources) => void, render: () => void) {
  let failure: ShaderFailure | null = null;
  const stop = watchShaderErrors(renderer, (f) => (failure ??= f));
  let lastGood: Sources | null = null;
  return {
    lastGood: () => lastGood,
    compile(sources: Sources): CompileResult {
      failure = null;
      apply(sources);
      render();
      const failed = failure as ShaderFailure | null;
      if (!failed) {
        lastGood = { ...sources };
        return { ok: true };
      }
      const lineCount = (s: Stage) => sources[s].split('\n').length;
      const diagnostics: Record<Stage, EditorDiagnostic[]> = { vertex: [], fragment: [] };
      if (failed.stage === 'link') diagnostics.fragment = [{ line: 1, message: `link: ${failed.log}`, severity: 'error' }];
      else diagnostics[failed.stage] = parseShaderLog(failed.log, { lineCount: lineCount(failed.stage) });
      if (failed.stage !== 'link' && diagnostics[failed.stage].length === 0) diagnostics[failed.stage] = [{ line: 1, message: failed.log, severity: 'error' }];
      if (lastGood) {
        apply(lastGood);
        render();
      }
      return { ok: false, failure: failed, diagnostics };
    },
    /** Forgets the last good sources (another material or mode). */
    reset() {
      lastGood = null;
    },
    dispose: stop,
  };
}
