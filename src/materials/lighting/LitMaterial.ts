import { Color, DoubleSide, FrontSide, type Camera, type Object3D, type Texture, type WebGLRenderer } from 'three';
import type { ParamValue, Schema } from '../../params/schema';
import { SchemaMaterial } from '../SchemaMaterial';
import { createLightUniforms, lightSet, sceneLightsFor, updateLightUniforms, type FixedLight } from './lightUniforms';
import { litFragmentShader, litVertexShader, type SurfaceChunks } from './litShaders';

const COLOR_UNIFORMS: Record<string, string> = {
  emissive: 'slEmissive',
  ambient: 'slAmbient',
  diffuse: 'slDiffuse',
  specular: 'slSpecular',
};

const PROGRAM_DEFINES: Record<string, (v: ParamValue) => [string, boolean]> = {
  specularModel: (v) => ['SL_SPECULAR_PHONG', v === 'phong'],
  shading: (v) => ['SL_VERTEX_SHADING', v === 'vertex'],
  space: (v) => ['SL_WORLD_SPACE', v === 'world'],
  twoSided: (v) => ['SL_TWO_SIDED', v === true],
  lightLoop: (v) => ['SL_UNROLLED_LIGHTS', v === 'unrolled'],
};
const UNROLLED_COUNT = 'SL_UNROLLED_LIGHT_COUNT';

/**
 * The shared base of every material that can be lit by the classic model
 * (src/glsl/lighting): it owns the lighting options of LIGHTING_SCHEMA, reads three's
 * scene lights into fixed-size uniforms before each draw, and leaves the surface
 * colour to the subclass (SurfaceChunks).
 */
export abstract class LitMaterial extends SchemaMaterial {
  /** Shader sources before the light count is written in (lightLoop 'unrolled'). */
  declare private templates: { vertex: string; fragment: string; count: number };

  protected constructor(owner: string, schema: Schema, options: object) {
    super(owner, schema, options);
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
      ...createLightUniforms(),
      slEmissive: { value: new Color() },
      slAmbient: { value: new Color() },
      slDiffuse: { value: new Color() },
      slSpecular: { value: new Color() },
      slShininess: { value: 30 },
      opacity: { value: 1 },
      ...uniforms,
    };
    this.defines = {};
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
  }

  protected setDefine(name: string, on: boolean): void {
    if (on) this.defines[name] = '';
    else delete this.defines[name];
  }

  protected applyParam(name: string, value: ParamValue): void {
    if (name in COLOR_UNIFORMS) {
      // The property's Color is the uniform's value, so material.diffuse.set(…) works as in three.
      this.uniforms[COLOR_UNIFORMS[name]].value = value;
    } else if (name === 'shininess') {
      this.uniforms.slShininess.value = value;
    } else if (name in PROGRAM_DEFINES) {
      const [define, on] = PROGRAM_DEFINES[name](value);
      this.setDefine(define, on);
      // Two-sided lighting is pointless if back faces are culled.
      if (name === 'twoSided') this.side = value ? DoubleSide : FrontSide;
    } else if (name !== 'fixedLights') {
      this.applySurfaceParam(name, value);
    }
  }

  override dispose(): void {
    (this.uniforms.slLightData.value as Texture).dispose();
    super.dispose();
  }

  override onBeforeRender(renderer: WebGLRenderer, scene: Object3D, camera: Camera): void {
    this.uniforms.opacity.value = this.opacity;
    if (!this.isLit()) return;
    const lights = sceneLightsFor(scene, camera, renderer.info.render.frame);
    const set = lightSet(lights, this.params.fixedLights as unknown as FixedLight[], camera, this.params.space as 'view' | 'world');
    const count = updateLightUniforms(this.uniforms as never, set);
    if (this.params.lightLoop === 'unrolled') this.writeLightCount(count);
  }
}
