import type { Camera, Material, Object3D, Scene, Texture, WebGLRenderer, WebGLRenderTarget } from 'three';
import { drawOnce } from './drawOnce';

type Program = { isReady(): boolean; getUniforms(): unknown };
type Renderable = Object3D & { material?: Material | Material[] };

/** One draw the page's frame asked for: what it would have drawn with, as it was at that moment. */
interface Draw {
  scene: Object3D;
  camera: Camera;
  target: WebGLRenderTarget | null;
  /** Each renderable object with the material(s) it had then (a page may swap materials between two draws). */
  items: [Renderable, Material | Material[]][];
  /** The objects the draw would show (visible, as are all their parents). */
  shown: Set<Object3D>;
}

export interface CompilePass {
  /** Resolves once every program the frame would draw with is linked (or the pass was cancelled). */
  done: Promise<void>;
  /**
   * Programs linked so far, and how many there are (an estimate until the last is reached:
   * materials that turn out to share a program drop out); then, in the 'draws' phase, objects
   * drawn once so far, of how many (textures uploaded, in the 'textures' phase between).
   */
  progress(): { phase: PassState['phase']; ready: number; total: number };
  /** Stops between two programs (the page went, or the context was lost). */
  cancel(): void;
}

export interface PassState {
  phase: 'programs' | 'textures' | 'draws';
  ready: number;
  total: number;
  cancelled: boolean;
}

/** A task's work before it yields, besides the one program it links. */
const TASK_BUDGET_MS = 30;

const isRenderable = (o: Object3D): o is Renderable => {
  const r = o as Renderable & { isMesh?: boolean; isPoints?: boolean; isLine?: boolean; isSprite?: boolean };
  return !!(r.isMesh || r.isPoints || r.isLine || r.isSprite) && !!r.material;
};

/** The next task of the event loop (a timeout: the browser may paint the progress line between two). */
const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/**
 * What decides a material's program, as far as can be told without compiling it: materials
 * with the same key almost always share one, so the progress line counts keys, not materials.
 */
function programKey(m: Material, o: Object3D): string {
  const x = m as Material & { defines?: Record<string, unknown>; customProgramCacheKey(): string };
  const obj = o as Object3D & { isSkinnedMesh?: boolean; isInstancedMesh?: boolean; morphTargetInfluences?: number[] };
  return [m.type, x.customProgramCacheKey(), JSON.stringify(x.defines ?? {}), obj.isSkinnedMesh, obj.isInstancedMesh, !!obj.morphTargetInfluences, o.receiveShadow].join('|');
}

function snapshot(scene: Object3D, camera: Camera, target: WebGLRenderTarget | null): Draw {
  const items: Draw['items'] = [];
  scene.traverse((o) => {
    if (isRenderable(o)) items.push([o, o.material!]);
  });
  const shown = new Set<Object3D>();
  scene.traverseVisible((o) => shown.add(o));
  return { scene, camera, target, items, shown };
}

/**
 * Compiles one object alone, with the material it had at the draw: a stand-in that inherits
 * everything from it but has no children (three's compile would walk them too) and that
 * material. Returns the materials' programs.
 */
function compileOne(renderer: WebGLRenderer, draw: Draw, [object, material]: Draw['items'][number]): Set<Program> {
  const alone = Object.create(object) as Renderable;
  alone.children = [];
  alone.material = material;
  const programs = new Set<Program>();
  // The lights are the drawn scene's (three takes them from the target scene, whatever it is).
  for (const m of renderer.compile(alone, draw.camera, draw.scene as Scene)) {
    const p = (renderer.properties.get(m) as { currentProgram?: Program }).currentProgram;
    if (p) programs.add(p);
  }
  return programs;
}

/**
 * Without KHR_parallel_shader_compile (SwiftShader): one program per task. three's compile only
 * queues a program's compile and link; the first status query waits for them. So each new
 * program is queried (getUniforms: three's own first use, with its error report) in the task
 * that made it, and the task yields: no task waits on more than one program.
 */
async function compileInTasks(renderer: WebGLRenderer, draws: Draw[], state: PassState): Promise<void> {
  const linked = new Set<Program>();
  const pending = new Set(draws.flatMap((d) => d.items.flatMap(([o, m]) => (Array.isArray(m) ? m : [m]).map((x) => programKey(x, o)))));
  state.total = pending.size;
  for (const draw of draws) {
    let started = performance.now();
    for (const item of draw.items) {
      if (state.cancelled) return;
      const before = renderer.getRenderTarget();
      renderer.setRenderTarget(draw.target);
      let fresh: Program[];
      try {
        fresh = [...compileOne(renderer, draw, item)].filter((p) => !linked.has(p));
      } finally {
        renderer.setRenderTarget(before);
      }
      for (const p of fresh) {
        p.getUniforms();
        linked.add(p);
      }
      for (const m of Array.isArray(item[1]) ? item[1] : [item[1]]) pending.delete(programKey(m, item[0]));
      state.ready = linked.size;
      state.total = Math.max(linked.size, linked.size + pending.size);
      if (fresh.length || performance.now() - started > TASK_BUDGET_MS) {
        await nextTask();
        started = performance.now();
      }
    }
  }
}

