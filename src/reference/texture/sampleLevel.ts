import type { RGBA, TexImage } from './image';
import { mipLevelFromGradients } from './mipLevelFromGradients';
import { sampleBilinear } from './sampleBilinear';
import { sampleNearest } from './sampleNearest';
import { linearMipLevels, nearestMipLevel } from './selectMipLevel';
import type { WrapMode } from './wrap';

/** A sampler as the twins model it: three's filters by their WebGL names, and the wrap modes. */
export interface SamplerModel {
  magFilter: 'nearest' | 'linear';
  minFilter: 'nearest' | 'linear' | 'nearestMipmapNearest' | 'nearestMipmapLinear' | 'linearMipmapNearest' | 'linearMipmapLinear';
  wrapS: WrapMode;
  wrapT?: WrapMode;
}
type Vec2 = readonly [number, number];

/**
 * Twin of slSampleLevel (src/glsl/texture/sampleLevel.glsl), textureLod on a mip chain (level
 * 0 first): λ = level; λ ≤ 0 is the magnification filter on level 0, otherwise the min filter,
 * on the one level it selects or blending the two (OpenGL ES 3.0 §3.8.10.4).
 */
export function sampleLevel(chain: readonly TexImage[], s: SamplerModel, uv: Vec2, level: number): RGBA {
  const read = (linear: boolean, k: number) => (linear ? sampleBilinear : sampleNearest)(chain[k], uv[0], uv[1], s.wrapS, s.wrapT ?? s.wrapS);
  if (level <= 0) return read(s.magFilter === 'linear', 0);
  const linear = s.minFilter.startsWith('linear');
  if (!s.minFilter.includes('Mipmap')) return read(linear, 0);
  const last = chain.length - 1;
  if (s.minFilter.endsWith('MipmapNearest')) return read(linear, nearestMipLevel(level, last));
  const { lower, upper, t } = linearMipLevels(level, last);
  const a = read(linear, lower);
  const b = read(linear, upper);
  return a.map((x, c) => x + (b[c] - x) * t) as RGBA;
}

/**
 * Twin of slSampleBias (src/glsl/texture/sampleBias.glsl), texture(tex, uv, bias): the level
 * from the screen derivatives of uv (dx, dy: the GPU's dFdx, dFdy), plus bias. The hardware's
 * isotropic rule; anisotropic filtering is not modelled.
 */
export const sampleBias = (chain: readonly TexImage[], s: SamplerModel, uv: Vec2, dx: Vec2, dy: Vec2, bias: number): RGBA =>
  sampleLevel(chain, s, uv, mipLevelFromGradients(dx, dy, [chain[0].width, chain[0].height]) + bias);

/**
 * Twin of slSampleGrad (src/glsl/texture/sampleGrad.glsl), textureGrad with the derivatives
 * scaled by gradScale: the level the scaled footprint gives (isotropic, as sampleBias).
 */
export const sampleGrad = (chain: readonly TexImage[], s: SamplerModel, uv: Vec2, dx: Vec2, dy: Vec2, gradScale: number): RGBA =>
  sampleLevel(chain, s, uv, mipLevelFromGradients([dx[0] * gradScale, dx[1] * gradScale], [dy[0] * gradScale, dy[1] * gradScale], [chain[0].width, chain[0].height]));
