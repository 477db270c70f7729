// npm run bench -- scene: a whole scene — 100 meshes, eight lights of every kind (two casting
// PCF shadows), fog — drawn with three's MeshPhongMaterial(P) and with our
// PhongModelMaterial({ brdf: 'three', ...P }), alternating blocks of frames in one run so drift
// hits both alike. Per variant: GPU ms/frame (timer query where the context has one, else
// render + gl.finish()) at 640×400, and JavaScript ms/frame (inside renderer.render, and the
// main thread's CPU time) in a second pass on a 64×40 canvas with 16² shadow maps: the same draws and the same
// JavaScript, without a CPU rasteriser drawing each variant's pixels on the same cores
// meanwhile. Writes bench/results/scene.md and scene.json.
import type { BenchContext, BenchPage } from './lib/context';
import { mainThreadCpu } from './lib/mainThreadCpu';
import { writeBenchResults } from './lib/provenance';
import { median } from './lib/stats';
import { sceneReport, type SceneRun, type SceneSamples } from './lib/sceneReport';
import type { GlCalls, ImageDifference, ProgramCounts, SceneBenchSetup, SceneFrameSamples, SceneGpuSamples, SceneVariant } from './page/scenes/sceneBench';

const WIDTH = 640;
const HEIGHT = 400;
/** The canvas of the JavaScript pass: the same aspect (the camera is kept), a hundredth of the pixels; its shadow maps 16² texels. */
const JS_SIZE = { width: 64, height: 40 };
const JS_SHADOW_MAP_SIZE = 16;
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

export default async function sceneBench(ctx: BenchContext): Promise<void> {
  const t0 = Date.now();
  const page = await ctx.openPage(WIDTH, HEIGHT);
  const setup = await page.call<SceneBenchSetup>('sceneBenchSetup', { width: WIDTH, height: HEIGHT });
  console.log(`scene: ${setup.meshes} meshes, ${setup.materials} materials per variant, lights ${JSON.stringify(setup.lights)}, ${setup.shadowedLights} shadowed; GPU timing: ${setup.gpuTiming}`);
  // A variant whose materials could not be made (the constructor threw) is reported, not measured.
  const errors: Partial<Record<SceneVariant, string>> = {};
  for (const v of VARIANTS) {
    if (setup.errors[v.key]) errors[v.key] = `constructor threw: ${setup.errors[v.key]}`;
  }
  const cpu = await mainThreadCpu(page.page);
  const programs: Partial<Record<SceneVariant, ProgramCounts | { error: string }>> = {};
  const samples = await rounds(page, cpu, errors, 'GPU', t0, async (live) => {
    for (const v of live) {
      programs[v.key] = await page.call<ProgramCounts>('sceneBenchProgramsOnLightChange', { variant: v.key }).catch((e: unknown) => ({ error: e instanceof Error ? e.message.split('\n')[0] : String(e) }));
    }
  });
  // Like for like? The two images, compared (informational: the cost comparison assumes the same work).
  const difference = samples.three && samples.ours ? await page.call<ImageDifference>('sceneBenchImageDifference').catch(() => null) : null;
  const glCalls: SceneRun['glCalls'] = {};
  for (const v of VARIANTS.filter((x) => !errors[x.key])) glCalls[v.key] = await page.call<GlCalls>('sceneBenchGlCalls', { variant: v.key }).catch(() => undefined);
  await page.call('sceneBenchResize', { ...JS_SIZE, shadowMapSize: JS_SHADOW_MAP_SIZE });
  const jsSamples = await rounds(page, cpu, errors, 'JavaScript', t0);
  await page.call('sceneBenchDispose');
  await page.close();

  const run: SceneRun = { setup, samples, jsSamples, glCalls, errors, programs, difference, variants: VARIANTS, webglRenderer: (await ctx.provenance()).webgl?.renderer ?? '' };
  const config = { width: WIDTH, height: HEIGHT, jsSize: JS_SIZE, jsShadowMapSize: JS_SHADOW_MAP_SIZE, rounds: ROUNDS, framesPerBlock: FRAMES, blockWarmup: BLOCK_WARMUP, warmup: WARMUP, targets: TARGET };
  const { markdown, figures } = sceneReport(run, config, (Date.now() - t0) / 1000);
  console.log(await writeBenchResults(ctx, 'scene', markdown, { config, setup, gpuTiming: setup.gpuTiming, errors, samples, jsSamples, glCalls, programs, imageDifference: difference, ...figures }));
  if (!samples.three) throw new Error(`scene bench: three's MeshPhongMaterial side did not run: ${errors.three ?? 'no samples'}`);
  if (!samples.ours) throw new Error(`scene bench: our side did not run: ${errors.ours ?? 'no samples'} (results written with three's side only)`);
}

