// PackedLighting with many short-range lights (issue 19 §3, issue 16's culling for WebGPU users):
// the lights are binned by the WebGL classes' own code (ClusterData) and each pixel loops over
// its cluster only. Its pictures equal the WebGL PhongModelMaterial picture of the same scene and
// an unculled one (lightCulling 'off': every light looped), on both of WebGPURenderer's backends;
// there is no cap (1000 lights), and changing the light count builds no node material.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { assertWebGPU, decodePixels, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';

let h: HarnessPage;
beforeAll(async () => {
  h = await openWebGPUHarness();
  await assertWebGPU(h.page);
});
afterAll(async () => h?.close());

interface Step {
  lights: number;
  picture: EncodedPixels;
  mode: 'clustered' | 'shared' | 'none';
  builds: number;
}
interface Run {
  steps: Step[];
  webgpu: boolean;
}

const SCENE = { lights: 300, range: 1.5, mixed: true };

function expectSame(a: EncodedPixels, b: EncodedPixels, what: string) {
  const s = pixelStats(decodePixels(a), decodePixels(b));
  console.log('FIGURE', what, formatStats(s));
  expect(s.coverage, `${what}: the lights light most of the picture`).toBeGreaterThan(0.5);
  expect(s.p99, `${what}: ${formatStats(s)}`).toBeLessThanOrEqual(2);
  expect(s.max, `${what}: ${formatStats(s)}`).toBeLessThanOrEqual(8);
}

describe.each(BACKENDS)('PackedLighting with 300 short-range lights (%s backend)', (backend) => {
  let webgl: EncodedPixels;
  let clustered: Run;
  let looped: Run;
  beforeAll(async () => {
    webgl = await h.call<EncodedPixels>('renderManyWebGL', SCENE);
    clustered = await h.call<Run>('renderManyPacked', { ...SCENE, backend, culling: 'auto' });
    looped = await h.call<Run>('renderManyPacked', { ...SCENE, backend, culling: 'off' });
  });

  it('ran on the backend asked for, culled with clusters (auto) and not culled (off)', () => {
    expect(clustered.webgpu).toBe(backend === 'webgpu');
    expect(clustered.steps[0].mode).toBe('clustered');
    // 'off': the lights past the uniform array in one list every pixel reads
    expect(looped.steps[0].mode).toBe('shared');
  });

  it('draws what WebGLRenderer draws with PhongModelMaterial', () => {
    expectSame(clustered.steps[0].picture, webgl, `${backend} clustered vs WebGL`);
  });

  it('draws what every light looped at every pixel draws (culling drops nothing)', () => {
    expectSame(clustered.steps[0].picture, looped.steps[0].picture, `${backend} clustered vs looped`);
  });
});

describe.each(BACKENDS)('PackedLighting light counts (%s backend)', (backend) => {
  // 300 → 1000 → 5 (below the threshold: looped) → 300 again
  const sequence = [1000, 5, 300];
  let run: Run;
  beforeAll(async () => {
    run = await h.call<Run>('renderManyPacked', { ...SCENE, backend, culling: 'auto', sequence });
  });

  it('builds the material once, then no node material for any change of the count', () => {
    expect(run.steps[0].builds, 'the first frame builds the material and the output pass').toBeGreaterThanOrEqual(1);
    expect(run.steps.slice(1).map((s) => s.builds)).toEqual(sequence.map(() => 0));
    expect(run.steps.map((s) => s.mode)).toEqual(['clustered', 'clustered', 'none', 'clustered']);
  });

  it('draws 1000 lights as WebGLRenderer does', async () => {
    const webgl = await h.call<EncodedPixels>('renderManyWebGL', { ...SCENE, lights: 1000 });
    expectSame(run.steps[1].picture, webgl, `${backend} 1000 lights vs WebGL`);
  });

  it('draws 5 lights, then 300 again, as WebGLRenderer does', async () => {
    const five = await h.call<EncodedPixels>('renderManyWebGL', { ...SCENE, lights: 5 });
    const s = pixelStats(decodePixels(run.steps[2].picture), decodePixels(five));
    expect(s.max, `5 lights: ${formatStats(s)}`).toBeLessThanOrEqual(8);
    expect(s.p99, `5 lights: ${formatStats(s)}`).toBeLessThanOrEqual(2);
    expectSame(run.steps[3].picture, await h.call<EncodedPixels>('renderManyWebGL', SCENE), `${backend} 300 lights after the sequence vs WebGL`);
  });
});

// Gouraud: the clusters looked up per vertex (the vertex stage's own texture nodes), as the WebGL class does.
describe.each(BACKENDS)('PackedLighting with 300 short-range lights, PhongModelNodeMaterial per vertex (%s backend)', (backend) => {
  it('draws what WebGLRenderer draws with PhongModelMaterial per vertex', async () => {
    const scene = { ...SCENE, material: { shading: 'vertex' } };
    const run = await h.call<Run>('renderManyPacked', { ...scene, backend, culling: 'auto' });
    expect(run.webgpu).toBe(backend === 'webgpu');
    expect(run.steps[0].mode).toBe('clustered');
    expectSame(run.steps[0].picture, await h.call<EncodedPixels>('renderManyWebGL', scene), `${backend} Gouraud clustered vs WebGL`);
  });
});
