import { AmbientLight, DoubleSide, FrontSide, Mesh, Scene, ShaderMaterial, Vector3, WebGLRenderer, WebGLRenderTarget, type BufferGeometry, type Material, type Texture } from 'three';
import { PatternMaterial, PhongModelMaterial, TextureMaterial } from '../../../index';
import type { EditorDiagnostic } from '../../core/codeEditor';
import { parseShaderLog, watchShaderErrors, withLineNumbers, type ShaderFailure } from '../../core/glslErrors';
import type { Picture } from './compare';
import { createCamera, createGeometry, createTextures } from './scene';
import type { Exercise, ExerciseView, ShaderPair, TargetSpec, TextureName, UniformValue } from './types';

/** Grading renders this many pixels a side per view: small, as CPU rasterisers are slow. */
export const GRADE_SIZE = 128;

/** A compile failure: the stage, and its messages at the lines of the code given. */
export interface CompileFailure {
  stage: ShaderFailure['stage'];
  log: string;
  diagnostics: EditorDiagnostic[];
}
export type ShaderResult = { ok: true; pictures: Picture[] } | { ok: false; failure: CompileFailure };

/**
 * Draws an exercise's views off-screen: the target with the library's material, and any
 * ShaderMaterial code (yours, a known mistake's) on the same geometry and cameras, into an
 * RGBA8 target (three writes linear values to a render target, no output conversion, so
 * both sides are compared as the lecture's ShaderMaterial writes them). Targets and known
 * mistakes are drawn once per page and kept.
 */
export class Grader {
  readonly renderer: WebGLRenderer;
  private target = new WebGLRenderTarget(GRADE_SIZE, GRADE_SIZE);
  private textures: Record<TextureName, Texture> = createTextures();
  private geometries = new Map<string, BufferGeometry>();
  private cache = new Map<string, Picture[]>();

  constructor() {
    this.renderer = new WebGLRenderer({ canvas: document.createElement('canvas'), antialias: false });
    this.renderer.setClearColor(0x000000, 0);
  }

  /** The target pictures, one per view. */
  targetPictures(ex: Exercise): Picture[] {
    const key = `${ex.id}/target`;
    let pictures = this.cache.get(key);
    if (!pictures) {
      const materials = ex.views.map((v) => this.targetMaterial(ex.target(v)));
      pictures = ex.views.map((v, i) => this.draw(ex, v, materials[i], ex.target(v)));
      for (const m of materials) m.dispose();
      this.cache.set(key, pictures);
    }
    return pictures;
  }

  /** A known mistake's pictures (its code never changes: drawn once). */
  mistakePictures(ex: Exercise, id: string, code: ShaderPair): Picture[] | null {
    const key = `${ex.id}/${id}`;
    if (!this.cache.has(key)) {
      const r = this.shaderPictures(ex, code);
      if (!r.ok) throw new Error(`exercise ${ex.id}: mistake ${id} does not compile: ${r.failure.log}`);
      this.cache.set(key, r.pictures);
    }
    return this.cache.get(key) ?? null;
  }

  /** ShaderMaterial code drawn in every view, or its compile errors at the lines of the code given. */
  shaderPictures(ex: Exercise, code: ShaderPair): ShaderResult {
    // three keeps the uniforms object a program was built with: one object, its values set per view
    const uniforms = this.uniformsOf(ex.views[0]);
    const material = new ShaderMaterial({
      vertexShader: withLineNumbers(code.vertex),
      fragmentShader: withLineNumbers(code.fragment),
      uniforms,
      side: ex.doubleSided ? DoubleSide : FrontSide,
      vertexColors: ex.vertexColors === true,
    });
    let failure: ShaderFailure | null = null;
    const stop = watchShaderErrors(this.renderer, (f) => (failure ??= f));
    try {
      const pictures: Picture[] = [];
      for (const view of ex.views) {
        for (const [k, u] of Object.entries(this.uniformsOf(view))) uniforms[k].value = u.value;
        pictures.push(this.draw(ex, view, material));
        const f = failure as ShaderFailure | null; // set by the callback during draw()
        if (f) return { ok: false, failure: { stage: f.stage, log: f.log, diagnostics: parseShaderLog(f.log, { lineCount: (f.stage === 'vertex' ? code.vertex : code.fragment).split('\n').length }) } };
      }
      return { ok: true, pictures };
    } finally {
      stop();
      material.dispose();
    }
  }

  private uniformsOf(view: ExerciseView): Record<string, { value: unknown }> {
    const value = (v: UniformValue): unknown => (typeof v === 'number' ? v : 'texture' in v ? this.textures[v.texture] : new Vector3(v[0], v[1], v[2]));
    return Object.fromEntries(Object.entries(view.uniforms).map(([k, v]) => [k, { value: value(v) }]));
  }

  private targetMaterial(spec: TargetSpec): Material {
    if (spec.material === 'phong') return new PhongModelMaterial(spec.options);
    if (spec.material === 'pattern') return new PatternMaterial(spec.options);
    return new TextureMaterial({ ...spec.options, map: this.textures[spec.map] });
  }

  private geometry(ex: Exercise): BufferGeometry {
    let g = this.geometries.get(ex.geometry);
    if (!g) this.geometries.set(ex.geometry, (g = createGeometry(ex.geometry)));
    return g;
  }

  private draw(ex: Exercise, view: ExerciseView, material: Material, spec?: TargetSpec): Picture {
    const scene = new Scene();
    const mesh = new Mesh(this.geometry(ex), material);
    if (view.rotation) mesh.rotation.set(...view.rotation);
    scene.add(mesh);
    if (spec?.material === 'phong' && spec.ambientLight) {
      const ambient = new AmbientLight(0xffffff, 1);
      ambient.color.setRGB(...spec.ambientLight);
      scene.add(ambient);
    }
    this.renderer.setRenderTarget(this.target);
    this.renderer.clear();
    this.renderer.render(scene, createCamera(view));
    const raw = new Uint8Array(GRADE_SIZE * GRADE_SIZE * 4);
    this.renderer.readRenderTargetPixels(this.target, 0, 0, GRADE_SIZE, GRADE_SIZE, raw);
    this.renderer.setRenderTarget(null);
    // GL reads bottom row first; pictures are top row first
    const data = new Uint8Array(raw.length);
    const row = GRADE_SIZE * 4;
    for (let y = 0; y < GRADE_SIZE; y++) data.set(raw.subarray((GRADE_SIZE - 1 - y) * row, (GRADE_SIZE - y) * row), y * row);
    return { width: GRADE_SIZE, height: GRADE_SIZE, data };
  }

  dispose(): void {
    this.target.dispose();
    for (const g of this.geometries.values()) g.dispose();
    for (const t of Object.values(this.textures)) t.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss(); // free the context now: pages remount often
  }
}
