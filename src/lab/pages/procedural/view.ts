import type { PageContext, Preset } from '../../core/page';
import { createOrbitCamera } from '../../core/orbitCamera';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { ErrorHeatmap } from './heatmap';
import { createErrorLegend } from './legend';
import { createPartsView } from './partsView';

/**
 * The Procedural page's view: a canvas without MSAA (the page is about what a shader does with
 * one sample per pixel), its camera (zoom as a value the page applies), the parts and their
 * divider in the demo's layout, the error heat map with its legend, and the overlay note.
 */
export function createProceduralView(ctx: PageContext, preset: Preset | undefined) {
  const view = createViewport(ctx.viewport, { antialias: false });
  const split = createSplitView(ctx.viewport);
  const parts = createPartsView(ctx.viewport, split);
  const heatmap = new ErrorHeatmap();
  const legend = createErrorLegend(ctx.viewport, heatmap.maxError);
  const note = Object.assign(document.createElement('div'), { className: 'lab-overlay-note' });
  ctx.viewport.append(note);
  const { camera, orbit, zoom } = createOrbitCamera(view, { near: 0.01, fresh: preset?.ownCamera, zoom: { mode: 'value', min: -5, max: 5 } });
  split.setLayout(preset?.layout ?? 'split', { camera, target: orbit.target });
  return {
    view,
    split,
    parts,
    heatmap,
    legend,
    note,
    camera,
    orbit,
    zoom,
    dispose(): void {
      note.remove();
      for (const d of [orbit, parts, split, heatmap, legend, view]) d.dispose();
    },
  };
}
