// npm run bench -- aa: anti-aliasing quality and cost of every pattern × mode.
// A plane at a grazing angle, swept from ~8 pixels per period at the bottom of the frame down
// to 1/16 pixel per period; each mode against a ground truth of ≥16×16 jittered samples over
// every pixel's exact footprint (linear RGB; 32×32 jittered). Writes bench/results/aa.md, aa-error-vs-zoom.png
// and aa-heatmap-<pattern>.png.
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import type { ModeSums } from './page/scenes/aaMeasure';

const PATTERNS = ['stripes', 'checker', 'grid', 'dots', 'rings'] as const;
const MODES = [
  { label: 'none', options: { antialias: 'none' } },
  { label: 'blur', options: { antialias: 'blur', blur: 0.05 } },
  { label: 'fwidth', options: { antialias: 'fwidth' } },
  { label: 'box', options: { antialias: 'box' } },
  { label: 'supersample 4×4', options: { antialias: 'supersample', samples: 4 } },
  // bakePattern (issue 4): the pattern box-filtered into every mip level, sampled by the hardware.
  { label: 'baked, trilinear', options: {}, baked: 1 },
  { label: 'baked, aniso ×16', options: {}, baked: 16 },
] as const;
const WIDTH = 320;
const HEIGHT = 200;
const VIEW = { kind: 'grazing', height: 1, pitchDeg: 14, fov: 50 } as const;
// Frequency at which the bottom row shows 8 px per period (measured once below), doubled per level.
const LEVELS = 8;
const BINS = { start: -4, step: 0.5, count: 14 }; // log2(px/period) from -4 (1/16) to 3 (8)
const RANGE: [number, number] = [1 / 8, 16];
const SHIFTS: [number, number][] = [
  [0, 0],
  [0.25, 0.15],
  [0.5, 0.3],
];
const MATERIAL = { color1: '#f2b233', color2: '#1f3a66', width: 0.4 };
const TRUTH_SAMPLES = 32;

const fmt = (v: number, d = 4) => (Number.isFinite(v) ? v.toFixed(d) : '—');

