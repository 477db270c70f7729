// Scenes for test/browser/pattern*.test.ts: a PatternMaterial on the plane of
// tools/page/patternPlane.ts (shared with bench/aa.bench.ts), rendered to the canvas (8-bit
// sRGB) or to float targets (linear) for error figures, and on a lit sphere.
import { AmbientLight, DirectionalLight, Mesh, PerspectiveCamera, PointLight, Scene, SphereGeometry, type Material } from 'three';
import { PatternMaterial, type PatternOptions } from '../../../../src/materials/PatternMaterial';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { PatternGroundTruthMaterial } from '../../../../src/materials/pattern/PatternGroundTruthMaterial';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';
import { patternBuildPlane, patternClipToObject, patternFootprints, patternRenderLinear, type PlaneSceneArgs, type PlaneView } from '../../../../tools/page/patternPlane';

export type { PlaneView };

/** Renders the PatternMaterial to the canvas; returns sRGB pixels (top row first) and the plane's projective map. */
export function patternRenderPlane(args: PlaneSceneArgs): { pixels: EncodedPixels; clipToObject: number[]; planeSize: [number, number] } {
  const r = renderer(args.width, args.height);
  const s = patternBuildPlane(args);
  const material = new PatternMaterial(args.material);
  s.mesh.material = material;
  const pixels = renderPixels(r, s.scene, s.camera);
  material.dispose();
  s.mesh.geometry.dispose();
  return { pixels, clipToObject: patternClipToObject(s), planeSize: s.planeSize };
}

export interface ErrorArgs {
  width: number;
  height: number;
  view: PlaneView;
  /** Pattern options shared by every mode (antialias is set per mode). */
  material: PatternOptions;
  modes: { label: string; options: PatternOptions }[];
  truthSamples?: number;
  /** Footprint range counted, in periods per pixel. */
  range?: [number, number];
}

/** RMSE in linear RGB of each mode against the ground truth, split at one period per pixel. */
export function patternErrors(args: ErrorArgs) {
  const { width, height } = args;
  const r = renderer(width, height);
  const s = patternBuildPlane(args);
  const m = args.material;
  const truthMat = new PatternGroundTruthMaterial({
    pattern: m.pattern,
    color1: m.color1,
    color2: m.color2,
    frequency: m.frequency,
    width: m.width,
    samples: args.truthSamples ?? 16,
  });
  const truth = patternRenderLinear(r, s, truthMat, width, height);
  truthMat.dispose();
  const foot = patternFootprints(s, width, height, m.frequency ?? 10, truth);
  const [lo, hi] = args.range ?? [0, Infinity];
  const result: Record<string, { magnified: number; minified: number; all: number }> = {};
  let counts = { magnified: 0, minified: 0 };
  for (const mode of args.modes) {
    const mat = new PatternMaterial({ ...m, ...mode.options });
    const img = patternRenderLinear(r, s, mat, width, height);
    mat.dispose();
    const sums = { magnified: 0, minified: 0 };
    counts = { magnified: 0, minified: 0 };
    for (let i = 0; i < width * height; i++) {
      const fp = foot[i];
      if (fp <= 0 || fp < lo || fp > hi) continue;
      const o = i * 4;
      const d0 = img[o] - truth[o], d1 = img[o + 1] - truth[o + 1], d2 = img[o + 2] - truth[o + 2];
      const e = (d0 * d0 + d1 * d1 + d2 * d2) / 3;
      const region = fp < 1 ? 'magnified' : 'minified';
      sums[region] += e;
      counts[region]++;
    }
    result[mode.label] = {
      magnified: Math.sqrt(sums.magnified / Math.max(counts.magnified, 1)),
      minified: Math.sqrt(sums.minified / Math.max(counts.minified, 1)),
      all: Math.sqrt((sums.magnified + sums.minified) / Math.max(counts.magnified + counts.minified, 1)),
    };
  }
  s.mesh.geometry.dispose();
  return { errors: result, counts };
}

/**
 * A lit sphere drawn twice: PatternMaterial (lit) and PhongModelMaterial with the given options,
 * under one directional, one point and one ambient light. Returns both images (top row first).
 */
export function patternLitSphere(args: { size: number; pattern: PatternOptions; phong: Record<string, unknown> }) {
  const r = renderer(args.size, args.size);
  const scene = new Scene();
  const sun = new DirectionalLight(0xffffff, 1.3);
  sun.position.set(2, 3, 4);
  const bulb = new PointLight(0xffaa66, 4, 0, 2);
  bulb.position.set(-1.5, 0.5, 1.8);
  scene.add(sun, bulb, new AmbientLight(0x404060, 1));
  const mesh = new Mesh(new SphereGeometry(1, 128, 96));
  scene.add(mesh);
  const camera = new PerspectiveCamera(40, 1, 0.1, 20);
  camera.position.set(0, 0.3, 3.3);
  camera.lookAt(0, 0, 0);
  const out: EncodedPixels[] = [];
  for (const material of [new PatternMaterial(args.pattern), new PhongModelMaterial(args.phong)] as Material[]) {
    mesh.material = material;
    out.push(renderPixels(r, scene, camera));
    material.dispose();
  }
  mesh.geometry.dispose();
  return { pattern: out[0], phong: out[1] };
}
