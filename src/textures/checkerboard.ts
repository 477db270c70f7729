import type { DataTexture } from 'three';
import { imageFromFunction, type TexImage } from '../reference/texture/image';
import type { Vec3 } from '../reference/vec3';
import { createDataTexture, type DataTextureOptions } from './dataTexture';

export interface CheckerboardOptions {
  /** Texels per side. */
  size?: number;
  /** Squares per side. */
  checks?: number;
  /** Linear RGB. color1 where floor(u·checks) + floor(v·checks) is even. */
  color1?: Vec3;
  color2?: Vec3;
}

/** A checkerboard: the classic minification test (its mean is the average of the two colours). */
export function checkerboardImage({ size = 256, checks = 8, color1 = [0.9, 0.9, 0.9], color2 = [0.05, 0.05, 0.05] }: CheckerboardOptions = {}): TexImage {
  return imageFromFunction(size, size, (u, v) => ((Math.floor(u * checks) + Math.floor(v * checks)) % 2 === 0 ? color1 : color2));
}

export const checkerboardTexture = (options: CheckerboardOptions = {}, texture: DataTextureOptions = {}): DataTexture =>
  createDataTexture(checkerboardImage(options), texture);
