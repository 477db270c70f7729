import { texel, type RGBA, type TexImage } from './image';
import { wrapTexel, type WrapMode } from './wrap';

/**
 * Twin of the hardware's LINEAR filter: the four texels around uv, weighted by the
 * distance to their centres (i0 = floor(u·w − ½), α = fract(u·w − ½)); each index is
 * wrapped on its own, so a repeat seam blends the last texel with the first.
 */
export function sampleBilinear(img: TexImage, u: number, v: number, wrapS: WrapMode, wrapT: WrapMode = wrapS): RGBA {
  const x = u * img.width - 0.5;
  const y = v * img.height - 0.5;
  const i0 = Math.floor(x);
  const j0 = Math.floor(y);
  const a = x - i0;
  const b = y - j0;
  const i = [wrapTexel(i0, img.width, wrapS), wrapTexel(i0 + 1, img.width, wrapS)];
  const j = [wrapTexel(j0, img.height, wrapT), wrapTexel(j0 + 1, img.height, wrapT)];
  const t00 = texel(img, i[0], j[0]);
  const t10 = texel(img, i[1], j[0]);
  const t01 = texel(img, i[0], j[1]);
  const t11 = texel(img, i[1], j[1]);
  return [0, 1, 2, 3].map((c) => (1 - a) * (1 - b) * t00[c] + a * (1 - b) * t10[c] + (1 - a) * b * t01[c] + a * b * t11[c]) as RGBA;
}
