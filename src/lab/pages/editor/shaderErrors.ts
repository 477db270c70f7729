import type { WebGLRenderer } from 'three';

/**
 * Catches the next compile or link error of `renderer` (three would only log it) and
 * translates the driver's line numbers to lines of the text the user edited.
 */
export function watchShaderErrors(renderer: WebGLRenderer, onError: (message: string, compiledSource: string) => void): () => void {
  const previous = renderer.debug.onShaderError;
  renderer.debug.onShaderError = (gl, program, vs, fs) => {
    const stages: [string, WebGLShader][] = [
      ['fragment', fs],
      ['vertex', vs],
    ];
    for (const [stage, shader] of stages) {
      const log = gl.getShaderInfoLog(shader)?.trim();
      if (!log || gl.getShaderParameter(shader, gl.COMPILE_STATUS)) continue;
      onError(`${stage} shader: ${log}`, gl.getShaderSource(shader) ?? '');
      return;
    }
    onError(`link: ${gl.getProgramInfoLog(program)?.trim() || 'the program did not link'}`, '');
  };
  return () => {
    renderer.debug.onShaderError = previous;
  };
}

/** "ERROR: 0:412: …" as "line 412: …": with withLineNumbers, the driver counts the user's own lines. */
export function relabelLines(log: string): string {
  return log.replace(/ERROR: 0:(\d+):/g, (_, n) => `line ${n}:`);
}

/**
 * The edited text with `#line` directives, so that the driver's line numbers are the
 * user's own: three expands every `#include` (and unrolls loops) before compiling, which
 * shifts every line after it. After each preprocessor line, `#line` says which line comes
 * next (GLSL ES 3.00: the line after the directive has that number). Not after
 * `unroll_loop_start`, which three's unroller must see followed by its `for`, nor after a
 * line continued with a backslash.
 */
export function withLineNumbers(text: string): string {
  const lines = text.split('\n');
  const numbered = lines.map((line, i) => {
    const t = line.trim();
    if (!t.startsWith('#') || t.includes('unroll_loop_start') || t.endsWith('\\')) return line;
    return `${line}\n#line ${i + 2}`;
  });
  return `#line 1\n${numbered.join('\n')}`;
}
