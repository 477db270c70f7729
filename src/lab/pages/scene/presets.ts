import type { Preset } from '../../core/page';

const FULL = [0, 0, 1, 1] as const;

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
];
