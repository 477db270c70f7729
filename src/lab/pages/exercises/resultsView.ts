import type { Difference, Picture } from '../../../course/compare';
import type { Exercise } from '../../../course/format';
import type { CompileFailure } from '../../../course/grader';
import { PASS_P99, type Verdict } from '../../../course/verdict';
import { blend, heatColour, heatmapPixels, heatPosition, LEGEND_TICKS, onBackground, type CompareMode } from './heatmap';
import { button, el } from './ui';

export interface Results {
  /** A new exercise: its views' rows, the targets drawn (null: the set's target cannot be drawn). */
  setExercise(ex: Exercise, targets: Picture[] | null): void;
  checking(): void;
  showVerdict(verdict: Verdict, yours: Picture[], diffs: Difference[]): void;
  showCompileError(failure: CompileFailure, warnings: readonly string[]): void;
  showRefused(message: string): void;
  /** Code not run on load (it was being checked when the page last stopped): why, and a button that checks it. */
  showHeld(message: string, run: () => void): void;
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

function figure(kind: string, caption: string): { box: HTMLElement; canvas: HTMLCanvasElement; caption: HTMLElement } {
  const box = el('figure', `ex-fig ex-fig-${kind}`);
  const canvas = el('canvas', 'ex-canvas');
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', caption);
  const cap = el('figcaption', undefined, caption);
  box.append(canvas, cap);
  return { box, canvas, caption: cap };
}

/** The heat map's scale: the ramp as a strip, with its ticks in /255 (log scale: 1/255 and 100/255 far apart). */
function legend(): HTMLElement {
  const box = el('figure', 'ex-legend');
  const strip = el('canvas', 'ex-legend-strip');
  const width = 256;
  const rgba = new Uint8ClampedArray(width * 4);
  for (let x = 0; x < width; x++) {
    const e = Math.round(Math.exp((x / (width - 1)) * Math.log(255)));
    rgba.set([...heatColour(e), 255], 4 * x);
  }
  paint(strip, width, 1, rgba);
  strip.setAttribute('role', 'img');
  strip.setAttribute('aria-label', 'Heat map scale, 1/255 to 255/255, logarithmic');
  const ticks = el('div', 'ex-legend-ticks');
  for (const t of LEGEND_TICKS) {
    const tick = el('span', 'ex-legend-tick', `${t}`);
    tick.style.left = `${100 * heatPosition(t)}%`;
    ticks.append(tick);
  }
  const exact = el('span', 'ex-legend-exact', 'exact');
  box.append(el('figcaption', undefined, `Difference per pixel, /255 (log scale; a pass needs 99% of pixels ≤ ${PASS_P99})`), exact, strip, ticks);
  return box;
}

interface Row {
  stats: HTMLElement;
  yours: HTMLCanvasElement;
  diff: HTMLCanvasElement;
  diffCaption: HTMLElement;
  target: Uint8ClampedArray | null;
  mine: Uint8ClampedArray | null;
  errors: Int16Array | null;
}

/** The compare mode's controls: difference, slide, onion skin, and how far. */
function modeControls(changed: () => void) {
  const box = el('fieldset', 'ex-modes');
  box.append(el('legend', undefined, 'Third picture'));
  let mode: CompareMode = 'difference';
  const names: [CompareMode, string][] = [['difference', 'Difference'], ['slide', 'Slide'], ['onion', 'Onion skin']];
  for (const [value, text] of names) {
    const label = el('label', 'ex-mode');
    const input = el('input');
    input.type = 'radio';
    input.name = 'ex-mode';
    input.value = value;
    input.checked = value === mode;
    input.addEventListener('change', () => {
      mode = value;
      changed();
    });
    label.append(input, ` ${text}`);
    box.append(label);
  }
  const amount = el('input', 'ex-mode-amount');
  amount.type = 'range';
  amount.min = '0';
  amount.max = '1';
  amount.step = '0.01';
  amount.value = '0.5';
  amount.setAttribute('aria-label', 'Where the slide splits, or how opaque the onion skin is');
  amount.addEventListener('input', changed);
  box.append(amount);
  return { box, mode: () => mode, amount: () => Number(amount.value) };
}

/** The verdict, and per view the target, yours and a third picture: their difference as a heat map, a slide or an onion skin. */
export function createResults(host: HTMLElement): Results {
  const verdictBox = el('section', 'ex-verdict');
  verdictBox.setAttribute('role', 'status');
  verdictBox.setAttribute('aria-live', 'polite');
  const badge = el('span', 'ex-badge');
  const summary = el('p', 'ex-summary');
  const diagnosis = el('ul', 'ex-diagnosis');
  const warningList = el('ul', 'ex-warnings');
  const noteLine = el('p', 'ex-note');
  const runHeld = button('ex-btn ex-btn-primary ex-run-held', 'Run the check', 'Check this code now (the loop guard stops loops that run too long)', () => heldRun?.());
  runHeld.hidden = true;
  let heldRun: (() => void) | null = null;
  const head = el('div', 'ex-verdict-head');
  head.append(badge, summary);
  verdictBox.append(head, diagnosis, warningList, runHeld, noteLine);
  const grid = el('div', 'ex-grid');
  let rows: Row[] = [];
  const repaint = () => rows.forEach(paintThird);
  const modes = modeControls(repaint);
  host.append(verdictBox, modes.box, grid, legend());

  function paintThird(r: Row): void {
    const mode = modes.mode();
    r.diffCaption.textContent = mode === 'difference' ? 'Difference' : mode === 'slide' ? 'Slide: target | yours' : 'Onion skin: yours over target';
    if (!r.target || !r.mine || !r.errors) return paint(r.diff, 1, 1, null);
    const side = Math.round(Math.sqrt(r.errors.length));
    paint(r.diff, side, side, mode === 'difference' ? heatmapPixels(r.errors) : blend(r.target, r.mine, side, mode, modes.amount()));
  }
  const setBadge = (kind: 'pass' | 'fail' | 'error' | 'busy', text: string) => {
    runHeld.hidden = true;
    heldRun = null;
    badge.className = `ex-badge ex-badge-${kind}`;
    badge.textContent = text;
  };
  const lines = (list: HTMLElement, items: readonly string[], className?: string) => list.replaceChildren(...items.map((d) => el('li', className, d)));
  const clearYours = () => {
    for (const r of rows) {
      r.mine = r.errors = null;
      paint(r.yours, 1, 1, null);
      paintThird(r);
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
        const target = figure('target', ex.target ? 'Target (library material)' : 'Target (the teacher’s solution)');
        const yours = figure('yours', 'Yours');
        const diff = figure('diff', 'Difference');
        const t = targets?.[i];
        const targetBytes = t ? onBackground(t.data) : null;
        if (t) paint(target.canvas, t.width, t.height, targetBytes);
        row.append(label, target.box, yours.box, diff.box);
        grid.append(row);
        return { stats, yours: yours.canvas, diff: diff.canvas, diffCaption: diff.caption, target: targetBytes, mine: null, errors: null };
      });
      lines(diagnosis, []);
      lines(warningList, []);
      summary.textContent = '';
      noteLine.textContent = '';
    },
    checking() {
      setBadge('busy', 'Checking…');
    },
    showVerdict(verdict, yours, diffs) {
      setBadge(verdict.pass ? 'pass' : 'fail', verdict.pass ? 'Passed' : 'Not yet');
      summary.textContent = verdict.summary;
      lines(diagnosis, verdict.diagnosis);
      lines(warningList, verdict.warnings, 'ex-warning');
      rows.forEach((r, i) => {
        r.mine = onBackground(yours[i].data);
        r.errors = diffs[i].errors;
        paint(r.yours, yours[i].width, yours[i].height, r.mine);
        paintThird(r);
        const v = verdict.views[i];
        r.stats.textContent = `p99 ${v.p99}/255 · max ${v.max}/255 ${v.pass ? '✓' : '✗'}`;
        r.stats.classList.toggle('ok', v.pass);
      });
    },
    showCompileError(failure, warnings) {
      setBadge('error', 'Does not compile');
      summary.textContent = `The ${failure.stage === 'link' ? 'program does not link' : `${failure.stage} shader does not compile`}: the messages are at their lines in the editor.`;
      const items = failure.diagnostics.length ? failure.diagnostics.map((d) => `${failure.stage} line ${d.line}: ${d.message}`) : [failure.log];
      lines(diagnosis, items, 'ex-compile');
      lines(warningList, warnings, 'ex-warning');
      clearYours();
    },
    showRefused(message) {
      setBadge('error', 'Not graded');
      summary.textContent = message;
      lines(diagnosis, []);
      lines(warningList, []);
      clearYours();
    },
    showHeld(message, run) {
      setBadge('error', 'Not run');
      summary.textContent = message;
      lines(diagnosis, []);
      lines(warningList, []);
      clearYours();
      heldRun = run;
      runHeld.hidden = false;
    },
    note(text) {
      noteLine.textContent = text;
    },
  };
}
