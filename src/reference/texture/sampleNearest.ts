import { texel, type RGBA, type TexImage } from './image';
import { wrapTexel, type WrapMode } from './wrap';

/**
 * Twin of the hardware's NEAREST filter: the texel whose square contains uv,
 * i = floor(u · width), wrapped. wrapT defaults to wrapS.
 */
export function sampleNearest(img: TexImage, u: number, v: number, wrapS: WrapMode, wrapT: WrapMode = wrapS): RGBA {
  const i = wrapTexel(Math.floor(u * img.width), img.width, wrapS);
  const j = wrapTexel(Math.floor(v * img.height), img.height, wrapT);
  return texel(img, i, j);
}
