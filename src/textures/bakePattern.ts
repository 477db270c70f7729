import { DataTexture, LinearFilter, LinearMipmapLinearFilter, RepeatWrapping, RGBAFormat, SRGBColorSpace, UnsignedByteType, type Color } from 'three';
import { PATTERN_SCHEMA } from '../params/pattern';
import { OptionError, validateOptions } from '../params/schema';
import type { PatternName } from '../reference/pattern/names';
import { writePatternTexel } from './patternTexel';

/** A PatternMaterial, or the options one would be built with. */
export type BakeSource = Record<string, unknown> | { isPatternMaterial: true; getOptions(): Record<string, unknown> };

export interface BakedLevel {
  width: number;
  height: number;
  /** sRGB-encoded RGBA8, row 0 at v = 0. */
  data: Uint8Array;
}

/**
 * Each mip level of a size × size texture of the pattern, every texel the exact box
 * average of the pattern over that texel's square of uv (the pattern's own 'box'
 * filter; see patternTexel.ts for where that maths lives), computed level by level, not
 * downsampled from an aliased image. Colours are mixed in linear RGB and stored sRGB-encoded.
 */
export function bakePatternLevels(source: BakeSource, size: number): BakedLevel[] {
  if (!Number.isInteger(size) || size < 1 || size > 4096 || (size & (size - 1)) !== 0) {
    throw new OptionError('bakePattern', 'size', size, 'a power of two from 1 to 4096');
  }
  const raw = 'isPatternMaterial' in source && source.isPatternMaterial ? (source as { getOptions(): Record<string, unknown> }).getOptions() : (source as Record<string, unknown>);
  const o = validateOptions('bakePattern', PATTERN_SCHEMA, raw, '', true);
  const colors = { pattern: o.pattern as PatternName, frequency: o.frequency as number, width: o.width as number, color1: o.color1 as Color, color2: o.color2 as Color };
  const levels: BakedLevel[] = [];
  for (let n = size; n >= 1; n >>= 1) {
    const data = new Uint8Array(n * n * 4);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) writePatternTexel(colors, n, i, j, data, (j * n + i) * 4);
    levels.push({ width: n, height: n, data });
  }
  return levels;
}

/**
 * bakePattern(options, size): any PatternMaterial pattern as a mip-mapped texture, so
 * procedurals get the hardware's minification (trilinear, anisotropic) for the price
 * of one texture read. The chain is explicit (generateMipmaps false); the texture
 * repeats, so uv × repeat tiles it like the pattern's own periodicity when frequency
 * is a whole number (checker: even). Anti-aliasing options of the source are ignored:
 * every level is the exact box average.
 */
export function bakePattern(source: BakeSource, size = 512): DataTexture {
  const levels = bakePatternLevels(source, size);
  const tex = new DataTexture(levels[0].data, size, size, RGBAFormat, UnsignedByteType);
  tex.mipmaps = levels as unknown as typeof tex.mipmaps;
  tex.generateMipmaps = false;
  tex.colorSpace = SRGBColorSpace;
  tex.wrapS = tex.wrapT = RepeatWrapping;
  tex.magFilter = LinearFilter;
  tex.minFilter = LinearMipmapLinearFilter;
  tex.name = 'baked pattern';
  tex.needsUpdate = true;
  return tex;
}
