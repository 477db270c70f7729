// The scene bench's results as markdown (bench/results/scene.md) and the figures its JSON keeps.
import type { GlCalls, ImageDifference, ProgramCounts, SceneBenchSetup, SceneVariant } from '../page/scenes/sceneBench';
import { markdownTable, median } from './stats';

export interface SceneSamples {
  /** ms inside renderer.render, per frame (wall clock). */
  js: number[];
  gpu: number[];
  /** render + gl.finish() wall time (= gpu without a timer query). */
  wall: number[];
  /** The main thread's CPU time per frame, one value per block (its timed frames together). */
  cpu: number[];
  /** Median of each block, in round order. */
  blockJs: number[];
  blockGpu: number[];
  disjoint: number;
  calls: number;
  triangles: number;
}

export interface SceneRun {
  setup: SceneBenchSetup;
  /** The GPU pass, at the full canvas. */
  samples: Partial<Record<SceneVariant, SceneSamples>>;
  /** The JavaScript pass, at config.jsSize. */
  jsSamples: Partial<Record<SceneVariant, SceneSamples>>;
  /** The WebGL calls of one untimed frame per variant. */
  glCalls: Partial<Record<SceneVariant, GlCalls>>;
  errors: Partial<Record<SceneVariant, string>>;
  programs: Partial<Record<SceneVariant, ProgramCounts | { error: string }>>;
  difference: ImageDifference | null;
  variants: { key: SceneVariant; label: string }[];
  webglRenderer: string;
}

interface SceneConfig {
  width: number;
  height: number;
  jsSize: { width: number; height: number };
  /** The JavaScript pass's shadow maps, texels a side. */
  jsShadowMapSize: number;
  rounds: number;
  framesPerBlock: number;
  blockWarmup: number;
  warmup: number;
  targets: { gpu: number; js: number };
}

type Measure = 'js' | 'cpu' | 'gpu' | 'wall' | 'jsFull';
const fmt = (v: number, d = 2) => (Number.isFinite(v) ? v.toFixed(d) : '—');

/** Medians, their ratios, the per-round ratios (steadier against drift), and what met its target. */
function figuresOf(run: SceneRun, targets: SceneConfig['targets']) {
  const { samples, jsSamples, errors } = run;
  // js and cpu from the JavaScript pass; gpu, wall and jsFull (the wall time in render at the full canvas) from the GPU pass
  const pick = (v: SceneVariant, k: Measure) => (k === 'js' || k === 'cpu' ? jsSamples[v]?.[k] : samples[v]?.[k === 'jsFull' ? 'js' : k]) ?? [];
  const med = (v: SceneVariant, k: Measure) => (pick(v, k).length ? median(pick(v, k)) : NaN);
  const ratio = (k: Measure) => med('ours', k) / med('three', k);
  const perRound = (k: 'js' | 'cpu' | 'gpu') => {
    const from = k === 'gpu' ? samples : jsSamples;
    const key = k === 'js' ? 'blockJs' : k === 'gpu' ? 'blockGpu' : 'cpu';
    const a = from.three?.[key] ?? [];
    const b = from.ours?.[key] ?? [];
    const r = a.map((x, i) => b[i] / x).filter(Number.isFinite);
    return r.length ? median(r) : NaN;
  };
  // Targets are judged only where both variants ran every round of both passes without an error.
  const measured = !!samples.three && !!samples.ours && !!jsSamples.three && !!jsSamples.ours && !errors.three && !errors.ours;
  const judged = { js: ratio('js'), gpu: ratio('gpu') };
  const met = measured ? { js: judged.js <= targets.js, gpu: judged.gpu <= targets.gpu } : null;
  const medians = Object.fromEntries(run.variants.map((v) => [v.key, { js: med(v.key, 'js'), cpu: med(v.key, 'cpu'), jsFull: med(v.key, 'jsFull'), gpu: med(v.key, 'gpu'), wall: med(v.key, 'wall') }]));
  const ratios = { js: judged.js, cpu: ratio('cpu'), jsFull: ratio('jsFull'), gpu: judged.gpu, wall: ratio('wall'), perRoundJs: perRound('js'), perRoundCpu: perRound('cpu'), perRoundGpu: perRound('gpu') };
  return { measured, judged, met, medians, ratios, med };
}

