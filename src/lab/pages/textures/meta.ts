import type { PageMeta } from '../../core/page';

/** What the navigation shows of this page before its code (index.ts, a chunk of its own) is loaded. */
export const meta: PageMeta = {
  id: 'textures',
  title: 'Textures',
  order: 2,
  description: 'Image textures as the lecture explains them: the texture object carries the image, its mip-maps and the sampling parameters; the fragment shader knows how far the next pixel is and picks the level; a bias shifts it. Drag to orbit, drag the divider to compare, drop an image of yours on the view.',
  view: { antialias: true },
};
