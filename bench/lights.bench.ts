// npm run bench -- lights: many lights of finite range over one floor, clustered culling
// against every pixel looping over every light and against MeshPhongMaterial; where the
// threshold between them lies; and what binning costs in JavaScript. Interleaved rounds, each
// ratio with its spread over rounds; a target is met only when every round meets it.
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { formatRatio, roundRatio } from './lib/rounds';
import { markdownTable, median } from './lib/stats';
import { CLUSTER_GRID } from '../src/materials/lighting/clusterData';
import { CLUSTER_THRESHOLD } from '../src/params/lighting';

const GRID_WORDS = `${CLUSTER_GRID.tilesX} × ${CLUSTER_GRID.tilesY} × ${CLUSTER_GRID.slices}`;

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 3);
const FRAMES = 5;
const SIZE = 512;
/** The range at which 16 lights cover the floor (4 × 4 lights, 4 apart). */
const R = 4;
// [lights, range]: the same floor at four densities, the range shrinking as the count grows
const SCALING: [number, number][] = [
  [16, R],
  [64, R / 2],
  [256, R / 4],
  [1024, R / 8],
];
const THRESHOLD: [number, number][] = [4, 8, 16, 32, 64, 128].map((n) => [n, R / 2]);
/** The most lights three's program holds here (SwiftShader: 4096 uniform vectors, 4 a point light). */
const THREE_MAX = 1000;

type Material = 'clustered' | 'off' | 'MeshPhongMaterial';

export default async function lights(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(SIZE, SIZE);
  const times = new Map<string, number[][]>();
  const programs = new Map<string, string>();
  const measure = async (material: Material, lights: number, range: number) => {
    const r = await page.call<{ times: number[]; program: string }>('lightsFrameTimes', { material, lights, range, frames: FRAMES, size: SIZE });
    const key = `${material}/${lights}/${range}`;
    // a configuration in both tables is measured in both, so each round adds one sample list only once
    if ((times.get(key)?.length ?? 0) > round) return;
    times.set(key, [...(times.get(key) ?? []), r.times]);
    programs.set(key, r.program);
  };
  let round = 0;
  for (; round < ROUNDS; round++) {
    for (const [n, range] of SCALING) {
      await measure('clustered', n, range);
      await measure('off', n, range);
      await measure('MeshPhongMaterial', Math.min(n, THREE_MAX), range);
    }
    for (const [n, range] of THRESHOLD) {
      await measure('clustered', n, range);
      await measure('off', n, range);
    }
  }
  const binning = await page.call<number[]>('clusterBinningTimes', { lights: 1024, range: R / 8, calls: 60 });
  const binningWide = await page.call<number[]>('clusterBinningTimes', { lights: 1024, range: R, calls: 60 });
  await page.close();
  const t = (m: Material, n: number, range: number) => times.get(`${m}/${n}/${range}`)!;
  const ms = (m: Material, n: number, range: number) => median(t(m, n, range).flat()).toFixed(1);
  const base = t('clustered', 16, R);
  const scalingRows = SCALING.map(([n, range]) => {
    const three = t('MeshPhongMaterial', Math.min(n, THREE_MAX), range);
    return [
      `${n} lights, range ${range}`,
      `${ms('clustered', n, range)} ms = ${formatRatio(roundRatio(t('clustered', n, range), base), n === 256 ? 2 : undefined)}`,
      `${ms('off', n, range)} ms`,
      `${median(three.flat()).toFixed(1)} ms${n > THREE_MAX ? ` (${THREE_MAX} lights)` : ''}`,
      formatRatio(roundRatio(t('clustered', n, range), three)),
    ];
  });
  const thresholdRows = THRESHOLD.map(([n, range]) => [n, `${ms('clustered', n, range)} ms`, `${ms('off', n, range)} ms`, formatRatio(roundRatio(t('clustered', n, range), t('off', n, range)))]);
  const sorted = [...binning].sort((a, b) => a - b);
  const p90 = sorted[Math.floor(sorted.length * 0.9)];
  const md = `# Many lights: clustered culling

A 16 × 16 floor seen from above at an angle, ${SIZE}×${SIZE}, under point lights of finite range on a jittered grid; PhongModelMaterial with brdf 'three' (lightCulling 'clustered' or 'off', timed once its program for the scene has compiled) and MeshPhongMaterial. Median ms/frame (render + 1-pixel readPixels) over ${ROUNDS} interleaved rounds of ${FRAMES} frames; ratios with the range of the per-round ratios in brackets. Headless Chromium, WebGL2 on SwiftShader (CPU).

## Cost follows the lights per pixel, not the lights in all

The same floor, the lights 4× as many and half the range each step, so each pixel is reached by about as many lights. Target: 256 lights of range r/4 cost ≤ 2× what 16 lights of range r cost (clustered).

${markdownTable(['scene', 'clustered (× the 16-light scene)', 'culling off', 'MeshPhongMaterial', 'clustered / MeshPhongMaterial'], scalingRows)}

## Where clustering starts to pay

Lights of range ${R / 2}; clustered / off below 1 means clustering is cheaper. lightCulling 'auto' clusters from ${CLUSTER_THRESHOLD} lights of finite range (CLUSTER_THRESHOLD); below 17 lights 'off' is the program with the lights written in (SL_INLINE_LIGHTS).

${markdownTable(['lights', 'clustered', 'off', 'clustered / off'], thresholdRows)}

## Binning in JavaScript

binLights for 1024 lights on the ${GRID_WORDS} grid, reusing its buffers: median ${median(binning).toFixed(2)} ms, p90 ${p90.toFixed(2)} ms, max ${Math.max(...binning).toFixed(2)} ms (range ${R / 8}; target ≤ 2 ms: ${median(binning) <= 2 ? 'met ✓' : 'not met ✗'}); with range ${R} (each light reaching far more clusters): median ${median(binningWide).toFixed(2)} ms.

Run: \`npm run bench -- lights\` (${new Date().toISOString().slice(0, 10)}).
`;
  console.log(
    await writeBenchResults(ctx, 'lights', md, {
      config: { rounds: ROUNDS, frames: FRAMES, size: SIZE, scaling: SCALING, threshold: THRESHOLD, threeMax: THREE_MAX },
      unit: 'ms/frame (render + 1-pixel readPixels); binning ms/call',
      samples: Object.fromEntries(times),
      programs: Object.fromEntries(programs),
      binning,
      binningWide,
    }),
  );
}
