import { DataTexture, LinearFilter, LinearMipmapLinearFilter, RepeatWrapping, RGBAFormat, SRGBColorSpace, UnsignedByteType, type Color } from 'three';
import { PATTERN_SCHEMA } from '../params/pattern';
import { OptionError, validateOptions } from '../params/schema';
import { patternColor, patternCoverage, type PatternName } from '../reference/pattern/coverage';
import { linearToSRGB } from '../reference/output';
import type { Vec3 } from '../reference/vec3';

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
 * filter, src/reference/pattern), computed level by level, not downsampled from an
 * aliased image. Colours are mixed in linear RGB and stored sRGB-encoded.
 */
export function bakePatternLevels(source: BakeSource, size: number): BakedLevel[] {
  if (!Number.isInteger(size) || size < 1 || size > 4096 || (size & (size - 1)) !== 0) {
    throw new OptionError('bakePattern', 'size', size, 'a power of two from 1 to 4096');
  }
  const raw = 'isPatternMaterial' in source && source.isPatternMaterial ? (source as { getOptions(): Record<string, unknown> }).getOptions() : (source as Record<string, unknown>);
  const o = validateOptions('bakePattern', PATTERN_SCHEMA, raw, '', true);
  const params = { pattern: o.pattern as PatternName, antialias: 'box' as const, frequency: o.frequency as number, width: o.width as number, blur: 0, samples: 1 };
  const c1 = (o.color1 as Color).toArray() as unknown as Vec3;
  const c2 = (o.color2 as Color).toArray() as unknown as Vec3;
  const levels: BakedLevel[] = [];
  for (let n = size; n >= 1; n >>= 1) {
    const ts = 1 / n; // one texel of this level, in uv
    const data = new Uint8Array(n * n * 4);
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const cov = patternCoverage(params, [(i + 0.5) * ts, (j + 0.5) * ts], [ts, 0], [0, ts]);
        const c = patternColor(c1, c2, cov);
        const k = (j * n + i) * 4;
        for (let ch = 0; ch < 3; ch++) data[k + ch] = Math.round(Math.min(Math.max(linearToSRGB(c[ch]), 0), 1) * 255);
        data[k + 3] = 255;
      }
    }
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
