import type { ClaimRect, Preset } from '../../core/page';

// Where the claims look, in fractions of the canvas (1100 × 720 window): the four columns'
// diffuse side (lower left of each sphere) and highlight (upper right, where h = n), and the
// two halves' highlight cores.
const column = (i: number, [l, t, r, b]: ClaimRect): ClaimRect => [l + i / 4, t, r + i / 4, b];
const DIFFUSE_SIDE: ClaimRect = [0.055, 0.55, 0.095, 0.62];
const HIGHLIGHT_4: ClaimRect = [0.135, 0.36, 0.175, 0.44];
const HIGHLIGHT_LEFT: ClaimRect = [0.29, 0.36, 0.33, 0.4];
const HIGHLIGHT_RIGHT: ClaimRect = [0.79, 0.36, 0.83, 0.4];
const LEFT: ClaimRect = [0, 0, 0.5, 1];
const RIGHT: ClaimRect = [0.5, 0, 1, 1];

/** The lecture's slides on THREE's materials, the metal/plastic workflow and the transformation of normals. */
export const presets: Preset[] = [
  {
    id: 'four-materials',
    title: 'What does THREE actually do?',
    description:
      "One sphere, light and colour under four materials. ShaderMaterial does whatever we tell it (here the lecture's model); MeshPhongMaterial is basically that model — the same diffuse side, a normalised highlight; MeshStandardMaterial is the metalness/roughness workflow; MeshPhysicalMaterial adds more (a clear coat here).",
    state: { section: 'four materials' },
    layout: 'side-by-side',
    // Measured: diffuse sides identical (RMSE 0), highlights 43 apart, the clear coat 10.5.
    claim: {
      kind: 'all',
      of: [
        { kind: 'regionsMatch', a: column(0, DIFFUSE_SIDE), b: column(1, DIFFUSE_SIDE), rmse: 1 },
        { kind: 'regionsDiffer', a: column(0, HIGHLIGHT_4), b: column(1, HIGHLIGHT_4), rmse: 20 },
        { kind: 'regionsDiffer', a: column(2, HIGHLIGHT_4), b: column(3, HIGHLIGHT_4), rmse: 5 },
      ],
    },
  },
  {
    id: 'plastic',
    title: 'Plastic: a white highlight',
    description: 'metalness 0: the specular colour is a dielectric’s grey (F0 = 0.04), so the highlight is white over the orange. Ours, converted by toPhongModel, takes c_s from the same split.',
    state: { section: 'workflow', metalness: '0', roughness: '0.3' },
    layout: 'side-by-side',
    // Measured saturation of the highlight: 0.20 (MeshStandardMaterial), 0.22 (ours).
    claim: {
      kind: 'all',
      of: [
        { kind: 'saturation', region: HIGHLIGHT_LEFT, max: 0.3 },
        { kind: 'saturation', region: HIGHLIGHT_RIGHT, max: 0.3 },
      ],
    },
  },
  {
    id: 'metal',
    title: 'Metal: a coloured highlight',
    description: 'metalness 1: the specular colour is the base colour and there is no diffuse, so the highlight keeps the colour — the lecture’s “metal is colored”.',
    state: { section: 'workflow', metalness: '1', roughness: '0.5' },
    layout: 'side-by-side',
    // Measured saturation of the highlight: 0.55 (MeshStandardMaterial), 0.44 (ours: the
    // converter's energy factor makes the metal's highlight as bright as three's GGX, and its
    // core clips towards white); a plastic's is 0.22.
    claim: {
      kind: 'all',
      of: [
        { kind: 'saturation', region: HIGHLIGHT_LEFT, min: 0.45 },
        { kind: 'saturation', region: HIGHLIGHT_RIGHT, min: 0.38 },
      ],
    },
  },
  {
    id: 'inverse-transpose',
    title: 'Normals by the inverse transpose',
    description:
      'A sphere squashed to a third of its height. Left: normals × normalMatrix, the inverse transpose — lit as a flattened ball is. Right: normals × the model-view matrix — squashed with the shape, they tilt away from the surface and the light falls wrongly. At stretch 1 the two agree.',
    state: { section: 'normals' },
    layout: 'side-by-side',
    // Measured: halves 11.9 apart when squashed; identical at stretch 1.
    claim: {
      kind: 'all',
      of: [
        { kind: 'regionsDiffer', a: LEFT, b: RIGHT, rmse: 6 },
        { kind: 'regionsMatch', a: { rect: LEFT, with: { stretch: '1' } }, b: { rect: RIGHT, with: { stretch: '1' } }, rmse: 0.5 },
      ],
    },
  },
];
