import { NearestFilter, LinearFilter, type Texture } from 'three';

/**
 * How many mip levels three uploads for a texture: its own `mipmaps` when it has them,
 * else floor(log2(max(width, height))) + 1 when it generates them and its min filter reads
 * mip-maps, else one. (three's rule, read through Texture's public fields: the lab needs it
 * for the legend and the caption and uses no material internals.)
 */
export function mipLevelCount(tex: Texture): number {
  const img = tex.image as { width?: number; height?: number } | null | undefined;
  const width = img?.width ?? 0;
  const height = img?.height ?? 0;
  if (width <= 0 || height <= 0) return 0;
  if (tex.mipmaps && tex.mipmaps.length > 0) return tex.mipmaps.length;
  const readsMips = tex.minFilter !== NearestFilter && tex.minFilter !== LinearFilter;
  return tex.generateMipmaps && readsMips ? Math.floor(Math.log2(Math.max(width, height))) + 1 : 1;
}
