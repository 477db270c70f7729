import type { Vec3 } from './vec3';

/** Twin of three's sRGBTransferOETF (colorspace_pars_fragment), applied by colorspace_fragment. */
export const linearToSRGB = (x: number): number => (x <= 0.0031308 ? x * 12.92 : Math.pow(x, 0.41666) * 1.055 - 0.055);

/** What an 8-bit sRGB framebuffer stores for a linear colour: encoded, clamped, rounded. */
export const toSRGB8 = (c: Vec3): Vec3 => c.map((x) => Math.round(Math.min(Math.max(linearToSRGB(x), 0), 1) * 255)) as unknown as Vec3;

/** The inverse, for reading pixels back into linear values. */
export const srgbToLinear = (x: number): number => (x < 0.04045 ? x * 0.0773993808 : Math.pow(x * 0.9478672986 + 0.0521327014, 2.4));
