import type { DataTexture } from 'three';
import { imageFromFunction, type TexImage } from '../reference/texture/image';
import { createDataTexture, type DataTextureOptions } from './dataTexture';

/**
 * A smooth height field for the vertex-displacement demo: `bumps` × `bumps` round hills,
 * heights 0..1 in every channel (the material reads red).
 */
export function hillsImage(size = 64, bumps = 3): TexImage {
  return imageFromFunction(size, size, (u, v) => {
    const h = (0.5 - 0.5 * Math.cos(2 * Math.PI * bumps * u)) * (0.5 - 0.5 * Math.cos(2 * Math.PI * bumps * v));
    return [h, h, h];
  });
}

export const hillsTexture = (size = 64, bumps = 3, texture: DataTextureOptions = {}): DataTexture => createDataTexture(hillsImage(size, bumps), texture);
