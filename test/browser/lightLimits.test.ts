import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';

// A fresh page for each test: the warnings are once per page, and each test counts its own.
let h: HarnessPage;
beforeEach(async () => {
  h = await openHarness();
});
afterEach(async () => h?.close());

type Shot = { result: EncodedPixels; warnings: string[] };

describe('lights past what the materials once took (64)', () => {
  it('66 point lights: all of them light the sphere (the two red ones past 64 too), with no warning', async () => {
    const { within, past, pastAgain } = await h.call<{ within: Shot; past: Shot; pastAgain: Shot }>('renderLightsPastTheLimit', { kept: 64, extra: 2 });
    const s = pixelStats(decodePixels(within.result), decodePixels(past.result));
    expect(s.fractionOver(40), formatStats(s)).toBeGreaterThan(0.2); // the two bright red lights past 64 add their light
    expect([within.warnings, past.warnings, pastAgain.warnings]).toEqual([[], [], []]);
  });

  it('65 lights of every kind, a spot light listed first: none is dropped', async () => {
    const r = await h.call<{ all: Shot; withoutSpot: Shot; withoutDirectional: Shot }>('renderKindsPastTheLimit', { kept: 64 });
    const all = decodePixels(r.all.result);
    for (const other of [r.withoutSpot, r.withoutDirectional]) {
      const s = pixelStats(all, decodePixels(other.result));
      expect(s.fractionOver(40), formatStats(s)).toBeGreaterThan(0.1);
    }
    expect(r.all.warnings).toEqual([]);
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
