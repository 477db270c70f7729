// npx tsx scripts/lightsPlot.ts [bench/results/lights.json] [src/lab/assets/lights-cost.svg]
// Draws the lights bench's figures (npm run bench -- lights) as an SVG for the Lighting page:
// ms per frame against the number of lights, for clustered culling, culling off and three's
// MeshPhongMaterial, over the bench's "same floor, range shrinking as lights grow" set (the
// points whose range × √lights is the same, so lights per pixel stay about the same). Each
// point is the median of every frame of every round; the bar spans the rounds' own medians.
// No input, no plot: the page then says how to make one. Nothing here invents a figure.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';

const [input = 'bench/results/lights.json', output = 'src/lab/assets/lights-cost.svg'] = process.argv.slice(2);
const SERIES = [
  { material: 'clustered', label: 'ours, clustered culling', color: '#4fc3f7' },
  { material: 'off', label: 'ours, culling off', color: '#ffb74d' },
  { material: 'MeshPhongMaterial', label: "three's MeshPhongMaterial", color: '#e57373' },
] as const;

interface Point {
  lights: number;
  median: number;
  low: number;
  high: number;
}

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

/** The samples map's keys, parsed; a key not of the form material/lights/range is an error naming it. */
function parse(samples: Record<string, number[][]>) {
  return Object.entries(samples).map(([key, rounds]) => {
    const [material, lights, range] = key.split('/');
    if (!material || !Number.isFinite(Number(lights)) || !Number.isFinite(Number(range)) || !Array.isArray(rounds))
      throw new Error(`${input}: samples key "${key}" is not material/lights/range with per-round arrays of ms`);
    return { material, lights: Number(lights), range: Number(range), rounds };
  });
}

/** The points of the equal-density set: range × √lights equal (within 5%) to its most common value. */
function densitySet(entries: ReturnType<typeof parse>): Map<string, Point[]> {
  const k = (e: { lights: number; range: number }) => e.range * Math.sqrt(e.lights);
  const counts = new Map<number, number>();
  for (const e of entries) counts.set(Math.round(k(e) * 10), (counts.get(Math.round(k(e) * 10)) ?? 0) + 1);
  const common = [...counts].sort((a, b) => b[1] - a[1])[0][0] / 10;
  const out = new Map<string, Point[]>();
  for (const e of entries) {
    if (Math.abs(k(e) / common - 1) > 0.05) continue;
    const perRound = e.rounds.map(median);
    const p = { lights: e.lights, median: median(e.rounds.flat()), low: Math.min(...perRound), high: Math.max(...perRound) };
    out.set(e.material, [...(out.get(e.material) ?? []), p].sort((a, b) => a.lights - b.lights));
  }
  return out;
}

