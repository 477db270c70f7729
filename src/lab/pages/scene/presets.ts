import type { Preset } from '../../core/page';

/** Starting points of the Scene page, as URL states. */
export const presets: Preset[] = [
  {
    id: 'drop-in',
    title: 'The drop-in: three.js | ours',
    description: "Every mesh of a glTF scene with MeshPhongMaterial (left) and converted by toPhongModel with brdf 'three' (right): the two halves should match.",
    state: {},
  },
  {
    id: 'more-lights',
    title: 'Adding lights: no new program',
    description: 'Five lights added (two point, two spot, one directional, with shadows). Press + and − in Lights: each new light setup costs three programs, ours none.',
    state: { 'add.point': '2', 'add.spot': '2', 'add.dir': '1' },
  },
  {
    id: 'ours-only',
    title: 'Ours, full view',
    description: 'The whole scene with PhongModelMaterial: three’s five light kinds, shadows and fog.',
    state: { view: 'PhongModelMaterial' },
  },
  {
    id: 'as-loaded',
    title: 'Against the loader’s MeshStandardMaterial',
    description: 'Left: what GLTFLoader made (MeshStandardMaterial, physically based); right: ours, roughness and metalness turned into shininess and colours — close, not equal.',
    state: { three: 'as loaded' },
  },
  {
    id: 'no-shadows-fog',
    title: 'Without shadows and fog',
    description: 'Shadow maps and fog off: the lights alone.',
    state: { shadows: 'false', fog: 'false' },
  },
];
