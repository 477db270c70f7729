// The generated test images: what each is designed to contain.
import { describe, expect, it } from 'vitest';
import { checkerboardImage } from '../../src/textures/checkerboard';
import { uvGridImage } from '../../src/textures/uvGrid';
import { zonePlateImage } from '../../src/textures/zonePlate';
import { siemensStarImage } from '../../src/textures/siemensStar';
import { hillsImage } from '../../src/textures/heightMap';
import { mipColorTexture } from '../../src/textures/mipColors';
import { tonemapToSRGB8 } from '../../src/lab/assets/photo';
import { boxMipChain, texel } from '../../src/reference/texture/index';
import { levelColor } from '../../src/reference/texture/levelColor';

const mean = (data: ArrayLike<number>, c = 0) => {
  let s = 0;
  for (let k = c; k < data.length; k += 4) s += data[k];
  return s / (data.length / 4);
};

describe('test images', () => {
  it('checkerboard: color1 on even squares, its mean halfway', () => {
    const img = checkerboardImage({ size: 16, checks: 4, color1: [1, 1, 1], color2: [0, 0, 0] });
    expect(texel(img, 0, 0)[0]).toBe(1);
    expect(texel(img, 4, 0)[0]).toBe(0);
    expect(texel(img, 4, 4)[0]).toBe(1);
    expect(boxMipChain(img).at(-1)!.data[0]).toBeCloseTo(0.5);
  });
  it('uv grid: red follows u, green follows v, with grid lines', () => {
    const img = uvGridImage(64);
    expect(texel(img, 50, 3)[0]).toBeGreaterThan(texel(img, 10, 3)[0]);
    expect(texel(img, 3, 50)[1]).toBeGreaterThan(texel(img, 3, 10)[1]);
    expect(texel(img, 8, 20)).toEqual([1, 1, 1, 1]); // the 1/8 line at u = 8/64
  });
  it('zone plate: the local frequency reaches ½ cycle per texel on the inscribed circle', () => {
    const size = 256;
    const img = zonePlateImage(size);
    // Phase π r²/size: from the centre to r = size/2 it turns through π·size/4, i.e. size/8 bright rings.
    let rings = 0;
    for (let i = size / 2 + 1; i < size - 1; i++) {
      const [a, b, c] = [texel(img, i - 1, size / 2)[0], texel(img, i, size / 2)[0], texel(img, i + 1, size / 2)[0]];
      if (b > a && b >= c) rings++;
    }
    expect(Math.abs(rings - size / 8)).toBeLessThanOrEqual(1);
    expect(texel(img, size / 2, size / 2)[0]).toBeCloseTo(1, 3); // bright centre
    expect(mean(img.data)).toBeGreaterThan(0.4);
    expect(mean(img.data)).toBeLessThan(0.6);
  });
  it('siemens star: half the wedges white, so the mean is half-way between its two greys', () => {
    const img = siemensStarImage(128, 32);
    expect(mean(img.data)).toBeCloseTo(0.03 + 0.45, 2);
  });
  it('hills: heights from 0 to 1', () => {
    const img = hillsImage(64, 3);
    const reds = Array.from({ length: 64 * 64 }, (_, k) => img.data[k * 4]);
    expect(Math.min(...reds)).toBeLessThan(0.01);
    expect(Math.max(...reds)).toBeGreaterThan(0.99);
  });
  it('the coloured mip chain is an explicit chain of flat level colours, no generated mip-maps', () => {
    const t = mipColorTexture(64);
    expect(t.generateMipmaps).toBe(false);
    expect(t.mipmaps.length).toBe(7);
    const level3 = t.mipmaps[3] as unknown as { data: Uint8Array; width: number };
    expect(level3.width).toBe(8);
    expect(Array.from(level3.data.slice(0, 3))).toEqual(levelColor(3).map((x) => Math.round(x * 255)));
  });
});

describe('photo tone mapping', () => {
  it('maps the log-average to mid grey and never clips to a hard white', () => {
    const data = new Float32Array([0.1, 0.1, 0.1, 1, 1, 1, 1, 1, 50, 50, 50, 1, 0.001, 0.001, 0.001, 1]);
    const out = tonemapToSRGB8(data, 2, 2, 4);
    expect(out[3]).toBe(255);
    expect(out[0]).toBeLessThan(out[4]);
    expect(out[4]).toBeLessThan(out[8]);
    expect(out[12]).toBeLessThan(out[0]);
  });
});