export default async function aa(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(1024, 768);
  // Base frequency: the bottom row's footprint is 1/8 period at level 0.
  const base = await page.call<number>('aaBottomFootprint', { width: WIDTH, height: HEIGHT, view: VIEW });
  const baseFrequency = 1 / 8 / base;
  console.log(`base frequency ${baseFrequency.toFixed(3)} (bottom row 8 px/period at level 0)`);

  type Acc = { magnified: [number, number]; minified: [number, number]; bins: [number, number][]; flicker: [number, number] };
  const zero = (): Acc => ({ magnified: [0, 0], minified: [0, 0], bins: Array.from({ length: BINS.count }, () => [0, 0]), flicker: [0, 0] });
  const add = (a: Acc, s: ModeSums) => {
    a.magnified[0] += s.magnified[0]; a.magnified[1] += s.magnified[1];
    a.minified[0] += s.minified[0]; a.minified[1] += s.minified[1];
    a.flicker[0] += s.flicker[0]; a.flicker[1] += s.flicker[1];
    s.bins.forEach((b, i) => { a.bins[i][0] += b[0]; a.bins[i][1] += b[1]; });
  };
  const results: Record<string, Record<string, Acc>> = {};
  const truthAcc: Record<string, Acc> = {};
  const heat: Record<string, { label: string; errors: number[] }[]> = {};
  const t0 = Date.now();
  for (const pattern of PATTERNS) {
    results[pattern] = Object.fromEntries(MODES.map((m) => [m.label, zero()]));
    truthAcc[pattern] = zero();
    for (let level = 0; level < LEVELS; level++) {
      const frequency = baseFrequency * 2 ** level;
      const out = await page.call<{ modes: Record<string, ModeSums>; truth: ModeSums }>('aaMeasure', {
        width: WIDTH, height: HEIGHT, view: VIEW, material: { ...MATERIAL, pattern, frequency }, modes: MODES, truthSamples: TRUTH_SAMPLES,
        shifts: SHIFTS, range: RANGE, bins: BINS, errorImages: level === 4,
      });
      for (const m of MODES) add(results[pattern][m.label], out.modes[m.label]);
      add(truthAcc[pattern], out.truth);
      if (level === 4) heat[pattern] = MODES.map((m) => ({ label: m.label, errors: out.modes[m.label].errors! }));
    }
    console.log(`${pattern}: measured (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
  }

  // Cost: a 1024×1024 frame at mid-sweep zoom. The machine is shared, so each round times every
  // mode back to back (median of 9 frames each) and the figures are medians over 5 rounds; the
  // cost ratios are medians of the per-round ratios, which cancel most of the drift between rounds.
  const ROUNDS = 5;
  const median = (v: number[]) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  const timing: Record<string, Record<string, number>> = {};
  const ratio: Record<string, { frame: number; above: number }> = {};
  const timingRounds: Record<string, Record<string, number>[]> = {};
  for (const pattern of PATTERNS) {
    const rounds: Record<string, number>[] = (timingRounds[pattern] = []);
    for (let round = 0; round < ROUNDS; round++) {
      const t: Record<string, number> = {};
      for (const m of MODES) {
        t[m.label] = await page.call<number>('aaTiming', {
          width: 1024, height: 1024, view: VIEW, material: { ...MATERIAL, pattern, frequency: baseFrequency * 8 }, mode: m, frames: 9,
        });
      }
      rounds.push(t);
    }
    timing[pattern] = Object.fromEntries(MODES.map((m) => [m.label, median(rounds.map((t) => t[m.label]))]));
    const ss = 'supersample 4×4';
    ratio[pattern] = {
      frame: median(rounds.map((t) => t.box / t[ss])),
      above: median(rounds.map((t) => (t.box - t.none) / (t[ss] - t.none))),
    };
  }

  const rmse = (p: [number, number]) => Math.sqrt(p[0] / Math.max(p[1], 1));
  const mean = (p: [number, number]) => p[0] / Math.max(p[1], 1);
  const lines: string[] = [];
  lines.push('# Anti-aliasing: error against the ground truth, and cost', '');
  lines.push(
    `Plane at a grazing angle (camera 1 unit above it, pitched ${VIEW.pitchDeg}° down, fov ${VIEW.fov}°), ${WIDTH}×${HEIGHT}; ` +
      `${LEVELS} zoom levels (frequency ×2 each), the bottom row from 8 px/period at level 0. Pixels counted: footprints of ${RANGE[0]} to ${RANGE[1]} periods. ` +
      `Ground truth: ${TRUTH_SAMPLES}×${TRUTH_SAMPLES} stratified jittered samples over each pixel's exact footprint (projective map), linear RGB. ` +
      `Colours ${MATERIAL.color1} / ${MATERIAL.color2}, width ${MATERIAL.width}; blur = 0.05 period.`,
    '',
    'RMSE in linear RGB (0..1). Magnified: footprint < 1 period; minified: > 1 period. Flicker: mean per-pixel change between frames ',
    'shifted by ¼ and ½ pixel, and its ratio to the ground truth\'s own change. ms/frame: 1024×1024, SwiftShader (CPU, a shared 2-core machine), median of 5 rounds of 9 frames, ',
    'with the cost above \'none\' in brackets.',
    '',
    "'baked': bakePattern's texture (every mip level the pattern box-filtered to that level; a 256² tile of two periods, repeated — rings, which do not tile, baked whole at up to 4096²) sampled by TextureMaterial, trilinear or with ×16 anisotropy. At a grazing angle trilinear picks the level for the footprint's long side and blurs the short one: anisotropy is what makes a baked pattern competitive, and a finite bake cannot resolve rings magnified.",
    '',
    '| pattern | mode | RMSE magnified | RMSE minified | flicker | flicker / truth | ms/frame |',
    '|---|---|---:|---:|---:|---:|---:|',
  );
  for (const pattern of PATTERNS) {
    const tf = mean(truthAcc[pattern].flicker);
    for (const m of MODES) {
      const a = results[pattern][m.label];
      const ms = timing[pattern][m.label];
      const over = ms - timing[pattern].none;
      lines.push(`| ${pattern} | ${m.label} | ${fmt(rmse(a.magnified))} | ${fmt(rmse(a.minified))} | ${fmt(mean(a.flicker))} | ${fmt(mean(a.flicker) / tf, 2)} | ${fmt(ms, 1)} (+${fmt(over, 1)}) |`);
    }
    lines.push(`| ${pattern} | *ground truth* | | | ${fmt(tf)} | 1.00 | |`);
  }
  const TARGETS = ['minified: box ≤ ¼ fwidth', 'minified: box ≤ 1.5 × ss 4×4', 'cost: box / ss 4×4, whole frame ≤ ¼', 'cost: box / ss 4×4 above none ≤ ¼', 'magnified: fwidth ≤ ½ none'];
  lines.push('', '## Targets', '', `| pattern | ${TARGETS.join(' | ')} |`, `|---|${TARGETS.map(() => '---').join('|')}|`);
  // Which patterns meet each target: the summary claims only those.
  const metBy = TARGETS.map(() => [] as string[]);
  const checksOf: Record<string, { target: string; value: number; limit: number; met: boolean }[]> = {};
  for (const pattern of PATTERNS) {
    const R = (label: string, region: 'magnified' | 'minified') => rmse(results[pattern][label][region]);
    const t = timing[pattern];
    const ss = 'supersample 4×4';
    void t;
    const checks = [
      [R('box', 'minified'), 0.25 * R('fwidth', 'minified')],
      [R('box', 'minified'), 1.5 * R(ss, 'minified')],
      [ratio[pattern].frame, 0.25],
      [ratio[pattern].above, 0.25],
      [R('fwidth', 'magnified'), 0.5 * R('none', 'magnified')],
    ];
    const cells = checks.map(([v, lim]) => `${v <= lim ? '✅' : '❌'} ${fmt(v, 4)} ≤ ${fmt(lim, 4)}`);
    checks.forEach(([v, lim], i) => v <= lim && metBy[i].push(pattern));
    checksOf[pattern] = checks.map(([value, limit], i) => ({ target: TARGETS[i], value, limit, met: value <= limit }));
    lines.push(`| ${pattern} | ${cells.join(' | ')} |`);
  }
  const all = TARGETS.filter((_, i) => metBy[i].length === PATTERNS.length);
  const some = TARGETS.map((t, i) => [t, metBy[i]] as const).filter(([, m]) => m.length > 0 && m.length < PATTERNS.length);
  const none = TARGETS.filter((_, i) => metBy[i].length === 0);
  const summary = [
    all.length === TARGETS.length ? 'All targets are met for every pattern.' : all.length ? `Met for every pattern: ${all.map((t) => `✅ ${t}`).join('; ')}.` : '',
    some.length ? `Met for some patterns only: ${some.map(([t, m]) => `${t} (${m.join(', ')}; ❌ for ${PATTERNS.filter((p) => !m.includes(p)).join(', ')})`).join('; ')}.` : '',
    none.length ? `Not met for any pattern: ${none.map((t) => `❌ ${t}`).join('; ')}.` : '',
  ].filter(Boolean).join(' ');
  lines.push(
    '',
    summary,
    '',
    "Cost on SwiftShader: drawing the plane with the unfiltered pattern ('none') already costs about a quarter of 4×4 supersampling " +
      `(rasterising, interpolating, colour conversion and writing 1024² pixels on the CPU), so the whole-frame ratio ${metBy[2].length ? 'is at best near ¼' : 'reaches ¼ for no pattern'}; ` +
      "the shading cost above 'none' is the figure that compares the filters (DESIGN.md: cost against the unfiltered pattern).",
  );
  lines.push('', '![error against zoom](aa-error-vs-zoom.png)', '');
  for (const pattern of PATTERNS) lines.push(`![${pattern} error heatmaps](aa-heatmap-${pattern}.png)`);
  const md = lines.join('\n') + '\n';
  // The markdown ends with the provenance block; aa.json has the figures behind every table and plot.
  const figures = Object.fromEntries(
    PATTERNS.map((pattern) => [
      pattern,
      {
        groundTruthFlicker: mean(truthAcc[pattern].flicker),
        modes: Object.fromEntries(
          MODES.map((m) => {
            const a = results[pattern][m.label];
            return [m.label, {
              rmseMagnified: rmse(a.magnified), rmseMinified: rmse(a.minified), flicker: mean(a.flicker),
              msPerFrame: timing[pattern][m.label],
              rmseByZoomBin: a.bins.map((b) => (b[1] > 0 ? Math.sqrt(b[0] / b[1]) : null)), pixelsByZoomBin: a.bins.map((b) => b[1]),
            }];
          }),
        ),
        costRatio: ratio[pattern],
        msPerFrameRounds: timingRounds[pattern],
        checks: checksOf[pattern],
      },
    ]),
  );
  console.log(
    await writeBenchResults(ctx, 'aa', md, {
      config: { patterns: PATTERNS, modes: MODES, width: WIDTH, height: HEIGHT, view: VIEW, levels: LEVELS, bins: BINS, range: RANGE, shifts: SHIFTS, material: MATERIAL, truthSamples: TRUTH_SAMPLES, baseFrequency, timing: { size: 1024, rounds: ROUNDS, framesPerMode: 9 } },
      unit: { rmse: 'linear RGB 0..1', msPerFrame: 'median ms/frame, 1024×1024' },
      figures,
      summary,
    }),
  );

  const x = Array.from({ length: BINS.count }, (_, i) => BINS.start + (i + 0.5) * BINS.step);
  const plot = await page.call<string>('aaPlot', {
    title: 'RMSE (linear RGB) against zoom — grazing plane, ground truth 32×32 over the exact footprint',
    x: x.map((v) => v),
    xLabel: 'pixels per period (log scale; left magnified, right minified)',
    yLabel: 'RMSE',
    series: [],
    panels: PATTERNS.map((pattern) => ({
      title: pattern,
      series: MODES.map((m) => ({ label: m.label, y: results[pattern][m.label].bins.map((b) => (b[1] > 50 ? Math.sqrt(b[0] / b[1]) : null)) })),
    })),
  });
  ctx.writeResult('aa-error-vs-zoom.png', Buffer.from(plot, 'base64'));
  for (const pattern of PATTERNS) {
    const png = await page.call<string>('aaHeatmaps', {
      title: `${pattern}: per-pixel error against the ground truth (zoom level 4; black 0, white ≥ 0.25; grey: not counted)`,
      width: WIDTH, height: HEIGHT, maxError: 0.25, images: heat[pattern],
    });
    ctx.writeResult(`aa-heatmap-${pattern}.png`, Buffer.from(png, 'base64'));
  }
  await page.close();
}
