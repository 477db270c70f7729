// npm run bench -- lighting: PhongModelMaterial (per fragment and per vertex) against
// three's MeshPhongMaterial, same scene, same run, interleaved rounds so drift hits all alike.
import type { BenchContext } from './lib/context';
import { markdownTable, median } from './lib/stats';

const MATERIALS = ['fragment', 'fragment, unrolled', 'vertex', 'MeshPhongMaterial'] as const;
const LIGHT_COUNTS = process.env.BENCH_LIGHTS ? process.env.BENCH_LIGHTS.split(",").map(Number) : [1, 4, 16];
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 4);
const FRAMES = 6;
const SIZE = 1024;

export default async function lighting(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(SIZE, SIZE);
  const times = new Map<string, number[]>();
  for (let round = 0; round < ROUNDS; round++) {
    for (const lights of LIGHT_COUNTS) {
      for (const material of MATERIALS) {
        const t = await page.call<number[]>('lightingFrameTimes', { material, lights, frames: FRAMES, size: SIZE });
        const key = `${material}/${lights}`;
        times.set(key, [...(times.get(key) ?? []), ...t]);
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
  const md = `# Lighting cost\n\nA sphere filling most of a ${SIZE}×${SIZE} viewport (64×32 segments), point lights only; median ms/frame over ${ROUNDS} interleaved rounds of ${FRAMES} frames, each frame ending in a 1-pixel readPixels. Headless Chromium, WebGL2 on SwiftShader (CPU), so absolute times are a CPU's; the ratios are the figures. 'fragment' is the default (the light count a uniform: no program is ever rebuilt); 'fragment, unrolled' is \`lightLoop: 'unrolled'\` (the count compiled in, as three does).\n\n${table}\n\nRun: \`npm run bench -- lighting\` (${new Date().toISOString().slice(0, 10)}).\n`;
  console.log(md);
  ctx.writeResult('lighting.md', md);
}
