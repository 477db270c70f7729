import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'scene',
  title: 'Scene',
  order: 5,
  description: "The drop-in, demonstrated: glTF models (CC0, @pmndrs/assets) under three's five light kinds, with shadows and fog. Left, every mesh with three's MeshPhongMaterial; right, the same meshes converted to ours by convertToPhongModel. Add lights and watch the program counts.",
  view: { antialias: true },
};
