import { AmbientLight, DoubleSide, FrontSide, Mesh, Scene, ShaderMaterial, UniformsLib, UniformsUtils, Vector3, WebGLRenderer, WebGLRenderTarget, type BufferGeometry, type Material, type Texture } from 'three';
import { PatternMaterial, PhongModelMaterial, TextureMaterial, type PatternOptions, type PhongModelOptions, type TextureMaterialOptions } from '../index';
import type { EditorDiagnostic } from '../lab/core/codeEditor';
import { parseShaderLog, watchShaderErrors, withLineNumbers, type ShaderFailure } from '../lab/core/glslErrors';
import type { Picture } from './compare';
import type { Exercise, ExerciseView, ShaderPair, TextureName, UniformValue } from './format';
import { resolveTarget, type ResolvedTarget } from './resolve';
import { createCamera, createGeometry, createLights, createTextures } from './scene';
import { placeSyntaxErrors } from './syntaxLines';
import { GUARD_CHECK_UNIFORM, guardStage, guardVerdict, readGuardPicture, type GuardReading } from './guard';

/** Work done in steps: a generator that yields where a caller may pause (one task a step), and returns the result. */
export type Steps<T> = Generator<void, T, void>;

/** Runs steps to the end at once (the CLI's check, tests). */
export function finish<T>(steps: Steps<T>): T {
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/**
 * Runs steps a task each, so that the page answers between them; null, with the steps closed
 * (their finally blocks run: materials disposed), once `stale()` says the result is no longer wanted.
 */
export async function paced<T>(steps: Steps<T>, stale: () => boolean, pause = () => new Promise<void>((r) => setTimeout(r, 0))): Promise<T | null> {
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
    await pause();
    if (stale()) {
      steps.return(undefined as never);
      return null;
    }
  }
}

/** Grading renders this many pixels a side per view: small, as CPU rasterisers are slow. */
export const GRADE_SIZE = 128;

/** A compile failure: the stage, and its messages at the lines of the code given. */
export interface CompileFailure {
  stage: ShaderFailure['stage'];
  log: string;
  diagnostics: EditorDiagnostic[];
}
/** `tooLong`: the loop guard stopped the code's loops at the check draw; in words, what was too long (nothing else was drawn). */
export type ShaderResult = { ok: true; pictures: Picture[] } | { ok: false; failure: CompileFailure } | { ok: false; tooLong: string };

/**
 * The loop guard's budgets (src/course/guard): loop iterations one pixel, and one vertex, may
 * run. A vertex's is smaller: every draw runs all of the mesh's vertices (the knot's 3 000).
 */
export const FRAGMENT_GUARD_BUDGET = 1024;
export const VERTEX_GUARD_BUDGET = 256;
/** The check draw's size a side: 32×32 pixels at the full budget take 25–200 ms on SwiftShader. */
export const CHECK_SIZE = 32;
/**
 * Loop iterations one view's GRADE_SIZE draw may run, all pixels together, estimated from the
 * check: about 0.1 s on SwiftShader at 15–60 ns an iteration, so that all the views of a check
 * together keep the page answering well within a second.
 */
export const VIEW_ITERATION_LIMIT = 2_000_000;

/** An exercise as the grader keys its cache: the set it is from, and the exercise. */
export interface Graded {
  /** Unique per loaded set (two sets may both have an exercise "stripes"). */
  setKey: string;
  ex: Exercise;
}

/**
 * Draws an exercise's views off-screen: the target (the library's material configured by the
 * set's `target`, or the teacher's solution where there is none), and any ShaderMaterial code
 * (yours, a known mistake's) on the same geometry, cameras and object transform, into an
 * RGBA8 target (three writes linear values to a render target, no output conversion, so both
 * sides are compared as the lecture's ShaderMaterial writes them). Targets and known mistakes
 * are drawn once and kept.
 */
export class Grader {
  readonly renderer: WebGLRenderer;
  private target = new WebGLRenderTarget(GRADE_SIZE, GRADE_SIZE);
  private textures: Record<TextureName, Texture> = createTextures();
  private geometries = new Map<string, BufferGeometry>();
  private cache = new Map<string, ShaderResult>();

  constructor() {
    this.renderer = new WebGLRenderer({ canvas: document.createElement('canvas'), antialias: false });
    this.renderer.setClearColor(0x000000, 0);
  }

  /** The target pictures, one per view; a compile failure when the target is the solution and it does not compile. */
  targetPictures(g: Graded): ShaderResult {
    return finish(this.targetSteps(g));
  }

