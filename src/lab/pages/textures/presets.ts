import type { Preset } from '../../core/page';

// The lecture's texture demos and a few more starting points. States are URL entries.
export const presets: Preset[] = [
  {
    id: 'no-filtering',
    title: 'No filtering',
    description: 'Nearest texel, no mip-maps: blocky texels in front, shimmering noise at the back where many texels fall in one pixel.',
    state: { image: 'checkerboard', repeat: '8', compare: 'off', 'm.magFilter': 'nearest', 'm.minFilter': 'nearest' },
  },
  {
    id: 'filtering',
    title: 'Filtering',
    description: 'Bilinear magnification, trilinear mip-mapping and 16× anisotropy: smooth in front, calm grey (the mean) at the back.',
    state: { image: 'checkerboard', repeat: '8', compare: 'off', 'm.magFilter': 'linear', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16' },
  },
  {
    id: 'no-filtering-vs-filtering',
    title: 'No filtering | filtering',
    description: "The lecture's two pictures side by side: left nearest without mip-maps, right trilinear with anisotropy. Drag the divider.",
    state: { image: 'checkerboard', repeat: '8', compare: 'no filtering', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16' },
  },
  {
    id: 'bias',
    title: 'Bias: texture(tex, uv, bias)',
    description: 'A bias of +1.5 reads 1.5 levels coarser than the hardware picked (blurrier); slide it negative to sharpen until it aliases. Left: the levels read.',
    state: { image: 'photo', repeat: '6', compare: 'mip colours', 'm.bias': '1.5', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '1' },
  },
  {
    id: 'mip-colours',
    title: 'Which level? Mip colours',
    description: 'Every mip level painted its own colour: red is level 0, then orange, yellow, green… The bands show where the hardware moved to a coarser level. Raise anisotropy and watch it keep finer levels.',
    state: { image: 'photo', compare: 'off', 'm.display': 'mipColors', 'm.minFilter': 'linearMipmapNearest', 'm.anisotropy': '1' },
  },
  {
    id: 'heat-map',
    title: 'Level heat map (derivatives)',
    description: 'λ = log2 of the pixel footprint in texels, computed in the shader from dFdx/dFdy (WebGL2 has no textureQueryLod), next to the levels the hardware really read.',
    state: { image: 'photo', compare: 'mip colours', 'm.display': 'level', 'm.minFilter': 'linearMipmapNearest', 'm.anisotropy': '1' },
  },
  {
    id: 'explicit-level',
    title: "Explicit level (lod 'level')",
    description: 'textureLod reads level 3 everywhere: no automatic choice, so the front is blurry and the back still aliases.',
    state: { image: 'photo', compare: 'no filtering', 'm.lod': 'level', 'm.level': '3', 'm.minFilter': 'linearMipmapLinear' },
  },
  {
    id: 'wrap',
    title: 'Wrap modes',
    description: "The UV grid with uv running outside 0..1: 'mirror' flips every other copy; try 'clamp' (edge texels smeared) and 'repeat'.",
    state: { image: 'uv grid', probe: 'sphere', repeat: '2.5', offset: '-0.75', compare: 'off', 'm.wrap': 'mirror' },
  },
  {
    id: 'height-map',
    title: 'Vertex shader: a height map',
    description: 'The vertex shader reads a height map with textureLod at an explicit level (it has no derivatives) and moves each vertex along its normal. Raise displacementLevel to smooth the hills.',
    state: { probe: 'height map', image: 'uv grid', repeat: '1', compare: 'off', 'm.displacementScale': '0.6', 'm.lit': 'true' },
  },
  {
    id: 'baked',
    title: 'Procedural baked to mip-maps',
    description: 'A PatternMaterial checker baked by bakePattern: every level the exact box average, so the hardware filters it. Left: the same texture unfiltered.',
    state: { image: 'baked pattern', bakedPattern: 'checker', bakedFrequency: '16', repeat: '8', compare: 'no filtering', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16' },
  },
];
