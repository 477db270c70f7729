import type { ClaimRGB } from '../../core/page';
import { srgbToLinear, toSRGB8 } from '../../../reference';

type RGB = [number, number, number];

/** A colour as written: URL hex (rrggbb) or the numbers 0..1. */
type Written = string | RGB;
const written = (c: Written): RGB => (typeof c === 'string' ? ([0, 2, 4].map((i) => parseInt(c.slice(i, i + 2), 16) / 255) as RGB) : c);

export interface ClassicTerms {
  /** c_e, c_a, c_d, c_s as written (c_a defaults to c_d, as the material's null). */
  emissive?: Written;
  ambient?: Written;
  diffuse: Written;
  specular?: Written;
  /** l_a: the AmbientLight colour, as written. */
  lightAmbient?: Written;
  /** c_light (a grey level: colour × intensity) and max(n·l, 0) (or |n·l|) at the point. */
  light?: number;
  nl?: number;
  /** The specular factor at the point: (n·h)^p or (e·r)^p. */
  s?: number;
  /** A colour attribute multiplying c_d and c_a (linear, as three takes vertex colours). */
  vertexColor?: RGB;
}

/**
 * The classic model at one point, as the Lighting page draws it with brdf 'classic':
 *   c_e + c_a·l_a + max(n·l, 0)·c_light·c_d + s·c_light·c_s
 * as the 8-bit pixel on screen. colorManagement 'three': the written colours are sRGB, decoded
 * to linear, lit, and the sum encoded to sRGB. 'none' (the lecture's ShaderMaterial): the
 * written numbers are lit and stored as they are.
 */
export function classicPixel(t: ClassicTerms, colorManagement: 'three' | 'none' = 'three'): ClaimRGB {
  const decode = (hex: Written): RGB => written(hex).map((x) => (colorManagement === 'three' ? srgbToLinear(x) : x)) as RGB;
  const vc = t.vertexColor ?? [1, 1, 1];
  const ce = decode(t.emissive ?? '000000');
  const cd = decode(t.diffuse).map((x, i) => x * vc[i]);
  const ca = (t.ambient ? decode(t.ambient) : decode(t.diffuse)).map((x, i) => x * vc[i]);
  const cs = decode(t.specular ?? '000000');
  const la = decode(t.lightAmbient ?? '000000');
  const light = t.light ?? 1;
  const sum = [0, 1, 2].map((i) => ce[i] + ca[i] * la[i] + (t.nl ?? 0) * light * cd[i] + (t.s ?? 0) * light * cs[i]) as RGB;
  if (colorManagement === 'three') return toSRGB8(sum) as unknown as ClaimRGB;
  return sum.map((x) => Math.round(Math.min(Math.max(x, 0), 1) * 255)) as unknown as ClaimRGB;
}