/** The textures a material draws with: its own texture properties and its uniforms' (a ShaderMaterial's). */
function texturesOf(m: Material, into: Set<Texture>): void {
  const found = (v: unknown) => {
    if ((v as Texture | null)?.isTexture) into.add(v as Texture);
  };
  for (const v of Object.values(m)) found(v);
  const uniforms = (m as Material & { uniforms?: Record<string, { value?: unknown }> }).uniforms;
  for (const u of Object.values(uniforms ?? {})) (Array.isArray(u?.value) ? u.value : [u?.value]).forEach(found);
}

/**
 * Each texture's first upload in its own task (initTexture, then finish): a big image, or one
 * that makes mipmaps, is paid alone and not inside a draw.
 */
async function uploadEach(renderer: WebGLRenderer, draws: Draw[], state: PassState): Promise<void> {
  const textures = new Set<Texture>();
  for (const d of draws) for (const [o, m] of d.items) if (d.shown.has(o)) for (const x of Array.isArray(m) ? m : [m]) texturesOf(x, textures);
  // What three uploads at the next use: a version the GPU does not have yet (three's own test).
  const fresh = [...textures].filter((t) => !t.isRenderTargetTexture && t.version > 0 && (renderer.properties.get(t) as { __version?: number }).__version !== t.version);
  Object.assign(state, { phase: 'textures', ready: 0, total: fresh.length });
  for (const t of fresh) {
    if (state.cancelled) return;
    renderer.initTexture(t);
    renderer.getContext().finish();
    state.ready++;
    await nextTask();
  }
}

/**
 * Then each shown object drawn once, alone, into one pixel (drawOnce), as many a task as fit
 * TASK_BUDGET_MS: what a program's first draw costs besides its link is paid a task at a time.
 * Objects of one draw that share a program and a geometry layout are drawn once for all.
 */
async function drawEachOnce(renderer: WebGLRenderer, draws: Draw[], state: PassState): Promise<void> {
  const work = draws.flatMap((d) => {
    const seen = new Set<string>();
    return d.items
      .filter(([o, m]) => {
        if (!d.shown.has(o)) return false;
        const key = [(Array.isArray(m) ? m : [m]).map((x) => programKey(x, o)).join(','), Object.keys((o as Object3D & { geometry?: { attributes: object } }).geometry?.attributes ?? {}).join(','), o.castShadow].join(' ');
        if (seen.has(key)) return false;
        seen.add(key);
        return true;
      })
      .map(([o]) => [d, o] as const);
  });
  Object.assign(state, { phase: 'draws', ready: 0, total: work.length });
  let started = performance.now();
  for (const [draw, object] of work) {
    if (state.cancelled) return;
    drawOnce(renderer, draw, object);
    state.ready++;
    if (performance.now() - started > TASK_BUDGET_MS) {
      await nextTask();
      started = performance.now();
    }
  }
}

/** With the extension: three's compileAsync, the browser links off the main thread. */
function compileInParallel(renderer: WebGLRenderer, draws: Draw[], state: PassState): Promise<void> {
  const materials = new Set<Material>();
  const waits = draws.map((d) => {
    const before = renderer.getRenderTarget();
    renderer.setRenderTarget(d.target);
    try {
      const compiled = renderer.compileAsync(d.scene, d.camera);
      for (const [, m] of d.items) for (const x of Array.isArray(m) ? m : [m]) materials.add(x);
      return compiled;
    } finally {
      renderer.setRenderTarget(before);
    }
  });
  const count = () => {
    const programs = new Set<Program>();
    for (const m of materials) {
      const p = (renderer.properties.get(m) as { currentProgram?: Program }).currentProgram;
      if (p) programs.add(p);
    }
    state.total = programs.size;
    state.ready = [...programs].filter((p) => p.isReady()).length;
  };
  count();
  const timer = setInterval(count, 50);
  return Promise.all(waits).then(() => (clearInterval(timer), count()));
}

/**
 * A frame drawn as a compile pass: every `renderer.render(scene, camera)` the page's frame asks
 * for is recorded (with the materials and render target of that moment) and nothing is drawn;
 * the programs are then compiled without blocking the main thread for long (see compileInTasks,
 * compileInParallel). The first real frame finds every program linked, instead of blocking on
 * each link in turn (a page's mount was one task of a second or more).
 */
export function compilePass(renderer: WebGLRenderer, frame: () => void): CompilePass {
  const draws: Draw[] = [];
  const render = renderer.render;
  renderer.render = (scene: Object3D, camera: Camera) => {
    draws.push(snapshot(scene, camera, renderer.getRenderTarget()));
  };
  try {
    frame();
  } finally {
    renderer.render = render;
  }
  const state: PassState = { phase: 'programs', ready: 0, total: 0, cancelled: false };
  const parallel = renderer.extensions.has('KHR_parallel_shader_compile');
  const done = nextTask()
    .then(() => (parallel ? compileInParallel(renderer, draws, state) : compileInTasks(renderer, draws, state)))
    .then(() => uploadEach(renderer, draws, state))
    .then(() => drawEachOnce(renderer, draws, state));
  return {
    done,
    progress: () => ({ phase: state.phase, ready: state.ready, total: state.total }),
    cancel() {
      state.cancelled = true;
    },
  };
}
