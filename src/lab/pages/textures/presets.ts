import type { ClaimRect, Preset } from '../../core/page';

// Regions of the canvas (fractions). The plane is a floor at a grazing angle: its far edge,
// the horizon, at about 0.34 of the height; the far band is minified, the bottom magnified.
const PLANE: ClaimRect = [0.05, 0.38, 0.95, 1];
const FAR: ClaimRect = [0.1, 0.345, 0.9, 0.42];
const FAR_LEFT: ClaimRect = [0.08, 0.345, 0.46, 0.42];
const FAR_RIGHT: ClaimRect = [0.54, 0.345, 0.92, 0.42];
const LEFT_PLANE: ClaimRect = [0.05, 0.38, 0.47, 1];
const LEVEL_LEFT: ClaimRect = [0.1, 0.37, 0.45, 0.7];
const LEVEL_RIGHT: ClaimRect = [0.55, 0.37, 0.9, 0.7];
// Mid-distance, where neither level 0 (the floor) nor the last level caps a shift of the level.
const MID_LEFT: ClaimRect = [0.1, 0.4, 0.45, 0.55];
const MID_RIGHT_MIRRORED = { rect: [0.55, 0.4, 0.9, 0.55], mirror: true } as const;
const SPHERE: ClaimRect = [0.4, 0.25, 0.6, 0.75];
const NEAREST = { 'm.magFilter': 'nearest', 'm.minFilter': 'nearest', 'm.anisotropy': '1' };
const FILTERED = { 'm.magFilter': 'linear', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16' };

// The lecture's texture demos and a few more starting points. States are URL entries.
export const presets: Preset[] = [
  {
    id: 'no-filtering',
    title: 'No filtering',
    description: 'Nearest texel, no mip-maps, the checkerboard repeated 32 times: hard texel edges in front, shimmering noise at the back where many texels fall in one pixel.',
    state: { image: 'checkerboard', repeat: '32', compare: 'off', 'm.magFilter': 'nearest', 'm.minFilter': 'nearest' },
    // The shimmering noise: the far band varies where the filtered picture is calm.
    claim: { kind: 'regionCalmer', a: { rect: FAR, with: FILTERED }, b: FAR, by: 30 },
  },
  {
    id: 'filtering',
    title: 'Filtering',
    description: 'Bilinear magnification, trilinear mip-mapping and 16× anisotropy, the checkerboard repeated 32 times: smooth in front, calm grey (the mean) at the back.',
    state: { image: 'checkerboard', repeat: '32', compare: 'off', 'm.magFilter': 'linear', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16' },
    claim: { kind: 'regionCalmer', a: FAR, b: { rect: FAR, with: NEAREST }, by: 30 },
  },
  {
    id: 'no-filtering-vs-filtering',
    title: 'No filtering | filtering',
    description: "The lecture's two pictures side by side: left nearest without mip-maps, right trilinear with anisotropy, the checkerboard repeated 32 times — noise at the back on the left, calm grey on the right. Drag the divider.",
    state: { image: 'checkerboard', repeat: '32', compare: 'no filtering', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16' },
    claim: { kind: 'regionCalmer', a: FAR_RIGHT, b: FAR_LEFT, by: 30 },
  },
  {
    id: 'bias',
    title: 'Bias: texture(tex, uv, bias)',
    description: 'A bias of +1.5 reads 1.5 levels coarser than the hardware picked (blurrier); slide it negative to sharpen until it aliases. Left: the levels read.',
    state: { image: 'photo', repeat: '6', compare: 'mip colours', 'm.bias': '1.5', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '1' },
    // The levels read with bias 0 are finer than with +1.5 (less at the front, where level 0 is the floor).
    claim: { kind: 'finerLevels', a: { rect: LEFT_PLANE, with: { 'm.bias': '0' } }, b: LEFT_PLANE, by: 1 },
  },
  {
    id: 'bias-vs-no-bias',
    title: 'LOD bias against no bias',
    description:
      'Right, texture(tex, uv, bias) with bias +1.5: the hardware reads 1.5 levels coarser than it picks (blurrier); left, the same without a bias. Turn the display to mipColors to see the levels themselves.',
    state: { image: 'photo', repeat: '6', compare: 'no bias', 'm.bias': '1.5', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '1' },
    // In mip colours, the right half reads levels 1.5 higher than the (mirrored) left, where no level bound caps them.
    claim: {
      kind: 'levelShift',
      a: { rect: MID_LEFT, with: { 'm.display': 'mipColors' } },
      b: { ...MID_RIGHT_MIRRORED, with: { 'm.display': 'mipColors' } },
      by: 1.5,
      within: 0.2,
    },
  },
  {
    id: 'mip-colours',
    title: 'Which level? Mip colours',
    description:
      'Every mip level painted its own colour: red is level 0, then orange, yellow, green… (trilinear: neighbours blend), so the colour says which level the hardware read. Raise anisotropy and watch it keep finer levels: at 16 the far floor turns back to red and orange (three applies anisotropy only with a …MipmapLinear min filter, as here).',
    state: { image: 'photo', compare: 'off', 'm.display': 'mipColors', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '1' },
    claim: { kind: 'finerLevels', a: { rect: FAR, with: { 'm.anisotropy': '16' } }, b: FAR, by: 2 },
  },
  {
    id: 'heat-map',
    title: 'Level heat map (derivatives)',
    description: 'λ = log2 of the pixel footprint in texels, computed in the shader from dFdx/dFdy (WebGL2 has no textureQueryLod), next to the levels the hardware really read.',
    state: { image: 'photo', compare: 'mip colours', 'm.display': 'level', 'm.minFilter': 'linearMipmapNearest', 'm.anisotropy': '1' },
    // The two halves (mirror images of one floor) read the same levels.
    claim: { kind: 'levelsMatch', a: LEVEL_LEFT, b: LEVEL_RIGHT, within: 0.25 },
  },
  {
    id: 'explicit-level',
    title: "Explicit level (lod 'level')",
    description: 'textureLod reads level 3 everywhere: no automatic choice, so the front is blurry and the back still aliases.',
    state: { image: 'photo', compare: 'no filtering', 'm.lod': 'level', 'm.level': '3', 'm.minFilter': 'linearMipmapLinear' },
    claim: { kind: 'meanLevel', region: { rect: PLANE, with: { 'm.display': 'mipColors', compare: 'off' } }, min: 2.9, max: 3.1 },
  },
  {
    id: 'wrap',
    title: 'Wrap modes',
    description: "The UV grid with uv running outside 0..1: 'mirror' flips every other copy; try 'clamp' (edge texels smeared) and 'repeat'.",
    state: { image: 'uv grid', probe: 'sphere', repeat: '2.5', offset: '-0.75', compare: 'off', 'm.wrap': 'mirror' },
    claim: { kind: 'regionsDiffer', a: SPHERE, b: { rect: SPHERE, with: { 'm.wrap': 'repeat' } }, rmse: 40 },
  },
  {
    id: 'height-map',
    title: 'Vertex shader: a height map',
    description: 'The vertex shader reads a height map with textureLod at an explicit level (it has no derivatives) and moves each vertex along its normal. Raise displacementLevel to smooth the hills.',
    state: { probe: 'height map', image: 'uv grid', repeat: '1', compare: 'off', 'm.displacementScale': '0.6', 'm.lit': 'true' },
    claim: { kind: 'regionsDiffer', a: [0, 0, 1, 1], b: { rect: [0, 0, 1, 1], with: { 'm.displacementScale': '0' } }, rmse: 15 },
  },
  {
    id: 'baked',
    title: 'Procedural baked to mip-maps',
    description: 'A PatternMaterial checker baked by bakePattern: every level the exact box average, so the hardware filters it. Left: the same texture unfiltered.',
    state: { image: 'baked pattern', bakedPattern: 'checker', bakedFrequency: '16', repeat: '8', compare: 'no filtering', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16' },
    claim: { kind: 'regionCalmer', a: FAR_RIGHT, b: FAR_LEFT, by: 15 },
  },
];
