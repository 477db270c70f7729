import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'procedural',
  title: 'Procedural',
  order: 3,
  description: 'Stripes, checker, grid, dots and rings that stay anti-aliased magnified and minified: step, blur, fwidth, the exact box average and supersampling, side by side, with the error against the ground truth. Drag (or arrow keys) to orbit, wheel or + / − to zoom; drag the divider to compare.',
  view: { antialias: false },
};
