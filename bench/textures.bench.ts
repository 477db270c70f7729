// npm run bench -- textures: the cost of every filter and LOD mode side by side (against
// three's MeshBasicMaterial on the same map), and under minification the error of each
// filter against a supersampled ground truth, plus the baked procedural against 'box'.
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { markdownTable, median } from './lib/stats';

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 5);
const FRAMES = 5;
const SIZE = 512; // cost viewport
const ERR_SIZE = 256; // error viewport
const SAMPLES = 16; // ground truth: 16 × 16 samples per pixel
const COST_MODES = [
  'nearest',
  'linear',
  'nearestMipmapNearest',
  'linearMipmapNearest',
  'nearestMipmapLinear',
  'linearMipmapLinear (trilinear)',
  'anisotropic ×16',
  'trilinear, bias +1',
  "trilinear, lod 'level' 2",
  "trilinear, lod 'grad' ×1",
  'MeshBasicMaterial (three, trilinear)',
];
const ERROR_MODES = ['nearest', 'linear', 'nearestMipmapNearest', 'linearMipmapLinear (trilinear)', 'anisotropic ×16'];
const PATTERN = { pattern: 'checker', frequency: 64, color1: '#f2b233', color2: '#1f3a66' };
const BAKED_MODES = ['none', 'box', 'baked', 'baked, anisotropic ×16'];

