import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const draw = async (shading: 'fragment' | 'vertex', cast: boolean) => decodePixels(await h.call<EncodedPixels>('renderGouraudShadow', { shading, cast }));

describe('Gouraud shading receives shadows', () => {
  it('evaluated at the vertices: on a plane of about a vertex per pixel, the picture of per-fragment shadows', async () => {
    const [fragment, vertex, unshadowed] = [await draw('fragment', true), await draw('vertex', true), await draw('vertex', false)];
    // the shadow is there: against the same Gouraud scene without it
    const effect = pixelStats(unshadowed, vertex);
    expect(effect.fractionOver(24), `the shadow darkens the plane (${formatStats(effect)})`).toBeGreaterThan(0.03);
    // and it is the per-fragment one, but for its edge: interpolated between vertices, and PCF's noise
    // rotation, which a vertex has no pixel for
    const s = pixelStats(fragment, vertex);
    console.log(`[gouraud shadow] vertex against fragment: ${formatStats(s)}`);
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(3);
    expect(s.fractionOver(24), formatStats(s)).toBeLessThanOrEqual(0.002);
    // measured: p99.9 19/255, max 44/255 (a few pixels of the shadow's edge, a vertex apart)
    expect(s.p999, formatStats(s)).toBeLessThanOrEqual(24);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(48);
  });
});
