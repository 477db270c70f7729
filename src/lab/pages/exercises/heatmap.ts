// The difference heat map's colours, on a log scale from 1/255 to 255/255, so an error of
// 1/255 and one of 100/255 look nothing alike: exact pixels are dark green, errors within the
// pass measure are blue-grey, and what fails goes from purple (3/255) through red and orange
// to pale yellow (255/255). The legend (resultsView.ts) draws the same function.

const BACKGROUND: readonly [number, number, number] = [11, 13, 17];
const EXACT: readonly [number, number, number] = [18, 48, 36];
const RAMP: readonly (readonly [number, number, number])[] = [
  [40, 60, 110], // 1/255
  [110, 30, 150],
  [200, 50, 90],
  [245, 120, 30],
  [252, 210, 80],
  [255, 255, 225], // 255/255
];

/** Where an error sits on the ramp, 0 (1/255) to 1 (255/255). */
export const heatPosition = (error: number): number => Math.min(1, Math.log(Math.max(1, error)) / Math.log(255));

/** Colour of one pixel's error (in /255); −1 is "not covered", 0 exact. */
export function heatColour(error: number): readonly [number, number, number] {
  if (error < 0) return BACKGROUND;
  if (error === 0) return EXACT;
  const t = heatPosition(error) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(t));
  const f = t - i;
  return [0, 1, 2].map((c) => Math.round(RAMP[i][c] + (RAMP[i + 1][c] - RAMP[i][c]) * f)) as unknown as readonly [number, number, number];
}

/** The heat map of per-pixel errors as RGBA bytes (ImageData's layout). */
export function heatmapPixels(errors: Int16Array): Uint8ClampedArray {
  const out = new Uint8ClampedArray(errors.length * 4);
  errors.forEach((e, i) => {
    out.set(heatColour(e), 4 * i);
    out[4 * i + 3] = 255;
  });
  return out;
}

/** The legend's ticks, in /255. */
export const LEGEND_TICKS = [1, 2, 4, 16, 64, 255] as const;

/** A rendered picture over the page's background (uncovered pixels are transparent). */
export function onBackground(data: Uint8Array): Uint8ClampedArray {
  const out = new Uint8ClampedArray(data.length);
  for (let i = 0; i < data.length; i += 4) {
    const covered = data[i + 3] > 0;
    for (let c = 0; c < 3; c++) out[i + c] = covered ? data[i + c] : BACKGROUND[c];
    out[i + 3] = 255;
  }
  return out;
}

export type CompareMode = 'difference' | 'slide' | 'onion';

/**
 * Target and yours in one picture: a slide (target left of `amount`·width, yours right of it)
 * or an onion skin (yours over the target at opacity `amount`). Both are onBackground bytes.
 */
export function blend(target: Uint8ClampedArray, yours: Uint8ClampedArray, width: number, mode: 'slide' | 'onion', amount: number): Uint8ClampedArray {
  const out = new Uint8ClampedArray(target.length);
  const split = Math.round(amount * width);
  for (let i = 0; i < target.length; i += 4) {
    const x = (i / 4) % width;
    for (let c = 0; c < 4; c++) {
      out[i + c] = mode === 'slide' ? (x < split ? target[i + c] : yours[i + c]) : Math.round(target[i + c] * (1 - amount) + yours[i + c] * amount);
    }
    if (mode === 'slide' && x === split) out.set([255, 255, 255, 255], i);
  }
  return out;
}
