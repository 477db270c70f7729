// The WebGPU side of the renderer switch (rendererSwitch.ts loads it on demand, so a WebGL page
// never loads three/webgpu): a WebGPURenderer with PackedLighting on a canvas of its own over
// the viewport's, kept at the viewport's size, resolution and output settings, and what the page
// draws with in its place. Its render() draws the scene with the node twins of the page's
// materials (nodeTwins.ts) and puts the page's materials back.
import { Color, type Camera, type Material, type Object3D, type Scene, type WebGLRenderer } from 'three';
import { WebGPURenderer } from 'three/webgpu';
import { PackedLighting } from '../../webgpu/index';
import { NodeTwins } from './nodeTwins';

export interface WebGPUView {
  /** What the page draws with: WebGPURenderer, with render() drawing the node twins. */
  renderer: WebGLRenderer;
  /** Native WebGPU, or three's fallback onto WebGL 2 (no adapter). */
  native: boolean;
  canvas: HTMLCanvasElement;
  twins: NodeTwins;
  dispose(): void;
}

type Slot = Material | Material[];
const clear = new Color();
const noPrograms = { get: () => ({}) };
interface Drawable extends Object3D {
  material?: Slot;
}

/** Puts each object's twin on (hiding those with none) and returns what puts the page's back. */
function wearTwins(scene: Object3D, twins: NodeTwins): () => void {
  const undo: (() => void)[] = [];
  scene.traverseVisible((o: Drawable) => {
    const slot = o.material;
    if (!slot) return;
    const list = Array.isArray(slot) ? slot : [slot];
    const worn = list.map((m) => twins.twinOf(m));
    if (worn.some((m) => m === null)) {
      o.visible = false;
      undo.push(() => (o.visible = true));
      return;
    }
    if (worn.every((m, i) => m === list[i])) return;
    o.material = Array.isArray(slot) ? (worn as Material[]) : worn[0]!;
    undo.push(() => (o.material = slot));
  });
  return () => undo.forEach((u) => u());
}

/** The output settings the page keeps on the viewport's renderer (colour management, shadows, clear colour), copied over. */
function followSettings(from: WebGLRenderer, to: WebGPURenderer): void {
  to.outputColorSpace = from.outputColorSpace;
  to.toneMapping = from.toneMapping;
  to.toneMappingExposure = from.toneMappingExposure;
  to.shadowMap.enabled = from.shadowMap.enabled;
  to.shadowMap.type = from.shadowMap.type;
}

/** `onNotes`: called when what the frames could not draw as WebGL draws it changes (in words). */
export async function createWebGPUView(gl: WebGLRenderer, antialias: boolean, onNotes: (notes: string[]) => void): Promise<WebGPUView> {
  const canvas = document.createElement('canvas');
  canvas.className = 'lab-canvas lab-canvas-webgpu';
  // The viewport's canvas under it keeps the pointer and the keyboard (orbit, magnifier keys).
  canvas.style.pointerEvents = 'none';
  canvas.setAttribute('aria-hidden', 'true');
  const gpu = new WebGPURenderer({ canvas, antialias, alpha: false });
  gpu.lighting = new PackedLighting();
  await gpu.init();
  gl.domElement.after(canvas);
  const twins = new NodeTwins();
  const size = () => {
    const pixelRatio = gl.getPixelRatio();
    const { width, height } = gl.domElement;
    gpu.setDrawingBufferSize(width / pixelRatio, height / pixelRatio, pixelRatio);
    // The magnifier's blocks: its fewer pixels shown as squares, as on the viewport's canvas.
    canvas.style.imageRendering = gl.domElement.style.imageRendering;
  };
  // A frame's draws are synchronous: their notes are read once the frame's task is done with them.
  let collecting = false;
  let shown = '';
  const collect = () => {
    if (collecting) return;
    collecting = true;
    queueMicrotask(() => {
      collecting = false;
      const notes = twins.take();
      if (notes.join('\n') !== shown) onNotes(notes);
      shown = notes.join('\n');
    });
  };
  const render = (scene: Object3D, camera: Camera) => {
    collect();
    if (canvas.width !== gl.domElement.width || canvas.height !== gl.domElement.height) size();
    followSettings(gl, gpu);
    gpu.setClearColor(gl.getClearColor(clear), gl.getClearAlpha());
    const putBack = wearTwins(scene, twins);
    try {
      gpu.render(scene as Scene, camera);
    } finally {
      putBack();
    }
  };
  // Everything else the page asks of its renderer (viewport, scissor, shadowMap…) is WebGPURenderer's own.
  const renderer = new Proxy(gpu, {
    get(target, key) {
      if (key === 'render') return render;
      // WebGL's program cache, asked for by the program counters: WebGPU compiles no WebGL program.
      if (key === 'properties') return noPrograms;
      const value = Reflect.get(target, key, target) as unknown;
      return typeof value === 'function' ? value.bind(target) : value;
    },
  }) as unknown as WebGLRenderer;
  size();
  return {
    renderer,
    native: (gpu.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true,
    canvas,
    twins,
    dispose() {
      twins.dispose();
      const backend = gpu.backend as unknown as { isWebGPUBackend?: boolean; gl?: WebGL2RenderingContext; context?: { unconfigure(): void } };
      void gpu.dispose();
      // Given back now, not when the canvas is collected (contexts pile up over many switches).
      if (backend.isWebGPUBackend) backend.context?.unconfigure();
      else backend.gl?.getExtension('WEBGL_lose_context')?.loseContext();
      canvas.remove();
    },
  };
}
