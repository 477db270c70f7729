// The difference heat map's colours: what is within the pass measure is dim, what is off
// glows from purple (a few /255) to pale yellow (64/255 and more), on a log scale.

const BACKGROUND: readonly [number, number, number] = [11, 13, 17];
const WITHIN: readonly [number, number, number] = [22, 40, 36];
const RAMP: readonly (readonly [number, number, number])[] = [
  [80, 18, 110],
  [190, 55, 80],
  [240, 120, 30],
  [252, 240, 150],
];

/** Colour of one pixel's error (in /255); −1 is "not covered". */
export function heatColour(error: number, passLimit: number): readonly [number, number, number] {
  if (error < 0) return BACKGROUND;
  if (error <= passLimit) return WITHIN;
  const t = Math.min(1, Math.log2(error / passLimit) / Math.log2(64 / passLimit)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(t));
  const f = t - i;
  return [0, 1, 2].map((c) => Math.round(RAMP[i][c] + (RAMP[i + 1][c] - RAMP[i][c]) * f)) as unknown as readonly [number, number, number];
}

/** The heat map of per-pixel errors as RGBA bytes (ImageData's layout). */
export function heatmapPixels(errors: Int16Array, passLimit: number): Uint8ClampedArray {
  const out = new Uint8ClampedArray(errors.length * 4);
  errors.forEach((e, i) => {
    out.set(heatColour(e, passLimit), 4 * i);
    out[4 * i + 3] = 255;
  });
  return out;
}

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
