import type { Preset } from '../../core/page';

const FULL = [0, 0, 1, 1] as const;
// The moving lights stand still at their paths' start: the same picture on every mount, to compare.
const STILL = { 'lights.move': 'false' };

/** Starting points of the Scene page, as URL states, each with the claim its test checks on the page's pixels. */
export const presets: Preset[] = [
  {
    id: 'drop-in',
    title: 'The drop-in: three.js | ours',
    description: "Every mesh of a glTF scene with MeshPhongMaterial (left) and converted by toPhongModel with brdf 'three' (right): the two halves should match.",
    state: {},
    // the two halves are the same picture: three's full view against ours
    claim: { kind: 'regionsMatch', a: { rect: FULL, with: { view: 'three.js' } }, b: { rect: FULL, with: { view: 'PhongModelMaterial' } }, rmse: 1 },
  },
  {
    id: 'more-lights',
    title: 'Adding lights: no new program',
    description: 'Five lights added (two point, two spot, one directional, with shadows). Press + and − in Lights: each new light setup costs three programs, ours none.',
    state: { 'add.point': '2', 'add.spot': '2', 'add.dir': '1' },
    claim: { kind: 'regionsMatch', a: { rect: FULL, with: { view: 'three.js' } }, b: { rect: FULL, with: { view: 'PhongModelMaterial' } }, rmse: 1 },
  },
  {
    id: 'ours-only',
    title: 'Ours, full view',
    description: 'The whole scene with PhongModelMaterial: three’s five light kinds, shadows and fog.',
    state: { view: 'PhongModelMaterial' },
    claim: { kind: 'regionsMatch', a: FULL, b: { rect: FULL, with: { view: 'three.js' } }, rmse: 1 },
  },
  {
    id: 'as-loaded',
    title: 'Against the loader’s MeshStandardMaterial',
    description: 'Left: what GLTFLoader made (MeshStandardMaterial, physically based); right: ours, roughness and metalness turned into shininess and colours — close, not equal.',
    state: { three: 'as loaded' },
    claim: { kind: 'regionsDiffer', a: { rect: FULL, with: { view: 'three.js' } }, b: { rect: FULL, with: { view: 'PhongModelMaterial' } }, rmse: 5 },
  },
  {
    id: 'no-shadows-fog',
    title: 'Without shadows and fog',
    description: 'Shadow maps and fog off: the lights alone.',
    state: { shadows: 'false', fog: 'false' },
    claim: { kind: 'regionsDiffer', a: FULL, b: { rect: FULL, demo: 'drop-in' }, rmse: 5 },
  },
  {
    id: 'many-lights',
    title: 'Hundreds of moving lights',
    description:
      "300 coloured point lights of short range moving over the models, ours alone (three's MeshPhongMaterial would shade all 300 at every pixel). Turn on the light-count view: each pixel is painted by how many lights it evaluated — only those reaching its cluster.",
    state: { 'lights.count': '300', view: 'PhongModelMaterial' },
    // The light-count view paints something else than the shaded picture (two pictures: a third, without the lights, outlasts the test's time on SwiftShader).
    claim: { kind: 'regionsDiffer', a: { rect: FULL, with: { ...STILL, debugView: 'lightCount' } }, b: { rect: FULL, with: STILL }, rmse: 20 },
  },
  {
    id: 'many-lights-three',
    title: 'Many moving lights: three.js | ours',
    description: '128 moving coloured point lights of short range, three’s MeshPhongMaterial (left) against ours (right): the same picture, three paying for every light at every pixel, ours only for those that reach it.',
    state: { 'lights.count': '128' },
    claim: { kind: 'regionsMatch', a: { rect: FULL, with: { ...STILL, view: 'three.js' } }, b: { rect: FULL, with: { ...STILL, view: 'PhongModelMaterial' } }, rmse: 1 },
  },
];
