import { LIGHTING_SCHEMA } from './lighting';
import type { Schema } from './schema';

/**
 * Sampler options. In three.js the filters, wrap modes and anisotropy belong to the
 * THREE.Texture, and a material never changes a texture it was given. So these default
 * to 'map' (0 for anisotropy): sample the map exactly as it is configured. Any other
 * value makes the material sample through its own copy of the map that shares the
 * image (same Source, so the same pixels, offset/repeat/rotation included) but has
 * that sampler setting; the map you passed is never modified.
 */
export const TEXTURE_SAMPLER_SCHEMA = {
  magFilter: {
    type: 'enum',
    values: ['map', 'nearest', 'linear'],
    default: 'map',
    group: 'Sampler',
    label: 'magnification filter',
    doc: "Magnification (a texel covers several pixels): 'nearest' shows the texels as squares, 'linear' blends the 4 nearest. 'map': the map's own setting.",
  },
  minFilter: {
    type: 'enum',
    values: ['map', 'nearest', 'linear', 'nearestMipmapNearest', 'nearestMipmapLinear', 'linearMipmapNearest', 'linearMipmapLinear'],
    default: 'map',
    group: 'Sampler',
    label: 'minification filter',
    doc: "Minification (many texels per pixel). 'nearest'/'linear' read level 0 only (aliasing); '…Mipmap…' read the mip-maps: first word how to sample in a level, last how to pick levels (one level, or blend two: trilinear). 'map': the map's own setting.",
  },
  wrap: {
    type: 'enum',
    values: ['map', 'clamp', 'repeat', 'mirror'],
    default: 'map',
    group: 'Sampler',
    label: 'wrap mode',
    doc: "Outside uv 0..1 (both axes): 'clamp' repeats the edge texels, 'repeat' tiles, 'mirror' tiles flipping every other copy. 'map': the map's own wrapS/wrapT.",
  },
  anisotropy: {
    type: 'number',
    default: 0,
    min: 0,
    max: 16,
    integer: true,
    ui: { min: 0, max: 16, step: 1 },
    group: 'Sampler',
    label: 'anisotropy',
    doc: 'Anisotropic filtering samples (1 = off). 0: the map\'s own. three clamps it to the device\'s maximum and applies it only with a "…MipmapLinear" min filter and a non-nearest mag filter.',
  },
} as const satisfies Schema;

export const TEXTURE_SCHEMA = {
  map: {
    type: 'texture',
    default: null,
    program: true,
    group: 'Texture',
    label: 'image (map)',
    doc: "The image. sRGB maps (colorSpace SRGBColorSpace) are decoded to linear by the hardware; data maps (NoColorSpace) are used as they are. Its offset/repeat/rotation (texture.matrix) apply.",
  },
  ...TEXTURE_SAMPLER_SCHEMA,
  lod: {
    type: 'enum',
    values: ['auto', 'level', 'grad'],
    default: 'auto',
    program: true,
    group: 'Level of detail',
    label: 'level of detail',
    doc: "How the mip level is chosen. 'auto': by the hardware from the derivatives, plus bias (texture(map, uv, bias)). 'level': the given level everywhere (textureLod). 'grad': from the derivatives scaled by gradScale (textureGrad).",
  },
  bias: {
    type: 'number',
    default: 0,
    min: -16,
    max: 16,
    ui: { min: -4, max: 4, step: 0.05 },
    group: 'Level of detail',
    label: 'LOD bias',
    doc: "'auto': added to the level the hardware picks; +1 is one level blurrier, −1 one sharper. The device clamps it to its MAX_TEXTURE_LOD_BIAS.",
  },
  level: {
    type: 'number',
    default: 0,
    min: 0,
    max: 16,
    ui: { min: 0, max: 10, step: 0.05 },
    group: 'Level of detail',
    label: 'mip level',
    symbol: 'λ',
    doc: "'level': the mip level read everywhere (0 = full resolution); fractions blend two levels with a …MipmapLinear min filter.",
  },
  gradScale: {
    type: 'number',
    default: 1,
    min: 0,
    exclusiveMin: true,
    max: 256,
    ui: { min: 0.125, max: 8, step: 0.005 },
    group: 'Level of detail',
    label: 'gradient scale',
    doc: "'grad': multiplies the uv derivatives given to textureGrad; 2 is one level coarser, ½ one finer.",
  },
  display: {
    type: 'enum',
    values: ['map', 'mipColors', 'level'],
    default: 'map',
    program: true,
    group: 'Display',
    label: 'display',
    doc: "'map': the texture. 'mipColors': the same sampling on a texture of the map's size whose every mip level has its own colour, so you see which level the hardware picked. 'level': a heat map of the level estimated in the shader from the derivatives (same colours).",
  },
  lit: {
    type: 'boolean',
    default: false,
    program: true,
    group: 'Display',
    label: 'lit by the model',
    doc: 'Use the texture as the diffuse and ambient colour of the lighting model (c_d and c_a multiplied by it); off: the texture colour as it is.',
  },
  displacementMap: {
    type: 'texture',
    default: null,
    program: true,
    group: 'Displacement',
    label: 'height map',
    doc: 'A height map read in the vertex shader (red channel) that moves each vertex along its normal. Read with textureLod at displacementLevel: the vertex shader has no derivatives. Lighting normals are not changed.',
  },
  displacementScale: {
    type: 'number',
    default: 1,
    ui: { min: -2, max: 2, step: 0.01 },
    group: 'Displacement',
    label: 'displacement scale',
    doc: 'Object-space distance for a height of 1.',
  },
  displacementLevel: {
    type: 'number',
    default: 0,
    min: 0,
    max: 16,
    ui: { min: 0, max: 8, step: 0.05 },
    group: 'Displacement',
    label: 'height map level',
    doc: 'The mip level the vertex shader reads the height map at (0 = full detail; higher = smoother surface).',
  },
  ...LIGHTING_SCHEMA,
} as const satisfies Schema;
