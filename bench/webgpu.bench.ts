// npm run bench -- webgpu: WebGPURenderer on native WebGPU. (1) The PackedLighting test's light
// sequence (tools/page/webgpuLightSequence.ts) under three's lighting, three's DynamicLighting
// addon and PackedLighting: node-material builds per step and the frame times. (2) The frame cost
// of PhongModelNodeMaterial (brdf 'three') under PackedLighting against MeshPhongNodeMaterial under
// three's lighting. Interleaved rounds so drift hits all alike; ratios with their spread over rounds.
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { formatRatio, roundRatio } from './lib/rounds';
import { markdownTable, median } from './lib/stats';
import { fiveLightScene } from '../tools/page/fiveLightScene';
import type { PhongCostCase, SequenceStep, WebGPULighting } from './page/scenes/webgpuBench';

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 3);
const SIZE = 512;
const STEADY_FRAMES = 3;
const COST_FRAMES = 6;
const LIGHT_COUNTS = [1, 8];
const LIGHTINGS: [WebGPULighting, string][] = [
  ['three', "three's Lighting (default)"],
  ['dynamic', "three's DynamicLighting"],
  ['packed', 'PackedLighting'],
];
const COST_CASES: PhongCostCase[] = ['three', 'ours', 'three, packed'];
const SPEC = fiveLightScene({ ambient: 0x3355aa, specular: 0xffffff, shininess: 40 }, SIZE);

interface Sequence {
  steps: SequenceStep[];
  webgpu: boolean;
}
type Adapter = Record<string, string> | null;

export default async function webgpu(ctx: BenchContext): Promise<void> {
  const page = await ctx.openPage(SIZE, SIZE, { webgpu: true });
  const adapter = await page.call<Adapter>('webgpuAdapterInfo');
  if (!adapter) throw new Error('webgpu bench: Chromium gave no WebGPU adapter (the flags in scripts/chromium.mjs, an http://127.0.0.1 page)');
  // sequences.get(lighting)[round]; cost.get(`${material}/${lights}`)[round] = that round's frame times
  const sequences = new Map<WebGPULighting, Sequence[]>();
  const cost = new Map<string, number[][]>();
  const push = <K, V>(m: Map<K, V[]>, k: K, v: V) => m.set(k, [...(m.get(k) ?? []), v]);
  let allWebGPU = true;
  // a discarded frame first: the page's first WebGPU renderer pays for starting the device
  await page.call('webgpuPhongFrameTimes', { which: 'three', lights: 1, frames: 1, size: SIZE });
  for (let round = 0; round < ROUNDS; round++) {
    // each round starts with another lighting, so none is always the one run first
    const order = LIGHTINGS.map((_, i) => LIGHTINGS[(i + round) % LIGHTINGS.length]);
    for (const [lighting] of order) {
      const s = await page.call<Sequence>('webgpuLightSequence', { lighting, spec: SPEC, frames: STEADY_FRAMES });
      allWebGPU &&= s.webgpu;
      push(sequences, lighting, s);
    }
    for (const lights of LIGHT_COUNTS) {
      for (const which of COST_CASES) {
        const r = await page.call<{ times: number[]; webgpu: boolean }>('webgpuPhongFrameTimes', { which, lights, frames: COST_FRAMES, size: SIZE });
        allWebGPU &&= r.webgpu;
        push(cost, `${which}/${lights}`, r.times);
      }
    }
  }
  await page.close();
  if (!allWebGPU) throw new Error('webgpu bench: a run fell back to the WebGL2 backend');
  const md = report(sequences, cost, adapter);
  console.log(
    await writeBenchResults(ctx, 'webgpu', md, {
      config: { rounds: ROUNDS, size: SIZE, steadyFrames: STEADY_FRAMES, costFrames: COST_FRAMES, lightCounts: LIGHT_COUNTS, lightings: LIGHTINGS.map(([l]) => l) },
      backend: { isWebGPUBackend: allWebGPU, adapter },
      unit: 'ms/frame (render + 1-pixel read of the canvas)',
      sequences: Object.fromEntries(sequences),
      cost: Object.fromEntries(cost),
    }),
  );
}

