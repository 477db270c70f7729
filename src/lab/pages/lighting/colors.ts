import { Color, LinearSRGBColorSpace, NoColorSpace, SRGBColorSpace, type Texture, type WebGLRenderer } from 'three';
import type { ParamValue } from '../../../index';

// colorManagement 'none' (the lecture's ShaderMaterial): the numbers as written are the values
// lit. A THREE.Color holds linear values decoded from the sRGB text, so the written numbers are
// its sRGB components; they are handed on as they are, and the output is not encoded.
export const asWritten = (c: Color): Color => c.clone().convertLinearToSRGB();

/** The page's values with every colour as written (for colorManagement 'none'). */
export function colorsAsWritten(values: Record<string, ParamValue>): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [k, v] of Object.entries(values)) out[k] = v instanceof Color ? asWritten(v) : v;
  return out;
}

/**
 * The renderer's output, the background and the probe texture for one colour management:
 * three's (sRGB output, an sRGB texture) or the lecture's (the numbers as they are).
 */
export function applyColorManagement(renderer: WebGLRenderer, background: Color, backgroundHex: number, texture: Texture, asLecture: boolean): void {
  renderer.outputColorSpace = asLecture ? LinearSRGBColorSpace : SRGBColorSpace;
  background.set(backgroundHex);
  if (asLecture) background.copy(asWritten(background));
  const textureSpace = asLecture ? NoColorSpace : SRGBColorSpace;
  if (texture.colorSpace !== textureSpace) {
    texture.colorSpace = textureSpace;
    texture.needsUpdate = true;
  }
}
