import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { MAX_LIGHTS } from '../../src/params/lighting';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';

// A fresh page for each test: the warnings are once per page, and each test counts its own.
let h: HarnessPage;
beforeEach(async () => {
  h = await openHarness();
});
afterEach(async () => h?.close());

type Shot = { result: EncodedPixels; warnings: string[] };

describe('lights past what the materials take', () => {
  it(`more than MAX_LIGHTS (${MAX_LIGHTS}) point lights: the first ${MAX_LIGHTS} light the sphere, the rest are dropped, named in one warning`, async () => {
    const { within, past, pastAgain } = await h.call<{ within: Shot; past: Shot; pastAgain: Shot }>('renderLightsPastTheLimit', { kept: MAX_LIGHTS, extra: 2 });
    const s = pixelStats(decodePixels(within.result), decodePixels(past.result));
    expect(s.max, formatStats(s)).toBe(0); // the two bright red lights past the limit add nothing
    expect(s.coverage).toBeGreaterThan(0.2);
    expect(within.warnings).toEqual([]);
    expect(past.warnings).toHaveLength(1);
    expect(past.warnings[0]).toMatch(new RegExp(`${MAX_LIGHTS + 2} directional/point/spot lights.*at most ${MAX_LIGHTS}.*ignored: 2 PointLight \\("red 0", "red 1"\\)`));
    expect(pastAgain.warnings).toEqual([]); // once, not per frame or per material
  });

  it('past the limit, spot lights go first: a spot listed first is dropped, a directional listed last is kept', async () => {
    const r = await h.call<{ all: Shot; withoutSpot: Shot; withoutDirectional: Shot }>('renderKindsPastTheLimit', { kept: MAX_LIGHTS });
    const all = decodePixels(r.all.result);
    // all of them draw exactly what the scene without the spot draws …
    const dropped = pixelStats(all, decodePixels(r.withoutSpot.result));
    expect(dropped.max, formatStats(dropped)).toBe(0);
    expect(dropped.coverage).toBeGreaterThan(0.2);
    // … and not what the scene without the directional light draws (there the spot fits, and lights the sphere red)
    const kept = pixelStats(all, decodePixels(r.withoutDirectional.result));
    expect(kept.fractionOver(40), formatStats(kept)).toBeGreaterThan(0.2);
    expect(r.all.warnings).toHaveLength(1);
    expect(r.all.warnings[0]).toMatch(/ignored: 1 SpotLight \("red spot"\)\.$/);
    expect(r.withoutSpot.warnings).toEqual([]);
  });

  it('a RectAreaLight (not supported) is ignored, with one warning that names it', async () => {
    const r = await h.call<{ without: Shot; with: Shot; withAgain: Shot }>('renderWithRectAreaLight');
    const s = pixelStats(decodePixels(r.without.result), decodePixels(r.with.result));
    expect(s.max, formatStats(s)).toBe(0);
    expect(s.coverage).toBeGreaterThan(0.2);
    expect(r.with.warnings).toHaveLength(1);
    expect(r.with.warnings[0]).toMatch(/RectAreaLight is not supported/);
    expect(r.withAgain.warnings).toEqual([]);
  });
});
