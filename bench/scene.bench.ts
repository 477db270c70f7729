// npm run bench -- scene: a whole scene — 100 meshes, eight lights of every kind (two casting
// PCF shadows), fog — drawn with three's MeshPhongMaterial(P) and with our
// PhongModelMaterial({ brdf: 'three', ...P }), alternating blocks of frames in one run so drift
// hits both alike. Per variant: JavaScript ms/frame (inside renderer.render) and GPU ms/frame
// (timer query where the context has one, else render + gl.finish()). Writes
// bench/results/scene.md and scene.json (raw samples).
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { markdownTable, median } from './lib/stats';
import type { ImageDifference, ProgramCounts, SceneBenchSetup, SceneFrameSamples, SceneVariant } from './page/scenes/sceneBench';

const WIDTH = 640;
const HEIGHT = 400;
/** Rounds of A B (three, ours); each a block of FRAMES timed frames after BLOCK_WARMUP untimed ones. */
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 10);
const FRAMES = 5;
const BLOCK_WARMUP = 1;
/** Untimed frames per variant before the first round (program compiles, shadow maps, caches). */
const WARMUP = 3;
const TARGET = { gpu: 1.1, js: 1.2 } as const;

const VARIANTS: { key: SceneVariant; label: string }[] = [
  { key: 'three', label: 'three (MeshPhongMaterial)' },
  { key: 'ours', label: "ours (PhongModelMaterial, brdf 'three')" },
];

interface Samples {
  js: number[];
  gpu: number[];
  /** render + gl.finish() wall time (= gpu without a timer query). */
  wall: number[];
  /** Median of each block, in round order. */
  blockJs: number[];
  blockGpu: number[];
  disjoint: number;
  calls: number;
  triangles: number;
}

const fmt = (v: number, d = 2) => (Number.isFinite(v) ? v.toFixed(d) : '—');

