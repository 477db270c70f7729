import { PATTERN_SCHEMA } from '../../../index';
import { addSchemaControls, createPanel, type SchemaControls } from '../../core/controls';
import type { PageContext } from '../../core/page';
import type { PageState } from '../../core/pageState';
import { NO_PANEL_CONTROL, PROCEDURAL_PAGE_SCHEMA } from './state';

// The lighting model's folders only matter when lit; out of the way at first.
const CLOSED_FOLDERS = ['Material', 'Model', 'Lights'];

/**
 * The Procedural page's panel: its own settings, then PatternMaterial's. Controls that do
 * nothing in the current state are hidden (blur width in the unit not in use, the heat map's
 * opacity without the overlay, the lecture's shader for patterns other than stripes).
 */
export function createProceduralPanel(ctx: PageContext, states: { page: PageState; mat: PageState }, apply: () => void) {
  const gui = createPanel(ctx.panel, 'Procedural textures');
  const page: SchemaControls = addSchemaControls(gui, PROCEDURAL_PAGE_SCHEMA, states.page.values, states.page.control(apply), { skip: NO_PANEL_CONTROL });
  const mat: SchemaControls = addSchemaControls(gui, PATTERN_SCHEMA, states.mat.values, states.mat.control(apply));
  for (const group of CLOSED_FOLDERS) mat.folders.get(group)?.close();
  return {
    page,
    /** Shows the controls that matter for these values. */
    relevance(): void {
      const p = states.page.values;
      const m = states.mat.values;
      const blurs = m.antialias === 'blur' || p.compare === 'blur';
      const pixels = p.blurUnit === 'pixels';
      page.controllers.blurUnit?.show(blurs);
      page.controllers.blurPixels?.show(blurs && pixels);
      mat.controllers.blur?.show(blurs && !pixels);
      page.controllers.overlayOpacity?.show(p.overlay === 'error');
      page.controllers.shader?.show(m.pattern === 'stripes');
      mat.controllers.samples?.show(m.antialias === 'supersample' || p.compare === 'supersample');
    },
    dispose: () => gui.destroy(),
  };
}
