import type { WebGLRenderer } from 'three';

/**
 * The WebGL context of a canvas, watched: whether it is lost now, and who to tell when it is
 * lost or restored. The browser may take a context back at any time (a GPU reset, too many
 * contexts): a page draws nothing then, says so, and must not judge what it reads back
 * (a lost context reads back zeros). `contextLost()` is the lab-wide answer for pages that
 * grade pictures (the Exercises page): true while any watched context is lost.
 */
export interface ContextWatch {
  readonly lost: boolean;
  /** Called with true when the context is lost, with false once it is restored (three has rebuilt its state by then). */
  onChange(cb: (lost: boolean) => void): () => void;
  /** Stops watching (before the canvas's context is released on purpose: that loss is no news). */
  dispose(): void;
}

const lostCanvases = new Set<HTMLCanvasElement>();

/** True while any context the lab watches is lost. */
export const contextLost = (): boolean => lostCanvases.size > 0;

/** The rendered-signal-like mark tests and tools read: document.body.dataset.contextLost = '1' while a context is lost. */
const mark = () => {
  if (contextLost()) document.body.dataset.contextLost = '1';
  else delete document.body.dataset.contextLost;
};

/**
 * Watches a renderer's canvas. The loss is prevented from being final (preventDefault: the
 * browser may then restore it); three's own listener rebuilds its state on restore, and this
 * watch tells its listeners after that.
 */
export function watchContext(renderer: WebGLRenderer): ContextWatch {
  const canvas = renderer.domElement;
  const listeners = new Set<(lost: boolean) => void>();
  let lost = renderer.getContext().isContextLost();
  const set = (now: boolean) => {
    lost = now;
    if (now) lostCanvases.add(canvas);
    else lostCanvases.delete(canvas);
    mark();
    for (const l of [...listeners]) l(now);
  };
  const onLost = (e: Event) => {
    e.preventDefault();
    set(true);
  };
  // three's own 'webglcontextrestored' listener was added first (in its constructor): it has run.
  const onRestored = () => set(false);
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);
  if (lost) set(true);
  return {
    get lost() {
      return lost;
    },
    onChange(cb) {
      listeners.add(cb);
      return () => listeners.delete(cb);
    },
    dispose() {
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      listeners.clear();
      lostCanvases.delete(canvas);
      mark();
    },
  };
}

/**
 * Gives a renderer's context back to the browser now, after what was made with it is disposed:
 * a long session of page changes would otherwise pile contexts up until the browser drops the
 * oldest ("Too many active WebGL contexts").
 */
export function releaseRenderer(renderer: WebGLRenderer, watch?: ContextWatch): void {
  watch?.dispose();
  renderer.dispose();
  if (!renderer.getContext().isContextLost()) renderer.forceContextLoss();
}
