// Bench scene for bench/scene.bench.ts: a 100-mesh scene under eight lights of every kind
// (two casting shadows) and fog, drawn with three's MeshPhongMaterial or with our
// PhongModelMaterial({ brdf: 'three', … }) from the same parameters, timed per frame.
// The page keeps one scene and both material sets; a variant is chosen by swapping
// mesh.material, so both draw the very same geometry, lights and shadow maps.
import {
  AmbientLight,
  BoxGeometry,
  Color,
  DirectionalLight,
  Fog,
  HemisphereLight,
  Mesh,
  MeshPhongMaterial,
  PCFShadowMap,
  PerspectiveCamera,
  PlaneGeometry,
  PointLight,
  Scene,
  SphereGeometry,
  SpotLight,
  TorusKnotGeometry,
  WebGLRenderer,
  type BufferGeometry,
  type Material,
} from 'three';
import { PhongModelMaterial } from '../../../src/materials/PhongModelMaterial';

export type SceneVariant = 'three' | 'ours';

/** MeshPhongMaterial's parameters, the same object handed to both materials. */
interface PhongParams {
  color: number;
  specular: number;
  shininess: number;
}

export interface SceneBenchSetup {
  /** 'timer query': EXT_disjoint_timer_query_webgl2; 'finish': wall time of render + gl.finish() + 1-pixel readPixels. */
  gpuTiming: 'timer query' | 'finish';
  meshes: number;
  /** Objects on the grid, x × z (the ground plane besides). */
  grid: [number, number];
  materials: number;
  lights: Record<string, number>;
  shadowedLights: number;
  /** Per variant: why its materials could not be made (the constructor threw), or null. */
  errors: Record<SceneVariant, string | null>;
}

export interface SceneFrameSamples {
  /** ms inside renderer.render (performance.now around the call). */
  js: number[];
  /** Wall time of render + gl.finish() + 1-pixel readPixels, ms. */
  wall: number[];
  /** renderer.info.render of the last frame: draw calls (shadow passes included) and triangles. */
  calls: number;
  triangles: number;
}

export interface SceneGpuSamples {
  /** ms per frame on the GPU (timer query) or the render + sync wall time (see gpuTiming). */
  gpu: number[];
  /** Frames whose timer query was discarded (GPU_DISJOINT_EXT): not in `gpu`. */
  disjoint: number;
}

interface TimerQueryExt {
  TIME_ELAPSED_EXT: number;
  GPU_DISJOINT_EXT: number;
}

interface State {
  renderer: WebGLRenderer;
  gl: WebGL2RenderingContext;
  timer: TimerQueryExt | null;
  scene: Scene;
  camera: PerspectiveCamera;
  meshes: Mesh[];
  /** Per variant, the material of each mesh (shared instances where meshes share a material). */
  materials: Partial<Record<SceneVariant, Material[]>>;
  geometries: BufferGeometry[];
  current: SceneVariant | null;
  pixel: Uint8Array;
  /** The last sceneBenchFrames call's timer queries, or its wall times without a timer query (see sceneBenchGpuTimes). */
  pending: { queries: WebGLQuery[]; wall: number[] };
}

/**
 * Waits for the GPU. Chromium's WebGL finish() is only a flush (it returns at once, the frame
 * still queued), so a 1-pixel readPixels after it is what makes the wait real.
 */
function sync(s: State): void {
  s.gl.finish();
  s.gl.readPixels(0, 0, 1, 1, s.gl.RGBA, s.gl.UNSIGNED_BYTE, s.pixel);
}

let state: State | null = null;

function must(): State {
  if (!state) throw new Error('scene bench: call sceneBenchSetup first');
  return state;
}

/** Grid layout: GRID_X × GRID_Z objects (99) plus the ground plane = 100 meshes. */
const GRID_X = 11;
const GRID_Z = 9;
const SPACING = 2.2;