function costTable(run: SceneRun, config: SceneConfig, f: ReturnType<typeof figuresOf>, gpuLabel: string): string {
  const withWall = run.setup.gpuTiming === 'timer query';
  const verdict = (k: 'js' | 'gpu') => (f.measured && Number.isFinite(f.judged[k]) ? `${f.judged[k].toFixed(2)}× ${f.met![k] ? '✓' : '✗'}` : '—');
  const rows = run.variants.map((v) => {
    const s = run.samples[v.key];
    if (!s) return [v.label, '—', '—', '—', '—', ...(withWall ? ['—'] : []), '—', '—', run.errors[v.key] ?? 'not measured'];
    const m = f.medians[v.key];
    const frames = `${s.js.length}${s.disjoint ? ` (${s.disjoint} disjoint)` : ''} + ${run.jsSamples[v.key]?.js.length ?? 0}`;
    return [v.label, fmt(m.js), fmt(m.cpu), fmt(m.jsFull), fmt(m.gpu, 1), ...(withWall ? [fmt(m.wall, 1)] : []), frames, `${s.calls} / ${s.triangles}`, run.errors[v.key] ?? ''];
  });
  const r = f.ratios;
  const times = (x: number) => (f.measured ? `${fmt(x)}×` : '—');
  rows.push([
    '**ours / three**',
    `${verdict('js')} (target ≤ ${config.targets.js}×)`,
    times(r.cpu),
    times(r.jsFull),
    `${verdict('gpu')} (target ≤ ${config.targets.gpu}×)`,
    ...(withWall ? [times(r.wall)] : []),
    '',
    '',
    f.measured ? `per-round median ratios: JavaScript ${fmt(r.perRoundJs)}×, its CPU time ${fmt(r.perRoundCpu)}×, GPU ${fmt(r.perRoundGpu)}×` : '',
  ]);
  const js = `${config.jsSize.width}×${config.jsSize.height}`;
  return markdownTable(
    ['variant', `JavaScript ms/frame in renderer.render, ${js} pass (median)`, `main-thread CPU ms/frame, ${js} pass (median of blocks)`, `JavaScript ms/frame at ${config.width}×${config.height} (informational)`, `${gpuLabel} ms/frame (median)`, ...(withWall ? ['frame incl. gl.finish + readPixels, wall ms (median)'] : []), `frames (GPU + JavaScript pass)`, 'draw calls / triangles per frame (shadow passes included)', 'notes'],
    rows,
  );
}

function summaryOf(run: SceneRun, config: SceneConfig, f: ReturnType<typeof figuresOf>): string {
  if (!f.measured) {
    return `Not compared: ${run.variants.filter((v) => !run.samples[v.key] || run.errors[v.key]).map((v) => `${v.label} — ${run.errors[v.key] ?? 'no samples'}`).join('; ')}. No target is claimed.`;
  }
  const met: string[] = [];
  const missed: string[] = [];
  for (const [k, name] of [['gpu', 'GPU'], ['js', 'JavaScript']] as const) {
    const r = f.judged[k];
    if (!Number.isFinite(r)) missed.push(`${name} ≤ ${config.targets[k]}× (not measured)`);
    else (r <= config.targets[k] ? met : missed).push(`${name} ${r.toFixed(2)}× ${r <= config.targets[k] ? '≤' : '>'} ${config.targets[k]}×`);
  }
  return `${met.length ? `Met: ${met.map((m) => `✓ ${m}`).join(', ')}.` : 'No target met.'}${missed.length ? ` Not met: ${missed.map((m) => `✗ ${m}`).join(', ')}.` : ''}`;
}

/** "1227 (uniformMatrix4fv 358, drawElements 258, …)" per variant. */
function glCallLine(run: SceneRun): string {
  const of = (c: GlCalls) => `${c.total} (${Object.entries(c.byName).sort((a, b) => b[1] - a[1]).slice(0, 5).map(([k, n]) => `${k} ${n}`).join(', ')}, …)`;
  const parts = run.variants.filter((v) => run.glCalls[v.key]).map((v) => `${v.label}: ${of(run.glCalls[v.key]!)}`);
  return parts.length ? `WebGL calls in one frame (untimed, every context method counted): ${parts.join('; ')}.` : '';
}

function programTable(run: SceneRun): string {
  const rows = run.variants.filter((v) => run.programs[v.key]).map((v) => {
    const p = run.programs[v.key]!;
    if ('error' in p) return [v.label, '—', '—', '—', `failed: ${p.error}`, '—'];
    return [v.label, p.before, p.withLight, p.afterRemoval, p.compiled.length ? p.compiled.join(', ') : 'none', fmt(p.firstFrameMs, 0)];
  });
  return rows.length ? markdownTable(['variant', 'programs before', 'with the light', 'after removing it', 'compiled for the light', 'first frame with it, ms'], rows) : 'Not measured.';
}

