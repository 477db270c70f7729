import type { Schema } from '../../../params/schema';
import { RENDERER_OPTION } from '../../core/rendererSwitch';

/** The Procedural page's own settings (the material's are PATTERN_SCHEMA, under the 'm.' prefix). */
export const PROCEDURAL_PAGE_SCHEMA = {
  probe: {
    type: 'enum',
    values: ['plane', 'square', 'sphere'],
    default: 'plane',
    group: 'View',
    label: 'probe',
    doc: "'plane': a floor at a grazing angle (magnified in front, minified far away; exact ground truth). 'square': the lecture's square facing the camera, where one pixel is the same part of a period everywhere (exact ground truth too). 'sphere': the test probe.",
  },
  zoom: {
    type: 'number',
    default: 0,
    min: -5,
    max: 5,
    ui: { min: -5, max: 5, step: 0.05 },
    group: 'View',
    label: 'zoom (log₂)',
    doc: 'log2 magnification, the same value as the mouse wheel and the + / − keys on the view. Positive: the camera zooms in (magnification). Negative: the pattern is 2^|zoom| times finer, as seen from that much further (minification), the probe keeping its size.',
  },
  compare: {
    type: 'enum',
    values: ['off', 'none', 'blur', 'fwidth', 'box', 'supersample', 'blur 0 | 3 | 10 px'],
    default: 'off',
    group: 'Compare',
    label: 'right of the divider',
    doc: "The right of the divider in this anti-aliasing mode, the left in the material's. 'blur 0 | 3 | 10 px': the lecture's 'too much of a good thing?' slide, three strips blurred over 0, 3 and 10 pixels.",
  },
  shader: {
    type: 'enum',
    values: ['PatternMaterial', 'lecture'],
    default: 'PatternMaterial',
    group: 'Compare',
    label: 'left: shader',
    doc: "The left of the divider drawn by PatternMaterial, or by the lecture's stripes shader as written: step(sw, su), or in 'blur' smoothstep(sw − blur, sw + blur, su), which softens only the 0→1 edge (the lecture's \"this is one sided!\"). Stripes only, unlit, colours managed as PatternMaterial's so only the edges differ.",
  },
  blurUnit: {
    type: 'enum',
    values: ['pixels', 'period'],
    default: 'pixels',
    group: 'Compare',
    label: 'blur in',
    doc: "'pixels': the blur is the width of each edge in screen pixels (1 = fwidth's one-pixel edge), measured along u at the centre of the view (on the square, everywhere; on the plane, nearer edges are wider). 'period': the material's blur, half of each edge in fractions of a period, as the lecture's smoothstep(sw − blur, sw + blur, su).",
  },
  blurPixels: {
    type: 'number',
    default: 3,
    min: 0,
    max: 40,
    ui: { min: 0, max: 20, step: 0.5 },
    group: 'Compare',
    label: 'blur width',
    symbol: 'px',
    doc: "'blur' with blur in pixels: each edge's width on screen, in pixels (0: step).",
  },
  overlay: {
    type: 'enum',
    values: ['off', 'error'],
    default: 'off',
    group: 'Error',
    label: 'error overlay',
    doc: 'error: each pixel’s error against the ground truth (plane and square: 16×16 samples over the exact footprint; sphere: 8×8 supersampling) as a heat map over the picture, with its mean and 99th percentile.',
  },
  overlayOpacity: {
    type: 'number',
    default: 0.5,
    min: 0,
    max: 1,
    ui: { min: 0, max: 1, step: 0.05 },
    group: 'Error',
    label: 'heat map opacity',
    doc: 'How much of the heat map covers the picture: 0 the picture alone, 1 the heat map alone.',
  },
  pixelSize: {
    type: 'enum',
    values: ['1', '2', '4', '8'],
    default: '1',
    group: 'View',
    label: 'pixels',
    doc: 'The view’s pixel magnifier (“Pixels ×n” on its toolbar, which is this setting’s control): the shader runs once per n×n block of screen pixels, shown as blocks. Absent from the URL: the view keeps the tab’s choice.',
  },
  spin: { type: 'boolean', default: false, group: 'View', label: 'spin the probe', doc: 'Slowly turn the probe (shows crawling and flicker).' },
  ...RENDERER_OPTION,
} as const satisfies Schema;

/** Options with no panel control of their own (the view's toolbar is the magnifier's). */
export const NO_PANEL_CONTROL = ['pixelSize'] as const;
