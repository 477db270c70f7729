import type { Vec3 } from './vec3';

/** Twin of three's sRGBTransferOETF (colorspace_pars_fragment), applied by colorspace_fragment. */
export const linearToSRGB = (x: number): number => (x <= 0.0031308 ? x * 12.92 : Math.pow(x, 0.41666) * 1.055 - 0.055);

/**
 * Twin of slSRGBTransferOETF (src/glsl/lighting/sRGBTransferOETF.glsl), what the lit materials
 * write for an sRGB output: three's curve as a quartic in x^(1/4), within 0.011/255 of it.
 */
export function sRGBTransferOETF(x: number): number {
  if (x <= 0.0031308) return x * 12.92;
  const u = Math.sqrt(Math.sqrt(x));
  return (((0.08129393 * u - 0.33540458) * u + 1.12259039) * u + 0.19617101) * u - 0.06461618;
}

/** What an 8-bit sRGB framebuffer stores for a linear colour: encoded, clamped, rounded. */
export const toSRGB8 = (c: Vec3): Vec3 => c.map((x) => Math.round(Math.min(Math.max(linearToSRGB(x), 0), 1) * 255)) as unknown as Vec3;

/** The inverse, for reading pixels back into linear values. */
export const srgbToLinear = (x: number): number => (x < 0.04045 ? x * 0.0773993808 : Math.pow(x * 0.9478672986 + 0.0521327014, 2.4));
