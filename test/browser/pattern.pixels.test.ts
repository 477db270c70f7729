// PatternMaterial's GPU pixels against the TypeScript twins (src/reference/pattern, src/reference/aa).
import { Color } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage, type Pixels } from './harness/page';
import { planeUv, planeUvJacobian, type Vec2 } from '../../src/reference/aa/index';
import { patternColor, patternCoverage, patternMean, patternPoint, PATTERN_NAMES, type PatternParams } from '../../src/reference/pattern/index';
import { toSRGB8 } from '../../src/reference/output';
import type { Vec3 } from '../../src/reference/vec3';
import type { PlaneView } from './page/scenes/patternScenes';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const C1 = '#f2b233';
const C2 = '#1f3a66';
const lin = (hex: string): Vec3 => {
  const c = new Color(hex); // three converts sRGB hex to linear
  return [c.r, c.g, c.b];
};

interface Rendered {
  pixels: Pixels;
  clipToObject: number[];
  planeSize: [number, number];
}
async function render(width: number, height: number, view: PlaneView, material: Record<string, unknown>): Promise<Rendered> {
  const out = await h.call<{ pixels: EncodedPixels; clipToObject: number[]; planeSize: [number, number] }>('patternRenderPlane', {
    width, height, view, material: { color1: C1, color2: C2, ...material },
  });
  return { ...out, pixels: decodePixels(out.pixels) };
}

/** The window position (gl_FragCoord convention) of pixel (x, row) of a top-row-first image. */
const frag = (x: number, row: number, height: number): Vec2 => [x + 0.5, height - row - 0.5];
const pixel = (p: Pixels, x: number, row: number): Vec3 => {
  const o = (row * p.width + x) * 4;
  return [p.data[o], p.data[o + 1], p.data[o + 2]];
};
const maxDiff = (a: Vec3, b: Vec3) => Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));

const FRONTAL: PlaneView = { kind: 'frontal', u0: 0.05, u1: 0.45, v0: 0.1, v1: 0.4, rotation: 0.35 };
const GRAZING: PlaneView = { kind: 'grazing', height: 1, pitchDeg: 20, fov: 50 };

describe("'none': each pattern matches its twin exactly where no edge crosses the pixel", () => {
  for (const [name, view, frequency] of [
    ['square-on, rotated', FRONTAL, 23],
    ['grazing perspective', GRAZING, 60],
  ] as const) {
    for (const pattern of PATTERN_NAMES) {
      it(`${pattern}, ${name}`, async () => {
        const W = 200, H = 150, w = 0.4;
        const r = await render(W, H, view, { pattern, antialias: 'none', frequency, width: w });
        let compared = 0, edge = 0, worst = 0;
        const seen = new Set<string>();
        for (let row = 0; row < H; row++) {
          for (let x = 0; x < W; x++) {
            const f = frag(x, row, H);
            // Only where a pixel spans under half a period: there the 5×5 grid below is finer than
            // any feature (stripe, line, disc ≥ 0.4 period), so no edge can hide between its points.
            const [jx, jy] = planeUvJacobian(f, [W, H], r.clipToObject, r.planeSize);
            if (frequency * Math.max(Math.hypot(jx[0], jx[1]), Math.hypot(jy[0], jy[1])) > 0.5) {
              edge++;
              continue;
            }
            // Edge test: the point pattern at a 5×5 grid over the pixel, widened by 10%.
            const values = new Set<number>();
            for (let j = 0; j < 5; j++) for (let i = 0; i < 5; i++) {
              const uv = planeUv([f[0] + 1.1 * (i / 4 - 0.5), f[1] + 1.1 * (j / 4 - 0.5)], [W, H], r.clipToObject, r.planeSize);
              values.add(Number.isFinite(uv[0]) && uv[0] >= 0 && uv[0] <= 1 && uv[1] >= 0 && uv[1] <= 1 ? patternPoint(pattern, uv, frequency, w) : -1);
            }
            if (values.size > 1 || values.has(-1)) {
              edge++;
              continue;
            }
            const expected = toSRGB8(patternColor(lin(C1), lin(C2), [...values][0]));
            const got = pixel(r.pixels, x, row);
            seen.add(expected.join(','));
            worst = Math.max(worst, maxDiff(got, expected));
            compared++;
          }
        }
        expect(compared, 'enough edge-free pixels').toBeGreaterThan(W * H * 0.2);
        expect(seen.size, 'both colours appear').toBe(2);
        expect(worst, `worst difference over ${compared} edge-free pixels, /255`).toBe(0);
        void edge;
      });
    }
  }
});

