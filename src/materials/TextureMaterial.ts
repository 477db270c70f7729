import { Matrix3, type Texture } from 'three';
import { TEXTURE_SCHEMA } from '../params/texture';
import type { ParamValue } from '../params/schema';
import { registerChunks } from './glslChunks';
import { TEXTURE_SOURCES } from './glslSources';
import { LitMaterial } from './lighting/LitMaterial';
import type { OptionsOf, ValuesOf } from '../params/types';
import { SampledMap } from './texture/SampledMap';
import { lastMipLevel, type SamplerOverrides } from './texture/samplerSettings';
import { TEXTURE_SURFACE } from './texture/textureShaders';

export type TextureMaterialOptions = OptionsOf<typeof TEXTURE_SCHEMA>;
export type MagFilterOption = (typeof TEXTURE_SCHEMA)['magFilter']['values'][number];
export type MinFilterOption = (typeof TEXTURE_SCHEMA)['minFilter']['values'][number];
export type WrapOption = (typeof TEXTURE_SCHEMA)['wrap']['values'][number];

const UNIFORM_OF: Record<string, string> = {
  bias: 'slBias',
  level: 'slLevel',
  gradScale: 'slGradScale',
  displacementScale: 'slDisplacementScale',
  displacementLevel: 'slDisplacementLevel',
};
const SAMPLER_OPTIONS = ['magFilter', 'minFilter', 'wrap', 'anisotropy'];
const IDENTITY = new Matrix3();

/**
 * An image texture the way the lecture explains it: the texture object carries the
 * image, its mip-maps and the sampling parameters; the fragment shader knows how far
 * the next pixel is and picks the level; a bias shifts that level.
 *
 * - `lod`: 'auto' = texture(map, uv, bias), 'level' = textureLod(map, uv, level),
 *   'grad' = textureGrad with the uv derivatives × gradScale.
 * - Sampler options (magFilter, minFilter, wrap, anisotropy) default to 'map': the
 *   map is sampled as configured. Other values sample a material-owned copy with that
 *   setting; the texture you pass is never modified (see TEXTURE_SAMPLER_SCHEMA).
 * - `display`: 'mipColors' shows which level the hardware reads, 'level' a heat map of
 *   the level estimated from the derivatives.
 * - `lit`: the texture becomes c_d and c_a of the lighting model (LIGHTING_SCHEMA).
 * - `displacementMap`: a height map read in the vertex shader at displacementLevel.
 * The map's offset/repeat/rotation apply (texture.matrix, updated before each draw
 * when matrixAutoUpdate is on, as three's own materials do).
 */
// The options as properties (installed by SchemaMaterial on first construction), typed from the schema.
export interface TextureMaterial extends ValuesOf<typeof TEXTURE_SCHEMA> {}

export class TextureMaterial extends LitMaterial<TextureMaterialOptions> {
  declare readonly isTextureMaterial: true;
  // Not a class field: applyParam runs inside the base constructor, before fields exist.
  declare private sampled: SampledMap;

  static readonly schema = TEXTURE_SCHEMA;

  // null and undefined are no options, as three's materials take them.
  constructor(options: TextureMaterialOptions | null = {}) {
    super('TextureMaterial', TEXTURE_SCHEMA, options ?? {});
    Object.defineProperty(this, 'isTextureMaterial', { value: true });
    registerChunks(TEXTURE_SOURCES); // the surface and displacement include the texture chunks
    // three's shadow pass displaces with the material's displacementMap, displacementScale and
    // displacementBias (WebGLShadowMap's depth material copies them): without a bias of ours it
    // would read undefined; 0 is what our height map adds (height × scale along the normal).
    Object.defineProperty(this, 'displacementBias', { value: 0, enumerable: true });
    this.syncMap();
  }

  protected surface() {
    return {
      chunks: TEXTURE_SURFACE,
      uniforms: {
        slMap: { value: null },
        slMapTransform: { value: IDENTITY },
        slBias: { value: 0 },
        slLevel: { value: 0 },
        slGradScale: { value: 1 },
        slMaxLevel: { value: 0 },
        slDisplacementMap: { value: null },
        slDisplacementTransform: { value: IDENTITY },
        slDisplacementScale: { value: 1 },
        slDisplacementLevel: { value: 0 },
      },
    };
  }

  protected isLit(): boolean {
    return this.params?.lit === true;
  }

  protected applySurfaceParam(name: string, value: ParamValue): void {
    if (name in UNIFORM_OF) {
      this.uniforms[UNIFORM_OF[name]].value = value;
    } else if (name === 'lit') {
      this.setDefine('SL_LIT', value === true);
    } else if (name === 'lod') {
      this.setDefine('SL_LOD_LEVEL', value === 'level');
      this.setDefine('SL_LOD_GRAD', value === 'grad');
    } else if (name === 'display') {
      this.setDefine('SL_DISPLAY_LEVEL', value === 'level');
      this.syncMap();
    } else if (name === 'map') {
      this.setDefine('SL_MAP', value !== null);
      this.syncMap();
    } else if (name === 'displacementMap') {
      const map = value as Texture | null;
      this.uniforms.slDisplacementMap.value = map;
      this.uniforms.slDisplacementTransform.value = map ? map.matrix : IDENTITY;
      this.setDefine('SL_DISPLACEMENT', map !== null);
    } else if (SAMPLER_OPTIONS.includes(name)) {
      this.syncMap();
    }
  }

  /** The texture the shader really samples (the map, a re-configured copy, or the mip colours). */
  get sampledTexture(): Texture | null {
    return this.uniforms.slMap.value as Texture | null;
  }

  // Points the sampler uniform at the texture to read; cheap, and run before every draw
  // so a map whose image arrives later (or changes) is picked up.
  private syncMap(): void {
    if (!this.params || !this.uniforms) return;
    if (!this.sampled) Object.defineProperty(this, 'sampled', { value: new SampledMap() });
    const map = (this.params.map as Texture | null) ?? null;
    const o = this.params as unknown as SamplerOverrides;
    const tex = this.sampled.resolve(map, { magFilter: o.magFilter, minFilter: o.minFilter, wrap: o.wrap, anisotropy: o.anisotropy }, this.params.display === 'mipColors');
    this.uniforms.slMap.value = tex;
    this.uniforms.slMapTransform.value = map ? map.matrix : IDENTITY;
    this.uniforms.slMaxLevel.value = tex ? lastMipLevel(tex) : 0;
  }

  override onBeforeRender(...args: Parameters<LitMaterial['onBeforeRender']>): void {
    for (const key of ['map', 'displacementMap'] as const) {
      const t = this.params[key] as Texture | null;
      if (t?.matrixAutoUpdate) t.updateMatrix();
    }
    this.syncMap();
    super.onBeforeRender(...args);
  }

  override dispose(): void {
    this.sampled?.dispose();
    super.dispose();
  }
}