export default async function sceneBench(ctx: BenchContext): Promise<void> {
  const t0 = Date.now();
  const page = await ctx.openPage(WIDTH, HEIGHT);
  const setup = await page.call<SceneBenchSetup>('sceneBenchSetup', { width: WIDTH, height: HEIGHT });
  const gpuLabel = setup.gpuTiming === 'timer query' ? 'GPU (timer query)' : 'frame incl. gl.finish (no timer query in this context)';
  const gpuShort = setup.gpuTiming === 'timer query' ? 'GPU' : 'frame incl. finish';
  console.log(`scene: ${setup.meshes} meshes, ${setup.materials} materials per variant, lights ${JSON.stringify(setup.lights)}, ${setup.shadowedLights} shadowed; GPU timing: ${gpuLabel}`);

  // A variant whose materials could not be made (the constructor threw) is reported, not measured.
  const errors: Partial<Record<SceneVariant, string>> = {};
  for (const v of VARIANTS) {
    const e = setup.errors[v.key];
    if (e) {
      errors[v.key] = `constructor threw: ${e}`;
      console.error(`scene: ${v.label}: ${errors[v.key]}`);
    }
  }
  const live = () => VARIANTS.filter((v) => !errors[v.key]);
  const samples: Partial<Record<SceneVariant, Samples>> = {};
  const frames = async (v: SceneVariant, n: number, warmup: number) => {
    try {
      return await page.call<SceneFrameSamples>('sceneBenchFrames', { variant: v, frames: n, warmup });
    } catch (e) {
      // A shader that does not compile, or a throw while drawing: report it and go on with the other.
      errors[v] = `rendering failed: ${e instanceof Error ? e.message.split('\n')[0] : String(e)}`;
      console.error(`scene: ${v}: ${errors[v]}`);
      return null;
    }
  };

  for (const v of live()) await frames(v.key, 0, WARMUP);
  const programs: Partial<Record<SceneVariant, ProgramCounts | { error: string }>> = {};
  for (let round = 0; round < ROUNDS; round++) {
    for (const v of live()) {
      const f = await frames(v.key, FRAMES, BLOCK_WARMUP);
      if (!f) continue;
      const s = (samples[v.key] ??= { js: [], gpu: [], wall: [], blockJs: [], blockGpu: [], disjoint: 0, calls: 0, triangles: 0 });
      s.js.push(...f.js);
      s.gpu.push(...f.gpu);
      s.wall.push(...f.wall);
      s.blockJs.push(median(f.js));
      s.blockGpu.push(f.gpu.length ? median(f.gpu) : NaN);
      s.disjoint += f.disjoint;
      s.calls = f.calls;
      s.triangles = f.triangles;
    }
    // Mid-run: what adding and removing a shadowed light does to the program count (informational).
    if (round === Math.floor(ROUNDS / 2) - 1) {
      for (const v of live()) {
        try {
          programs[v.key] = await page.call<ProgramCounts>('sceneBenchProgramsOnLightChange', { variant: v.key });
        } catch (e) {
          programs[v.key] = { error: e instanceof Error ? e.message.split('\n')[0] : String(e) };
        }
      }
    }
    console.log(`round ${round + 1}/${ROUNDS} (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
  }
  // Like for like? The two images, compared (informational: the cost comparison assumes the same work).
  const difference = samples.three && samples.ours ? await page.call<ImageDifference>('sceneBenchImageDifference').catch(() => null) : null;
  await page.call('sceneBenchDispose');
  await page.close();

  const med = (v: SceneVariant, k: 'js' | 'gpu' | 'wall') => (samples[v]?.[k].length ? median(samples[v]![k]) : NaN);
  // Ratios of the medians, and (steadier against drift) the median of the per-round ratios.
  const ratio = (k: 'js' | 'gpu') => med('ours', k) / med('three', k);
  const perRound = (k: 'js' | 'gpu') => {
    const a = samples.three?.[k === 'js' ? 'blockJs' : 'blockGpu'] ?? [];
    const b = samples.ours?.[k === 'js' ? 'blockJs' : 'blockGpu'] ?? [];
    const r = a.map((x, i) => b[i] / x).filter(Number.isFinite);
    return r.length ? median(r) : NaN;
  };
  // Targets are judged only where both variants ran every round without an error.
  const measured = !!samples.three && !!samples.ours && !errors.three && !errors.ours;
  const verdict = (k: 'js' | 'gpu') => {
    const r = ratio(k);
    return measured && Number.isFinite(r) ? `${r.toFixed(2)}× ${r <= TARGET[k] ? '✓' : '✗'}` : '—';
  };

  // With a timer query, the wall time of render + finish is shown beside it (the same figure without one).
  const withWall = setup.gpuTiming === 'timer query';
  const rows = VARIANTS.map((v) => {
    const s = samples[v.key];
    if (!s) return [v.label, '—', '—', ...(withWall ? ['—'] : []), '—', '—', errors[v.key] ?? 'not measured'];
    return [
      v.label,
      fmt(med(v.key, 'js')),
      fmt(med(v.key, 'gpu'), 1),
      ...(withWall ? [fmt(med(v.key, 'wall'), 1)] : []),
      `${s.js.length}${s.disjoint ? ` (${s.disjoint} disjoint)` : ''}`,
      `${s.calls} / ${s.triangles}`,
      errors[v.key] ?? '',
    ];
  });
  rows.push([
    '**ours / three**',
    `${verdict('js')} (target ≤ ${TARGET.js}×)`,
    `${verdict('gpu')} (target ≤ ${TARGET.gpu}×)`,
    ...(withWall ? [measured ? `${fmt(med('ours', 'wall') / med('three', 'wall'))}×` : '—'] : []),
    '',
    '',
    measured ? `per-round median ratios: JavaScript ${fmt(perRound('js'))}×, ${gpuShort} ${fmt(perRound('gpu'))}×` : '',
  ]);
  const table = markdownTable(
    ['variant', 'JavaScript ms/frame (median)', `${gpuLabel} ms/frame (median)`, ...(withWall ? ['frame incl. gl.finish + readPixels, wall ms (median)'] : []), 'frames', 'draw calls / triangles per frame (shadow passes included)', 'notes'],
    rows,
  );

  // The summary claims only what this run met.
  const met: string[] = [];
  const missed: string[] = [];
  for (const [k, name] of [['gpu', gpuShort], ['js', 'JavaScript']] as const) {
    const r = ratio(k);
    if (!Number.isFinite(r)) missed.push(`${name} ≤ ${TARGET[k]}× (not measured)`);
    else if (r <= TARGET[k]) met.push(`${name} ${r.toFixed(2)}× ≤ ${TARGET[k]}×`);
    else missed.push(`${name} ${r.toFixed(2)}× > ${TARGET[k]}×`);
  }
  const summary = measured
    ? `${met.length ? `Met: ${met.map((m) => `✓ ${m}`).join(', ')}.` : 'No target met.'}${missed.length ? ` Not met: ${missed.map((m) => `✗ ${m}`).join(', ')}.` : ''}`
    : `Not compared: ${VARIANTS.filter((v) => !samples[v.key] || errors[v.key]).map((v) => `${v.label} — ${errors[v.key] ?? 'no samples'}`).join('; ')}. No target is claimed.`;
  const swiftShader = /swiftshader/i.test((await ctx.provenance()).webgl?.renderer ?? '');
  const gpuNote =
    setup.gpuTiming === 'timer query'
      ? `GPU ms/frame: a TIME_ELAPSED_EXT query (EXT_disjoint_timer_query_webgl2) around renderer.render, results polled after the block (frames flagged GPU_DISJOINT_EXT dropped).${swiftShader ? " The context is SwiftShader's (ANGLE on SwiftShader Vulkan offers the timer query): its 'GPU' is the CPU rasteriser, sharing the machine's cores with everything else." : ''}`
      : "GPU column: the context has no EXT_disjoint_timer_query_webgl2, so it is the wall time of renderer.render + gl.finish() + the 1-pixel readPixels — the JavaScript time plus the GPU's (on SwiftShader, the CPU rasteriser's) work.";

  const programRows = VARIANTS.filter((v) => programs[v.key]).map((v) => {
    const p = programs[v.key]!;
    if ('error' in p) return [v.label, '—', '—', '—', `failed: ${p.error}`, '—'];
    return [v.label, p.before, p.withLight, p.afterRemoval, p.compiled.length ? p.compiled.join(', ') : 'none', fmt(p.firstFrameMs, 0)];
  });
  const programTable = programRows.length
    ? markdownTable(['variant', 'programs before', 'with the light', 'after removing it', 'compiled for the light', 'first frame with it, ms'], programRows)
    : 'Not measured.';

  const lightList = Object.entries(setup.lights).map(([k, n]) => `${n} ${k}`).join(', ');
  const md = `# Scene cost: PhongModelMaterial against MeshPhongMaterial

${setup.meshes} meshes (spheres, boxes, torus knots on a ${setup.grid[0]}×${setup.grid[1]} grid, and a ground plane), every one casting and receiving shadows, ${setup.materials} materials per variant (every fifth mesh shares the previous one's); ${lightList} — ${setup.shadowedLights} casting shadows (PCFShadowMap); THREE.Fog. ${WIDTH}×${HEIGHT} canvas, no MSAA. Each variant draws the same scene, lights and shadow maps: three's \`new MeshPhongMaterial(P)\` against our \`new PhongModelMaterial({ brdf: 'three', ...P })\`, P = { color, specular, shininess } per material.

${WARMUP} untimed frames per variant first, then ${ROUNDS} rounds of three, ours (ABAB…), each a block of ${BLOCK_WARMUP} untimed and ${FRAMES} timed frames; medians over all timed frames. JavaScript ms/frame: performance.now() around renderer.render (shadow passes included). Each frame then ends, outside that time, in gl.finish() and a 1-pixel readPixels — Chromium's WebGL finish() is only a flush and returns at once, the readPixels is what waits for the GPU — so no frame queues behind another. ${gpuNote}

${table}

**Summary:** ${summary}

## Programs when a shadowed light comes and goes (informational)

Mid-run, after round ${Math.floor(ROUNDS / 2)}: renderer.info.programs.length, then with one more shadow-casting PointLight (after one frame), then after removing it (after one frame). Both variants share one renderer, so shadow-pass programs compiled for the first are cached for the second.

${programTable}

${difference ? `Like for like: our image against three's, per channel over the whole canvas: mean |Δ| ${difference.meanAbs.toFixed(2)}/255, max ${difference.maxAbs}/255, ${(difference.fractionOver8 * 100).toFixed(2)}% of pixels off by more than 8/255.\n\n` : ''}Raw samples: \`scene.json\`. Run: \`npm run bench -- scene\` (${((Date.now() - t0) / 1000).toFixed(0)} s).
`;
  const written = await writeBenchResults(ctx, 'scene', md, {
    config: { width: WIDTH, height: HEIGHT, rounds: ROUNDS, framesPerBlock: FRAMES, blockWarmup: BLOCK_WARMUP, warmup: WARMUP, targets: TARGET },
    setup,
    gpuTiming: setup.gpuTiming,
    gpuLabel,
    errors,
    samples,
    medians: Object.fromEntries(VARIANTS.map((v) => [v.key, { js: med(v.key, 'js'), gpu: med(v.key, 'gpu') }])),
    ratios: { js: ratio('js'), gpu: ratio('gpu'), perRoundJs: perRound('js'), perRoundGpu: perRound('gpu') },
    met: measured ? { js: ratio('js') <= TARGET.js, gpu: ratio('gpu') <= TARGET.gpu } : null,
    programs,
    imageDifference: difference,
  });
  console.log(written);
  if (!samples.three) throw new Error(`scene bench: three's MeshPhongMaterial side did not run: ${errors.three ?? 'no samples'}`);
  if (!samples.ours) throw new Error(`scene bench: our side did not run: ${errors.ours ?? 'no samples'} (results written with three's side only)`);
}
