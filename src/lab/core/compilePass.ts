import type { Camera, Material, Object3D, Scene, WebGLRenderer } from 'three';
import { drawEachOnce } from './drawOnce';
import { uploadEach } from './firstUploads';
import { materialsOf, nextTask, programKey, snapshot, TASK_BUDGET_MS, type Draw, type PassState, type Program, type Renderable } from './passDraws';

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
  const pending = new Set(draws.flatMap((d) => d.items.flatMap(([o, m]) => materialsOf(m).map((x) => programKey(x, o)))));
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
      for (const m of materialsOf(item[1])) pending.delete(programKey(m, item[0]));
      state.ready = linked.size;
      state.total = Math.max(linked.size, linked.size + pending.size);
      if (fresh.length || performance.now() - started > TASK_BUDGET_MS) {
        await nextTask();
        started = performance.now();
      }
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
      for (const [, m] of d.items) for (const x of materialsOf(m)) materials.add(x);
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
