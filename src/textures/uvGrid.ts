import type { DataTexture } from 'three';
import { imageFromFunction, type TexImage } from '../reference/texture/image';
import { createDataTexture, type DataTextureOptions } from './dataTexture';

/**
 * A UV grid: red grows with u, green with v, white lines every 1/8 and thin dark ones
 * every 1/32, so orientation, offset/repeat/rotation and wrap are readable at a glance.
 */
export function uvGridImage(size = 256): TexImage {
  const line = (x: number, n: number, w: number) => {
    const f = x * n;
    return Math.abs(f - Math.round(f)) * (size / n) < w;
  };
  return imageFromFunction(size, size, (u, v) => {
    if (line(u, 8, 1) || line(v, 8, 1)) return [1, 1, 1];
    if (line(u, 32, 0.5) || line(v, 32, 0.5)) return [0.02, 0.02, 0.05];
    return [0.1 + 0.8 * u, 0.1 + 0.8 * v, 0.35];
  });
}

export const uvGridTexture = (size = 256, texture: DataTextureOptions = {}): DataTexture => createDataTexture(uvGridImage(size), texture);
