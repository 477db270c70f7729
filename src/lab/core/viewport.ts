import { WebGLRenderer } from 'three';

export interface Viewport {
  renderer: WebGLRenderer;
  canvas: HTMLCanvasElement;
  /** CSS pixels. */
  size(): { width: number; height: number };
  onResize(cb: (width: number, height: number) => void): void;
  /** Calls `frame` on every animation frame until the returned function is called. */
  loop(frame: (timeMs: number) => void): () => void;
  dispose(): void;
}

/** A canvas that fills `host` and keeps its renderer sized to it. */
export function createViewport(host: HTMLElement, options: { antialias?: boolean } = {}): Viewport {
  const canvas = document.createElement('canvas');
  canvas.className = 'lab-canvas';
  host.appendChild(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: options.antialias ?? true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  const listeners: ((w: number, h: number) => void)[] = [];
  const size = () => ({ width: Math.max(1, host.clientWidth), height: Math.max(1, host.clientHeight) });
  const resize = () => {
    const { width, height } = size();
    renderer.setSize(width, height, false);
    for (const l of listeners) l(width, height);
  };
  const observer = new ResizeObserver(resize);
  observer.observe(host);
  resize();
  let frames = new Set<number>();
  return {
    renderer,
    canvas,
    size,
    onResize(cb) {
      listeners.push(cb);
      const { width, height } = size();
      cb(width, height);
    },
    loop(frame) {
      let id = 0;
      const tick = (t: number) => {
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
    },
  };
}