describe('every mode matches its twin (square-on, rotated plane: exact derivatives)', () => {
  const TOL = 3;
  // Pixels 1.6× taller than wide in uv, so no choice in the shader (checker's slicing axis) is a tie.
  const FRONTAL_STRETCHED: PlaneView = { ...FRONTAL, v1: FRONTAL.v0 + 0.3 * 1.6 };
  // GPU derivatives are finite differences of an affine uv here, so the twin gets the same footprint.
  const modes: Partial<PatternParams>[] = [
    { antialias: 'blur', blur: 0.08 },
    { antialias: 'fwidth' },
    { antialias: 'box' },
    { antialias: 'supersample', samples: 3 },
  ];
  for (const pattern of PATTERN_NAMES) {
    for (const mode of modes) {
      // Minified, only 'box' filters at the footprint's scale: the other modes alias there (by
      // design), so a sub-pixel rounding of uv changes their pixels and no comparison is meaningful.
      const frequencies = mode.antialias === 'box' ? [9, 300] : [9];
      for (const frequency of frequencies) {
        it(`${pattern} ${mode.antialias}, ${frequency === 9 ? 'magnified' : 'minified'}`, async () => {
          const W = 160, H = 120, w = 0.4;
          const r = await render(W, H, FRONTAL_STRETCHED, { pattern, frequency, width: w, ...mode });
          const params: PatternParams = { pattern, antialias: 'none', frequency, width: w, blur: 0.03, samples: 4, ...mode } as PatternParams;
          let within = 0, total = 0, worst = 0;
          for (let row = 0; row < H; row++) {
            for (let x = 0; x < W; x++) {
              const f = frag(x, row, H);
              const uv = planeUv(f, [W, H], r.clipToObject, r.planeSize);
              const [dx, dy] = planeUvJacobian(f, [W, H], r.clipToObject, r.planeSize);
              const m = 2 * Math.max(Math.abs(dx[0]) + Math.abs(dy[0]), Math.abs(dx[1]) + Math.abs(dy[1]));
              if (uv[0] < m || uv[0] > 1 - m || uv[1] < m || uv[1] > 1 - m) continue; // off the plane, or its edge
              const expected = toSRGB8(patternColor(lin(C1), lin(C2), patternCoverage(params, uv, dx, dy)));
              const d = maxDiff(pixel(r.pixels, x, row), expected);
              worst = Math.max(worst, d);
              if (d <= TOL) within++;
              total++;
            }
          }
          // Float32 on the GPU against float64 here: ≤ 3/255 on 99% of the plane's pixels, and never
          // more than 12/255 for the filtered modes. Supersampling: a sample point can land on either
          // side of an edge, which moves the coverage by one sample's weight (1/9 at 3×3): never more
          // than that one point's worth: 62.6/255 in sRGB at most for these colours, so 64 with rounding (measured: 63).
          expect(within / total, `fraction within ${TOL}/255 (worst ${worst}/255)`).toBeGreaterThanOrEqual(0.99);
          expect(worst, 'worst pixel, /255').toBeLessThanOrEqual(mode.antialias === 'supersample' ? 64 : 12);
        });
      }
    }
  }
});

describe("'box' at strong minification gives the mean colour", () => {
  for (const pattern of PATTERN_NAMES) {
    it(`${pattern}: within 2/255 of mix(color2, color1, mean) at ~40 periods per pixel`, async () => {
      const W = 96, H = 72, w = 0.35;
      // uv [0.6, 0.9]: away from the rings' centre, where they are straight across a pixel.
      const view: PlaneView = { kind: 'frontal', u0: 0.6, u1: 0.9, v0: 0.6, v1: 0.825, rotation: 0 };
      const frequency = (40 * W) / 0.3;
      const r = await render(W, H, view, { pattern, antialias: 'box', frequency, width: w });
      const expected = toSRGB8(patternColor(lin(C1), lin(C2), patternMean(pattern, w)));
      let worst = 0;
      for (let row = 0; row < H; row++) for (let x = 0; x < W; x++) worst = Math.max(worst, maxDiff(pixel(r.pixels, x, row), expected));
      expect(worst, `worst /255 against ${expected}`).toBeLessThanOrEqual(2);
    });
  }
});

describe("'blur' is symmetric: the rising and falling edges of a stripe have the same profile", () => {
  for (const blur of [0.03, 0.1, 0.25]) {
    it(`blur ${blur}`, async () => {
      // 64 px per period, width ½: the rising edge (u·f integer) and the falling one both on pixel boundaries.
      const W = 256, H = 8;
      const view: PlaneView = { kind: 'frontal', u0: 0, u1: 0.5, v0: 0.2, v1: 0.2 + 8 / 512, rotation: 0 };
      const r = await render(W, H, view, { pattern: 'stripes', antialias: 'blur', frequency: 8, width: 0.5, blur });
      const row = 4;
      let worst = 0;
      let graded = 0;
      for (let period = 1; period < 3; period++) {
        const rise = period * 64; // pixel index of the first pixel after the rising edge
        const fall = rise + 32;
        for (let j = 0; j < 32; j++) {
          // inside the stripe, j px from each edge; and outside, j px from each edge
          worst = Math.max(worst, maxDiff(pixel(r.pixels, rise + j, row), pixel(r.pixels, fall - 1 - j, row)));
          worst = Math.max(worst, maxDiff(pixel(r.pixels, rise - 1 - j, row), pixel(r.pixels, fall + j, row)));
        }
        const edgePixel = pixel(r.pixels, rise, row);
        if (maxDiff(edgePixel, pixel(r.pixels, rise + 16, row)) > 2 && maxDiff(edgePixel, pixel(r.pixels, rise - 16, row)) > 2) graded++;
      }
      expect(worst, 'rising vs falling profile, /255').toBeLessThanOrEqual(1);
      // The wrap-around (rising) edge is graded too — the lecture's one-sided version leaves it a step.
      expect(graded).toBe(2);
    });
  }
});
