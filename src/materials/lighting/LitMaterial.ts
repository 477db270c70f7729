import { Color, DoubleSide, VSMShadowMap, BasicShadowMap, type Camera, type Object3D, type WebGLRenderer } from 'three';
import type { ParamValue, Schema } from '../../params/schema';
import { MATERIAL_PARAMETERS } from '../../params/threeParameters';
import { SchemaMaterial } from '../SchemaMaterial';
import { registerChunks } from '../glslChunks';
import { LIGHTING_SOURCES } from '../glslSources';
import type { LoopOptions } from './lightFeatures';
import { LightPrograms } from './lightPrograms';
import { MATERIAL_LIGHT_UNIFORMS, type FixedLight, type LightPack } from './lightPack';
import { lightPackFor, releaseLightPacks } from './packPool';
import { litFragmentShader, litVertexShader, type SurfaceChunks } from './litShaders';
import { createThreeUniforms, refreshThreeUniforms, type ThreeFields } from './threeUniforms';
import { encodeOutputOnCompile } from './outputEncoding';

const PROGRAM_DEFINES: Record<string, (v: ParamValue) => [string, boolean]> = {
  specularModel: (v) => ['SL_SPECULAR_PHONG', v === 'phong'],
  shading: (v) => ['SL_VERTEX_SHADING', v === 'vertex'],
  space: (v) => ['SL_WORLD_SPACE', v === 'world'],
  twoSided: (v) => ['SL_TWO_SIDED', v === true],
  lightLoop: (v) => ['SL_UNROLLED_LIGHTS', v === 'unrolled'],
  brdf: (v) => ['SL_BRDF_THREE', v === 'three'],
  debugView: (v) => ['SL_DEBUG_LIGHT_COUNT', v === 'lightCount'],
  ambient: (v) => ['SL_OWN_AMBIENT', v !== null],
};
const UNROLLED_COUNT = 'SL_UNROLLED_LIGHT_COUNT';

// renderer.shadowMap.type → the filter define (three's generateShadowMapTypeDefine: PCF unless Basic or VSM).
const shadowTypeDefine = (type: number): string => (type === BasicShadowMap ? 'SL_SHADOWMAP_BASIC' : type === VSMShadowMap ? 'SL_SHADOWMAP_VSM' : 'SL_SHADOWMAP_PCF');
const SHADOW_DEFINES = ['SL_SHADOWMAP_BASIC', 'SL_SHADOWMAP_VSM', 'SL_SHADOWMAP_PCF'];

/**
 * The shared base of every material that can be lit by the classic model
 * (src/glsl/lighting). Its shaders are three's meshphong, chunk for chunk (fog, clipping,
 * log depth, maps, alpha test, dithering, tone mapping come with three's includes), with
 * three's lights replaced by ours: read from the scene before each draw into a light
 * texture shared by every material of the scene, so no change of lights ever needs a new
 * program. The subclass gives the surface colour (SurfaceChunks).
 */
export abstract class LitMaterial<Options extends object = object> extends SchemaMaterial<Options> {
  /** Shader sources before the light count is written in (lightLoop 'unrolled'). */
  declare private templates: { vertex: string; fragment: string; count: number };
  /** What the last draw bound (see onBeforeRender): the pack, the renderer's shadow state as one number, and the render() call (frame, scene, camera, renderer) it was made ready for. */
  declare private bound: { pack: LightPack | null; shadowState: number; frame: number; scene: Object3D | null; camera: Camera | null; renderer: WebGLRenderer | null };
  /** The light-set programs (lightLoop 'auto'): the one drawn with, those compiled in the background. */
  declare private variants: LightPrograms;
  declare disposed: boolean;
  /** Set by the background compiler around its warm-up draw (backgroundCompile.ts). */
  declare warming: boolean;
  declare readonly isLitMaterial: true;

  static {
    // the sRGB output without pow() (outputEncoding.ts), after a user's own onBeforeCompile
    encodeOutputOnCompile(this.prototype);
  }

  protected constructor(owner: string, schema: Schema, options: object, threeParameters = MATERIAL_PARAMETERS) {
    super(owner, schema, options, threeParameters);
    Object.defineProperty(this, 'isLitMaterial', { value: true });
    registerChunks(LIGHTING_SOURCES); // the shaders include the lighting chunks (#include <sl_…>); a surface registers its own
  }

  /** The subclass's surface colour code and its uniforms. */
  protected abstract surface(): { chunks: SurfaceChunks; uniforms: Record<string, { value: unknown }> };
  /**
   * Whether the lighting model applies (a PatternMaterial can be unlit). Also called once
   * from initShader, before any option is stored: read options as `this.params?.x`, and
   * set SL_LIT with setDefine when the deciding option is applied.
   */
  protected abstract isLit(): boolean;
  /** Subclass options; lighting options are handled here. */
  protected abstract applySurfaceParam(name: string, value: ParamValue): void;

