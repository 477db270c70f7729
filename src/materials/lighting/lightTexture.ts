import { DataTexture, FloatType, RGBAFormat, type WebGLRenderer } from 'three';
import { PACKED_LIGHT_FLOATS } from '../../reference/lighting/sceneLights';

/** Lights a row of slLightData holds: light i is texels (i % 256) * 4 … + 3 of row i / 256 (phongLightSlot.glsl). */
export const LIGHTS_PER_ROW = 256;
const TEXELS_PER_LIGHT = PACKED_LIGHT_FLOATS / 4;

/** A light texture of `rows` rows: RGBA float texels read with texelFetch only (no filtering, no mip-maps, no colour space). */
export function createLightTexture(rows = 1): DataTexture {
  const texture = new DataTexture(new Float32Array(PACKED_LIGHT_FLOATS * LIGHTS_PER_ROW * rows), TEXELS_PER_LIGHT * LIGHTS_PER_ROW, rows, RGBAFormat, FloatType);
  texture.needsUpdate = true;
  return texture;
}

/** The most lights this renderer's textures hold (its maximum texture height, 256 lights a row). */
export const lightCapacity = (renderer: WebGLRenderer): number => LIGHTS_PER_ROW * renderer.capabilities.maxTextureSize;

/**
 * A texture that holds `n` lights: `texture` when it does, else a new one twice as tall (the old
 * one disposed: a texture's size is fixed once uploaded). A count the GPU cannot hold is refused.
 */
export function lightTextureFor(texture: DataTexture, n: number, renderer: WebGLRenderer): DataTexture {
  const rows = Math.max(1, Math.ceil(n / LIGHTS_PER_ROW));
  if (rows <= texture.image.height) return texture;
  const capacity = lightCapacity(renderer);
  if (n > capacity) {
    throw new RangeError(`shading-lab: ${n} directional/point/spot lights in view; this GPU's light texture holds at most ${capacity} (${LIGHTS_PER_ROW} a row × MAX_TEXTURE_SIZE ${renderer.capabilities.maxTextureSize}). Merge distant lights, or hide those out of range.`);
  }
  let grown = texture.image.height;
  while (grown < rows) grown *= 2;
  texture.dispose();
  return createLightTexture(Math.min(grown, renderer.capabilities.maxTextureSize));
}
