import {
  ClampToEdgeWrapping,
  LinearFilter,
  LinearMipmapLinearFilter,
  LinearMipmapNearestFilter,
  MirroredRepeatWrapping,
  NearestFilter,
  NearestMipmapLinearFilter,
  NearestMipmapNearestFilter,
  RepeatWrapping,
  type MagnificationTextureFilter,
  type MinificationTextureFilter,
  type Texture,
  type Wrapping,
} from 'three';

/** The material's sampler options; 'map' / 0 keep the map's own setting. */
export interface SamplerOverrides {
  magFilter: string;
  minFilter: string;
  wrap: string;
  anisotropy: number;
}

export const MAG_FILTERS: Record<string, MagnificationTextureFilter> = { nearest: NearestFilter, linear: LinearFilter };
export const MIN_FILTERS: Record<string, MinificationTextureFilter> = {
  nearest: NearestFilter,
  linear: LinearFilter,
  nearestMipmapNearest: NearestMipmapNearestFilter,
  nearestMipmapLinear: NearestMipmapLinearFilter,
  linearMipmapNearest: LinearMipmapNearestFilter,
  linearMipmapLinear: LinearMipmapLinearFilter,
};
export const WRAPS: Record<string, Wrapping> = { clamp: ClampToEdgeWrapping, repeat: RepeatWrapping, mirror: MirroredRepeatWrapping };

export const overridesNothing = (o: SamplerOverrides): boolean => o.magFilter === 'map' && o.minFilter === 'map' && o.wrap === 'map' && o.anisotropy === 0;

/** Writes the overridden settings onto a texture the material owns; true if anything changed. */
export function applyOverrides(tex: Texture, o: SamplerOverrides): boolean {
  let changed = false;
  const set = <K extends 'magFilter' | 'minFilter' | 'wrapS' | 'wrapT' | 'anisotropy'>(key: K, value: Texture[K]) => {
    if (tex[key] !== value) {
      tex[key] = value;
      changed = true;
    }
  };
  if (o.magFilter !== 'map') set('magFilter', MAG_FILTERS[o.magFilter]);
  if (o.minFilter !== 'map') set('minFilter', MIN_FILTERS[o.minFilter]);
  if (o.wrap !== 'map') {
    set('wrapS', WRAPS[o.wrap]);
    set('wrapT', WRAPS[o.wrap]);
  }
  if (o.anisotropy !== 0) set('anisotropy', o.anisotropy);
  return changed;
}

/** Copies the sampler state of one texture to another; true if anything changed. */
export function copySampler(to: Texture, from: Texture): boolean {
  let changed = false;
  for (const key of ['magFilter', 'minFilter', 'wrapS', 'wrapT', 'anisotropy'] as const) {
    if (to[key] !== from[key]) {
      (to as unknown as Record<string, unknown>)[key] = from[key];
      changed = true;
    }
  }
  return changed;
}

/** Width and height of a texture's image once it has one (image, bitmap, canvas, video or data). */
export function imageSize(tex: Texture): { width: number; height: number } | null {
  const img = tex.image as { width?: number; height?: number; videoWidth?: number; videoHeight?: number } | null | undefined;
  if (!img) return null;
  const width = img.videoWidth || img.width || 0;
  const height = img.videoHeight || img.height || 0;
  return width > 0 && height > 0 ? { width, height } : null;
}

/** The last mip level the hardware has for this texture as three will upload it. */
export function lastMipLevel(tex: Texture): number {
  const size = imageSize(tex);
  if (!size) return 0;
  if (tex.mipmaps && tex.mipmaps.length > 0) return tex.mipmaps.length - 1;
  const mipFilter = tex.minFilter !== NearestFilter && tex.minFilter !== LinearFilter;
  return tex.generateMipmaps && mipFilter ? Math.floor(Math.log2(Math.max(size.width, size.height))) : 0;
}