  protected initShader(): void {
    const { chunks, uniforms } = this.surface();
    this.uniforms = {
      ...createThreeUniforms(),
      ...Object.fromEntries(MATERIAL_LIGHT_UNIFORMS.map((k) => [k, { value: null }])),
      slAmbient: { value: new Color() },
      ...uniforms,
    };
    this.defines = {};
    this.lights = false; // our lights: three's would tie the program to the light count
    this.clipping = true;
    Object.defineProperty(this, 'bound', { value: { pack: null, shadowState: -1, frame: -1, scene: null, camera: null, renderer: null }, writable: true, configurable: true });
    Object.defineProperty(this, 'variants', { value: new LightPrograms(this), writable: true, configurable: true });
    Object.defineProperty(this, 'disposed', { value: false, writable: true, configurable: true });
    Object.defineProperty(this, 'warming', { value: false, writable: true, configurable: true });
    this.setDefine('SL_LIT', this.isLit());
    this.templates = { vertex: litVertexShader(chunks), fragment: litFragmentShader(chunks), count: -1 };
    this.writeLightCount(0);
  }

  // three unrolls `for (int i = 0; i < N; i ++)` only for a literal N: write it into the source.
  private writeLightCount(n: number): void {
    if (n === this.templates.count) return;
    this.templates.count = n;
    this.vertexShader = this.templates.vertex.replaceAll(UNROLLED_COUNT, String(n));
    this.fragmentShader = this.templates.fragment.replaceAll(UNROLLED_COUNT, String(n));
    this.needsUpdate = true;
    this.variants?.reset();
  }

  /** Sets or clears a define; a change needs another program (needsUpdate), no change costs nothing. */
  protected setDefine(name: string, on: boolean): void {
    if (on === name in this.defines) return;
    if (on) this.defines[name] = '';
    else delete this.defines[name];
    this.needsUpdate = true;
    // the variants compiled so far were for the old program
    this.variants?.reset();
  }

  protected applyParam(name: string, value: ParamValue): void {
    if (name in PROGRAM_DEFINES) {
      const [define, on] = PROGRAM_DEFINES[name](value);
      this.setDefine(define, on);
      // The lecture's two-sided lighting needs the back faces drawn.
      if (name === 'twoSided' && value) this.side = DoubleSide;
    }
    if (name === 'ambient' && value !== null) this.uniforms.slAmbient.value = value;
    else if (!(name in PROGRAM_DEFINES) && !['emissive', 'diffuse', 'specular', 'shininess', 'fixedLights'].includes(name)) this.applySurfaceParam(name, value);
  }

  /** three's name for the diffuse colour c_d: the same Color object as `diffuse`. */
  get color(): Color {
    return this.params?.diffuse as Color;
  }
  set color(value: unknown) {
    if (this.params) this.setParam('diffuse', value);
  }

  override dispose(): void {
    this.disposed = true;
    releaseLightPacks(this);
    super.dispose();
  }

  override onBeforeRender(renderer: WebGLRenderer, scene: Object3D, camera: Camera, _geometry?: unknown, object?: Object3D): void {
    // A material drawn for many meshes in one render() call is made ready once: its uniforms
    // are the material's, not the mesh's (three refreshes them only when the material changes).
    const frame = renderer.info.render.frame;
    const b = this.bound;
    if (!this.warming && b.frame === frame && b.scene === scene && b.camera === camera && b.renderer === renderer) {
      if (b.pack) this.variants.seen(renderer, object ?? scene); // the meshes a background compile draws, as they come
      return;
    }
    Object.assign(b, { frame, scene, camera, renderer });
    refreshThreeUniforms(this.uniforms, this as unknown as ThreeFields);
    if (this.warming) return; // the warm-up draw keeps the variant and the pack on
    this.followRenderer(renderer);
    if (!this.isLit()) {
      // an unlit program has no block SlLights to bind
      if (this.uniformsGroups.length > 0) this.uniformsGroups = [];
      this.bound.pack = null;
      return;
    }
    const fixed = this.params.fixedLights as unknown as FixedLight[];
    const pack = lightPackFor(scene, camera, renderer, this.params.space as 'view' | 'world', fixed, this);
    // The pack's own uniform objects, shared, so that a draw with the same pack as the last one costs nothing here.
    if (pack !== this.bound.pack) {
      this.bound.pack = pack;
      for (const k of MATERIAL_LIGHT_UNIFORMS) this.uniforms[k] = pack.uniforms[k];
      this.uniformsGroups = [pack.uniforms.block];
    }
    if (this.params.lightLoop === 'unrolled') this.writeLightCount(pack.count);
    const variant = this.variants.choose(pack, this.params as unknown as LoopOptions, renderer, scene, camera, object ?? scene);
    if (variant.clustered) pack.clusters.ensure(pack.uniforms, renderer);
  }

  /**
   * Which light-set program the last draw used: 'general' (every light set; also while a
   * specialised one compiles), or the specialised program's defines (lightLoop 'auto').
   */
  get lightProgram(): string {
    return this.variants.drawn?.key ?? 'general';
  }

  // Renderer features that change our program, once each, as they change three's: shadows on or off, and their filter.
  private followRenderer(renderer: WebGLRenderer): void {
    const shadows = renderer.shadowMap.enabled && this.isLit();
    const state = shadows ? renderer.shadowMap.type + 1 : 0;
    if (state === this.bound.shadowState) return;
    this.bound.shadowState = state;
    this.setDefine('SL_SHADOWS', shadows);
    const type = shadowTypeDefine(renderer.shadowMap.type);
    for (const d of SHADOW_DEFINES) this.setDefine(d, shadows && d === type);
  }
}
