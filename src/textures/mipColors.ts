import { NearestMipmapNearestFilter, type DataTexture } from 'three';
import { imageFromFunction, type TexImage } from '../reference/texture/image';
import { levelColor } from '../reference/texture/levelColor';
import { createDataTexture } from './dataTexture';

/**
 * The coloured mip chain: level k is flat levelColor(k) (exact in RGBA8), sizes
 * ⌊w/2^k⌋ × ⌊h/2^k⌋ (at least 1) down to 1×1, as WebGL requires of a full chain.
 */
export function mipColorChain(width: number, height: number): TexImage[] {
  const chain: TexImage[] = [];
  for (let k = 0; ; k++) {
    const w = Math.max(1, width >> k);
    const h = Math.max(1, height >> k);
    chain.push(imageFromFunction(w, h, () => levelColor(k)));
    if (w === 1 && h === 1) return chain;
  }
}

/**
 * A texture whose every level has its own colour (explicit `mipmaps`, generateMipmaps
 * false), NoColorSpace so the colours are exact: the picture shows which level the
 * hardware read. Nearest-mipmap-nearest by default, so each pixel shows one level.
 */
export function mipColorTexture(width = 256, height = width): DataTexture {
  const chain = mipColorChain(width, height);
  const tex = createDataTexture(chain[0], { mipmaps: chain });
  tex.minFilter = NearestMipmapNearestFilter;
  return tex;
}