  /** targetPictures in steps: it yields between draws, so that a caller can let the page answer (paced()). */
  *targetSteps(g: Graded): Steps<ShaderResult> {
    const key = `${g.setKey}/${g.ex.id}/target`;
    let r = this.cache.get(key);
    if (!r) {
      const spec = g.ex.target;
      if (!spec) r = yield* this.shaderSteps(g.ex, g.ex.solution);
      else {
        const targets = g.ex.views.map((v) => resolveTarget(spec, v));
        const materials = targets.map((t) => this.targetMaterial(t));
        r = { ok: true, pictures: g.ex.views.map((v, i) => this.draw(g.ex, v, materials[i], targets[i].ambientLight)) };
        for (const m of materials) m.dispose();
      }
      this.cache.set(key, r);
    }
    return r;
  }

  /** Known code's pictures (a mistake's, the solution's: it never changes, so it is drawn once). */
  knownPictures(g: Graded, name: string, code: ShaderPair): ShaderResult {
    return finish(this.knownSteps(g, name, code));
  }

  *knownSteps(g: Graded, name: string, code: ShaderPair): Steps<ShaderResult> {
    const key = `${g.setKey}/${g.ex.id}/${name}`;
    let r = this.cache.get(key);
    if (!r) this.cache.set(key, (r = yield* this.shaderSteps(g.ex, code)));
    return r;
  }

  /**
   * ShaderMaterial code drawn in every view, or its compile errors at the lines of the code
   * given. Guarded (the default): its loops are bounded (src/course/guard), and each view is
   * first drawn CHECK_SIZE² with the guard's check on; when the loops were stopped or would
   * run too long at GRADE_SIZE, that is the result, in words, and nothing more is drawn.
   * `guard: false` draws the code as written (the guard's own test compares the two).
   */
  shaderPictures(ex: Exercise, code: ShaderPair, options: { guard?: boolean } = {}): ShaderResult {
    return finish(this.shaderSteps(ex, code, options));
  }

  /** shaderPictures in steps: a yield after each draw but the last (the first draw compiles). */
  *shaderSteps(ex: Exercise, code: ShaderPair, { guard = true }: { guard?: boolean } = {}): Steps<ShaderResult> {
    // three keeps the uniforms object a program was built with: one object, its values set per view
    // with `lights`, three fills its own light uniforms (lights_pars_begin) from the view's scene lights
    const lightUniforms: Record<string, { value: unknown }> = ex.lights ? UniformsUtils.clone(UniformsLib.lights) : {};
    const uniforms: Record<string, { value: unknown }> = { ...lightUniforms, ...this.uniformsOf(ex.views[0]) };
    const check = { value: false };
    if (guard) uniforms[GUARD_CHECK_UNIFORM] = check;
    const stage = (text: string, s: 'vertex' | 'fragment') =>
      guard ? guardStage(text, s, { budget: s === 'vertex' ? VERTEX_GUARD_BUDGET : FRAGMENT_GUARD_BUDGET, numberLines: withLineNumbers }).text : withLineNumbers(text);
    const material = new ShaderMaterial({
      vertexShader: stage(code.vertex, 'vertex'),
      fragmentShader: stage(code.fragment, 'fragment'),
      uniforms,
      side: ex.doubleSided ? DoubleSide : FrontSide,
      vertexColors: ex.vertexColors === true,
      lights: ex.lights === true,
    });
    let failure: ShaderFailure | null = null;
    const stop = watchShaderErrors(this.renderer, (f) => (failure ??= f));
    const failed = (): ShaderResult | null => {
      const f = failure as ShaderFailure | null; // set by the callback during a draw
      if (!f) return null;
      const source = f.stage === 'vertex' ? code.vertex : code.fragment;
      const parsed = parseShaderLog(f.log, { lineCount: source.split('\n').length });
      return { ok: false, failure: { stage: f.stage, log: f.log, diagnostics: f.stage === 'link' ? parsed : placeSyntaxErrors(parsed, source) } };
    };
    try {
      const pictures: Picture[] = [];
      for (const view of ex.views) {
        if (pictures.length) yield;
        for (const [k, u] of Object.entries(this.uniformsOf(view))) uniforms[k].value = u.value;
        if (guard) {
          check.value = true;
          const reading = readGuardPicture(this.render(ex, view, material, CHECK_SIZE));
          check.value = false;
          const tooLong = failed() ?? guardResult(reading, view.label);
          if (tooLong) return tooLong;
          yield;
        }
        pictures.push(this.draw(ex, view, material));
        const f = failed();
        if (f) return f;
      }
      return { ok: true, pictures };
    } finally {
      stop();
      material.dispose();
    }
  }

