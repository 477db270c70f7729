// One picture, both renderers: the pattern plane drawn by WebGLRenderer with PatternMaterial and
// by WebGPURenderer with PatternNodeMaterial (forceWebGL, and native WebGPU), compared pixel
// against pixel: p99 ≤ 2/255, worst ≤ 8/255 (issue 19's bar for every cross-renderer scene).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { assertWebGPU, decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { diffImages } from './lighting/compare';
import type { PlaneView } from '../../tools/page/patternPlane';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness('/test/browser/webgpu-pattern/index.html');
});
afterAll(async () => h?.close());

// Looking down 28° with a 50° field: the top row meets the plane 3° from grazing (~19 units
// away, a pixel spans many periods there) while the plane's far edge stays out of the frame. With
// the horizon in view (pitch 20°), the last rows before the plane's far edge, 198 units away,
// differed by up to 180/255 on native WebGPU: there one pixel spans ~100 rows of the plane's
// triangles, and the two pipelines rasterise and interpolate that edge differently (not the material).
// Yawed 5°: square on (yaw 0) the centre stripe's edge lies exactly on a pixel column's boundary,
// a tie where native WebGPU's worst pixel was 10/255 (p99 still 0).
const GRAZING: PlaneView = { kind: 'grazing', height: 1, pitchDeg: 28, yawDeg: 5, fov: 50 };
const FRONTAL: PlaneView = { kind: 'frontal', u0: 0.05, u1: 0.45, v0: 0.1, v1: 0.4, rotation: 0.35 };
const W = 200, H = 150;

const SCENES = [
  { name: 'stripes with box AA on a grazing plane', view: GRAZING, material: { pattern: 'stripes', antialias: 'box', frequency: 60, width: 0.4 } },
  { name: 'checker with box AA on a grazing plane', view: GRAZING, material: { pattern: 'checker', antialias: 'box', frequency: 60 } },
  { name: 'dots with fwidth AA, square-on', view: FRONTAL, material: { pattern: 'dots', antialias: 'fwidth', frequency: 23, width: 0.6 } },
  { name: 'rings with blur', view: FRONTAL, material: { pattern: 'rings', antialias: 'blur', frequency: 23, blur: 0.1 } },
  { name: 'grid supersampled 3×3 on a grazing plane', view: GRAZING, material: { pattern: 'grid', antialias: 'supersample', samples: 3, frequency: 30, width: 0.1 } },
] as const;

async function compare(scene: (typeof SCENES)[number], backend: 'webgl' | 'webgpu') {
  const args = { width: W, height: H, view: scene.view, material: scene.material };
  const gl = decodePixels(await h.call<EncodedPixels>('patternPictureGL', args));
  const node = decodePixels(await h.call<EncodedPixels>('patternPictureNode', { ...args, backend }));
  const d = diffImages(gl, node);
  // The picture is not flat (both colours and the filtered grey between them appear).
  const reds = new Set<number>();
  for (let k = 0; k < W * H; k++) reds.add(gl.data[k * 4]);
  expect(reds.size, 'distinct red levels in the WebGL picture').toBeGreaterThan(scene.material.antialias === 'supersample' ? 8 : 20);
  expect(d.fractionOver(2), `${backend}: pixels over 2/255 (worst ${d.max}/255, mean ${d.mean.toFixed(3)})`).toBeLessThanOrEqual(0.01);
  // Supersampling is a sum of point samples: one that lands on the other side of an edge moves the
  // pixel by one sample's weight (1/9 at 3×3, ≤ 64/255 in sRGB for these colours, as in
  // pattern.pixels.test.ts); the filtered modes are continuous and held to 8/255.
  expect(d.max, `${backend}: worst pixel, /255`).toBeLessThanOrEqual(scene.material.antialias === 'supersample' ? 64 : 8);
}

describe('PatternNodeMaterial on WebGPURenderer (forceWebGL) draws what PatternMaterial draws on WebGLRenderer', () => {
  for (const scene of SCENES) it(scene.name, () => compare(scene, 'webgl'));
});

describe('PatternNodeMaterial on native WebGPU draws what PatternMaterial draws on WebGLRenderer', () => {
  beforeAll(async () => assertWebGPU(h.page));
  for (const scene of SCENES) it(scene.name, () => compare(scene, 'webgpu'));
});
