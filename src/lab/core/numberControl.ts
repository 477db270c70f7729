import type { NumberController } from 'lil-gui';
import type { NumberSpec } from '../../params/schema';

/**
 * What lil-gui does by itself to a number box is clamp to the slider's range, silently
 * (shininess 2000 became 256). Here the box's own events are taken before lil-gui sees them
 * (capture phase on the controller): typed text is handed on as it is, on Enter or leaving
 * the box, and the page's state validates it against the schema; arrows step without
 * clamping. Whatever the page refuses is reported by it, and the control shows the last
 * good value again (see addSchemaControls).
 */
export function guardNumberBox(c: NumberController, spec: NumberSpec, commit: (value: unknown) => void): void {
  const input = c.$input;
  const step = stepOf(c, spec);
  const take = () => {
    const text = input.value.trim();
    const n = text === '' ? NaN : Number(text);
    const value = Number.isFinite(n) ? n : text;
    if (value !== c.getValue()) commit(value);
  };
  const own = (e: Event) => e.target === input;
  c.domElement.addEventListener(
    'input',
    (e) => {
      if (own(e)) e.stopPropagation();
    },
    true,
  );
  c.domElement.addEventListener('change', (e) => own(e) && take(), true);
  c.domElement.addEventListener(
    'keydown',
    (e) => {
      if (!own(e)) return;
      if (e.key === 'Enter') {
        e.stopPropagation();
        take();
        input.blur();
      } else if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
        e.stopPropagation();
        e.preventDefault();
        const by = (e.key === 'ArrowUp' ? 1 : -1) * step * (e.shiftKey ? 10 : 1);
        commit(tidy((c.getValue() as number) + by));
        input.value = String(c.getValue());
      }
    },
    true,
  );
  // lil-gui's vertical drag on the box and its wheel clamp to the slider too; the slider is for that.
  for (const type of ['wheel', 'mousedown'] as const) c.domElement.addEventListener(type, (e) => own(e) && e.stopPropagation(), true);
}

/** The slider's step: the schema's, else an integer's 1, else a hundredth of the range. */
export function stepOf(c: NumberController, spec: NumberSpec): number {
  if (spec.ui?.step) return spec.ui.step;
  if (spec.integer) return 1;
  const lo = c._min as number | undefined;
  const hi = c._max as number | undefined;
  return lo !== undefined && hi !== undefined ? (hi - lo) / 100 : 0.1;
}

const tidy = (v: number) => Number(v.toPrecision(12));

/**
 * The slider as a keyboard control (WAI-ARIA slider): focusable, named by the control's
 * label, its range and value announced; arrows step, PageUp/PageDown step ten times,
 * Home/End go to the ends of the slider's range.
 */
export function keyboardSlider(c: NumberController, spec: NumberSpec, commit: (value: unknown) => void): void {
  const slider = c.$slider;
  if (!slider) return;
  const lo = c._min as number;
  const hi = c._max as number;
  const step = stepOf(c, spec);
  slider.tabIndex = 0;
  slider.setAttribute('role', 'slider');
  slider.setAttribute('aria-labelledby', c.$name.id);
  slider.setAttribute('aria-valuemin', String(lo));
  slider.setAttribute('aria-valuemax', String(hi));
  const show = () => slider.setAttribute('aria-valuenow', String(c.getValue()));
  const updateDisplay = c.updateDisplay.bind(c);
  c.updateDisplay = () => {
    updateDisplay();
    show();
    return c;
  };
  show();
  slider.addEventListener('keydown', (e) => {
    const v = c.getValue() as number;
    const by: Record<string, number> = { ArrowRight: step, ArrowUp: step, ArrowLeft: -step, ArrowDown: -step, PageUp: 10 * step, PageDown: -10 * step };
    let next: number;
    if (e.key === 'Home') next = lo;
    else if (e.key === 'End') next = hi;
    else if (e.key in by) {
      const d = by[e.key] * (e.shiftKey && e.key.startsWith('Arrow') ? 10 : 1);
      // Outside the slider's range (a typed 2000) a step towards it lands on its end, a step away does nothing.
      if ((d > 0 && v >= hi) || (d < 0 && v <= lo)) return e.preventDefault();
      next = Math.min(hi, Math.max(lo, lo + Math.round((v + d - lo) / step) * step));
    } else return;
    e.preventDefault();
    if (tidy(next) !== v) commit(tidy(next));
  });
}
