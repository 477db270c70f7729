// The aa benchmark's page side: renders a PatternMaterial mode and the ground truth into float
// targets, and reduces the per-pixel errors to sums the Node side combines (bench/aa.bench.ts).
import type { Material } from 'three';
import { PatternGroundTruthMaterial } from '../../../src/materials/pattern/PatternGroundTruthMaterial';
import { PatternMaterial, type PatternOptions } from '../../../src/materials/PatternMaterial';
import { patternBuildPlane, patternFootprints, patternRenderLinear, type PlaneView } from '../../../tools/page/patternPlane';
import { renderer } from '../../../tools/page/gl';
import { bakedPatternMaterial } from './textureBaked';

export interface MeasureArgs {
  width: number;
  height: number;
  view: PlaneView;
  material: PatternOptions;
  modes: AaMode[];
  truthSamples: number;
  /** Sub-pixel camera shifts; the first frame gives the RMSE, consecutive frames the flicker. */
  shifts: [number, number][];
  /** Footprint range counted (periods per pixel). */
  range: [number, number];
  /** log2(pixels per period) bin edges start and step, and the bin count. */
  bins: { start: number; step: number; count: number };
  /** Also return each mode's per-pixel error (first frame), for heatmaps. */
  errorImages?: boolean;
}

/** A PatternMaterial mode, or with `baked` the pattern baked by bakePattern and sampled by TextureMaterial at that anisotropy. */
export interface AaMode {
  label: string;
  options: PatternOptions;
  baked?: number;
}

/**
 * The material a mode draws with. 'baked' tiles one bake of two periods (128 texels per
 * period, every mip level box-filtered) with the map's repeat, so it keeps its resolution
 * at any frequency; rings are not periodic in uv and are baked whole, at up to 4096².
 */
function materialFor(m: PatternOptions, mode: AaMode) {
  if (mode.baked === undefined) return new PatternMaterial({ ...m, ...mode.options });
  const f = m.frequency ?? 1;
  const periodic = m.pattern !== 'rings';
  const pattern = { pattern: m.pattern, color1: m.color1, color2: m.color2, width: m.width, frequency: periodic ? 2 : f };
  const bakeSize = periodic ? 256 : Math.min(4096, 2 ** Math.ceil(Math.log2(Math.max(256, 32 * f))));
  const material = bakedPatternMaterial({ pattern, bakeSize, anisotropy: mode.baked });
  if (periodic) material.map!.repeat.set(f / 2, f / 2);
  return material;
}

export interface ModeSums {
  /** Σ squared error and count per region. */
  magnified: [number, number];
  minified: [number, number];
  /** Σ squared error and count per log2(px/period) bin. */
  bins: [number, number][];
  /** Σ frame-to-frame colour change and count. */
  flicker: [number, number];
  errors?: number[];
}

const err2 = (a: Float32Array, b: Float32Array, o: number) => {
  const d0 = a[o] - b[o], d1 = a[o + 1] - b[o + 1], d2 = a[o + 2] - b[o + 2];
  return (d0 * d0 + d1 * d1 + d2 * d2) / 3;
};

export function aaMeasure(args: MeasureArgs): { modes: Record<string, ModeSums>; truth: ModeSums; pixels: number } {
  const { width, height } = args;
  const r = renderer(width, height);
  const f = args.material.frequency ?? 10;
  const frames = (make: () => Material) => {
    const mat = make();
    const out = args.shifts.map((shift) => {
      const s = patternBuildPlane({ width, height, view: args.view, shift });
      const img = patternRenderLinear(r, s, mat, width, height);
      s.mesh.geometry.dispose();
      return img;
    });
    mat.dispose();
    return out;
  };
  const m = args.material;
  const truth = frames(() => new PatternGroundTruthMaterial({ pattern: m.pattern, color1: m.color1, color2: m.color2, frequency: f, width: m.width, samples: args.truthSamples }));
  const s0 = patternBuildPlane({ width, height, view: args.view, shift: args.shifts[0] });
  const foot = patternFootprints(s0, width, height, f, truth[0]);
  s0.mesh.geometry.dispose();
  const [lo, hi] = args.range;
  const { start, step, count } = args.bins;
  const mask = new Int16Array(width * height).fill(-1); // bin index, -1: not counted
  let pixels = 0;
  for (let i = 0; i < mask.length; i++) {
    const fp = foot[i];
    if (fp <= 0 || fp < lo || fp > hi) continue;
    const b = Math.floor((Math.log2(1 / fp) - start) / step);
    mask[i] = Math.min(Math.max(b, 0), count - 1);
    pixels++;
  }
  const reduce = (imgs: Float32Array[], withErrors: boolean): ModeSums => {
    const sums: ModeSums = { magnified: [0, 0], minified: [0, 0], bins: Array.from({ length: count }, () => [0, 0] as [number, number]), flicker: [0, 0] };
    const errors = withErrors ? new Array<number>(width * height).fill(-1) : undefined;
    for (let i = 0; i < mask.length; i++) {
      if (mask[i] < 0) continue;
      const e = err2(imgs[0], truth[0], i * 4);
      const region = foot[i] < 1 ? sums.magnified : sums.minified;
      region[0] += e;
      region[1]++;
      sums.bins[mask[i]][0] += e;
      sums.bins[mask[i]][1]++;
      if (errors) errors[i] = Math.sqrt(e);
      for (let t = 1; t < imgs.length; t++) {
        sums.flicker[0] += Math.sqrt(err2(imgs[t], imgs[t - 1], i * 4));
        sums.flicker[1]++;
      }
    }
    if (errors) sums.errors = errors;
    return sums;
  };
  const modes: Record<string, ModeSums> = {};
  for (const mode of args.modes) modes[mode.label] = reduce(frames(() => materialFor(m, mode)), !!args.errorImages);
  return { modes, truth: reduce(truth, false), pixels };
}

/** Median ms per frame of a mode (gl.finish after each frame), at the given size. */
export function aaTiming(args: { width: number; height: number; view: PlaneView; material: PatternOptions; mode: AaMode; frames: number }): number {
  const r = renderer(args.width, args.height);
  const s = patternBuildPlane(args);
  const mat = materialFor(args.material, args.mode);
  s.mesh.material = mat;
  const gl = r.getContext();
  const px = new Uint8Array(4);
  r.render(s.scene, s.camera); // compile
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const times: number[] = [];
  for (let i = 0; i < args.frames; i++) {
    const t0 = performance.now();
    r.render(s.scene, s.camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    times.push(performance.now() - t0);
  }
  mat.dispose();
  s.mesh.geometry.dispose();
  times.sort((a, b) => a - b);
  return times[Math.floor(times.length / 2)];
}

/** Periods per pixel at the bottom-centre pixel for frequency 1 (sets the sweep's base frequency). */
export function aaBottomFootprint(args: { width: number; height: number; view: PlaneView }): number {
  const s = patternBuildPlane(args);
  const covered = new Float32Array(args.width * args.height * 4).fill(1);
  const foot = patternFootprints(s, args.width, args.height, 1, covered);
  s.mesh.geometry.dispose();
  return foot[Math.floor(args.width / 2)];
}
