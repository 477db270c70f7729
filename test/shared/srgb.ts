// three's colour-space transfer functions, written out from its shaders (colorspace_pars_fragment)
// and ColorManagement.js: what an 8-bit sRGB canvas holds, and how an sRGB texel decodes.
type RGB = readonly [number, number, number];

const encode = (x: number): number => (x <= 0.0031308 ? x * 12.92 : 1.055 * Math.pow(x, 0.41666) - 0.055);

/** One linear value → the sRGB byte an 8-bit canvas or texel stores (encoded, clamped, rounded). */
export const srgbByte = (x: number): number => Math.round(Math.min(Math.max(encode(x), 0), 1) * 255);

/** Linear RGB → the sRGB bytes the canvas stores (encoded, clamped, rounded). */
export const srgb8 = (c: RGB): RGB => c.map(srgbByte) as unknown as RGB;

/** An sRGB-encoded value in 0…1 → linear, as the hardware decodes an SRGB8_ALPHA8 texel. */
export const decodeSrgb = (x: number): number => (x < 0.04045 ? x * 0.0773993808 : Math.pow(x * 0.9478672986 + 0.0521327014, 2.4));
