/**
 * A texture level as the twins see it: RGBA values in 0..1, row 0 first. Row 0 is
 * t = 0, as WebGL stores a DataTexture (three uploads DataTextures with flipY false),
 * so texel (i, j) has its centre at uv = ((i + 0.5) / width, (j + 0.5) / height).
 */
export interface TexImage {
  width: number;
  height: number;
  /** width × height × 4 values, RGBA. */
  data: ArrayLike<number>;
}

export type RGBA = [number, number, number, number];

/** The RGBA of texel (i, j); i, j must already be inside the image. */
export function texel(img: TexImage, i: number, j: number): RGBA {
  const k = (j * img.width + i) * 4;
  return [img.data[k], img.data[k + 1], img.data[k + 2], img.data[k + 3]];
}

/** An image from a function of the texel centre, e.g. for the generated test images. */
export function imageFromFunction(width: number, height: number, f: (u: number, v: number, i: number, j: number) => readonly number[]): TexImage & { data: Float32Array } {
  const data = new Float32Array(width * height * 4);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const c = f((i + 0.5) / width, (j + 0.5) / height, i, j);
      data.set([c[0], c[1], c[2], c.length > 3 ? c[3] : 1], (j * width + i) * 4);
    }
  }
  return { width, height, data };
}

/** The bytes of an RGBA8 texture for those values. */
export function toBytes(img: TexImage): Uint8Array {
  const out = new Uint8Array(img.data.length);
  for (let k = 0; k < out.length; k++) out[k] = Math.round(Math.min(Math.max(img.data[k], 0), 1) * 255);
  return out;
}

/** The inverse of toBytes. */
export function fromBytes(width: number, height: number, bytes: ArrayLike<number>): TexImage & { data: Float32Array } {
  const data = new Float32Array(width * height * 4);
  for (let k = 0; k < data.length; k++) data[k] = bytes[k] / 255;
  return { width, height, data };
}
