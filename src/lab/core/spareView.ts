/**
 * A WebGL context made for a page while its code loads: creating one is a long sync task
 * (100–450 ms on SwiftShader), so it is made in a task of its own, before the page's mount,
 * which takes it (createViewport) instead of making its own. Sized to the host: a live resize
 * is a sync reallocation as long. Pages say in their meta.ts that they draw in the lab's
 * viewport (`view`); a spare no page took is given back to the browser.
 */
export interface SpareView {
  host: HTMLElement;
  canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  antialias: boolean;
}

let spare: SpareView | null = null;

const drop = (s: SpareView) => s.gl.getExtension('WEBGL_lose_context')?.loseContext();

/** Makes the spare for `host` (a canvas of the host's size, not yet in the page). */
export function prepareSpare(host: HTMLElement, antialias: boolean, pixelRatio: number): void {
  releaseSpare();
  const canvas = document.createElement('canvas');
  // The class first: whoever watches the lab's canvases (the tests) sees this context made.
  canvas.className = 'lab-canvas';
  canvas.width = Math.floor(Math.max(1, host.clientWidth) * pixelRatio);
  canvas.height = Math.floor(Math.max(1, host.clientHeight) * pixelRatio);
  // three's WebGLRenderer asks for these when it makes its own (viewport.ts asks for the rest).
  const gl = canvas.getContext('webgl2', { antialias, preserveDrawingBuffer: true, alpha: true, depth: true, stencil: false, premultipliedAlpha: true, powerPreference: 'default', failIfMajorPerformanceCaveat: false });
  if (gl) spare = { host, canvas, gl, antialias };
}

/** The spare, when it was made for this host, with these attributes and at this size (else it is given back). */
export function takeSpare(host: HTMLElement, antialias: boolean, width: number, height: number): SpareView | null {
  const s = spare;
  spare = null;
  if (!s) return null;
  if (s.host === host && s.antialias === antialias && s.canvas.width === width && s.canvas.height === height && !s.gl.isContextLost()) return s;
  drop(s);
  return null;
}

export function releaseSpare(): void {
  if (spare) drop(spare);
  spare = null;
}
