// The texture filters' minification error at a grazing angle, against a supersampled ground
// truth: measured by bench/textures.bench.ts and checked by test/browser/texture.anisotropy.test.ts.
import { MeshBasicMaterial, type Material, type Texture } from 'three';
import { TextureMaterial, type TextureMaterialOptions } from '../../src/materials/TextureMaterial';
import { checkerboardTexture } from '../../src/textures/checkerboard';
import { loadPhoto } from '../../src/lab/assets/photo';
import { textureBenchRenderer, textureGrazingView, textureModeErrors, textureSupersampled } from './textureView';

/** The modes the benchmark compares, as TextureMaterial options (or three's own material). */
export const TEXTURE_MODES: Record<string, TextureMaterialOptions | 'MeshBasicMaterial'> = {
  nearest: { magFilter: 'nearest', minFilter: 'nearest' },
  linear: { magFilter: 'linear', minFilter: 'linear' },
  nearestMipmapNearest: { minFilter: 'nearestMipmapNearest' },
  linearMipmapNearest: { minFilter: 'linearMipmapNearest' },
  nearestMipmapLinear: { minFilter: 'nearestMipmapLinear' },
  'linearMipmapLinear (trilinear)': { minFilter: 'linearMipmapLinear', anisotropy: 1 },
  'anisotropic ×16': { minFilter: 'linearMipmapLinear', anisotropy: 16 },
  'trilinear, bias +1': { minFilter: 'linearMipmapLinear', anisotropy: 1, bias: 1 },
  "trilinear, lod 'level' 2": { minFilter: 'linearMipmapLinear', anisotropy: 1, lod: 'level', level: 2 },
  "trilinear, lod 'grad' ×1": { minFilter: 'linearMipmapLinear', anisotropy: 1, lod: 'grad', gradScale: 1 },
  'MeshBasicMaterial (three, trilinear)': 'MeshBasicMaterial',
};

const textures = new Map<string, Texture>();
export async function textureOf(name: string): Promise<Texture> {
  let t = textures.get(name);
  if (!t) {
    // checker: 8-texel squares, tiled 4× over the plane; photo: the forest panorama, tiled 4×.
    t = name === 'photo' ? await loadPhoto('forest') : checkerboardTexture({ size: 512, checks: 64 });
    t.repeat.set(4, 4);
    textures.set(name, t);
  }
  return t;
}

export function materialFor(mode: string, map: Texture): Material {
  const o = TEXTURE_MODES[mode];
  if (!o) throw new Error(`unknown texture bench mode "${mode}"; known: ${Object.keys(TEXTURE_MODES).join(', ')}`);
  if (o === 'MeshBasicMaterial') return new MeshBasicMaterial({ map });
  return new TextureMaterial({ map, magFilter: 'linear', wrap: 'repeat', ...o });
}

export async function textureMaxAnisotropy(): Promise<number> {
  return textureBenchRenderer(8, 8).capabilities.getMaxAnisotropy();
}

/** RMSE (linear RGB) of each mode against the texture's level 0, bilinear, averaged over samples² points per pixel. */
export async function textureMinificationErrors(a: { modes: string[]; texture: string; size: number; samples: number }): Promise<Record<string, number>> {
  const r = textureBenchRenderer(a.size, a.size);
  const map = await textureOf(a.texture);
  const truthMaterial = new TextureMaterial({ map, lod: 'level', level: 0, magFilter: 'linear', minFilter: 'linear', wrap: 'repeat' });
  const truthView = textureGrazingView(truthMaterial);
  const truth = textureSupersampled(r, truthView.scene, truthView.camera, a.size, a.samples);
  truthView.dispose();
  truthMaterial.dispose();
  return textureModeErrors(r, a.size, truth, a.modes, (mode) => materialFor(mode, map));
}