/** Per step: builds (the same every round, else the range) and the median change-frame and steady ms over rounds. */
function sequenceTable(sequences: Map<WebGPULighting, Sequence[]>): string {
  const names = sequences.get('three')![0].steps.map((s) => s.name);
  const cell = (lighting: WebGPULighting, i: number) => {
    const steps = sequences.get(lighting)!.map((s) => s.steps[i]);
    const builds = steps.map((s) => s.builds);
    const b = Math.min(...builds) === Math.max(...builds) ? `${builds[0]}` : `${Math.min(...builds)}–${Math.max(...builds)}`;
    return `${b} / ${median(steps.map((s) => s.changeMs)).toFixed(1)} / ${median(steps.flatMap((s) => s.steadyMs)).toFixed(1)}`;
  };
  const rows = names.map((name, i) => [name, ...LIGHTINGS.map(([l]) => cell(l, i))]);
  const totals = LIGHTINGS.map(([l]) => {
    const perRound = sequences.get(l)!.map((s) => s.steps.slice(1).reduce((a, st) => a + st.builds, 0));
    const changeMs = sequences.get(l)!.map((s) => s.steps.slice(1).reduce((a, st) => a + st.changeMs, 0));
    return `${median(perRound)} builds, ${median(changeMs).toFixed(0)} ms`;
  });
  rows.push(['**the 9 changes, summed**', ...totals]);
  return markdownTable(['step', ...LIGHTINGS.map(([, label]) => `${label}: builds / change ms / steady ms`)], rows);
}

function costTable(cost: Map<string, number[][]>): string {
  const rows = LIGHT_COUNTS.map((n) => {
    const three = cost.get(`three/${n}`)!;
    const ours = cost.get(`ours/${n}`)!;
    const packed = cost.get(`three, packed/${n}`)!;
    const ms = (t: number[][]) => median(t.flat()).toFixed(1);
    return [n, ms(three), ms(ours), formatRatio(roundRatio(ours, three)), ms(packed), formatRatio(roundRatio(packed, three))];
  });
  return markdownTable(
    ['point lights', "MeshPhongNodeMaterial, three's lighting: ms", "PhongModelNodeMaterial brdf 'three', PackedLighting: ms", 'ours / three', 'MeshPhongNodeMaterial, PackedLighting: ms', '/ three'],
    rows,
  );
}

function report(sequences: Map<WebGPULighting, Sequence[]>, cost: Map<string, number[][]>, adapter: Adapter): string {
  const gpu = adapter ? [adapter.vendor, adapter.architecture, adapter.device, adapter.description].filter(Boolean).join(', ') || 'no adapter info' : 'none';
  return `# WebGPU: PackedLighting

WebGPURenderer on its native WebGPU backend (\`renderer.backend.isWebGPUBackend\` checked on every run; adapter: ${gpu}). A frame is \`render()\` and a 1-pixel read of the canvas in the same task (which waits for the GPU), timed after a \`requestAnimationFrame\`; ${SIZE}×${SIZE} canvas; ${ROUNDS} interleaved rounds (each starting with another lighting), a fresh renderer per run, after one discarded run that starts the device. Headless Chromium, WebGPU on SwiftShader's Vulkan (CPU), so absolute times are a CPU's.

## The light sequence

The PackedLighting test's scene and sequence (tools/page/webgpuLightSequence.ts: five lights, a PhongModelNodeMaterial sphere with MeshPhongNodeMaterial, MeshStandardNodeMaterial and MeshBasicNodeMaterial ones beside it). Per step: node-material builds the change caused / ms of the frame right after it (the one that rebuilds) / median ms of the ${STEADY_FRAMES} frames after that; medians over rounds. Pictures are not compared here: test/browser/webgpu.lighting.packed.test.ts checks PackedLighting's against three's; DynamicLighting's are not checked.

${sequenceTable(sequences)}

## Frame cost

A sphere filling most of the canvas (64×32 segments), point lights only; median ms/frame over ${ROUNDS} rounds of ${COST_FRAMES} frames (after 3 warm-up frames); MeshPhongNodeMaterial under PackedLighting splits what the lighting costs from what the material costs; each ratio is against MeshPhongNodeMaterial under three's lighting, with the range of the per-round ratios in brackets.

${costTable(cost)}

Run: \`npm run bench -- webgpu\` (${new Date().toISOString().slice(0, 10)}).
`;
}
