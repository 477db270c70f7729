import type { Schema } from '../../../params/schema';

/** How the shader chooses between its big and its small path (the lecture's "Thinking About Shaders"). */
export const BRANCH_VARIANTS = ['if on a pixel value', 'built-ins (step, mix)', 'if on a uniform'] as const;
export type BranchVariant = (typeof BRANCH_VARIANTS)[number];

/** The Branches page's settings. */
export const BRANCHES_PAGE_SCHEMA = {
  variant: {
    type: 'enum',
    values: BRANCH_VARIANTS,
    default: 'if on a pixel value',
    group: 'Shader',
    label: 'how the path is chosen',
    doc: "if on a pixel value: if (x > .5) { big } else { small }, x per pixel. built-ins: mix(small, big, step(.5, x)), both computed everywhere. if on a uniform: the condition is the same for every pixel, so every pixel takes one path.",
  },
  condition: {
    type: 'enum',
    values: ['halves', 'every other pixel'],
    default: 'halves',
    group: 'Shader',
    label: 'where x > .5',
    doc: 'halves: the right half takes the big path (neighbouring pixels agree, except at the edge). every other pixel: a checkerboard of single pixels, so every group of pixels run together disagrees.',
  },
  big: { type: 'boolean', default: true, group: 'Shader', label: 'uniform condition true', doc: "The uniform's value for 'if on a uniform': true, every pixel takes the big path; false, the small one." },
  work: { type: 'number', integer: true, default: 48, min: 1, max: 512, ui: { min: 1, max: 256, step: 1 }, group: 'Shader', label: 'big path: loop iterations', doc: 'How much the big path computes (iterations of a cosine palette).' },
} as const satisfies Schema;
