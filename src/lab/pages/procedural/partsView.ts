import type { PerspectiveCamera, WebGLRenderer } from 'three';
import type { SplitView } from '../../core/splitView';
import type { Part } from './materials';

/**
 * Draws the page's parts: one view, two on either side of the split view's divider (or side
 * by side), or several fixed strips (the lecture's blur widths), each with its label.
 */
export function createPartsView(host: HTMLElement, split: SplitView) {
  const labels: HTMLElement[] = [];
  const stripLabels = (texts: string[]) => {
    while (labels.length < texts.length) {
      const l = Object.assign(document.createElement('div'), { className: 'split-label procedural-strip-label' });
      host.append(l);
      labels.push(l);
    }
    labels.forEach((l, i) => {
      l.style.display = i < texts.length ? '' : 'none';
      l.textContent = texts[i] ?? '';
      l.style.left = `${((i + 0.5) / texts.length) * 100}%`;
    });
  };

  return {
    /** Shows the labels of these parts (call when they change). */
    setParts(parts: readonly Part[]): void {
      const strips = parts.length > 2;
      split.setEnabled(parts.length === 2);
      split.setLabels(strips ? '' : (parts[0]?.label ?? ''), parts[1]?.label ?? '');
      stripLabels(strips ? parts.map((p) => p.label) : []);
      if (strips) host.dataset.strips = String(parts.length);
      else delete host.dataset.strips;
    },
    /** Draws every part with `draw(part index)`, scissored to its place. */
    render(r: WebGLRenderer, count: number, draw: (index: number) => void, camera: PerspectiveCamera): void {
      if (count <= 2) {
        split.render(r, () => draw(0), () => draw(1), camera);
        return;
      }
      const w = host.clientWidth;
      const h = host.clientHeight;
      r.setScissorTest(true);
      r.setViewport(0, 0, w, h);
      for (let i = 0; i < count; i++) {
        const x0 = Math.round((i * w) / count);
        r.setScissor(x0, 0, Math.round(((i + 1) * w) / count) - x0, h);
        draw(i);
      }
      r.setScissorTest(false);
    },
    dispose(): void {
      labels.forEach((l) => l.remove());
      delete host.dataset.strips;
    },
  };
}
