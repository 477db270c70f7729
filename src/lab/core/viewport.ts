import { WebGLRenderer } from 'three';
import { compilePass, type CompilePass } from './compilePass';
import { releaseRenderer, watchContext, type ContextWatch } from './glContext';
import { holdRendered } from './renderedSignal';
import { takeSpare } from './spareView';
import { createMagnifier, type Magnifier } from './magnifier';
import './view.css';

export interface Viewport {
  renderer: WebGLRenderer;
  canvas: HTMLCanvasElement;
  /** The viewport's buttons (Reset view, the pixel magnifier), top right: add a page's own here. */
  tools: HTMLElement;
  /** Renders at 1/n resolution shown as blocks; owns the renderer's pixel ratio. */
  magnifier: Magnifier;
  /** The unmagnified pixel ratio (device pixels per CSS pixel, at most 2). */
  pixelRatio: number;
  /** CSS pixels. */
  size(): { width: number; height: number };
  /** Called now and whenever the CSS size or the drawing buffer's resolution (the magnifier) changes. */
  onResize(cb: (width: number, height: number) => void): void;
  /** Called before every frame `loop` draws (the camera restores a kept view here, at the first). */
  beforeFrame(cb: () => void): void;
  /** Calls `frame` on every animation frame until the returned function is called. */
  loop(frame: (timeMs: number) => void): () => void;
  /** The canvas's WebGL context: lost or not, and when that changes (the loop draws nothing while it is lost). */
  context: ContextWatch;
  /**
   * Called when what was drawn before is gone: once the context is restored (three has rebuilt
   * its state), and after a compile pass (which drew nothing). Redraw what is not redrawn every
   * frame, remake what lived in the old context.
   */
  onRestored(cb: () => void): void;
  /**
   * The next frame is a compile pass (core/compilePass.ts): its draws start compiling their
   * programs in parallel and draw nothing; frames resume, and the rendered signal may rise, once
   * every program is linked, with a progress line meanwhile. The loop's first frame is one.
   */
  precompile(): void;
  /** A line of text over the view (textContent), kept under `key` until set to null: the context lost, a kept view dropped. */
  notice(key: string, text: string | null): void;
  /** Disposes the renderer and gives its context back to the browser. */
  dispose(): void;
}

const LOST_TEXT = 'The browser took this view’s WebGL context away (a GPU reset, or too many views open): nothing is drawn until it gives it back. Nothing you set is lost.';

/** The viewport's lines of text over the picture (role=status: read out as they come). */
function noticeBox(host: HTMLElement) {
  const box = document.createElement('div');
  box.className = 'view-notice';
  box.setAttribute('role', 'status');
  box.hidden = true;
  host.append(box);
  const lines = new Map<string, string>();
  return {
    box,
    set(key: string, text: string | null) {
      if (text === null) lines.delete(key);
      else lines.set(key, text);
      box.replaceChildren(...[...lines.values()].map((t) => Object.assign(document.createElement('p'), { textContent: t })));
      box.hidden = lines.size === 0;
    },
  };
}

