// The Textures page's captions and level count, read from three's public texture fields.
import { DataTexture, LinearFilter, LinearMipmapLinearFilter, LinearMipmapNearestFilter, NearestFilter } from 'three';
import { describe, expect, it } from 'vitest';
import { describeMaterial } from '../../src/lab/pages/textures/compare';
import { mipLevelCount } from '../../src/lab/pages/textures/mipLevels';

const texture = (w: number, h: number, o: { minFilter?: number; magFilter?: number; anisotropy?: number; generateMipmaps?: boolean } = {}) => {
  const t = new DataTexture(new Uint8Array(w * h * 4), w, h);
  Object.assign(t, { minFilter: LinearMipmapLinearFilter, magFilter: LinearFilter, generateMipmaps: true, ...o });
  return t;
};

describe('mipLevelCount', () => {
  it('floor(log2(max(w, h))) + 1 levels when three generates mip-maps for a mip filter', () => {
    expect(mipLevelCount(texture(512, 256))).toBe(10);
    expect(mipLevelCount(texture(300, 17))).toBe(9); // 300 → 150 → … → 1: nine sizes
    expect(mipLevelCount(texture(1, 1))).toBe(1);
  });

  it('one level without a mip filter or without generated mip-maps; its own mipmaps when it has them', () => {
    expect(mipLevelCount(texture(512, 512, { minFilter: LinearFilter }))).toBe(1);
    expect(mipLevelCount(texture(512, 512, { minFilter: NearestFilter }))).toBe(1);
    expect(mipLevelCount(texture(512, 512, { generateMipmaps: false }))).toBe(1);
    const own = texture(4, 4);
    own.mipmaps = [{ data: new Uint8Array(64), width: 4, height: 4 }, { data: new Uint8Array(16), width: 2, height: 2 }] as unknown as DataTexture['mipmaps'];
    expect(mipLevelCount(own)).toBe(2);
  });
});

describe('describeMaterial', () => {
  const m = { minFilter: 'linearMipmapLinear', magFilter: 'linear', lod: 'auto', bias: 0, display: 'map' };
  it('says anisotropy as the hardware applies it (three: only with …MipmapLinear and a non-nearest mag filter, clamped to the device)', () => {
    expect(describeMaterial(m, texture(8, 8, { anisotropy: 16 }), 16)).toBe('linearMipmapLinear / linear, aniso 16 · auto level');
    expect(describeMaterial(m, texture(8, 8, { anisotropy: 16 }), 4)).toBe("linearMipmapLinear / linear, aniso 4 (16 asked; the device's max) · auto level");
    expect(describeMaterial(m, texture(8, 8, { anisotropy: 16, minFilter: LinearMipmapNearestFilter }), 16)).toContain('aniso 16 unused (needs …MipmapLinear)');
    expect(describeMaterial(m, texture(8, 8, { anisotropy: 16, magFilter: NearestFilter }), 16)).toContain('aniso 16 unused');
    expect(describeMaterial(m, texture(8, 8, { anisotropy: 1 }), 16)).toContain('no aniso');
  });

  it('names the level choice and the display', () => {
    expect(describeMaterial({ ...m, bias: 1.5 }, texture(8, 8), 16)).toMatch(/bias \+1\.5$/);
    expect(describeMaterial({ ...m, lod: 'level', level: 3, display: 'mipColors' }, texture(8, 8), 16)).toMatch(/level 3 · mip colours$/);
  });
});
