import type { Difference, Picture } from './compare';
import type { CompileFailure } from './grader';
import { heatmapPixels, onBackground } from './heatmap';
import type { Exercise } from './types';
import { el } from './ui';
import { PASS_P99, type Verdict } from './verdict';

export interface Results {
  /** A new exercise: its views' rows, the targets drawn. */
  setExercise(ex: Exercise, targets: Picture[]): void;
  checking(): void;
  showVerdict(verdict: Verdict, yours: Picture[], diffs: Difference[]): void;
  showCompileError(failure: CompileFailure): void;
  /** A note under the verdict (solution shown, share link…); '' clears it. */
  note(text: string): void;
}

function paint(canvas: HTMLCanvasElement, width: number, height: number, rgba: Uint8ClampedArray | null): void {
  canvas.width = width;
  canvas.height = height;
  const g = canvas.getContext('2d')!;
  if (rgba) g.putImageData(new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, width, height), 0, 0);
  else g.clearRect(0, 0, width, height);
}

function figure(kind: string, caption: string): { box: HTMLElement; canvas: HTMLCanvasElement } {
  const box = el('figure', `ex-fig ex-fig-${kind}`);
  const canvas = el('canvas', 'ex-canvas');
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', caption);
  box.append(canvas, el('figcaption', undefined, caption));
  return { box, canvas };
}

/** The verdict, and per view the target, yours and their difference as a heat map. */
export function createResults(host: HTMLElement): Results {
  const verdictBox = el('section', 'ex-verdict');
  verdictBox.setAttribute('role', 'status');
  verdictBox.setAttribute('aria-live', 'polite');
  const badge = el('span', 'ex-badge');
  const summary = el('p', 'ex-summary');
  const diagnosis = el('ul', 'ex-diagnosis');
  const noteLine = el('p', 'ex-note');
  const head = el('div', 'ex-verdict-head');
  head.append(badge, summary);
  verdictBox.append(head, diagnosis, noteLine);
  const grid = el('div', 'ex-grid');
  const legend = el('div', 'ex-legend');
  legend.append(el('span', undefined, `≤ ${PASS_P99}/255`), el('span', 'ex-legend-ramp'), el('span', undefined, '64/255 +'));
  host.append(verdictBox, grid, legend);
  let rows: { stats: HTMLElement; yours: HTMLCanvasElement; diff: HTMLCanvasElement }[] = [];

  const setBadge = (kind: 'pass' | 'fail' | 'error' | 'busy', text: string) => {
    badge.className = `ex-badge ex-badge-${kind}`;
    badge.textContent = text;
  };
  const clearYours = () => {
    for (const r of rows) {
      paint(r.yours, 1, 1, null);
      paint(r.diff, 1, 1, null);
      r.stats.textContent = '';
    }
  };

  return {
    setExercise(ex, targets) {
      grid.replaceChildren();
      rows = ex.views.map((view, i) => {
        const row = el('div', 'ex-row');
        const label = el('div', 'ex-row-label');
        const stats = el('span', 'ex-row-stats');
        label.append(el('span', 'ex-row-name', `View ${String.fromCharCode(65 + i)} · ${view.label}`), stats);
        const target = figure('target', 'Target (library material)');
        const yours = figure('yours', 'Yours');
        const diff = figure('diff', 'Difference');
        paint(target.canvas, targets[i].width, targets[i].height, onBackground(targets[i].data));
        row.append(label, target.box, yours.box, diff.box);
        grid.append(row);
        return { stats, yours: yours.canvas, diff: diff.canvas };
      });
      diagnosis.replaceChildren();
      summary.textContent = '';
      noteLine.textContent = '';
    },
    checking() {
      setBadge('busy', 'Checking…');
    },
    showVerdict(verdict, yours, diffs) {
      setBadge(verdict.pass ? 'pass' : 'fail', verdict.pass ? 'Passed' : 'Not yet');
      summary.textContent = verdict.summary;
      diagnosis.replaceChildren(...verdict.diagnosis.map((d) => el('li', undefined, d)));
      rows.forEach((r, i) => {
        paint(r.yours, yours[i].width, yours[i].height, onBackground(yours[i].data));
        paint(r.diff, yours[i].width, yours[i].height, heatmapPixels(diffs[i].errors, PASS_P99));
        const v = verdict.views[i];
        r.stats.textContent = `p99 ${v.p99}/255 · max ${v.max}/255 ${v.pass ? '✓' : '✗'}`;
        r.stats.classList.toggle('ok', v.pass);
      });
    },
    showCompileError(failure) {
      setBadge('error', 'Does not compile');
      summary.textContent = `The ${failure.stage === 'link' ? 'program does not link' : `${failure.stage} shader does not compile`}: the messages are at their lines in the editor.`;
      const lines = failure.diagnostics.length ? failure.diagnostics.map((d) => `${failure.stage} line ${d.line}: ${d.message}`) : [failure.log];
      diagnosis.replaceChildren(...lines.map((d) => el('li', 'ex-compile', d)));
      clearYours();
    },
    note(text) {
      noteLine.textContent = text;
    },
  };
}