/** One P per mesh: varied colours and highlights; every fifth mesh shares the previous mesh's material. */
function paramsPerMesh(count: number): { params: PhongParams[]; materialOf: number[] } {
  const params: PhongParams[] = [];
  const materialOf: number[] = [];
  const c = new Color();
  for (let i = 0; i < count; i++) {
    if (i % 5 === 4) {
      materialOf.push(materialOf[i - 1]);
      continue;
    }
    c.setHSL((i * 0.137) % 1, 0.55 + 0.3 * ((i * 7) % 3) / 2, 0.35 + 0.25 * ((i * 5) % 4) / 3);
    const s = 0.15 + 0.85 * (((i * 3) % 7) / 6);
    params.push({ color: c.getHex(), specular: new Color(s, s, s).getHex(), shininess: 5 + ((i * 13) % 96) });
    materialOf.push(params.length - 1);
  }
  return { params, materialOf };
}

function makeMaterials(variant: SceneVariant, params: PhongParams[]): Material[] {
  return params.map((P) =>
    variant === 'three'
      ? new MeshPhongMaterial(P)
      : // PhongModelMaterial takes MeshPhongMaterial's parameter names; brdf 'three' is three's BRDF.
        new PhongModelMaterial({ brdf: 'three', ...P }),
  );
}

function assign(s: State, variant: SceneVariant): void {
  if (s.current === variant) return;
  const set = s.materials[variant];
  if (!set) throw new Error(`scene bench: no materials for "${variant}"`);
  s.meshes.forEach((m, i) => (m.material = set[i]));
  s.current = variant;
}

/**
 * Draws a variant, a frame every 20 ms, until every material of ours draws with its program
 * for the scene (lightLoop 'auto' compiles it in the background) or 60 s have passed; returns
 * the programs they draw with.
 */
export async function sceneBenchSettle(a: { variant: SceneVariant }): Promise<string[]> {
  const s = must();
  assign(s, a.variant);
  const ours = (s.materials[a.variant] ?? []).filter((m): m is PhongModelMaterial => m instanceof PhongModelMaterial);
  const start = performance.now();
  do {
    s.renderer.render(s.scene, s.camera);
    sync(s);
    await new Promise((resolve) => setTimeout(resolve, 20));
  } while (ours.some((m) => m.lightProgram.startsWith('general')) && performance.now() - start < 60_000);
  return [...new Set(ours.map((m) => m.lightProgram))];
}