  // Every shader may read `time` (seconds): 0 unless the view sets it, so grading is repeatable.
  private uniformsOf(view: ExerciseView): Record<string, { value: unknown }> {
    const value = (v: UniformValue): unknown => (typeof v === 'number' ? v : 'texture' in v ? this.textures[v.texture] : new Vector3(v[0], v[1], v[2]));
    const out: Record<string, { value: unknown }> = { time: { value: 0 } };
    for (const [k, v] of Object.entries(view.uniforms)) out[k] = { value: value(v) };
    return out;
  }

  // A `{texture: name}` option is that texture.
  private targetMaterial(t: ResolvedTarget): Material {
    const options = Object.fromEntries(Object.entries(t.options).map(([k, v]) => [k, isTextureRef(v) ? this.textures[v.texture] : v]));
    if (t.material === 'phong') return new PhongModelMaterial(options as PhongModelOptions);
    if (t.material === 'pattern') return new PatternMaterial(options as PatternOptions);
    return new TextureMaterial(options as TextureMaterialOptions);
  }

  private geometry(ex: Exercise): BufferGeometry {
    let g = this.geometries.get(ex.geometry);
    if (!g) this.geometries.set(ex.geometry, (g = createGeometry(ex.geometry)));
    return g;
  }

  private draw(ex: Exercise, view: ExerciseView, material: Material, ambientLight?: readonly [number, number, number]): Picture {
    const raw = this.render(ex, view, material, GRADE_SIZE, ambientLight);
    // GL reads bottom row first; pictures are top row first
    const data = new Uint8Array(raw.length);
    const row = GRADE_SIZE * 4;
    for (let y = 0; y < GRADE_SIZE; y++) data.set(raw.subarray((GRADE_SIZE - 1 - y) * row, (GRADE_SIZE - y) * row), y * row);
    return { width: GRADE_SIZE, height: GRADE_SIZE, data };
  }

  /** The view drawn size×size into the grading target (its corner), cleared to 0 0 0 0, read back bottom row first. */
  private render(ex: Exercise, view: ExerciseView, material: Material, size: number, ambientLight?: readonly [number, number, number]): Uint8Array {
    const scene = new Scene();
    const mesh = new Mesh(this.geometry(ex), material);
    if (view.rotation) mesh.rotation.set(...view.rotation);
    if (view.scale) mesh.scale.set(...view.scale);
    scene.add(mesh);
    for (const light of createLights(view.sceneLights)) scene.add(light);
    if (ambientLight) {
      const ambient = new AmbientLight(0xffffff, 1);
      ambient.color.setRGB(...ambientLight);
      scene.add(ambient);
    }
    this.target.viewport.set(0, 0, size, size);
    this.renderer.setRenderTarget(this.target);
    this.renderer.clear();
    this.renderer.render(scene, createCamera(view));
    const raw = new Uint8Array(size * size * 4);
    this.renderer.readRenderTargetPixels(this.target, 0, 0, size, size, raw);
    this.renderer.setRenderTarget(null);
    this.target.viewport.set(0, 0, GRADE_SIZE, GRADE_SIZE);
    return raw;
  }

  dispose(): void {
    this.target.dispose();
    for (const g of this.geometries.values()) g.dispose();
    for (const t of Object.values(this.textures)) t.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss(); // free the context now: pages remount often
  }
}

const isTextureRef = (v: unknown): v is { texture: TextureName } => typeof v === 'object' && v !== null && !Array.isArray(v) && Object.keys(v).length === 1 && 'texture' in v;

/** What the check draw of one view says: the guard stopped the loops, or the full draw would run too long; null when neither. */
function guardResult(reading: GuardReading, label: string): ShaderResult | null {
  const stopped = guardVerdict(reading, { budget: reading.vertexTripped ? VERTEX_GUARD_BUDGET : FRAGMENT_GUARD_BUDGET });
  if (stopped) return { ok: false, tooLong: `View “${label}”: ${stopped} Nothing was graded.` };
  const estimate = reading.totalIterations * (GRADE_SIZE / CHECK_SIZE) ** 2;
  if (estimate <= VIEW_ITERATION_LIMIT) return null;
  return {
    ok: false,
    tooLong: `View “${label}”: the shader's loops would run about ${(estimate / 1e6).toFixed(1)} million iterations to draw this view (at most ${reading.maxIterations} for one pixel); grading draws at most ${VIEW_ITERATION_LIMIT / 1e6} million a view, so that the page keeps answering. Nothing was graded.`,
  };
}
