import type { Texture } from 'three';
import { TEXTURE_SCHEMA } from '../../../index';
import { addSchemaControls, createPanel, type SchemaControls } from '../../core/controls';
import type { PageContext } from '../../core/page';
import type { PageState } from '../../core/pageState';
import { attachImageInput } from './fileInput';
import { TEXTURES_PAGE_SCHEMA } from './state';

// The lighting model's and the displacement's folders only matter on some probes: closed at first.
const CLOSED_FOLDERS = ['Material', 'Model', 'Lights', 'Displacement'];

/**
 * The Textures page's panel: the page's settings, a 'Load image…' button beside them (and
 * drop on the view), then the material's options. `onImage` receives a loaded user image.
 * Controls that do nothing in the current state are hidden (`relevance`).
 */
export function createTexturesPanel(
  ctx: PageContext,
  states: { page: PageState; mat: PageState },
  apply: () => void,
  onImage: (texture: Texture, name: string) => void,
): { pageControls: SchemaControls; relevance(): void; dispose(): void } {
  const gui = createPanel(ctx.panel, 'Textures');
  const onPage = states.page.control(() => {
    ctx.report([]);
    apply();
  });
  const pageControls = addSchemaControls(gui, TEXTURES_PAGE_SCHEMA, states.page.values, onPage);
  const input = attachImageInput(ctx.viewport, onImage, (message) => ctx.report([`${message} — the page keeps its current image.`]));
  const sceneFolder = gui.folders.find((f) => f._title === 'Scene') ?? gui;
  sceneFolder.add({ load: () => input.open() }, 'load').name('Load image… (or drop one)');
  const matControls = addSchemaControls(gui, TEXTURE_SCHEMA, states.mat.values, states.mat.control(apply));
  for (const f of gui.folders) if (CLOSED_FOLDERS.includes(f._title)) f.close();
  return {
    pageControls,
    /** Shows the controls that matter for the current values (no control that does nothing). */
    relevance(): void {
      const p = states.page.values;
      const m = states.mat.values;
      pageControls.controllers.bakedPattern?.show(p.image === 'baked pattern');
      pageControls.controllers.bakedFrequency?.show(p.image === 'baked pattern');
      matControls.controllers.bias?.show(m.lod === 'auto');
      matControls.controllers.level?.show(m.lod === 'level');
      matControls.controllers.gradScale?.show(m.lod === 'grad');
      matControls.folders.get('Displacement')?.show(p.probe === 'height map');
    },
    dispose() {
      input.dispose();
      gui.destroy();
    },
  };
}
