import { guardLoops, type Unguarded } from './loopGuard';

export type GuardStage = 'vertex' | 'fragment';

/**
 * Loop iterations one shader invocation (a pixel) may run, all its loops together. Chosen by
 * measuring on SwiftShader (2 shared cores): an iteration of `a += sin(a + x)` costs 15–60 ns
 * a pixel, so a 32×32 check of a loop that never ends takes 1024 × 1024 iterations, 25–200 ms
 * (at 4096 it took up to 0.8 s with the machine busy: too close to the 1 s the page may
 * block). The lecture's shaders loop over a few lights; a ray march of a few hundred steps fits.
 */
export const GUARD_BUDGET = 1024;

/** The uniform the check sets: while true, the fragment shader writes the guard's flags instead of its colour. */
export const GUARD_CHECK_UNIFORM = 'slGuardCheck';

export interface GuardedStage {
  /** The whole text to compile: the guard's declarations, the user's lines (numbered), the guard's main. */
  text: string;
  loops: number;
  unguarded: Unguarded[];
}

export interface GuardOptions {
  budget?: number;
  /**
   * Numbers the user's (rewritten) lines for the driver, e.g. the lab's withLineNumbers; by
   * default one `#line 1`, so that the guard's declarations above do not shift the lines.
   */
  numberLines?: (text: string) => string;
}

const prologue = (stage: GuardStage, budget: number) =>
  [
    `#define SL_GUARD_BUDGET ${budget}`,
    `uniform bool ${GUARD_CHECK_UNIFORM};`,
    'highp int sl_guardN = 0;',
    `${stage === 'vertex' ? 'out' : 'in'} highp float sl_guardVertexTrip;`,
  ].join('\n');

// The check's picture, per pixel: r = this pixel's loops were stopped, g = a vertex's were,
// b·256 + a = the pixel's loop iterations (at most 65535). Written last, after the user's
// main, so that nothing of theirs (colour conversion, tone mapping) changes it.
const EPILOGUE: Record<GuardStage, string> = {
  vertex: `void main() {
  sl_main();
  sl_guardVertexTrip = sl_guardN > SL_GUARD_BUDGET ? 1.0 : 0.0;
}`,
  fragment: `void main() {
  sl_main();
  if (${GUARD_CHECK_UNIFORM}) {
    int n = min(sl_guardN, 65535);
    gl_FragColor = vec4(sl_guardN > SL_GUARD_BUDGET ? 1.0 : 0.0, sl_guardVertexTrip > 0.0 ? 1.0 : 0.0, float(n / 256) / 255.0, float(n - (n / 256) * 256) / 255.0);
  }
}`,
};

/**
 * One stage of a user's shader with its loops bounded: every loop counts into one
 * per-invocation counter and stops once it passes the budget; the check (a draw with
 * slGuardCheck true) reads the counter back as colours (readGuardPicture). Both stages of
 * a program must be guarded (the vertex stage hands its flag to the fragment stage).
 * Without a `main` to rename the text is left to the compiler, which reports it.
 */
export function guardStage(source: string, stage: GuardStage, options: GuardOptions = {}): GuardedStage {
  const budget = options.budget ?? GUARD_BUDGET;
  if (!Number.isInteger(budget) || budget < 1 || budget > 65535) throw new RangeError(`guardStage: option "budget" got ${budget}; allowed: an integer from 1 to 65535`);
  const r = guardLoops(source);
  const numbered = (options.numberLines ?? ((t: string) => `#line 1\n${t}`))(r.text);
  const text = `${prologue(stage, budget)}\n${numbered}${r.mainRenamed ? `\n${EPILOGUE[stage]}\n` : ''}`;
  return { text, loops: r.loops, unguarded: r.unguarded };
}
