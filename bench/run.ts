// npm run bench [-- name …]: runs bench/<name>.bench.ts (all of them without names) in
// headless Chromium and writes bench/results/<name>.md, ending in a provenance block (commit,
// tree state, date, Chromium, WebGL renderer, Node, CPUs: lib/provenance.ts), and <name>.json
// with the raw figures and the same provenance. BENCH_RESULTS_DIR=<dir> writes there instead.
import { readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { openBenchContext } from './lib/context';

const dir = fileURLToPath(new URL('.', import.meta.url));
const available = readdirSync(dir)
  .filter((f) => f.endsWith('.bench.ts'))
  .map((f) => f.replace(/\.bench\.ts$/, ''))
  .sort();
const asked = process.argv.slice(2).filter((a) => !a.startsWith('-'));
const unknown = asked.filter((a) => !available.includes(a));
if (unknown.length) {
  console.error(`bench: unknown benchmark ${unknown.map((u) => `"${u}"`).join(', ')}; available: ${available.join(', ')}`);
  process.exit(2);
}
const ctx = await openBenchContext();
let failed = false;
try {
  for (const name of asked.length ? asked : available) {
    console.log(`\n# bench ${name}`);
    const mod = (await import(`./${name}.bench.ts`)) as { default: (c: typeof ctx) => Promise<void> };
    try {
      await mod.default(ctx);
    } catch (e) {
      failed = true;
      console.error(`bench ${name} failed:`, e);
    }
  }
} finally {
  await ctx.close();
}
process.exit(failed ? 1 : 0);
