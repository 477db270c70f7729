import type { DataTexture } from 'three';
import { imageFromFunction, type TexImage } from '../reference/texture/image';
import { createDataTexture, type DataTextureOptions } from './dataTexture';

/**
 * A Siemens star: `spokes` black and white wedges meeting at the centre, where they
 * get finer than any texel. Each texel is the average of 4×4 samples, so level 0 is
 * itself free of jaggies and only the sampling under test can add them.
 */
export function siemensStarImage(size = 256, spokes = 32): TexImage {
  const n = 4;
  return imageFromFunction(size, size, (_u, _v, i, j) => {
    let sum = 0;
    for (let a = 0; a < n; a++) {
      for (let b = 0; b < n; b++) {
        const x = i + (a + 0.5) / n - size / 2;
        const y = j + (b + 0.5) / n - size / 2;
        sum += Math.sin(spokes * Math.atan2(y, x)) >= 0 ? 1 : 0;
      }
    }
    const g = 0.03 + 0.9 * (sum / (n * n));
    return [g, g, g];
  });
}

export const siemensStarTexture = (size = 256, spokes = 32, texture: DataTextureOptions = {}): DataTexture =>
  createDataTexture(siemensStarImage(size, spokes), texture);
