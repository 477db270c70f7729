// The 'baked' anti-aliasing mode for the aa benchmark: a PatternMaterial pattern baked
// into a mip-mapped texture (bakePattern) and drawn by TextureMaterial with trilinear or
// anisotropic filtering, measured like the others against PatternGroundTruthMaterial.
import type { Material } from 'three';
import { PatternMaterial } from '../../../src/materials/PatternMaterial';
import { PatternGroundTruthMaterial } from '../../../src/materials/pattern/PatternGroundTruthMaterial';
import { TextureMaterial } from '../../../src/materials/TextureMaterial';
import { bakePattern } from '../../../src/textures/bakePattern';
import { textureBenchRenderer, textureModeErrors, textureTimeFrames, textureGrazingView, textureRenderLinear } from '../../../tools/page/textureView';

export interface BakedOptions {
  /** PatternMaterial options: pattern, color1, color2, frequency, width. */
  pattern: Record<string, unknown>;
  /** Texels per side of the baked level 0 (power of two). */
  bakeSize?: number;
  /** 1 = trilinear; more = anisotropic (three clamps to the device maximum). */
  anisotropy?: number;
}

/**
 * The material for mode 'baked': what an aa bench scene puts on its plane in place of
 * PatternMaterial. The same uv, so it shows the same pattern.
 */
export function bakedPatternMaterial(o: BakedOptions): TextureMaterial {
  const map = bakePattern(o.pattern, o.bakeSize ?? 1024);
  const m = new TextureMaterial({ map, minFilter: 'linearMipmapLinear', magFilter: 'linear', anisotropy: o.anisotropy ?? 1 });
  // The material owns the baked texture: free it with the material.
  const dispose = m.dispose.bind(m);
  m.dispose = () => {
    dispose();
    map.dispose();
  };
  return m;
}

function materialFor(mode: string, o: BakedOptions): Material {
  if (mode === 'baked') return bakedPatternMaterial(o);
  if (mode === 'baked, anisotropic ×16') return bakedPatternMaterial({ ...o, anisotropy: 16 });
  return new PatternMaterial({ ...o.pattern, antialias: mode } as ConstructorParameters<typeof PatternMaterial>[0]);
}

/**
 * RMSE in linear RGB against PatternGroundTruthMaterial (samples² jittered points per
 * pixel over its exact footprint) on the textures bench's grazing plane, for PatternMaterial
 * modes ('none', 'box', …) and 'baked' / 'baked, anisotropic ×16'.
 */
export function textureBakedErrors(a: BakedOptions & { modes: string[]; size: number; samples: number }): Record<string, number> {
  const r = textureBenchRenderer(a.size, a.size);
  const truthMaterial = new PatternGroundTruthMaterial({ ...a.pattern, samples: a.samples });
  const truthView = textureGrazingView(truthMaterial);
  const truth = textureRenderLinear(r, truthView.scene, truthView.camera, a.size, a.size);
  truthView.dispose();
  truthMaterial.dispose();
  return textureModeErrors(r, a.size, truth, a.modes, (mode) => materialFor(mode, a));
}

/** ms per frame of a mode on the same view. */
export function textureBakedFrameTimes(a: BakedOptions & { mode: string; size: number; frames: number }): number[] {
  const r = textureBenchRenderer(a.size, a.size);
  const material = materialFor(a.mode, a);
  const view = textureGrazingView(material);
  const times = textureTimeFrames(r, view.scene, view.camera, a.frames);
  view.dispose();
  material.dispose();
  return times;
}

