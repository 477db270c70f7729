import type { WebGLRenderer } from 'three';
import { readSession, writeSession } from './sessionStore';

/** How many screen pixels wide one drawn pixel is shown. */
export const MAGNIFICATIONS = [1, 2, 4, 8] as const;
export type Magnification = (typeof MAGNIFICATIONS)[number];

export interface Magnifier {
  readonly factor: Magnification;
  /** Draws one pixel per n×n block of screen pixels, shown as blocks (no smoothing); not kept for the tab (the toolbar's choice is). */
  set(factor: number): void;
  onChange(cb: (factor: Magnification) => void): () => void;
  /** The toolbar's choice ("Pixels ×n"). */
  readonly control: HTMLElement;
}

const STORE_KEY = 'pixels';

/**
 * The lab's pixel magnifier: the renderer draws at 1/n of the base pixel ratio and the canvas,
 * its CSS size kept, is scaled up with nearest filtering, so that one-pixel effects (jaggies,
 * step edges, fwidth's one-pixel ramp) become blocks a student can see. The choice is kept for
 * the browser tab (sessionStorage); a fresh tab starts unmagnified.
 */
export function createMagnifier(renderer: WebGLRenderer, canvas: HTMLCanvasElement, basePixelRatio: number, resized: () => void): Magnifier {
  const listeners = new Set<(f: Magnification) => void>();
  let factor: Magnification = 1;
  const label = document.createElement('label');
  label.className = 'view-tool view-magnifier';
  label.title = 'Pixel magnifier: draw fewer pixels and show each as a block, to see one-pixel effects';
  const caption = document.createElement('span');
  caption.textContent = 'Pixels';
  const select = document.createElement('select');
  select.setAttribute('aria-label', 'Pixel magnifier: screen pixels per drawn pixel');
  for (const n of MAGNIFICATIONS) select.append(Object.assign(document.createElement('option'), { value: String(n), textContent: n === 1 ? '×1' : `×${n}` }));
  label.append(caption, select);

  // Only the toolbar's choice is kept for the tab: a page's (a demo's magnification) is the demo's.
  const apply = (n: Magnification, notify: boolean, keep: boolean) => {
    const changed = n !== factor;
    if (keep) writeSession(STORE_KEY, n);
    factor = n;
    select.value = String(n);
    renderer.setPixelRatio(basePixelRatio / n);
    canvas.style.imageRendering = n > 1 ? 'pixelated' : '';
    canvas.classList.toggle('view-magnified', n > 1);
    if (!changed) return;
    resized();
    if (notify) for (const l of listeners) l(n);
  };
  const parse = (value: unknown): Magnification | null => (MAGNIFICATIONS as readonly number[]).includes(Number(value)) ? (Number(value) as Magnification) : null;

  select.addEventListener('change', () => apply(parse(select.value) ?? 1, true, true));
  // Storage is anyone's to edit: only a number is a kept choice (`[8]` or `"8"` would coerce).
  const stored = readSession(STORE_KEY);
  const kept = typeof stored === 'number' ? parse(stored) : null;
  if (kept && kept > 1) apply(kept, false, false);

  return {
    get factor() {
      return factor;
    },
    set(n) {
      const f = parse(n);
      if (f === null) throw new RangeError(`magnifier: factor ${String(n)} is not one of ${MAGNIFICATIONS.join(', ')}`);
      apply(f, true, false);
    },
    onChange(cb) {
      listeners.add(cb);
      return () => listeners.delete(cb);
    },
    control: label,
  };
}