/** A canvas that fills `host` and keeps its renderer sized to it, with the viewport's toolbar. */
export function createViewport(host: HTMLElement, options: { antialias?: boolean } = {}): Viewport {
  const pixelRatio = Math.min(window.devicePixelRatio, 2);
  // A context made while the page's code loaded (spareView.ts), when it fits; else one made now.
  // The canvas has its final size before the context exists: a resize of a live context is a
  // sync reallocation (200–500 ms on SwiftShader), writing the same size again costs nothing.
  const first = { width: Math.max(1, host.clientWidth), height: Math.max(1, host.clientHeight) };
  const antialias = options.antialias ?? true;
  const made = takeSpare(host, antialias, Math.floor(first.width * pixelRatio), Math.floor(first.height * pixelRatio));
  const canvas = made?.canvas ?? document.createElement('canvas');
  if (!made) {
    canvas.width = Math.floor(first.width * pixelRatio);
    canvas.height = Math.floor(first.height * pixelRatio);
  }
  canvas.className = 'lab-canvas';
  // The CSS size is the host's whatever the drawing buffer's resolution (the magnifier draws fewer pixels).
  Object.assign(canvas.style, { width: '100%', height: '100%', display: 'block' });
  // orbitCamera.ts makes it focusable (keyboard orbit) and names the keys.
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'Rendered view');
  const tools = document.createElement('div');
  tools.className = 'view-tools';
  tools.setAttribute('role', 'toolbar');
  tools.setAttribute('aria-label', 'View');
  host.append(canvas, tools);
  const renderer = new WebGLRenderer({ canvas, context: made?.gl, antialias, preserveDrawingBuffer: true });
  // Given a context, three takes its alpha (true) for the clear's: opaque, as when it makes its own.
  if (made) renderer.setClearAlpha(1);
  // Not setPixelRatio: it would write the canvas's size times the ratio first.
  renderer.setDrawingBufferSize(first.width, first.height, pixelRatio);
  const listeners: ((w: number, h: number) => void)[] = [];
  const before: (() => void)[] = [];
  const restored: (() => void)[] = [];
  const notices = noticeBox(host);
  const context = watchContext(renderer);
  context.onChange((lost) => {
    notices.set('context', lost ? LOST_TEXT : null);
    if (!lost) for (const r of restored) r();
  });
  const size = () => ({ width: Math.max(1, host.clientWidth), height: Math.max(1, host.clientHeight) });
  const resize = () => {
    resizeDue = false;
    const { width, height } = size();
    renderer.setSize(width, height, false);
    for (const l of listeners) l(width, height);
  };
  // The first frame of a mount compiles its programs in parallel instead of drawing.
  let compileDue = true;
  let compiling = false;
  let disposed = false;
  let cancelCompile = () => {};
  const compileFrame = (frame: () => void) => {
    compileDue = false;
    compiling = true;
    const release = holdRendered();
    let finished = false;
    // redraw: the pass drew nothing, so what pages draw once (not every frame) is drawn again.
    const end = (redraw: boolean) => {
      if (finished) return;
      finished = true;
      compiling = false;
      release();
      notices.set('compile', null);
      if (redraw && !disposed) for (const r of restored) r();
    };
    let pass: CompilePass;
    try {
      pass = compilePass(renderer, frame);
    } catch (e) {
      end(false);
      throw e;
    }
    const progress = () => {
      if (finished || disposed) return;
      const { phase, ready, total } = pass.progress();
      const step = Math.min(ready + 1, total);
      notices.set('compile', !total ? 'compiling programs' : phase === 'programs' ? `compiling ${step} of ${total} programs` : phase === 'textures' ? `uploading ${step} of ${total} textures` : `first draws: ${step} of ${total}`);
      setTimeout(progress, 50);
    };
    progress();
    // A lost context never finishes compiling: the pass ends there, and the restore redraws.
    const stopOnLoss = context.onChange((lost) => lost && (pass.cancel(), end(false)));
    cancelCompile = () => pass.cancel();
    void pass.done.then(
      () => {
        stopOnLoss();
        end(true);
      },
      (e: unknown) => {
        stopOnLoss();
        end(false);
        notices.set('compile-error', `Compiling the programs failed: ${(e as Error).message}`);
      },
    );
  };
  // A storm of size changes costs one resize per animation frame, done just before that frame's
  // draw (a resize clears the canvas: done after it, the picture would flash empty).
  let resizeDue = false;
  let loops = 0;
  const resizeSoon = () => {
    if (resizeDue) return;
    resizeDue = true;
    if (!loops) requestAnimationFrame(() => resizeDue && resize());
  };
  const magnifier = createMagnifier(renderer, canvas, pixelRatio, resize);
  tools.append(magnifier.control);
  const observer = new ResizeObserver(resizeSoon);
  observer.observe(host);
  resize();
  let frames = new Set<number>();
  return {
    renderer,
    canvas,
    tools,
    magnifier,
    pixelRatio,
    size,
    onResize(cb) {
      listeners.push(cb);
      const { width, height } = size();
      cb(width, height);
    },
    beforeFrame(cb) {
      before.push(cb);
    },
    loop(frame) {
      let id = 0;
      let running = true;
      loops++;
      const tick = (t: number) => {
        if (resizeDue) resize();
        // Lost, the context draws nothing and reads back zeros: the page waits for it.
        if (!context.lost && !compiling) {
          for (const b of before) b();
          if (compileDue) compileFrame(() => frame(t));
          else frame(t);
        }
        frames.delete(id);
        id = requestAnimationFrame(tick);
        frames.add(id);
      };
      id = requestAnimationFrame(tick);
      frames.add(id);
      return () => {
        if (running) loops--;
        running = false;
        cancelAnimationFrame(id);
        frames.delete(id);
      };
    },
    context,
    onRestored(cb) {
      restored.push(cb);
    },
    notice: (key, text) => notices.set(key, text),
    precompile() {
      compileDue = true;
    },
    dispose() {
      disposed = true;
      cancelCompile();
      for (const id of frames) cancelAnimationFrame(id);
      frames = new Set();
      observer.disconnect();
      releaseRenderer(renderer, context);
      canvas.remove();
      tools.remove();
      notices.box.remove();
    },
  };
}
