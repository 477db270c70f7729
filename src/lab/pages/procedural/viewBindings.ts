import type { SchemaControls } from '../../core/controls';
import type { ZoomValue } from '../../core/cameraZoom';
import type { PageState } from '../../core/pageState';
import type { Viewport } from '../../core/viewport';

/**
 * The view's own controls as the page's settings. The wheel, the + / − keys and Reset view
 * drive `zoom` (the panel's control shows it); the toolbar's pixel magnifier is `pixelSize`:
 * a demo's or the URL's is applied (a demo without one is unmagnified), otherwise the choice
 * kept for the tab is written back.
 */
export function bindViewControls(o: { page: PageState; view: Viewport; zoom: ZoomValue; controls: SchemaControls; apply: () => void; given: boolean; magnified: () => void }): void {
  const { page, view } = o;
  o.zoom.onChange((z) => {
    if (!page.set('zoom', Math.round(z * 100) / 100)) return;
    o.controls.set('zoom', page.values.zoom);
    o.apply();
    page.save();
  });
  if (o.given) view.magnifier.set(Number(page.values.pixelSize));
  else page.set('pixelSize', String(view.magnifier.factor));
  view.magnifier.onChange((n) => {
    if (page.set('pixelSize', String(n))) page.save();
    o.magnified();
  });
}