export default async function textures(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(SIZE, SIZE);
  const maxAniso = await page.call<number>('textureMaxAnisotropy');

  // Cost: interleaved rounds, so drift hits every mode alike.
  const times = new Map<string, number[]>();
  // Each round starts one mode later, so no mode always runs first (warm caches, load from elsewhere).
  const rotate = <T,>(xs: readonly T[], k: number): T[] => xs.map((_, i) => xs[(i + k) % xs.length]);
  for (let round = 0; round < ROUNDS; round++) {
    for (const mode of rotate(COST_MODES, round)) {
      const t = await page.call<number[]>('textureFrameTimes', { mode, texture: 'photo', size: SIZE, frames: FRAMES });
      times.set(mode, [...(times.get(mode) ?? []), ...t]);
    }
    for (const mode of rotate(BAKED_MODES, round)) {
      const t = await page.call<number[]>('textureBakedFrameTimes', { mode, pattern: PATTERN, size: SIZE, frames: FRAMES });
      times.set(`pattern ${mode}`, [...(times.get(`pattern ${mode}`) ?? []), ...t]);
    }
  }
  const base = median(times.get('MeshBasicMaterial (three, trilinear)')!);
  const costRows = COST_MODES.map((m) => [m, median(times.get(m)!).toFixed(2), `${(median(times.get(m)!) / base).toFixed(2)}×`]);
  const boxMs = median(times.get('pattern box')!);
  const bakedCostRows = BAKED_MODES.map((m) => [m, median(times.get(`pattern ${m}`)!).toFixed(2), `${(median(times.get(`pattern ${m}`)!) / boxMs).toFixed(2)}×`]);

  // Error under minification.
  const errors: Record<string, Record<string, number>> = {};
  for (const texture of ['checker', 'photo']) {
    errors[texture] = await page.call<Record<string, number>>('textureMinificationErrors', { modes: ERROR_MODES, texture, size: ERR_SIZE, samples: SAMPLES });
  }
  const baked = await page.call<Record<string, number>>('textureBakedErrors', { modes: BAKED_MODES, pattern: PATTERN, size: ERR_SIZE, samples: SAMPLES });
  await page.close();

  const errRows = ERROR_MODES.map((m) => [m, errors.checker[m].toFixed(4), errors.photo[m].toFixed(4)]);
  const bakedRows = BAKED_MODES.map((m) => [m === 'none' || m === 'box' ? `PatternMaterial '${m}'` : `TextureMaterial(bakePattern(…, 1024)) ${m === 'baked' ? 'trilinear' : 'anisotropic ×16'}`, baked[m].toFixed(4)]);
  const date = new Date().toISOString().slice(0, 10);
  // The figures the tables support, computed from this run rather than typed in.
  const ms = (m: string) => median(times.get(m)!);
  const tri = 'linearMipmapLinear (trilinear)';
  const aniso = 'anisotropic ×16';
  const findings = [
    `Without mip-maps ('nearest', 'linear') the minified checker is ${(errors.checker.nearest / errors.checker[tri]).toFixed(1)}× and ${(errors.checker.linear / errors.checker[tri]).toFixed(1)}× further from the truth than trilinear: the aliasing of the lecture's "no filtering" picture.`,
    `Anisotropic ×16 cuts trilinear's error ${(errors.checker[tri] / errors.checker[aniso]).toFixed(1)}× (checker) and ${(errors.photo[tri] / errors.photo[aniso]).toFixed(1)}× (photo) for ${(ms(aniso) / ms(tri)).toFixed(2)}× its frame time.`,
    `TextureMaterial's trilinear costs ${(ms(tri) / base).toFixed(2)}× three's MeshBasicMaterial on the same map; relative to it, bias +1 costs ${(ms('trilinear, bias +1') / ms(tri)).toFixed(2)}×, an explicit level ${(ms("trilinear, lod 'level' 2") / ms(tri)).toFixed(2)}× and textureGrad ${(ms("trilinear, lod 'grad' ×1") / ms(tri)).toFixed(2)}× (SwiftShader's slow path).`,
    `Baked to mip-maps, the procedural checker has ${(baked.baked / baked.box).toFixed(1)}× (trilinear) and ${(baked['baked, anisotropic ×16'] / baked.box).toFixed(1)}× (anisotropic ×16) the error of PatternMaterial's exact 'box', and ${(baked.baked / baked.none).toFixed(2)}× / ${(baked['baked, anisotropic ×16'] / baked.none).toFixed(2)}× that of the unfiltered pattern; it costs ${(ms('pattern baked') / boxMs).toFixed(2)}× / ${(ms('pattern baked, anisotropic ×16') / boxMs).toFixed(2)}× 'box' here (texture reads are dear on a CPU rasteriser). Its worth is that any pattern, however complex its maths, becomes one filtered texture read.`,
  ];
  const md = `# Image textures: cost and quality of the filters

Headless Chromium, WebGL2 on SwiftShader (CPU): absolute times are a CPU's, the ratios are the figures. Device maximum anisotropy: ${maxAniso}${maxAniso <= 1 ? ' (none: the anisotropic rows sample like trilinear)' : ''}.

## Cost (ms/frame)

The 24 × 24 plane at a grazing angle filling a ${SIZE}×${SIZE} viewport, the Poly Haven forest photograph (512×256, sRGB, GPU mip-maps) tiled 4×; TextureMaterial with each sampler / LOD setting against three's MeshBasicMaterial with the same map (trilinear). Median over ${ROUNDS} interleaved rounds of ${FRAMES} frames, each ending in a 1-pixel readPixels.

${markdownTable(['mode', 'ms/frame', 'vs MeshBasicMaterial'], costRows)}

The procedural checker (frequency 64) on the same plane: PatternMaterial's modes against the baked texture.

${markdownTable(['mode', 'ms/frame', "vs PatternMaterial 'box'"], bakedCostRows)}

## Error under minification (RMSE, linear RGB, lower is better)

Same plane in a ${ERR_SIZE}×${ERR_SIZE} viewport, error over the pixels the plane covers. Images: the ground truth is level 0 read bilinearly at ${SAMPLES}×${SAMPLES} points per pixel (the view rendered ${SAMPLES}× larger, box-averaged in linear RGB). checker: 512² with 8-texel squares, tiled 4×; photo: the forest panorama, tiled 4×.

${markdownTable(['filter', 'checker', 'photo'], errRows)}

Procedural checker (frequency 64): ground truth PatternGroundTruthMaterial, ${SAMPLES}×${SAMPLES} jittered samples of the exact pixel footprint.

${markdownTable(['mode', 'RMSE'], bakedRows)}

## What the numbers say

${findings.map((f) => `- ${f}`).join('\n')}

Run: \`npm run bench -- textures\` (${date}). Other processes on the machine disturb the timings; the error tables are deterministic.
`;
  // The markdown ends with the provenance block; textures.json has every frame time and error behind the tables.
  console.log(
    await writeBenchResults(ctx, 'textures', md, {
      config: { rounds: ROUNDS, framesPerMode: FRAMES, size: SIZE, errorSize: ERR_SIZE, samples: SAMPLES, costModes: COST_MODES, errorModes: ERROR_MODES, pattern: PATTERN, bakedModes: BAKED_MODES },
      maxAnisotropy: maxAniso,
      unit: { times: 'ms/frame (render + 1-pixel readPixels)', errors: 'RMSE, linear RGB' },
      samples: Object.fromEntries(times),
      medians: Object.fromEntries([...times].map(([k, v]) => [k, median(v)])),
      errors,
      bakedErrors: baked,
      findings,
    }),
  );
}
