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

/** "ERROR: 0:412: …" counts lines of the whole shader three sends; `offset` is where the user's text starts in it. */
export function relabelLines(log: string, offset: number): string {
  return log.replace(/ERROR: 0:(\d+):/g, (_, n) => `line ${Number(n) - offset}:`);
}

/** 0-based line of the compiled source where the edited text begins (its first non-empty line). */
export function offsetOf(compiled: string, edited: string): number {
  const first = edited.split('\n').find((l) => l.trim() !== '') ?? '';
  const i = compiled.split('\n').indexOf(first);
  return i < 0 ? 0 : i - edited.split('\n').indexOf(first);
}
