import { Mesh, Scene, WebGLRenderTarget, type BufferGeometry, type RenderTargetOptions, type Camera, type Material, type Object3D, type WebGLRenderer } from 'three';

/** A program three is compiling or has compiled (WebGLProgram.isReady polls KHR_parallel_shader_compile). */
export interface ProgramLike {
  isReady(): boolean;
  program?: WebGLProgram;
}

/** One variant of a material's program, compiled in the background. */
export interface VariantEntry {
  state: 'queued' | 'compiling' | 'ready' | 'failed';
  programs: ProgramLike[];
  gl?: WebGL2RenderingContext;
}

/** The material whose variant is compiled. */
export interface VariantHost {
  readonly disposed: boolean;
  /** While true, a draw keeps the defines and the light pack it has (the warm-up draw). */
  warming: boolean;
}
/** A way to put a variant's defines on the material and take them off again (returns the key that was on). */
interface Defines {
  putOn(key: string): string;
}
interface DrawnProgram {
  currentProgram?: ProgramLike;
  uniformsList?: unknown;
}

interface Job {
  host: VariantHost & Material;
  programs: Defines;
  key: string;
  entry: VariantEntry;
  renderer: WebGLRenderer;
  scene: Object3D;
  camera: Camera;
  objects: Object3D[];
  /** The render target drawn into (three's programs differ by it: colour space, tone mapping). */
  target: WebGLRenderTarget | null;
}

const queue: Job[] = [];
let scheduled = false;

/** Whether this renderer compiles without blocking (KHR_parallel_shader_compile, which SwiftShader lacks). */
export const compilesInParallel = (renderer: WebGLRenderer): boolean => renderer.extensions.has('KHR_parallel_shader_compile');

/**
 * How long a light set must hold before its program is compiled where compiling blocks (no
 * KHR_parallel_shader_compile): a scene whose lights keep changing then never pays for a
 * compile, and one that settles pays once, in a task between frames.
 */
export const SETTLE_MS = 500;

/**
 * Starts compiling `key`'s program for the objects drawn with the material, after the current
 * render() has returned (three's compile cannot run inside a render): the variant's defines go
 * on, renderer.compile asks three for its program (with KHR_parallel_shader_compile, a call
 * that returns at once), and the defines come off again, so that the material keeps drawing
 * with the program it has until `entry.state` is 'ready'.
 */
export function compileVariant(job: Omit<Job, 'entry'>): VariantEntry {
  const entry: VariantEntry = { state: 'queued', programs: [] };
  queue.push({ ...job, entry });
  if (!scheduled) {
    scheduled = true;
    setTimeout(runQueue, 0);
  }
  return entry;
}

// With parallel compiling every job only starts a compile: all of them now. Without it each
// job blocks while its program links and warms up, so one job a task, the page answering
// between them (a scene of many materials would otherwise block for all of them at once).
function runQueue(): void {
  scheduled = false;
  const parallel = queue.length > 0 && compilesInParallel(queue[0].renderer);
  for (const job of queue.splice(0, parallel ? queue.length : 1)) startJob(job);
  if (queue.length > 0) {
    scheduled = true;
    setTimeout(runQueue, 0);
  }
}

function startJob({ host, programs: defines, key, entry, renderer, scene, camera, objects, target }: Job): void {
  if (host.disposed) {
    entry.state = 'failed';
    return;
  }
  const props = renderer.properties.get(host) as DrawnProgram;
  const drawnWith = props.currentProgram;
  const before = defines.putOn(key);
  const drawnInto = [renderer.getRenderTarget(), renderer.getActiveCubeFace(), renderer.getActiveMipmapLevel()] as const;
  renderer.setRenderTarget(target);
  try {
    const programs = new Set<ProgramLike>();
    for (const object of objects) {
      renderer.compile(object, camera, scene as Scene);
      const program = props.currentProgram;
      if (program) programs.add(program);
    }
    entry.programs = [...programs];
    entry.gl = renderer.getContext() as WebGL2RenderingContext;
    entry.state = entry.programs.length > 0 ? 'compiling' : 'failed';
    // Without parallel compiling, finish the link here, in this task between frames, and draw
    // once into a 1×1 target like the real one: a CPU rasteriser (SwiftShader) builds its
    // pipeline at the first draw, which would otherwise be a frame's.
    if (!compilesInParallel(renderer)) {
      for (const p of entry.programs) if (p.program) entry.gl.getProgramParameter(p.program, entry.gl.LINK_STATUS);
      warmUp(host, renderer, scene, camera, objects, target);
    }
  } catch {
    entry.state = 'failed';
  } finally {
    defines.putOn(before);
    // the material draws on with the program it had, until this one is ready
    props.currentProgram = drawnWith;
    props.uniformsList = null;
    renderer.setRenderTarget(...drawnInto);
  }
}

/** Whether the entry's programs are compiled and linked (polled: never blocks). */
export function isReady(entry: VariantEntry): boolean {
  if (entry.state === 'compiling' && entry.programs.every((p) => p.isReady())) {
    // a variant that failed to link is never drawn: the general program goes on (three has logged why)
    const linked = entry.programs.every((p) => !p.program || entry.gl?.getProgramParameter(p.program, entry.gl.LINK_STATUS) !== false);
    entry.state = linked ? 'ready' : 'failed';
  }
  return entry.state === 'ready';
}

const warmTargets = new WeakMap<WebGLRenderer, Map<string, WebGLRenderTarget>>();

// A 1×1 target of the real target's kind (the canvas: 8-bit RGBA), kept per renderer.
function warmTarget(renderer: WebGLRenderer, like: WebGLRenderTarget | null): WebGLRenderTarget {
  const t = like?.texture;
  const key = t ? `${t.type}:${t.format}:${t.colorSpace}:${like!.samples}:${like!.depthBuffer}:${like!.stencilBuffer}` : 'canvas';
  let targets = warmTargets.get(renderer);
  if (!targets) warmTargets.set(renderer, (targets = new Map()));
  let target = targets.get(key);
  if (!target) {
    const options = t ? ({ type: t.type, format: t.format, colorSpace: t.colorSpace, samples: like!.samples, depthBuffer: like!.depthBuffer, stencilBuffer: like!.stencilBuffer } as RenderTargetOptions) : {};
    targets.set(key, (target = new WebGLRenderTarget(1, 1, options)));
  }
  return target;
}

/** One draw of each object's geometry with the material (its variant on, the scene's fog and environment) into a 1×1 target. */
function warmUp(host: VariantHost & Material, renderer: WebGLRenderer, scene: Object3D, camera: Camera, objects: Object3D[], target: WebGLRenderTarget | null): void {
  const stage = new Scene();
  const real = scene as Scene;
  if (real.isScene) Object.assign(stage, { fog: real.fog, environment: real.environment });
  for (const o of objects) {
    const geometry = (o as Mesh).geometry as BufferGeometry | undefined;
    if (!geometry || !(o as Mesh).isMesh) continue;
    const proxy = new Mesh(geometry, host);
    proxy.matrixAutoUpdate = false;
    proxy.matrix.copy(o.matrixWorld);
    proxy.frustumCulled = false;
    stage.add(proxy);
  }
  const autoClear = renderer.autoClear;
  host.warming = true;
  try {
    renderer.setRenderTarget(warmTarget(renderer, target));
    renderer.autoClear = true;
    renderer.render(stage, camera);
    renderer.getContext().finish();
  } finally {
    host.warming = false;
    renderer.autoClear = autoClear;
  }
}
