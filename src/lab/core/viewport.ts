import { WebGLRenderer } from 'three';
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
  dispose(): void;
}

/** A canvas that fills `host` and keeps its renderer sized to it, with the viewport's toolbar. */
export function createViewport(host: HTMLElement, options: { antialias?: boolean } = {}): Viewport {
  const canvas = document.createElement('canvas');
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
  const renderer = new WebGLRenderer({ canvas, antialias: options.antialias ?? true, preserveDrawingBuffer: true });
  const pixelRatio = Math.min(window.devicePixelRatio, 2);
  renderer.setPixelRatio(pixelRatio);
  const listeners: ((w: number, h: number) => void)[] = [];
  const before: (() => void)[] = [];
  const size = () => ({ width: Math.max(1, host.clientWidth), height: Math.max(1, host.clientHeight) });
  const resize = () => {
    const { width, height } = size();
    renderer.setSize(width, height, false);
    for (const l of listeners) l(width, height);
  };
  const magnifier = createMagnifier(renderer, canvas, pixelRatio, resize);
  tools.append(magnifier.control);
  const observer = new ResizeObserver(resize);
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
      const tick = (t: number) => {
        for (const b of before) b();
        frame(t);
        frames.delete(id);
        id = requestAnimationFrame(tick);
        frames.add(id);
      };
      id = requestAnimationFrame(tick);
      frames.add(id);
      return () => {
        cancelAnimationFrame(id);
        frames.delete(id);
      };
    },
    dispose() {
      for (const id of frames) cancelAnimationFrame(id);
      frames = new Set();
      observer.disconnect();
      renderer.dispose();
      canvas.remove();
      tools.remove();
    },
  };
}
