import type { Schema } from '../../../params/schema';
import { RENDERER_OPTION } from '../../core/rendererSwitch';

/** The Textures page's own settings; the material's options come from TEXTURE_SCHEMA (URL prefix 'm.'). */
export const TEXTURES_PAGE_SCHEMA = {
  image: {
    type: 'enum',
    values: ['photo', 'checkerboard', 'uv grid', 'zone plate', 'siemens star', 'baked pattern', 'your image'],
    default: 'checkerboard',
    group: 'Scene',
    label: 'image',
    doc: "The texture: a natural photograph (Poly Haven, CC0), generated test images, a procedural pattern baked to mip-maps, or an image of yours (drop it on the view or use 'Load image…').",
  },
  probe: {
    type: 'enum',
    values: ['plane', 'sphere', 'height map'],
    default: 'plane',
    group: 'Scene',
    label: 'probe',
    doc: "'plane': a floor at a grazing angle (minification at the back, magnification in front). 'sphere': the test probe. 'height map': a plane displaced in the vertex shader (see Displacement).",
  },
  repeat: { type: 'number', default: 6, min: 0.25, max: 64, ui: { min: 0.25, max: 32, step: 0.25 }, group: 'Scene', label: 'repeat', doc: 'How many times the image tiles across the surface (texture.repeat).' },
  offset: { type: 'number', default: 0, min: -4, max: 4, ui: { min: -2, max: 2, step: 0.01 }, group: 'Scene', label: 'offset', doc: 'Shifts the image (texture.offset); with repeat, shows uv outside 0..1 for the wrap modes.' },
  rotation: { type: 'number', default: 0, min: -3.1416, max: 3.1416, ui: { min: -3.1416, max: 3.1416, step: 0.01 }, group: 'Scene', label: 'rotation', doc: 'Rotates the image about its centre (texture.rotation, radians).' },
  compare: {
    type: 'enum',
    values: ['off', 'no filtering', 'no bias', 'mip colours', 'level heat map'],
    default: 'no filtering',
    group: 'Compare',
    label: 'left of the divider',
    doc: "Left of the divider: 'no filtering' (nearest, no mip-maps: the lecture's left image), 'no bias' (the same with LOD bias 0), the mip colours or the heat map with the same settings; right: the material as set.",
  },
  bakedPattern: {
    type: 'enum',
    values: ['stripes', 'checker', 'grid', 'dots', 'rings'],
    default: 'checker',
    group: 'Scene',
    label: 'baked pattern',
    doc: "'baked pattern': which PatternMaterial pattern bakePattern turns into a mip-mapped texture.",
  },
  bakedFrequency: { type: 'number', default: 8, min: 1, max: 64, integer: true, ui: { min: 1, max: 64, step: 1 }, group: 'Scene', label: 'baked periods', doc: "'baked pattern': periods across the texture (checker: even, so it tiles)." },
  ...RENDERER_OPTION,
} as const satisfies Schema;
