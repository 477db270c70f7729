import type { DataTexture } from 'three';
import { imageFromFunction, type TexImage } from '../reference/texture/image';
import { createDataTexture, type DataTextureOptions } from './dataTexture';

/**
 * A zone plate: 0.5 + 0.5·cos(π r² / size), r in texels from the centre. Its local
 * frequency grows linearly, r / size cycles per texel, reaching the texel Nyquist
 * limit (½) on the inscribed circle: every frequency is present once, so any filter's
 * aliasing shows up as false rings.
 */
export function zonePlateImage(size = 256): TexImage {
  return imageFromFunction(size, size, (_u, _v, i, j) => {
    const x = i + 0.5 - size / 2;
    const y = j + 0.5 - size / 2;
    const g = 0.5 + 0.5 * Math.cos((Math.PI * (x * x + y * y)) / size);
    return [g, g, g];
  });
}

export const zonePlateTexture = (size = 256, texture: DataTextureOptions = {}): DataTexture => createDataTexture(zonePlateImage(size), texture);
