import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'lighting',
  title: 'Lighting',
  order: 1,
  description: 'The classic local lighting model — emissive + ambient + diffuse + specular — on the sphere test probe, next to three.js’s MeshPhongMaterial under the same lights (three divides by π, normalises its specular and has no ambient colour of its own: ours with brdf ‘three’ is its maths). Side by side on the sphere; View › layout also splits one picture with a divider, or adds a second camera. Drag to orbit.',
  view: { antialias: true },
};
