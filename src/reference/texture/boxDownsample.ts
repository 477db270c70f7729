import type { TexImage } from './image';

/**
 * One box-filtered mip level: each texel the average of the 2×2 texels under it (a
 * side already 1 texel long stays 1). Power-of-two sizes only, where the box is exact.
 * Values are averaged as given: pass linear values for a colour texture, which is
 * what a correct mip chain averages.
 */
export function boxDownsample(img: TexImage): TexImage & { data: Float32Array } {
  const pot = (n: number) => n >= 1 && (n & (n - 1)) === 0;
  if (!pot(img.width) || !pot(img.height)) throw new RangeError(`boxDownsample: ${img.width}×${img.height} is not a power-of-two size`);
  const width = Math.max(1, img.width >> 1);
  const height = Math.max(1, img.height >> 1);
  const fx = img.width / width;
  const fy = img.height / height;
  const data = new Float32Array(width * height * 4);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const sum = [0, 0, 0, 0];
      for (let y = j * fy; y < (j + 1) * fy; y++) {
        for (let x = i * fx; x < (i + 1) * fx; x++) {
          const k = (y * img.width + x) * 4;
          for (let c = 0; c < 4; c++) sum[c] += img.data[k + c];
        }
      }
      const n = fx * fy;
      data.set(sum.map((s) => s / n), (j * width + i) * 4);
    }
  }
  return { width, height, data };
}

/** The whole chain, level 0 (the image itself) down to 1×1. */
export function boxMipChain(img: TexImage): TexImage[] {
  const chain: TexImage[] = [img];
  while (chain[chain.length - 1].width > 1 || chain[chain.length - 1].height > 1) chain.push(boxDownsample(chain[chain.length - 1]));
  return chain;
}