/** ROUNDS rounds of one block per variant (ABAB…); `midRun` after the middle round. */
async function rounds(page: BenchPage, cpu: () => Promise<number>, errors: Partial<Record<SceneVariant, string>>, pass: string, t0: number, midRun?: (live: typeof VARIANTS) => Promise<void>) {
  const live = () => VARIANTS.filter((v) => !errors[v.key]);
  // A shader that does not compile, or a throw while drawing: report it and go on with the other variant.
  const guarded = async <T>(v: SceneVariant, work: () => Promise<T>): Promise<T | null> => {
    try {
      return await work();
    } catch (e) {
      errors[v] = `rendering failed: ${e instanceof Error ? e.message.split('\n')[0] : String(e)}`;
      console.error(`scene: ${v}: ${errors[v]}`);
      return null;
    }
  };
  for (const v of live()) await guarded(v.key, () => page.call('sceneBenchFrames', { variant: v.key, frames: 0, warmup: WARMUP }));
  // ours is timed with its programs for the scene, which compile in the background (lightLoop 'auto')
  for (const v of live()) await guarded(v.key, () => page.call<string[]>('sceneBenchSettle', { variant: v.key }).then((p) => console.log(`${pass}: ${v.key} draws with ${p.join(', ') || 'three'}`)));
  const samples: Partial<Record<SceneVariant, SceneSamples>> = {};
  for (let round = 0; round < ROUNDS; round++) {
    for (const v of live()) {
      const b = await guarded(v.key, () => block(page, cpu, v.key));
      if (b) addBlock((samples[v.key] ??= { js: [], gpu: [], wall: [], cpu: [], blockJs: [], blockGpu: [], disjoint: 0, calls: 0, triangles: 0 }), b);
    }
    if (midRun && round === Math.floor(ROUNDS / 2) - 1) await midRun(live());
    console.log(`${pass} round ${round + 1}/${ROUNDS} (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
  }
  return samples;
}

type Block = SceneFrameSamples & SceneGpuSamples & { cpu: number };

/**
 * One block: its untimed frame, then FRAMES timed ones with the main thread's CPU time read
 * around that call alone (the timer queries are polled afterwards, outside it).
 */
async function block(page: BenchPage, cpu: () => Promise<number>, v: SceneVariant): Promise<Block> {
  await page.call('sceneBenchFrames', { variant: v, frames: 0, warmup: BLOCK_WARMUP });
  const before = await cpu();
  const f = await page.call<SceneFrameSamples>('sceneBenchFrames', { variant: v, frames: FRAMES, warmup: 0 });
  const after = await cpu();
  const g = await page.call<SceneGpuSamples>('sceneBenchGpuTimes');
  return { ...f, ...g, cpu: (after - before) / FRAMES };
}

function addBlock(s: SceneSamples, b: Block): void {
  s.js.push(...b.js);
  s.gpu.push(...b.gpu);
  s.wall.push(...b.wall);
  s.cpu.push(b.cpu);
  s.blockJs.push(median(b.js));
  s.blockGpu.push(b.gpu.length ? median(b.gpu) : NaN);
  s.disjoint += b.disjoint;
  s.calls = b.calls;
  s.triangles = b.triangles;
}