/** Builds the renderer, the scene and both material sets; returns what was built. */
export function sceneBenchSetup(a: { width: number; height: number }): SceneBenchSetup {
  if (state) sceneBenchDispose();
  const canvas = document.createElement('canvas');
  document.body.appendChild(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
  const gl = renderer.getContext();
  if (!(gl instanceof WebGL2RenderingContext)) throw new Error('scene bench: no WebGL2 context');
  renderer.setPixelRatio(1);
  renderer.setSize(a.width, a.height, false);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = PCFShadowMap;
  const timer = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExt | null;

  const scene = new Scene();
  scene.background = new Color(0x1d2330);
  scene.fog = new Fog(0x1d2330, 14, 48);

  // Lights: 1 ambient, 1 hemisphere, 2 directional (one shadowed), 2 point, 2 spot (one shadowed).
  scene.add(new AmbientLight(0x404040, 0.6));
  scene.add(new HemisphereLight(0x8fb4ff, 0x4a3520, 0.5));
  const sun = new DirectionalLight(0xfff1d6, 1.6);
  sun.position.set(-10, 10, 7);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);
  Object.assign(sun.shadow.camera, { left: -16, right: 16, top: 14, bottom: -14, near: 1, far: 45 });
  sun.shadow.camera.updateProjectionMatrix();
  scene.add(sun, sun.target);
  const fill = new DirectionalLight(0x9ab8ff, 0.5);
  fill.position.set(10, 6, -8);
  scene.add(fill, fill.target);
  const warm = new PointLight(0xff8844, 12, 14, 2);
  warm.position.set(-5, 3, 2);
  const cool = new PointLight(0x44aaff, 12, 14, 2);
  cool.position.set(6, 3, -3);
  scene.add(warm, cool);
  const spot = new SpotLight(0xffffff, 40, 30, Math.PI / 7, 0.3, 2);
  spot.position.set(2, 12, 8);
  spot.target.position.set(0, 0, 0);
  spot.castShadow = true;
  spot.shadow.mapSize.set(512, 512);
  const spot2 = new SpotLight(0xff66cc, 25, 25, Math.PI / 9, 0.5, 2);
  spot2.position.set(-9, 8, -7);
  spot2.target.position.set(-4, 0, -2);
  scene.add(spot, spot.target, spot2, spot2.target);

  const geometries: BufferGeometry[] = [new SphereGeometry(0.8, 32, 16), new BoxGeometry(1.3, 1.3, 1.3), new TorusKnotGeometry(0.55, 0.18, 96, 12)];
  const ground = new PlaneGeometry(GRID_X * SPACING + 8, GRID_Z * SPACING + 8);
  geometries.push(ground);
  const meshes: Mesh[] = [];
  const floor = new Mesh(ground);
  floor.rotation.x = -Math.PI / 2;
  floor.receiveShadow = true;
  floor.castShadow = true;
  meshes.push(floor);
  for (let z = 0; z < GRID_Z; z++) {
    for (let x = 0; x < GRID_X; x++) {
      const i = z * GRID_X + x;
      const m = new Mesh(geometries[i % 3]);
      m.position.set((x - (GRID_X - 1) / 2) * SPACING, 0.9, (z - (GRID_Z - 1) / 2) * SPACING);
      m.rotation.set(i * 0.37, i * 0.61, 0);
      m.castShadow = true;
      m.receiveShadow = true;
      meshes.push(m);
    }
  }
  scene.add(...meshes);

  const { params, materialOf } = paramsPerMesh(meshes.length);
  const materials: State['materials'] = {};
  const errors: Record<SceneVariant, string | null> = { three: null, ours: null };
  for (const variant of ['three', 'ours'] as const) {
    try {
      const set = makeMaterials(variant, params);
      materials[variant] = materialOf.map((k) => set[k]);
    } catch (e) {
      errors[variant] = e instanceof Error ? e.message : String(e);
    }
  }

  const camera = new PerspectiveCamera(50, a.width / a.height, 0.5, 80);
  camera.position.set(0, 11, 17);
  camera.lookAt(0, 0, 0.5);

  state = { renderer, gl, timer, scene, camera, meshes, materials, geometries, current: null, pixel: new Uint8Array(4), pending: { queries: [], wall: [] } };
  const lights: Record<string, number> = {};
  let shadowed = 0;
  scene.traverse((o) => {
    if (!('isLight' in o)) return;
    lights[o.type] = (lights[o.type] ?? 0) + 1;
    if ((o as DirectionalLight).castShadow) shadowed++;
  });
  return { gpuTiming: timer ? 'timer query' : 'finish', meshes: meshes.length, grid: [GRID_X, GRID_Z], materials: params.length, lights, shadowedLights: shadowed, errors };
}

/** How long a block waits for its timer query results. */
const QUERY_WAIT_MS = 20_000;
const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/**
 * Renders `frames` frames of a variant after `warmup` untimed ones. Each frame: performance.now()
 * around renderer.render (JavaScript), then gl.finish() and a 1-pixel readPixels (see sync) so no
 * frame queues behind another; a TIME_ELAPSED_EXT query around the render where the context has
 * one, its results left for sceneBenchGpuTimes — so that this call's main-thread CPU time (which
 * the bench reads around it) holds the frames and not the polling for query results.
 */
export function sceneBenchFrames(a: { variant: SceneVariant; frames: number; warmup: number }): SceneFrameSamples {
  const s = must();
  assign(s, a.variant);
  const { renderer, gl, timer, scene, camera } = s;
  for (let i = 0; i < a.warmup; i++) {
    renderer.render(scene, camera);
    sync(s);
  }
  throwIfBroken(renderer);
  const js: number[] = [];
  const wall: number[] = [];
  const queries: WebGLQuery[] = [];
  if (timer) gl.getParameter(timer.GPU_DISJOINT_EXT); // clears the disjoint flag
  for (let i = 0; i < a.frames; i++) {
    const q = timer ? gl.createQuery() : null;
    if (q) gl.beginQuery(timer!.TIME_ELAPSED_EXT, q);
    const t0 = performance.now();
    renderer.render(scene, camera);
    const t1 = performance.now();
    if (q) {
      gl.endQuery(timer!.TIME_ELAPSED_EXT);
      queries.push(q);
    }
    sync(s);
    const t2 = performance.now();
    js.push(t1 - t0);
    wall.push(t2 - t0);
  }
  s.pending.queries.forEach((q) => gl.deleteQuery(q));
  s.pending = { queries, wall };
  return { js, wall, calls: renderer.info.render.calls, triangles: renderer.info.render.triangles };
}

