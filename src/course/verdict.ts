import type { Difference } from './compare';

/** Passes when the 99th percentile of the error is at most this, in /255 (the measure of our own tests), in every view. */
export const PASS_P99 = 2;
/** A student's picture "is" a known mistake's when it matches that mistake's rendering this closely in every view. */
export const MISTAKE_P99 = 2;
/** Share of the object's pixels that must be off for a "brighter / darker overall" remark. */
const OVERALL_SHIFT = 3;

export interface ViewVerdict {
  label: string;
  p99: number;
  max: number;
  pass: boolean;
}

export interface Verdict {
  pass: boolean;
  /** One line: passed or not, and the measure. */
  summary: string;
  views: ViewVerdict[];
  /** What is wrong, in words, where it can be recognised. */
  diagnosis: string[];
  /** The known mistake recognised, if any. */
  mistake?: string;
  /** Said whether or not it passes (a uniform that reads 0). */
  warnings: string[];
}

export interface VerdictInput {
  labels: readonly string[];
  /** Yours against the target, per view. */
  target: readonly Difference[];
  /** Yours against each known mistake's rendering, per view. */
  mistakes: readonly { id: string; message: string; diffs: readonly Difference[] }[];
  /** Whether your pictures are one flat colour while the targets are not. */
  flat: boolean;
  /** The set's rules your source breaks (each fails the check, however it renders). */
  rules?: readonly string[];
  /** Remarks on the source that do not fail it (a uniform no view sets). */
  warnings?: readonly string[];
}

const worst = (diffs: readonly Difference[]) => diffs.reduce((m, d) => Math.max(m, d.p99), 0);
const meanOf = (diffs: readonly Difference[]) => diffs.reduce((s, d) => s + d.mean, 0) / Math.max(1, diffs.length);

/** The verdict, and a diagnosis: a recognised mistake first, then what the error pattern says. */
export function judge(input: VerdictInput): Verdict {
  const views = input.target.map((d, i) => ({ label: input.labels[i], p99: d.p99, max: d.max, pass: d.p99 <= PASS_P99 }));
  const rules = [...(input.rules ?? [])];
  const warnings = [...(input.warnings ?? [])];
  const looksRight = views.every((v) => v.pass);
  const p99 = worst(input.target);
  const max = input.target.reduce((m, d) => Math.max(m, d.max), 0);
  if (looksRight && !rules.length) {
    return { pass: true, views, diagnosis: [], warnings, summary: `p99 ${p99}/255 ≤ ${PASS_P99}/255 in all ${views.length} views · worst pixel ${max}/255` };
  }
  // The closest known mistake: by its worst view, then by its mean error (renders of two mistakes can tie on p99).
  const matches = input.mistakes.filter((m) => worst(m.diffs) <= MISTAKE_P99).sort((a, b) => worst(a.diffs) - worst(b.diffs) || meanOf(a.diffs) - meanOf(b.diffs));
  const named = (m: (typeof matches)[number]) => ({ diagnosis: [...rules, ...(rules.includes(m.message) ? [] : [m.message])], mistake: m.id });
  if (looksRight) {
    // right pictures with a forbidden word: a known mistake drawing the same (the solution written with an if) is named too
    const summary = `The pictures match (p99 ${p99}/255), but the code breaks the exercise's rules`;
    return matches.length ? { pass: false, views, warnings, summary, ...named(matches[0]) } : { pass: false, views, diagnosis: rules, warnings, summary };
  }
  const summary = `p99 ${p99}/255, pass needs ≤ ${PASS_P99}/255 in every view · worst pixel ${max}/255`;
  if (matches.length) return { pass: false, views, summary, warnings, ...named(matches[0]) };
  return { pass: false, views, summary, warnings, diagnosis: [...rules, ...patternRemarks(input, views)] };
}

// No known mistake matched: say what the error looks like.
function patternRemarks(input: VerdictInput, views: ViewVerdict[]): string[] {
  const out: string[] = [];
  if (input.flat) out.push('Your shader draws one flat colour: nothing in it varies over the surface yet.');
  const failing = views.filter((v) => !v.pass);
  if (failing.length < views.length) out.push(`It matches in ${views.filter((v) => v.pass).map((v) => `“${v.label}”`).join(', ')} but not in ${failing.map((v) => `“${v.label}”`).join(', ')}: something depends on the camera, the light or a parameter that your shader does not follow.`);
  const shift = input.target.reduce((s, d) => s + d.signedMean, 0) / input.target.length;
  if (Math.abs(shift) >= OVERALL_SHIFT) out.push(`Yours is ${shift > 0 ? 'brighter' : 'darker'} than the target by ${Math.abs(shift).toFixed(1)}/255 on average.`);
  const off = input.target.reduce((s, d) => s + fractionOver(d, PASS_P99), 0) / input.target.length;
  out.push(`${(100 * off).toFixed(off < 0.1 ? 1 : 0)}% of the object’s pixels are off by more than ${PASS_P99}/255: the heat map shows where.`);
  return out;
}

/** Fraction of covered pixels whose error exceeds `limit`. */
export function fractionOver(d: Difference, limit: number): number {
  let n = 0;
  for (const e of d.errors) if (e > limit) n++;
  return d.covered ? n / d.covered : 0;
}