/** The markdown and the figures (medians, ratios, what was met) of one run. */
export function sceneReport(run: SceneRun, config: SceneConfig, seconds: number) {
  const f = figuresOf(run, config.targets);
  const { setup, difference } = run;
  const timer = setup.gpuTiming === 'timer query';
  const swiftShader = /swiftshader/i.test(run.webglRenderer);
  const gpuLabel = timer ? 'GPU (timer query)' : 'frame incl. gl.finish (no timer query in this context)';
  const gpuNote = timer
    ? `GPU ms/frame: a TIME_ELAPSED_EXT query (EXT_disjoint_timer_query_webgl2) around renderer.render, results polled after the block (frames flagged GPU_DISJOINT_EXT dropped).${swiftShader ? " The context is SwiftShader's (ANGLE on SwiftShader Vulkan offers the timer query): its 'GPU' is the CPU rasteriser, sharing the machine's cores with everything else." : ''}`
    : 'GPU column: the context has no EXT_disjoint_timer_query_webgl2, so it is the wall time of renderer.render + gl.finish() + the 1-pixel readPixels — the JavaScript time plus the GPU\'s (on SwiftShader, the CPU rasteriser\'s) work.';
  const lightList = Object.entries(setup.lights).map(([k, n]) => `${n} ${k}`).join(', ');
  const markdown = `# Scene cost: PhongModelMaterial against MeshPhongMaterial

${setup.meshes} meshes (spheres, boxes, torus knots on a ${setup.grid[0]}×${setup.grid[1]} grid, and a ground plane), every one casting and receiving shadows, ${setup.materials} materials per variant (every fifth mesh shares the previous one's); ${lightList} — ${setup.shadowedLights} casting shadows (PCFShadowMap); THREE.Fog. ${config.width}×${config.height} canvas, no MSAA. Each variant draws the same scene, lights and shadow maps: three's \`new MeshPhongMaterial(P)\` against our \`new PhongModelMaterial({ brdf: 'three', ...P })\`, P = { color, specular, shininess } per material.

Two passes, each ${config.warmup} untimed frames per variant, then ${config.rounds} rounds of three, ours (ABAB…), each a block of ${config.blockWarmup} untimed and ${config.framesPerBlock} timed frames. Each frame ends, outside the render, in gl.finish() and a 1-pixel readPixels — Chromium's WebGL finish() is only a flush and returns at once, the readPixels is what waits for the GPU — so no frame queues behind another.

- **GPU pass**, ${config.width}×${config.height}: ${gpuNote}
- **JavaScript pass**, the same scene, camera and draws on a ${config.jsSize.width}×${config.jsSize.height} canvas, with ${config.jsShadowMapSize}² shadow maps (the size of a map is fragment work only: three draws the same casters into it): performance.now() around renderer.render (median over frames; the target is judged on it), and the page's main-thread CPU time (Chrome DevTools' Performance.getMetrics ThreadTime around a block's timed frames, per frame). renderer.render does the same JavaScript at any canvas size; at ${config.width}×${config.height}${swiftShader ? ', where SwiftShader draws each frame on the same two cores (and their hyperthreads) while renderer.render is still issuing it,' : ''} the JavaScript time also holds the time the main thread waits for, or shares, a core with the rasteriser — which grows with the variant's GPU work, not its JavaScript. That figure is shown beside it, informational.

${costTable(run, config, f, gpuLabel)}

**Summary:** ${summaryOf(run, config, f)}

${glCallLine(run)}

## Programs when a shadowed light comes and goes (informational)

Mid-run, after round ${Math.floor(config.rounds / 2)}: renderer.info.programs.length, then with one more shadow-casting PointLight (after one frame), then after removing it (after one frame). Both variants share one renderer, so shadow-pass programs compiled for the first are cached for the second.

${programTable(run)}

${difference ? `Like for like: our image against three's, per channel over the whole canvas: mean |Δ| ${difference.meanAbs.toFixed(2)}/255, max ${difference.maxAbs}/255, ${(difference.fractionOver8 * 100).toFixed(2)}% of pixels off by more than 8/255.\n\n` : ''}Raw samples: \`scene.json\`. Run: \`npm run bench -- scene\` (${seconds.toFixed(0)} s).
`;
  return { markdown, figures: { gpuLabel, medians: f.medians, ratios: f.ratios, met: f.met } };
}