// three logs a shader that does not compile or link and draws nothing: make that an error here.
// (program.diagnostics: set on first use while renderer.debug.checkShaderErrors is on; not in @types/three.)
function throwIfBroken(renderer: WebGLRenderer): void {
  type Diagnosed = { name: string; cacheKey: string; diagnostics?: { runnable: boolean; programLog: string; vertexShader: { log: string }; fragmentShader: { log: string } } };
  const broken = ((renderer.info.programs ?? []) as unknown as Diagnosed[]).find((p) => p.diagnostics && !p.diagnostics.runnable);
  if (!broken) return;
  const d = broken.diagnostics!;
  throw new Error(`program "${programLabel(broken)}" does not compile or link: ${[d.programLog, d.fragmentShader.log, d.vertexShader.log].join(' ').trim().slice(0, 400)}`);
}

/** The GPU times of the last sceneBenchFrames call: its timer queries' results, or its wall times without a timer query. */
export async function sceneBenchGpuTimes(): Promise<SceneGpuSamples> {
  const s = must();
  const { gl, timer } = s;
  const { queries, wall } = s.pending;
  s.pending = { queries: [], wall: [] };
  if (!timer) return { gpu: wall, disjoint: 0 };
  // Query results become available only after control returns to the event loop.
  const gpu: number[] = [];
  let disjoint = 0;
  const start = performance.now();
  let polls = 0;
  for (const [i, q] of queries.entries()) {
    while (!gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE)) {
      if (performance.now() - start > QUERY_WAIT_MS) {
        queries.forEach((x) => gl.deleteQuery(x));
        throw new Error(`scene bench: timer query ${i + 1} of ${queries.length} not available after ${QUERY_WAIT_MS / 1000} s (${polls} polls, glError ${gl.getError()})`);
      }
      await nextTask();
      polls++;
    }
    if (gl.getParameter(timer.GPU_DISJOINT_EXT)) disjoint++;
    else gpu.push((gl.getQueryParameter(q, gl.QUERY_RESULT) as number) / 1e6);
    gl.deleteQuery(q);
  }
  return { gpu, disjoint };
}

export interface ProgramCounts {
  /** renderer.info.programs.length before, with one more shadowed light (after a frame), and after removing it (after a frame). */
  before: number;
  withLight: number;
  afterRemoval: number;
  /** Names of the programs the added light made compile. */
  compiled: string[];
  /** Wall time of the frame right after the light was added (program compiles included), render + sync. */
  firstFrameMs: number;
}

/** A program's material name, else the shader id its cache key starts with ('phong', 'distance' …). */
function programLabel(p: { name: string; cacheKey: string }): string {
  if (p.name) return p.name;
  const head = p.cacheKey.split(',')[0];
  return head.length <= 24 ? head : `${head.slice(0, 12)}…`;
}

/** Adds a shadow-casting PointLight, renders, removes it, renders; counts programs at each step. */
export function sceneBenchProgramsOnLightChange(a: { variant: SceneVariant }): ProgramCounts {
  const s = must();
  assign(s, a.variant);
  const { renderer, scene, camera } = s;
  const programs = () => renderer.info.programs ?? [];
  renderer.render(scene, camera);
  sync(s);
  const beforeList = new Set(programs());
  const before = beforeList.size;
  const extra = new PointLight(0xffffff, 10, 16, 2);
  extra.position.set(0, 5, 0);
  extra.castShadow = true;
  extra.shadow.mapSize.set(256, 256);
  scene.add(extra);
  const t0 = performance.now();
  renderer.render(scene, camera);
  sync(s);
  const firstFrameMs = performance.now() - t0;
  const withList = programs();
  const withLight = withList.length;
  const compiled = withList.filter((p) => !beforeList.has(p)).map(programLabel);
  scene.remove(extra);
  extra.dispose();
  renderer.render(scene, camera);
  sync(s);
  return { before, withLight, afterRemoval: programs().length, compiled, firstFrameMs };
}

