// npm run bench -- lighting: PhongModelMaterial (per fragment and per vertex) against
// three's MeshPhongMaterial, same scene, same run, interleaved rounds so drift hits all alike.
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { markdownTable, median } from './lib/stats';

const MATERIALS = ['fragment', 'fragment, unrolled', 'vertex', 'MeshPhongMaterial'] as const;
const LIGHT_COUNTS = process.env.BENCH_LIGHTS ? process.env.BENCH_LIGHTS.split(",").map(Number) : [1, 4, 16];
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 4);
const FRAMES = 6;
const SIZE = 1024;

export default async function lighting(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(SIZE, SIZE);
  // Frame times of one configuration, added to those of earlier rounds under `key`.
  const measure = async (into: Map<string, number[]>, key: string, args: Record<string, unknown>) => {
    const t = await page.call<number[]>('lightingFrameTimes', { frames: FRAMES, size: SIZE, ...args });
    into.set(key, [...(into.get(key) ?? []), ...t]);
  };
  const times = new Map<string, number[]>();
  for (let round = 0; round < ROUNDS; round++) {
    for (const lights of LIGHT_COUNTS) {
      for (const material of MATERIALS) await measure(times, `${material}/${lights}`, { material, lights });
    }
  }
  // What the one-light gap is made of: the same shader with terms cut out (wrong images, true costs).
  const cuts = [[], ['hemisphere'], ['spot'], ['hemisphere', 'spot']] as const;
  const cutTimes = new Map<string, number[]>();
  for (let round = 0; round < ROUNDS; round++) {
    for (const without of cuts) {
      for (const material of ['fragment', 'fragment, unrolled', 'MeshPhongMaterial'] as const) {
        if (material === 'MeshPhongMaterial' && without.length) continue;
        await measure(cutTimes, `${material}/${without.join('+')}`, { material, lights: 1, without });
      }
    }
  }
  await page.close();
  const ms = (m: string, n: number) => median(times.get(`${m}/${n}`)!);
  const rows = LIGHT_COUNTS.map((n) => {
    const three = ms('MeshPhongMaterial', n);
    const frag = ms('fragment', n);
    const vert = ms('vertex', n);
    const unrolled = ms('fragment, unrolled', n);
    const fragOk = frag / three <= 1.0;
    const vertOk = n !== 16 || vert / three <= 0.5;
    return [
      n,
      frag.toFixed(1),
      unrolled.toFixed(1),
      vert.toFixed(1),
      three.toFixed(1),
      `${(frag / three).toFixed(2)}× ${fragOk ? '✓' : '✗'}`,
      `${(unrolled / three).toFixed(2)}×`,
      `${(vert / three).toFixed(2)}×${n === 16 ? (vertOk ? ' ✓' : ' ✗') : ''}`,
    ];
  });
  const table = markdownTable(
    ['point lights', 'fragment ms', 'fragment, unrolled ms', 'vertex ms', 'MeshPhongMaterial ms', 'fragment / three (≤ 1.0)', 'unrolled / three', 'vertex / three (≤ 0.5 at 16)'],
    rows,
  );
  const threeOne = median(cutTimes.get('MeshPhongMaterial/')!);
  const cutRows = cuts.map((without) => {
    const loop = median(cutTimes.get(`fragment/${without.join('+')}`)!);
    const unrolled = median(cutTimes.get(`fragment, unrolled/${without.join('+')}`)!);
    return [without.length ? `without ${without.join(' and ')}` : 'as shipped', `${loop.toFixed(1)} ms = ${(loop / threeOne).toFixed(2)}×`, `${unrolled.toFixed(1)} ms = ${(unrolled / threeOne).toFixed(2)}×`];
  });
  const cutTable = markdownTable(['1 point light', 'fragment (loop)', 'fragment, unrolled (no loop)'], cutRows);
  const md = `# Lighting cost\n\nA sphere filling most of a ${SIZE}×${SIZE} viewport (64×32 segments), point lights only; median ms/frame over ${ROUNDS} interleaved rounds of ${FRAMES} frames, each frame ending in a 1-pixel readPixels. Headless Chromium, WebGL2 on SwiftShader (CPU), so absolute times are a CPU's; the ratios are the figures. 'fragment' is the default (the light count a uniform: no program is ever rebuilt); 'fragment, unrolled' is \`lightLoop: 'unrolled'\` (the count compiled in, as three does).\n\n${table}\n\n## What the one-light gap is made of\n\nOne light, our shader with terms cut out (the images are then wrong, the costs are true), against MeshPhongMaterial's ${threeOne.toFixed(1)} ms in the same run. A CPU renderer runs every branch, so one program that serves every light kind without recompiling pays for the hemisphere term and the spot cone even where there are none; the two columns differ by what the loop costs.\n\n${cutTable}\n\nRun: \`npm run bench -- lighting\` (${new Date().toISOString().slice(0, 10)}).\n`;
  // The markdown ends with the provenance block; lighting.json has every frame time behind the medians.
  console.log(
    await writeBenchResults(ctx, 'lighting', md, {
      config: { materials: MATERIALS, lightCounts: LIGHT_COUNTS, rounds: ROUNDS, framesPerConfiguration: FRAMES, size: SIZE, cuts },
      unit: 'ms/frame (render + 1-pixel readPixels)',
      samples: Object.fromEntries(times),
      cutSamples: Object.fromEntries(cutTimes),
      medians: Object.fromEntries([...times].map(([k, v]) => [k, median(v)])),
      cutMedians: Object.fromEntries([...cutTimes].map(([k, v]) => [k, median(v)])),
    }),
  );
}
