import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { MAX_LIGHTS } from '../../src/params/lighting';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

type Shot = { result: EncodedPixels; warnings: string[] };

describe('lights past what the materials take', () => {
  it(`more than MAX_LIGHTS (${MAX_LIGHTS}) directional/point/spot lights: the first ${MAX_LIGHTS} light the sphere, the rest are dropped with one warning`, async () => {
    const { within, past, pastAgain } = await h.call<{ within: Shot; past: Shot; pastAgain: Shot }>('renderLightsPastTheLimit', { kept: MAX_LIGHTS, extra: 2 });
    const s = pixelStats(decodePixels(within.result), decodePixels(past.result));
    expect(s.max, formatStats(s)).toBe(0); // the two bright red lights past the limit add nothing
    expect(s.coverage).toBeGreaterThan(0.2);
    expect(within.warnings).toEqual([]);
    expect(past.warnings).toHaveLength(1);
    expect(past.warnings[0]).toMatch(new RegExp(`${MAX_LIGHTS + 2} directional/point/spot lights.*at most ${MAX_LIGHTS}`));
    expect(pastAgain.warnings).toEqual([]); // once, not per frame or per material
  });

  it('a RectAreaLight (not supported) is ignored, with one warning that names it', async () => {
    const r = await h.call<{ without: Shot; with: Shot; withAgain: Shot }>('renderWithRectAreaLight');
    const s = pixelStats(decodePixels(r.without.result), decodePixels(r.with.result));
    expect(s.max, formatStats(s)).toBe(0);
    expect(r.with.warnings).toHaveLength(1);
    expect(r.with.warnings[0]).toMatch(/RectAreaLight is not supported/);
    expect(r.withAgain.warnings).toEqual([]);
  });
});