export interface ImageDifference {
  meanAbs: number;
  maxAbs: number;
  fractionOver8: number;
}

/** How far our image is from three's: per-channel |Δ| over the whole canvas, 0..255. */
export function sceneBenchImageDifference(): ImageDifference {
  const s = must();
  const read = (v: SceneVariant) => {
    assign(s, v);
    s.renderer.render(s.scene, s.camera);
    const { drawingBufferWidth: w, drawingBufferHeight: h } = s.gl;
    const px = new Uint8Array(w * h * 4);
    s.gl.readPixels(0, 0, w, h, s.gl.RGBA, s.gl.UNSIGNED_BYTE, px);
    return px;
  };
  const a = read('three');
  const b = read('ours');
  let sum = 0;
  let max = 0;
  let over = 0;
  for (let i = 0; i < a.length; i += 4) {
    let m = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a[i + c] - b[i + c]);
      sum += d;
      m = Math.max(m, d);
    }
    max = Math.max(max, m);
    if (m > 8) over++;
  }
  const pixels = a.length / 4;
  return { meanAbs: sum / (pixels * 3), maxAbs: max, fractionOver8: over / pixels };
}

/**
 * Resizes the canvas, the camera kept as it is, and with `shadowMapSize` every shadow map:
 * the same draws, the same JavaScript work in renderer.render, with less fragment work for the
 * rasteriser (see scene.bench.ts). A shadow map's size is fragment work only: three draws the
 * same casters into it at any size.
 */
export function sceneBenchResize(a: { width: number; height: number; shadowMapSize?: number }): void {
  const s = must();
  s.renderer.setSize(a.width, a.height, false);
  if (a.shadowMapSize === undefined) return;
  const size = a.shadowMapSize;
  s.scene.traverse((o) => {
    const light = o as DirectionalLight;
    if (!light.isLight || !light.castShadow || !light.shadow) return;
    light.shadow.mapSize.set(size, size);
    light.shadow.map?.dispose();
    light.shadow.map = null; // three makes it again at the new size
  });
}

/** WebGL calls of one frame: how many in all, and by method. */
export interface GlCalls {
  total: number;
  byName: Record<string, number>;
}

/**
 * The WebGL calls one frame of a variant makes (untimed): every method of the context counted
 * while renderer.render runs, then restored. Deterministic, unlike the clock: what the
 * JavaScript asks of the GPU process, call by call.
 */
export function sceneBenchGlCalls(a: { variant: SceneVariant }): GlCalls {
  const s = must();
  assign(s, a.variant);
  const gl = s.gl as unknown as Record<string, unknown>;
  const byName: Record<string, number> = {};
  const names = Object.getOwnPropertyNames(WebGL2RenderingContext.prototype).filter((k) => k !== 'constructor' && typeof gl[k] === 'function');
  for (const k of names) {
    const f = (gl[k] as (...x: unknown[]) => unknown).bind(gl);
    gl[k] = (...x: unknown[]) => {
      byName[k] = (byName[k] ?? 0) + 1;
      return f(...x);
    };
  }
  try {
    s.renderer.render(s.scene, s.camera);
  } finally {
    for (const k of names) delete gl[k]; // the prototype's methods again
  }
  sync(s);
  return { total: Object.values(byName).reduce((x, y) => x + y, 0), byName };
}

/** One frame of a variant as a PNG data URL (for looking at the scene; not timed). */
export function sceneBenchSnapshot(a: { variant: SceneVariant }): string {
  const s = must();
  assign(s, a.variant);
  s.renderer.render(s.scene, s.camera);
  return s.renderer.domElement.toDataURL('image/png');
}

export function sceneBenchDispose(): void {
  if (!state) return;
  const s = state;
  state = null;
  const seen = new Set<Material>();
  for (const set of Object.values(s.materials)) for (const m of set ?? []) seen.add(m);
  seen.forEach((m) => m.dispose());
  s.geometries.forEach((g) => g.dispose());
  s.renderer.dispose();
  s.renderer.forceContextLoss();
  s.renderer.domElement.remove();
}
