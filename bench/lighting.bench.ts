// npm run bench -- lighting: PhongModelMaterial (per fragment, brdf 'three', the general
// program, unrolled, per vertex) against three's MeshPhongMaterial, same scene, same run,
// interleaved rounds so drift hits all alike; each ratio with its spread over rounds. A target
// is met only when every round meets it.
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { formatRatio, roundRatio } from './lib/rounds';
import { markdownTable, median } from './lib/stats';
import { LIGHTING_VARIANTS } from './lib/lightingVariants';

type Variant = keyof typeof LIGHTING_VARIANTS;
// BENCH_MATERIALS='a;b' narrows the run to some variants (MeshPhongMaterial is always drawn: the ratios need it)
const MATERIALS = (Object.keys(LIGHTING_VARIANTS) as Variant[]).filter((m) => !process.env.BENCH_MATERIALS || m === 'MeshPhongMaterial' || process.env.BENCH_MATERIALS.split(';').includes(m));
const LIGHT_COUNTS = process.env.BENCH_LIGHTS ? process.env.BENCH_LIGHTS.split(',').map(Number) : [1, 4, 16];
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 5);
const FRAMES = 12;
const SIZE = 1024;
/** ours / MeshPhongMaterial, for the default model and brdf 'three' (issue 16). */
const target = (lights: number) => (lights <= 1 ? 1.0 : 0.85);

export default async function lighting(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(SIZE, SIZE);
  // times.get(key)[round] = that round's frame times
  const times = new Map<string, number[][]>();
  const programs = new Map<string, string>();
  for (let round = 0; round < ROUNDS; round++) {
    for (const lights of LIGHT_COUNTS) {
      for (const material of MATERIALS) {
        const r = await page.call<{ times: number[]; program: string }>('lightingFrameTimes', { frames: FRAMES, size: SIZE, material, lights });
        const key = `${material}/${lights}`;
        times.set(key, [...(times.get(key) ?? []), r.times]);
        programs.set(key, r.program);
      }
    }
  }
  await page.close();
  const rows = LIGHT_COUNTS.map((n) => {
    const three = times.get(`MeshPhongMaterial/${n}`)!;
    const cell = (m: Variant, t?: number) => {
      const ours = times.get(`${m}/${n}`);
      return ours ? `${median(ours.flat()).toFixed(1)} ms = ${formatRatio(roundRatio(ours, three), t)}` : 'not run';
    };
    return [n, median(three.flat()).toFixed(1), cell('fragment', target(n)), cell("fragment, brdf 'three'", target(n)), cell('fragment, general program'), cell('fragment, unrolled'), cell('vertex')];
  });
  const table = markdownTable(['point lights', 'MeshPhongMaterial ms', `fragment (default) / three`, `brdf 'three' / three`, 'general program / three', 'unrolled / three', 'vertex / three'], rows);
  const programList = [...programs].filter(([k]) => !k.startsWith('MeshPhong')).map(([k, p]) => `- ${k}: \`${p}\``).join('\n');
  const md = `# Lighting cost

A sphere filling most of a ${SIZE}×${SIZE} viewport (64×32 segments), point lights only; median ms/frame over ${ROUNDS} interleaved rounds of ${FRAMES} frames, each frame ending in a 1-pixel readPixels; each ratio is ours / MeshPhongMaterial with the range of the per-round ratios in brackets. ✓: every round meets the target (≤ 1.0× at 1 light, ≤ 0.85× at 4 and 16). Headless Chromium, WebGL2 on SwiftShader (CPU), so absolute times are a CPU's; the ratios are the figures.

'fragment' is the default (lightLoop 'auto': the program made for the scene, compiled in the background, timed once it draws); 'general program' is lightLoop 'uniform' (one program for every light set, what 'auto' draws while its program compiles); 'unrolled' compiles the count in, as three does.

${table}

The programs drawn with:

${programList}

Run: \`npm run bench -- lighting\` (${new Date().toISOString().slice(0, 10)}).
`;
  console.log(
    await writeBenchResults(ctx, 'lighting', md, {
      config: { materials: MATERIALS, lightCounts: LIGHT_COUNTS, rounds: ROUNDS, framesPerConfiguration: FRAMES, size: SIZE },
      unit: 'ms/frame (render + 1-pixel readPixels)',
      samples: Object.fromEntries(times),
      programs: Object.fromEntries(programs),
    }),
  );
}
