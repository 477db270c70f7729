import type { ErrorStats } from './errorStats';
import { formatStats } from './errorStats';

/**
 * The error overlay's legend, bottom right of the view: the heat map's colour scale (the
 * ramp of heatmap.ts) and, per part of the view, the mean and 99th percentile of the error
 * the heat map shows.
 */
export function createErrorLegend(host: HTMLElement, maxError: number) {
  const box = Object.assign(document.createElement('div'), { className: 'procedural-legend' });
  const scale = Object.assign(document.createElement('div'), { className: 'procedural-legend-scale' });
  const bar = Object.assign(document.createElement('span'), { className: 'procedural-legend-bar' });
  scale.append(Object.assign(document.createElement('span'), { textContent: '0' }), bar, Object.assign(document.createElement('span'), { textContent: `≥ ${maxError} RMS error (linear RGB)` }));
  const stats = Object.assign(document.createElement('div'), { className: 'procedural-stats' });
  stats.setAttribute('aria-live', 'polite');
  box.append(scale, stats);
  host.append(box);
  let shown = '';
  return {
    /** Hidden with null; otherwise each part's label and statistics. */
    show(parts: { label: string; stats: ErrorStats | undefined }[] | null): void {
      box.style.display = parts ? '' : 'none';
      const text = parts ? parts.map((p) => `${p.label}: ${p.stats ? formatStats(p.stats) : 'measuring…'}`).join('  |  ') : '';
      if (text !== shown) stats.textContent = shown = text;
    },
    dispose: () => box.remove(),
  };
}
