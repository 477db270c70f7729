import type { ShaderPair, Triple } from '../types';

/**
 * The pair with `from` replaced by `to` in one stage: mistakes are written as edits of the
 * solution, so they stay in step with it. A `from` that is not there is an error in the data.
 */
export function edit(pair: ShaderPair, stage: keyof ShaderPair, from: string, to: string): ShaderPair {
  if (!pair[stage].includes(from)) throw new Error(`exercise data: "${from}" is not in the ${stage} shader`);
  return { ...pair, [stage]: pair[stage].replace(from, to) };
}

/** A unit vector (light directions are given normalised, as the lecture's l̂). */
export function unit(v: Triple): Triple {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}
