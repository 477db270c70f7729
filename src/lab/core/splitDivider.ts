const MIN = 0.05;
const MAX = 0.95;
const STEP = 0.02;
const BIG_STEP = 0.1;

export interface Divider {
  element: HTMLElement;
  /** 0..1 of the width, kept within [0.05, 0.95]. */
  fraction: number;
  dispose(): void;
}

/**
 * The comparison divider: dragged with a pointer, or focused and moved with the keyboard as an
 * ARIA window splitter (ArrowLeft/Right 2 %, with Shift 10 %, Home/End to the ends).
 */
export function createDivider(host: HTMLElement, onMove: () => void): Divider {
  const element = document.createElement('div');
  element.className = 'split-divider';
  element.title = 'Drag, or focus and use the arrow keys, to compare';
  element.tabIndex = 0;
  element.setAttribute('role', 'separator');
  element.setAttribute('aria-orientation', 'vertical');
  element.setAttribute('aria-label', 'Comparison divider: left and right of it, the two sides compared');
  element.setAttribute('aria-valuemin', String(MIN * 100));
  element.setAttribute('aria-valuemax', String(MAX * 100));
  host.append(element);
  let fraction = 0.5;
  const show = () => {
    element.style.left = `${fraction * 100}%`;
    const pct = Math.round(fraction * 100);
    element.setAttribute('aria-valuenow', String(pct));
    element.setAttribute('aria-valuetext', `${pct}% from the left`);
  };
  const set = (f: number) => {
    // Rounded to a thousandth, so that keyboard steps land on whole percents.
    fraction = Math.round(Math.min(MAX, Math.max(MIN, f)) * 1000) / 1000;
    show();
    onMove();
  };
  show();

  let dragging = false;
  element.addEventListener('pointerdown', (e) => {
    dragging = true;
    element.setPointerCapture(e.pointerId);
    e.stopPropagation();
  });
  element.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    const rect = host.getBoundingClientRect();
    set((e.clientX - rect.left) / rect.width);
  });
  element.addEventListener('pointerup', () => (dragging = false));
  element.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? BIG_STEP : STEP;
    const to: Record<string, number> = { ArrowLeft: fraction - step, ArrowDown: fraction - step, ArrowRight: fraction + step, ArrowUp: fraction + step, Home: MIN, End: MAX };
    if (!(e.key in to)) return;
    e.preventDefault();
    // The canvas's own keys (orbit) must not see these.
    e.stopPropagation();
    set(to[e.key]);
  });

  return {
    element,
    get fraction() {
      return fraction;
    },
    set fraction(f: number) {
      set(f);
    },
    dispose: () => element.remove(),
  };
}
