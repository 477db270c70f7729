// The lab's renderer switch: a page draws with the viewport's WebGLRenderer and our GLSL
// classes, or with three's WebGPURenderer and our node classes (webgpuView.ts, loaded only when
// asked for). The choice is a page option like any other (RENDERER_OPTION, in the page's schema,
// so the URL keeps it); the page calls `set` from its apply and draws with `renderer`.
import type { WebGLRenderer } from 'three';
import type { Schema } from '../../params/schema';
import type { Viewport } from './viewport';
import type { WebGPUView } from './webgpuView';

/** The option, declared once: each page spreads it into its own schema. */
export const RENDERER_OPTION = {
  renderer: {
    type: 'enum',
    values: ['WebGL', 'WebGPU'],
    default: 'WebGL',
    group: 'Renderer',
    label: 'renderer',
    doc: "'WebGL': WebGLRenderer with the GLSL materials (PhongModelMaterial, PatternMaterial, TextureMaterial). 'WebGPU': three's WebGPURenderer with their node twins (PhongModelNodeMaterial, PatternNodeMaterial, TextureNodeMaterial) and PackedLighting, the same options; the picture is the same. Without a WebGPU adapter WebGPURenderer runs on its WebGL 2 backend: the view says which.",
  },
} as const satisfies Schema;

export type RendererChoice = (typeof RENDERER_OPTION.renderer.values)[number];

export interface RendererSwitch {
  /** What the page draws with now: the viewport's WebGLRenderer, or WebGPURenderer once it has started. */
  readonly renderer: WebGLRenderer;
  /** What draws now ('WebGPU' only once WebGPURenderer has started). */
  readonly drawing: RendererChoice;
  /** Switches (WebGPURenderer starts asynchronously; WebGL draws meanwhile). */
  set(choice: string): void;
  /** A page feature the WebGPU picture leaves out, in words (null: it is drawn, or WebGL draws). */
  lacking(key: string, text: string | null): void;
  dispose(): void;
}

const NOTICE = 'renderer';
export const BACKEND_TEXT = {
  native: 'Renderer: WebGPU (native).',
  fallback: 'Renderer: WebGPU renderer on its WebGL 2 backend (this browser gave no WebGPU adapter).',
};

/**
 * The switch for a page's viewport. The host's data-backend says what draws ('webgl',
 * 'webgpu' or 'webgpu-webgl2'; 'starting' meanwhile), for tests and scripts. The viewport's
 * WebGL canvas stays under WebGPU's, idle: it keeps the pointer, the keyboard and the magnifier.
 */
export function createRendererSwitch(view: Viewport, { antialias = true } = {}): RendererSwitch {
  const host = view.canvas.parentElement!;
  let wanted: RendererChoice = 'WebGL';
  let gpu: WebGPUView | null = null;
  let starting: Promise<void> | null = null;
  let disposed = false;
  const own = new Map<string, string>();
  let fromTwins: string[] = [];
  const show = () => {
    if (wanted !== 'WebGPU' || !gpu) return view.notice(NOTICE, null);
    const texts = [gpu.native ? BACKEND_TEXT.native : BACKEND_TEXT.fallback, ...own.values(), ...fromTwins];
    view.notice(NOTICE, texts.join(' '));
  };
  const mark = (backend: string) => (host.dataset.backend = backend);
  mark('webgl');

  const stop = () => {
    gpu?.dispose();
    gpu = null;
    fromTwins = [];
    mark('webgl');
    show();
  };
  const start = () => {
    mark('starting');
    view.notice(NOTICE, 'Renderer: starting WebGPURenderer… (WebGL draws meanwhile)');
    starting = import('./webgpuView')
      .then((m) => m.createWebGPUView(view.renderer, antialias, (notes) => ((fromTwins = notes), show())))
      .then(
        (made) => {
          starting = null;
          if (disposed || wanted !== 'WebGPU') return made.dispose();
          gpu = made;
          mark(made.native ? 'webgpu' : 'webgpu-webgl2');
          show();
        },
        (e: unknown) => {
          starting = null;
          mark('webgl');
          view.notice(NOTICE, `Renderer: WebGPURenderer could not start (${(e as Error).message}); WebGL draws.`);
        },
      );
  };

  return {
    get renderer() {
      return gpu?.renderer ?? view.renderer;
    },
    get drawing() {
      return gpu ? 'WebGPU' : 'WebGL';
    },
    set(choice) {
      wanted = choice === 'WebGPU' ? 'WebGPU' : 'WebGL';
      if (wanted === 'WebGL') stop();
      else if (!gpu && !starting) start();
    },
    lacking(key, text) {
      if (text === null) own.delete(key);
      else own.set(key, text);
      show();
    },
    dispose() {
      disposed = true;
      wanted = 'WebGL';
      stop();
      view.notice(NOTICE, null);
      delete host.dataset.backend;
    },
  };
}
