import { GUARD_BUDGET } from './guardShader';

export interface GuardReading {
  /** Some pixel's loops passed the budget. */
  fragmentTripped: boolean;
  /** Some vertex's loops passed the budget (seen where its triangles cover pixels). */
  vertexTripped: boolean;
  /** The most loop iterations one pixel ran. */
  maxIterations: number;
  /** Loop iterations of all the pixels drawn, together. */
  totalIterations: number;
}

/** Reads the guard's flags from the RGBA8 pixels of a check draw (cleared to 0 0 0 0 before). */
export function readGuardPicture(rgba: Uint8Array): GuardReading {
  const r: GuardReading = { fragmentTripped: false, vertexTripped: false, maxIterations: 0, totalIterations: 0 };
  for (let i = 0; i < rgba.length; i += 4) {
    if (rgba[i] > 127) r.fragmentTripped = true;
    if (rgba[i + 1] > 127) r.vertexTripped = true;
    const n = rgba[i + 2] * 256 + rgba[i + 3];
    r.totalIterations += n;
    if (n > r.maxIterations) r.maxIterations = n;
  }
  return r;
}

/**
 * What was too long, in words, or null. `frameIterations` is the estimate for a whole
 * frame of the page's view (the check's total scaled by the pixel ratio); above
 * `frameLimit` the shader would hold the page for too long at every frame.
 */
export function guardVerdict(reading: GuardReading, opts: { budget?: number; frameIterations?: number; frameLimit?: number } = {}): string | null {
  const budget = opts.budget ?? GUARD_BUDGET;
  if (reading.vertexTripped)
    return `The vertex shader's loops ran past ${budget} iterations for one vertex, and the loop guard stopped them: a loop that never ends, or one too long to draw.`;
  if (reading.fragmentTripped)
    return `The fragment shader's loops ran past ${budget} iterations for one pixel, and the loop guard stopped them: a loop that never ends, or one too long to draw (all the loops of a pixel share that budget).`;
  const { frameIterations, frameLimit } = opts;
  if (frameIterations !== undefined && frameLimit !== undefined && frameIterations > frameLimit)
    return `The shader's loops would run about ${Math.round(frameIterations / 1e6)} million iterations a frame (at most ${reading.maxIterations} for one pixel); the page draws at most ${Math.round(frameLimit / 1e6)} million a frame, so that it keeps answering.`;
  return null;
}
