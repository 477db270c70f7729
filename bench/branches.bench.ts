// npm run bench -- branches: the lecture's "Thinking About Shaders" made measurable — what an
// if on a per-pixel value costs against one path everywhere, a divergent branch, built-ins
// (step, mix) and a branch on a uniform. The same cases and measurement as the Branches page.
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { markdownTable } from './lib/stats';
import type { CostTable } from '../src/lab/pages/branches/timing';

const WORK = 48;
const SIZE = 256;
const ROUNDS = 15;

export default async function branches(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(64, 64);
  const gpu = await page.call<CostTable>('branchesCosts', { work: WORK, size: SIZE, rounds: ROUNDS, wallClock: false });
  const wall = await page.call<CostTable>('branchesCosts', { work: WORK, size: SIZE, rounds: ROUNDS, wallClock: true });
  await page.close();

  const ratio = (t: CostTable, i: number) => t.rows[i].median / t.rows[1].median;
  const rows = gpu.rows.map((r, i) => [r.name, gpu.source === 'timer query' ? r.median.toFixed(3) : '—', wall.rows[i].median.toFixed(3), `${ratio(gpu, i).toFixed(2)}×`, `${ratio(wall, i).toFixed(2)}×`]);
  // The lecture's claim, checked on the figures: where pixels that run together disagree,
  // both paths are paid — the divergent branch costs about what the big path does everywhere.
  const divergent = ratio(wall, 3);
  const md = `# Branches: what a per-pixel if costs (the lecture's "Thinking About Shaders")

A ${SIZE}×${SIZE} full-screen quad; the big path is ${WORK} iterations of a cosine palette, the small one a flat gradient. Each case drawn 4 times per sample, cases interleaved over ${ROUNDS} rounds after one untimed round; medians. GPU: EXT_disjoint_timer_query_webgl2 (${gpu.source === 'timer query' ? 'available' : 'not offered by this context'}); wall: performance.now() to a 1-pixel readPixels, which waits for the frame.

${markdownTable(['how the path is chosen', 'GPU ms/draw', 'wall ms/draw', 'GPU × big only', 'wall × big only'], rows)}

**Summary:** the divergent branch (every other pixel) costs ${divergent.toFixed(2)}× the big path everywhere by the wall clock${divergent > 0.75 ? ' — both paths are run where neighbouring pixels disagree, as the lecture says' : ' — less than both paths: this context does not run both sides'}; the built-ins run both paths everywhere (${ratio(wall, 4).toFixed(2)}×).

Raw samples: \`branches.json\`. Run: \`npm run bench -- branches\`.`;
  await writeBenchResults(ctx, 'branches', md, { work: WORK, size: SIZE, rounds: ROUNDS, gpu, wall });
  console.log(md);
}
