import type { WebGLRenderer } from 'three';

export interface SplitView {
  /** Where the divider is, 0..1 of the width. */
  fraction: number;
  setLabels(left: string, right: string): void;
  setEnabled(on: boolean): void;
  /**
   * Draws the left of the divider with `left` and the right with `right` (scissored halves
   * of one canvas; each callback renders whatever it likes, e.g. the same scene with another material).
   */
  render(renderer: WebGLRenderer, left: () => void, right: () => void): void;
  dispose(): void;
}

/** Two renders compared on one canvas with a draggable divider, as in the lecture's side-by-side slides. */
export function createSplitView(host: HTMLElement): SplitView {
  const divider = document.createElement('div');
  divider.className = 'split-divider';
  divider.title = 'Drag to compare';
  const leftLabel = document.createElement('div');
  leftLabel.className = 'split-label split-label-left';
  const rightLabel = document.createElement('div');
  rightLabel.className = 'split-label split-label-right';
  host.append(divider, leftLabel, rightLabel);
  let enabled = true;
  const view: SplitView = {
    fraction: 0.5,
    setLabels(l, r) {
      leftLabel.textContent = l;
      rightLabel.textContent = r;
    },
    setEnabled(on) {
      enabled = on;
      divider.style.display = rightLabel.style.display = on ? '' : 'none';
    },
    render(renderer, left, right) {
      const w = host.clientWidth;
      const h = host.clientHeight;
      divider.style.left = `${view.fraction * 100}%`;
      const split = enabled ? Math.round(w * view.fraction) : w;
      renderer.setScissorTest(true);
      renderer.setViewport(0, 0, w, h);
      renderer.setScissor(0, 0, split, h);
      left();
      if (enabled) {
        renderer.setScissor(split, 0, w - split, h);
        right();
      }
      renderer.setScissorTest(false);
    },
    dispose() {
      divider.remove();
      leftLabel.remove();
      rightLabel.remove();
    },
  };
  let dragging = false;
  divider.addEventListener('pointerdown', (e) => {
    dragging = true;
    divider.setPointerCapture(e.pointerId);
    e.stopPropagation();
  });
  divider.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    const rect = host.getBoundingClientRect();
    view.fraction = Math.min(0.95, Math.max(0.05, (e.clientX - rect.left) / rect.width));
  });
  divider.addEventListener('pointerup', () => (dragging = false));
  return view;
}
