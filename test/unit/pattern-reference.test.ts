import { describe, expect, it } from 'vitest';
import {
  discBox,
  pulse,
  pulseBox,
  pulseIntegral1,
  pulseIntegral2,
  pulseSmooth,
  trapezoidCdf,
  type Vec2,
} from '../../src/reference/aa/index';
import { patternCoverage, patternMean, patternPoint, PATTERN_NAMES, type PatternName } from '../../src/reference/pattern/index';

// A small deterministic generator, so failures reproduce.
function rng(seed: number) {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/** Brute-force average of the point pattern over the linear footprint uv + dx·s + dy·t, s,t ∈ [-½,½]: n×n midpoints. */
function bruteBox(pattern: PatternName, uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number, n = 400): number {
  let sum = 0;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const s = (i + 0.5) / n - 0.5;
      const t = (j + 0.5) / n - 0.5;
      sum += patternPoint(pattern, [uv[0] + dx[0] * s + dy[0] * t, uv[1] + dx[1] * s + dy[1] * t], f, w);
    }
  }
  return sum / (n * n);
}

describe('pulse train closed forms', () => {
  it('P1 and P2 are antiderivatives of the pulse (numeric check)', () => {
    const r = rng(1);
    for (let trial = 0; trial < 50; trial++) {
      const w = r();
      const x = (r() - 0.5) * 20;
      const h = 1e-4;
      expect((pulseIntegral1(x + h, w) - pulseIntegral1(x - h, w)) / (2 * h)).toBeCloseTo((pulse(x + h, w) + pulse(x - h, w)) / 2, 3);
      expect((pulseIntegral2(x + h, w) - pulseIntegral2(x - h, w)) / (2 * h)).toBeCloseTo(pulseIntegral1(x, w), 3);
    }
  });

  it('trapezoidCdf is the CDF of U(-h,h)+U(-k,k)', () => {
    const r = rng(2);
    for (let trial = 0; trial < 30; trial++) {
      const h = 0.01 + r();
      const k = h * r();
      const d = (r() - 0.5) * 2.4 * (h + k);
      // P(a + b < d) by 1-D integration over a: fraction of b ∈ [-k, k] below d - a.
      const n = 20000;
      let p = 0;
      for (let i = 0; i < n; i++) {
        const a = -h + (2 * h * (i + 0.5)) / n;
        p += Math.min(Math.max((d - a + k) / (2 * k), 0), 1);
      }
      expect(trapezoidCdf(d, h, k)).toBeCloseTo(p / n, 4);
    }
  });

  it("pulseBox equals the brute-force footprint average, magnified to minified (both closed forms)", () => {
    const r = rng(3);
    for (let trial = 0; trial < 60; trial++) {
      const w = r();
      const scale = Math.pow(2, -4 + 9 * r()); // footprint from 1/16 to 32 periods
      const dx = (r() - 0.5) * 2 * scale;
      const dy = (r() - 0.5) * 2 * scale;
      const x = (r() - 0.5) * 50;
      const brute = bruteBox('stripes', [x, 0], [dx, 0], [dy, 0], 1, w, 600);
      expect(Math.abs(pulseBox(x, dx, dy, w) - brute)).toBeLessThan(3e-3);
    }
  });

  it('pulseBox is stable at extreme magnification and at the regime switch', () => {
    for (const [dx, dy] of [
      [1e-6, 0],
      [1e-4, 1e-6],
      [0.49, 0.01],
      [0.51, 0.0],
      [0.3, 0.2],
    ]) {
      for (let x = -2; x < 2; x += 0.01) {
        const v = pulseBox(x, dx, dy, 0.4);
        expect(v).toBeGreaterThanOrEqual(0);
        expect(v).toBeLessThanOrEqual(1);
      }
    }
    // Exactly one period of footprint: the mean, wherever it sits.
    for (let x = 0; x < 1; x += 0.05) expect(pulseBox(x, 1, 0, 0.3)).toBeCloseTo(0.3, 4);
  });

  it('pulseSmooth is symmetric and keeps w = 0 and w = 1 flat', () => {
    for (const e of [0.01, 0.1, 0.3, 0.5]) {
      for (let t = 0; t < 0.5; t += 0.01) {
        // rising edge at 0, falling at w: the profile at 0 + t equals the one at w - t
        expect(pulseSmooth(t, 0.4, e)).toBeCloseTo(pulseSmooth(0.4 - t, 0.4, e), 10);
        expect(pulseSmooth(-t, 0.4, e)).toBeCloseTo(pulseSmooth(0.4 + t, 0.4, e), 10);
      }
      for (let x = -1; x < 1; x += 0.03) {
        expect(pulseSmooth(x, 0, e)).toBeCloseTo(0, 10);
        expect(pulseSmooth(x, 1, e)).toBeCloseTo(1, 10);
      }
    }
  });
});

describe('disc lattice box average', () => {
  it('matches brute force for boxes from a fraction of a cell to many cells', () => {
    const r = rng(4);
    for (let trial = 0; trial < 40; trial++) {
      const w = 0.05 + 0.95 * r();
      const sx = Math.pow(2, -4 + 7 * r());
      const sy = Math.pow(2, -4 + 7 * r());
      const c: Vec2 = [(r() - 0.5) * 10, (r() - 0.5) * 10];
      const got = discBox([c[0] - sx / 2, c[1] - sy / 2], [c[0] + sx / 2, c[1] + sy / 2], w / 2);
      const brute = bruteBox('dots', c, [sx, 0], [0, sy], 1, w, 500);
      expect(Math.abs(got - brute)).toBeLessThan(4e-3);
    }
  });
});

describe('every pattern in box mode', () => {
  it('matches brute force for axis-aligned footprints (exact) and converges to the mean', () => {
    const r = rng(5);
    for (const pattern of PATTERN_NAMES) {
      for (let trial = 0; trial < 12; trial++) {
        const w = 0.1 + 0.8 * r();
        const f = 8;
        const uv: Vec2 = [0.1 + 0.8 * r(), 0.1 + 0.8 * r()];
        const s = Math.pow(2, -3 + 5 * r()) / f;
        const dx: Vec2 = [s, 0];
        const dy: Vec2 = [0, s * (0.5 + r())];
        const got = patternCoverage({ pattern, antialias: 'box', frequency: f, width: w, blur: 0, samples: 1 }, uv, dx, dy);
        const brute = bruteBox(pattern, uv, dx, dy, f, w, 700);
        // rings: straight-ring approximation, looser away from the centre only
        expect(Math.abs(got - brute), `${pattern} w=${w} s=${s * f}`).toBeLessThan(pattern === 'rings' ? 0.03 : 4e-3);
      }
      // 40 periods per pixel: the mean
      const w = 0.3;
      const got = patternCoverage({ pattern, antialias: 'box', frequency: 400, width: w, blur: 0, samples: 1 }, [0.83, 0.71], [0.1, 0], [0, 0.1]);
      expect(got, pattern).toBeCloseTo(patternMean(pattern, w), 2);
    }
  });
});
