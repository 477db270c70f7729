import { LIGHTING_SCHEMA } from './lighting';
import type { Schema } from './schema';
import { ANTIALIAS_MODES, PATTERN_NAMES } from '../reference/pattern/names';

/** PatternMaterial's options: the pattern, its anti-aliasing, then the lighting model's (used when lit). */
export const PATTERN_SCHEMA = {
  pattern: {
    type: 'enum',
    values: PATTERN_NAMES,
    default: 'stripes',
    program: true,
    group: 'Pattern',
    label: 'pattern',
    doc: "stripes: color1 where fract(u·f) < width (the lecture's); checker; grid lines; dots (discs); rings around uv (½, ½).",
  },
  color1: { type: 'color', default: '#f2b233', group: 'Pattern', label: 'stripe colour', symbol: 'c_1', doc: 'Colour of the stripes, lines, dots, rings and even checker squares.' },
  color2: { type: 'color', default: '#1f3a66', group: 'Pattern', label: 'background colour', symbol: 'c_2', doc: 'Background colour.' },
  frequency: {
    type: 'number',
    default: 10,
    min: 0,
    exclusiveMin: true,
    ui: { min: 1, max: 200, step: 0.5 },
    group: 'Pattern',
    label: 'frequency',
    symbol: 'f',
    doc: 'Periods per unit of uv (> 0).',
  },
  width: {
    type: 'number',
    default: 0.5,
    min: 0,
    max: 1,
    ui: { min: 0, max: 1, step: 0.01 },
    group: 'Pattern',
    label: 'stripe width',
    symbol: 'sw',
    doc: 'Fraction of each period in color1 (dots: the disc diameter; checker ignores it).',
  },
  antialias: {
    type: 'enum',
    values: ANTIALIAS_MODES,
    default: 'box',
    program: true,
    group: 'Anti-aliasing',
    label: 'anti-aliasing',
    doc: "'none': step; 'blur': smoothstep of fixed width; 'fwidth': one pixel wide from derivatives; 'box': exact footprint average; 'supersample': N×N samples.",
  },
  blur: {
    type: 'number',
    default: 0.03,
    min: 0,
    max: 0.5,
    ui: { min: 0, max: 0.5, step: 0.005 },
    group: 'Anti-aliasing',
    label: 'blur half-width',
    symbol: 'blur',
    doc: "'blur': half-width of each edge's smoothstep, in fractions of a period (both edges).",
  },
  samples: {
    type: 'number',
    default: 4,
    min: 1,
    max: 8,
    integer: true,
    ui: { min: 1, max: 8, step: 1 },
    group: 'Anti-aliasing',
    label: 'samples per axis',
    symbol: 'N',
    doc: "'supersample': N×N samples over the pixel footprint.",
  },
  lit: {
    type: 'boolean',
    default: false,
    program: true,
    group: 'Pattern',
    label: 'lit by the model',
    doc: 'Use the filtered pattern as the diffuse (and ambient) colour of the lighting model.',
  },
  ...LIGHTING_SCHEMA,
} as const satisfies Schema;

/** The ground truth's options: the pattern's, and how densely each pixel's exact footprint is sampled. */
export const GROUND_TRUTH_SCHEMA = {
  pattern: PATTERN_SCHEMA.pattern,
  color1: PATTERN_SCHEMA.color1,
  color2: PATTERN_SCHEMA.color2,
  frequency: PATTERN_SCHEMA.frequency,
  width: PATTERN_SCHEMA.width,
  samples: {
    type: 'number',
    default: 16,
    min: 16,
    max: 64,
    integer: true,
    doc: 'N×N samples per pixel over its exact footprint (at least 16×16).',
  },
  jitter: {
    type: 'boolean',
    default: true,
    doc: 'Jitter each sample inside its stratum, so footprints of many periods average instead of aliasing.',
  },
} as const satisfies Schema;
