import { LinearMipmapLinearFilter, NearestFilter, NearestMipmapLinearFilter, type Texture } from 'three';

/**
 * The Textures page's comparisons: the right of the divider is the material as set; the
 * left is the same with a few options changed, so the one difference is what is compared.
 */
export const LEFT_OPTIONS: Record<string, Record<string, unknown>> = {
  'no filtering': { magFilter: 'nearest', minFilter: 'nearest', anisotropy: 1, lod: 'auto', bias: 0, display: 'map' },
  'no bias': { bias: 0 },
  'mip colours': { display: 'mipColors' },
  'level heat map': { display: 'level' },
};

export const LEFT_LABELS: Record<string, string> = {
  'no filtering': 'no filtering (nearest, no mip-maps)',
  'no bias': 'no bias',
  'mip colours': 'mip colours: the levels read',
  'level heat map': 'heat map: λ from derivatives',
};

// three applies anisotropy only with a '…MipmapLinear' min filter and a non-nearest mag filter,
// clamped to the device's maximum (WebGLTextures.setTextureParameters): read from the texture
// the material really samples, the label says what the hardware does.
function anisotropyLabel(sampled: Texture | null, deviceMax: number): string {
  if (!sampled) return 'aniso …';
  const a = sampled.anisotropy;
  if (a <= 1) return 'no aniso';
  const mipLinear = sampled.minFilter === LinearMipmapLinearFilter || sampled.minFilter === NearestMipmapLinearFilter;
  if (!mipLinear || sampled.magFilter === NearestFilter) return `aniso ${a} unused (needs …MipmapLinear)`;
  return a > deviceMax ? `aniso ${deviceMax} (${a} asked; the device's max)` : `aniso ${a}`;
}

/** A half's caption: the material's sampler (as the sampled texture has it), level choice and display. */
export function describeMaterial(m: Record<string, unknown>, sampled: Texture | null, deviceMax: number): string {
  const bias = Number(m.bias);
  const lod = m.lod === 'level' ? `level ${m.level}` : m.lod === 'grad' ? `grad ×${m.gradScale}` : bias !== 0 ? `bias ${bias > 0 ? '+' : ''}${bias}` : 'auto level';
  const display = m.display === 'mipColors' ? ' · mip colours' : m.display === 'level' ? ' · heat map' : '';
  return `${m.minFilter} / ${m.magFilter}, ${anisotropyLabel(sampled, deviceMax)} · ${lod}${display}`;
}

/** Whether a view shows the mip-level colours (so the legend belongs on screen). */
export const showsLevels = (compare: string, display: unknown): boolean => compare === 'mip colours' || compare === 'level heat map' || display !== 'map';
