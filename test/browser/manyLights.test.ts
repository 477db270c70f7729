// Any number of lights (issue 16): PhongModelMaterial draws every light of the scene, with
// clustered culling or without, per fragment and per vertex, in view and world space, as
// three's MeshPhongMaterial draws them (in additive passes of at most 64 lights, into a float
// target, past what three compiles in one program); its programs for the light set compile
// in the background (no render() creates one after the first frame), and it warns of nothing.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

interface Compared {
  ours: EncodedPixels;
  three: EncodedPixels;
  warnings: string[];
  compiledInRender: number;
  drawnWith: string;
  frames: number;
}

async function compare(args: Record<string, unknown>, drawnWith: RegExp, p99 = 3, max = 12) {
  const r = await h.call<Compared>('manyLightsCompare', args);
  const s = pixelStats(decodePixels(r.ours), decodePixels(r.three));
  console.log(`[many lights] ${JSON.stringify(args)}: ${formatStats(s)}; drawn with "${r.drawnWith}" after ${r.frames} frames`);
  expect(s.coverage, 'the lights light most of the picture').toBeGreaterThan(0.5);
  expect(s.p99, formatStats(s)).toBeLessThanOrEqual(p99);
  expect(s.max, formatStats(s)).toBeLessThanOrEqual(max);
  expect(r.warnings).toEqual([]);
  expect(r.compiledInRender, 'programs compiled inside render() after the first frame').toBe(0);
  expect(r.drawnWith).toMatch(drawnWith);
  return r;
}

describe('no cap on lights', () => {
  it('1024 point lights, clustered (auto): as three draws them in 16 passes of 64', async () => {
    await compare({ lights: 1024, range: 1.5, threePass: 64 }, /SL_CLUSTERED/);
  });
  it('1024 point lights, culling off: every pixel loops over all of them, same picture', async () => {
    await compare({ lights: 1024, range: 1.5, threePass: 64, options: { lightCulling: 'off' } }, /SL_SPECIALISED(?!.*CLUSTERED)/);
  });
  it('200 point lights of unlimited range (nothing to cull): as three draws them in one program', async () => {
    await compare({ lights: 200, range: 0 }, /SL_SPECIALISED/);
  });
});

describe('clustered culling', () => {
  it('spot lights in clusters', async () => {
    await compare({ lights: 300, kind: 'spot', range: 2.5 }, /SL_CLUSTERED/);
  });
  it('per vertex (Gouraud), clustered and not: the same picture', async () => {
    const on = await h.call<Compared>('manyLightsCompare', { lights: 300, kind: 'mixed', options: { shading: 'vertex', lightCulling: 'clustered' } });
    const off = await h.call<Compared>('manyLightsCompare', { lights: 300, kind: 'mixed', options: { shading: 'vertex', lightCulling: 'off' } });
    const s = pixelStats(decodePixels(on.ours), decodePixels(off.ours));
    expect(s.coverage).toBeGreaterThan(0.5);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(1);
    expect(on.drawnWith).toMatch(/SL_CLUSTERED/);
    expect(off.drawnWith).not.toMatch(/SL_CLUSTERED/);
    expect([on.compiledInRender, off.compiledInRender]).toEqual([0, 0]);
  });
  it('world space, mixed point and spot lights', async () => {
    await compare({ lights: 300, kind: 'mixed', options: { space: 'world' } }, /SL_CLUSTERED/);
  });
  it('the classic model (brdf classic, Phong specular): clustered equals culling off', async () => {
    const opts = { brdf: 'classic', specularModel: 'phong' };
    const on = await h.call<Compared>('manyLightsCompare', { lights: 300, kind: 'mixed', options: { ...opts, lightCulling: 'clustered' } });
    const off = await h.call<Compared>('manyLightsCompare', { lights: 300, kind: 'mixed', options: { ...opts, lightCulling: 'off' } });
    const s = pixelStats(decodePixels(on.ours), decodePixels(off.ours));
    expect(s.coverage).toBeGreaterThan(0.5);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(1);
  });
  it('lights moving between frames', async () => {
    await compare({ lights: 300, kind: 'mixed', move: 0.05 }, /SL_CLUSTERED/);
  });
  it('a light whose range crosses the near plane', async () => {
    await compare({ lights: 100, nearLight: true }, /SL_CLUSTERED/);
  });
});

describe('light data is given back', () => {
  it('100 fresh cameras and 50 fresh scenes end within 4 textures and 4 buffers of the start', async () => {
    const { start, end } = await h.call<{ start: Record<string, number>; end: Record<string, number> }>('lightPackMemory', { cameras: 100, scenes: 50 });
    console.log(`[many lights] memory: ${JSON.stringify(start)} → ${JSON.stringify(end)}`);
    expect(end.textures - start.textures).toBeLessThanOrEqual(4);
    expect(end.buffers - start.buffers).toBeLessThanOrEqual(4);
    expect(end.packs).toBeLessThanOrEqual(2);
  });
});
