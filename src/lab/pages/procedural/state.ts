import type { Schema } from '../../../params/schema';

/** The Procedural page's own settings (the material's are PATTERN_SCHEMA, under the 'm.' prefix). */
export const PROCEDURAL_PAGE_SCHEMA = {
  probe: { type: 'enum', values: ['plane', 'sphere'], default: 'plane', group: 'View', doc: 'The test probe: a tilted plane (exact ground truth) or a sphere.' },
  zoom: {
    type: 'number',
    default: 0,
    min: -5,
    max: 5,
    ui: { min: -5, max: 5, step: 0.05 },
    group: 'View',
    doc: 'log2 magnification. Positive: the camera zooms in (magnification). Negative: the pattern is 2^|zoom| times finer, as seen from that much further (minification), the probe keeping its size.',
  },
  compare: {
    type: 'enum',
    values: ['off', 'none', 'blur', 'fwidth', 'box', 'supersample'],
    default: 'off',
    group: 'View',
    doc: 'Split view: the right of the divider in this anti-aliasing mode, the left in the material’s.',
  },
  overlay: {
    type: 'enum',
    values: ['off', 'error'],
    default: 'off',
    group: 'View',
    doc: 'error: per-pixel error against the ground truth (plane: 16×16 samples over the exact footprint; sphere: 8×8 supersampling), as a heatmap.',
  },
  pixelSize: {
    type: 'number',
    integer: true,
    default: 1,
    min: 1,
    max: 8,
    ui: { min: 1, max: 8, step: 1 },
    group: 'View',
    doc: 'A magnifier for one-pixel effects (jaggies, fwidth’s one-pixel edge): the shader runs once per n×n block of screen pixels, shown as blocks.',
  },
  spin: { type: 'boolean', default: false, group: 'View', doc: 'Slowly turn the probe (shows crawling and flicker).' },
} as const satisfies Schema;
