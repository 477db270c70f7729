import type { WebGLRenderer } from 'three';
import type { EditorDiagnostic } from './codeEditor';

// GLSL compile errors in the user's own line numbers. three compiles a text the user never
// sees: its prefix (#version, precision, defines, uniforms, attributes) in front and every
// `#include` expanded. Two ways to get the user's lines back, both here:
// - `withLineNumbers(text)`: `#line` directives in the text itself, so the driver counts the
//   user's lines whatever three adds or expands (the robust one; the editor page uses it);
// - `lineOffset` in parseShaderLog: subtract the lines prepended, when the text has no
//   `#include` (count them with `prependedLines`).

export type ShaderStage = 'vertex' | 'fragment';

/** A failed compile or link, as the driver reported it. */
export interface ShaderFailure {
  /** The stage whose compile failed; 'link' when both compiled but did not link. */
  stage: ShaderStage | 'link';
  log: string;
}

/**
 * The text with `#line` directives, so that the driver's line numbers are the user's own:
 * after each preprocessor line, `#line` says which line comes next (GLSL ES 3.00: the line
 * after the directive has that number). Not after `unroll_loop_start`, which three's unroller
 * must see followed by its `for`, nor after a line continued with a backslash.
 */
export function withLineNumbers(text: string): string {
  const numbered = text.split('\n').map((line, i) => {
    const t = line.trim();
    if (!t.startsWith('#') || t.includes('unroll_loop_start') || t.endsWith('\\')) return line;
    return `${line}\n#line ${i + 2}`;
  });
  return `#line 1\n${numbered.join('\n')}`;
}

/** Lines in front of `userText` in the source the driver compiled (getShaderSource); -1 when absent. */
export function prependedLines(compiledSource: string, userText: string): number {
  const at = compiledSource.indexOf(userText);
  return at < 0 ? -1 : compiledSource.slice(0, at).split('\n').length - 1;
}

/**
 * The driver's "ERROR: 0:LINE: message" / "WARNING: 0:LINE: message" lines as diagnostics at
 * LINE - lineOffset. A message outside 1..lineCount (in code three added) goes to line 1 and
 * says so. ANGLE's trailing "compilation terminated" and counts are dropped: they add nothing.
 */
export function parseShaderLog(log: string, opts: { lineOffset?: number; lineCount?: number } = {}): EditorDiagnostic[] {
  const offset = opts.lineOffset ?? 0;
  const out: EditorDiagnostic[] = [];
  for (const raw of log.split('\n')) {
    const m = /^\s*(ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/.exec(raw);
    if (!m) continue;
    const message = m[3].trim();
    if (/compilation terminated/.test(message)) continue;
    const line = Number(m[2]) - offset;
    const inside = line >= 1 && (opts.lineCount === undefined || line <= opts.lineCount);
    out.push({
      line: inside ? line : 1,
      message: inside ? message : `${message} (at line ${m[2]} of the code three adds around yours)`,
      severity: m[1] === 'ERROR' ? 'error' : 'warning',
    });
  }
  return out;
}

/** `parseShaderLog` as text, one "line N: message" per diagnostic (for logs and status lines). */
export function describeDiagnostics(list: readonly EditorDiagnostic[]): string {
  return list.map((d) => `line ${d.line}: ${d.message}`).join('\n');
}

/**
 * Catches every compile or link failure of `renderer` (three would only log it) until the
 * returned function is called. three calls it synchronously inside render(), when a new
 * program is first used.
 */
export function watchShaderErrors(renderer: WebGLRenderer, onError: (failure: ShaderFailure) => void): () => void {
  const previous = renderer.debug.onShaderError;
  renderer.debug.onShaderError = (gl, program, vs, fs) => {
    for (const [stage, shader] of [['fragment', fs], ['vertex', vs]] as const) {
      const log = gl.getShaderInfoLog(shader)?.trim();
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return onError({ stage, log: log || `the ${stage} shader did not compile` });
    }
    onError({ stage: 'link', log: gl.getProgramInfoLog(program)?.trim() || 'the program did not link' });
  };
  return () => {
    renderer.debug.onShaderError = previous;
  };
}