const W = 620;
const H = 380;
const PAD = { left: 64, right: 20, top: 40, bottom: 92 };
const esc = (s: string) => s.replace(/[&<>"]/g, (c) => `&#${c.charCodeAt(0)};`);

function svg(points: Map<string, Point[]>, note: string): string {
  const all = [...points.values()].flat();
  const [x0, x1] = [Math.min(...all.map((p) => p.lights)), Math.max(...all.map((p) => p.lights))];
  const y0 = 10 ** Math.floor(Math.log10(Math.min(...all.map((p) => p.low))));
  const y1 = 10 ** Math.ceil(Math.log10(Math.max(...all.map((p) => p.high))));
  const X = (n: number) => PAD.left + ((Math.log2(n) - Math.log2(x0)) / (Math.log2(x1) - Math.log2(x0) || 1)) * (W - PAD.left - PAD.right);
  const Y = (ms: number) => H - PAD.bottom - ((Math.log10(ms) - Math.log10(y0)) / (Math.log10(y1) - Math.log10(y0))) * (H - PAD.top - PAD.bottom);
  const parts: string[] = [];
  for (let d = y0; d <= y1 * 1.001; d *= 10) {
    parts.push(`<line x1="${PAD.left}" x2="${W - PAD.right}" y1="${Y(d)}" y2="${Y(d)}" stroke="#333a46"/>`);
    parts.push(`<text x="${PAD.left - 6}" y="${Y(d) + 4}" text-anchor="end">${d >= 1 ? d : d.toPrecision(1)}</text>`);
  }
  const ticks = [...new Set(all.map((p) => p.lights))].sort((a, b) => a - b);
  // 1000 beside 1024 (three's cap): one label where two would overlap
  const shown = ticks.filter((n, i) => i === ticks.length - 1 || X(ticks[i + 1]) - X(n) > 24);
  for (const n of shown) parts.push(`<text x="${X(n)}" y="${H - PAD.bottom + 16}" text-anchor="middle">${n}</text>`);
  parts.push(`<text x="${(PAD.left + W - PAD.right) / 2}" y="${H - PAD.bottom + 34}" text-anchor="middle">lights (log scale)</text>`);
  parts.push(`<text x="16" y="${(PAD.top + H - PAD.bottom) / 2}" text-anchor="middle" transform="rotate(-90 16 ${(PAD.top + H - PAD.bottom) / 2})">ms per frame (log scale)</text>`);
  SERIES.forEach((s, i) => {
    const ps = points.get(s.material) ?? [];
    if (ps.length) parts.push(`<polyline fill="none" stroke="${s.color}" stroke-width="2" points="${ps.map((p) => `${X(p.lights)},${Y(p.median)}`).join(' ')}"/>`);
    for (const p of ps) {
      parts.push(`<line x1="${X(p.lights)}" x2="${X(p.lights)}" y1="${Y(p.low)}" y2="${Y(p.high)}" stroke="${s.color}"/>`);
      parts.push(`<circle cx="${X(p.lights)}" cy="${Y(p.median)}" r="3.5" fill="${s.color}"><title>${esc(`${s.label}: ${p.lights} lights, ${p.median.toFixed(1)} ms (rounds ${p.low.toFixed(1)}–${p.high.toFixed(1)})`)}</title></circle>`);
    }
    const lx = PAD.left + i * 180;
    parts.push(`<rect x="${lx}" y="${H - 36}" width="14" height="4" fill="${s.color}"/><text x="${lx + 20}" y="${H - 31}">${esc(s.label)}</text>`);
  });
  parts.push(`<text x="${PAD.left}" y="${H - 12}" fill="#8b93a1">${esc(note)}</text>`);
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" width="${W}" height="${H}" role="img" aria-labelledby="t">
<title id="t">Milliseconds per frame against the number of lights: ours with clustered culling, ours with culling off, and MeshPhongMaterial</title>
<rect width="${W}" height="${H}" fill="#14171d"/>
<g font-family="sans-serif" font-size="12" fill="#d6dae1">
<text x="${PAD.left}" y="22" font-size="14">Cost of a frame as lights grow (same floor, shorter range)</text>
${parts.join('\n')}
</g>
</svg>
`;
}

if (!existsSync(input)) {
  console.log(`${input} does not exist: run npm run bench -- lights first. Nothing written.`);
  process.exit(0);
}
const data = JSON.parse(readFileSync(input, 'utf8')) as { samples?: Record<string, number[][]>; provenance?: { commit?: string; webgl?: { renderer?: string }; runStarted?: string } };
if (!data.samples) throw new Error(`${input}: no "samples" map (material/lights/range → per-round arrays of ms)`);
const points = densitySet(parse(data.samples));
const p = data.provenance;
const note = `npm run bench -- lights${p?.commit ? ` at ${p.commit.slice(0, 7)}` : ''}${p?.runStarted ? `, ${p.runStarted.slice(0, 10)}` : ''}${/SwiftShader/.test(p?.webgl?.renderer ?? '') ? ', SwiftShader' : ''}; bars: spread over rounds`;
writeFileSync(output, svg(points, note));
console.log(`wrote ${output} (${[...points].map(([m, ps]) => `${m}: ${ps.length} points`).join(', ')})`);
