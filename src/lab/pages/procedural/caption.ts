import type { PageValues } from './materials';

/** The overlay note while the error is shown: what the error is measured against. */
export function overlayNote(probe: string): string {
  const truth = probe === 'sphere' ? 'an 8×8 supersampled reference' : 'the ground truth (16×16 samples over each pixel’s exact footprint)';
  return `heat map: error against ${truth}`;
}

/** The overlay note otherwise: the pattern, its frequency as drawn, the zoom and the magnifier. */
export function caption(m: Record<string, unknown>, p: PageValues, frequency: number, magnified: number): string {
  const pixels = magnified > 1 ? ` · pixels ×${magnified}` : '';
  return `${String(m.pattern)} · ${frequency.toPrecision(4)} periods per uv unit · zoom ${p.zoom.toFixed(2)}${pixels}`;
}
