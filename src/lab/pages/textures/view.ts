import { Vector3, type Texture } from 'three';
import type { PageContext, Preset } from '../../core/page';
import { createOrbitCamera } from '../../core/orbitCamera';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { describeMaterial, LEFT_LABELS } from './compare';
import { createLevelLegend } from './legend';
import { VIEWS } from './probes';

// Orbit stays above the floors (from below they show nothing); round the sphere it is free.
const ABOVE_THE_FLOOR = Math.PI / 2 - 0.06;

/** The Textures page's view: canvas, camera, the divider in the demo's layout, the level legend and the overlay note. */
export function createTexturesView(ctx: PageContext, preset: Preset | undefined) {
  const view = createViewport(ctx.viewport);
  const split = createSplitView(ctx.viewport);
  const legend = createLevelLegend(ctx.viewport);
  const note = Object.assign(document.createElement('div'), { className: 'lab-overlay-note' });
  ctx.viewport.append(note);
  const { camera, orbit } = createOrbitCamera(view, { fov: 50, near: 0.05, far: 200, fresh: preset?.ownCamera });
  split.setLayout(preset?.layout ?? 'split', { camera, target: orbit.target });
  const deviceMax = view.renderer.capabilities.getMaxAnisotropy();
  return {
    view,
    split,
    legend,
    note,
    camera,
    orbit,
    deviceMax,
    /** The probe's own viewpoint (Reset view's home) and orbit limit. */
    home(probe: string): void {
      orbit.maxPolarAngle = probe === 'sphere' ? Math.PI : ABOVE_THE_FLOOR;
      orbit.setHome(new Vector3(...VIEWS[probe].position), new Vector3(...VIEWS[probe].target));
    },
    /** The halves' captions: with no comparison the left names the one view. */
    label(compare: string, m: Record<string, unknown>, right: Texture | null, left: Texture | null): void {
      split.setEnabled(compare !== 'off');
      const ours = describeMaterial(m, right, deviceMax);
      if (compare === 'off') split.setLabels(ours, '');
      else split.setLabels(compare === 'no bias' ? `no bias: ${describeMaterial({ ...m, bias: 0 }, left, deviceMax)}` : LEFT_LABELS[compare], ours);
    },
    dispose(): void {
      note.remove();
      for (const d of [orbit, split, legend, view]) d.dispose();
    },
  };
}
