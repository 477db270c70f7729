import type { ClaimRect, ClaimRGB, Preset } from '../../core/page';

// The lecture's procedural-texture demos (lecture-shaders.md, "A Shader... Stripes" onwards),
// as URL states of the Procedural page. Material keys carry the 'm.' prefix.
const stripes = { 'm.pattern': 'stripes', 'm.frequency': '10', 'm.width': '0.5', 'm.color1': 'f2b233', 'm.color2': '1f3a66' };
// The stripes' two colours as 8-bit sRGB (unlit: the colour written is the colour on screen).
const COLORS: [ClaimRGB, ClaimRGB] = [
  [0xf2, 0xb2, 0x33],
  [0x1f, 0x3a, 0x66],
];
const TOLERANCE = 3;
// Regions of the canvas (fractions). The plane runs from the bottom edge to its far edge at
// about 0.27 of the height (zoom ≤ 0; magnified, it fills the picture).
const PLANE: ClaimRect = [0, 0.3, 1, 1];
const LEFT: ClaimRect = [0.03, 0, 0.48, 1];
const RIGHT: ClaimRect = [0.52, 0, 0.97, 1];
const NEAR: ClaimRect = [0, 0.75, 1, 1];
const NEAR_LEFT: ClaimRect = [0.03, 0.55, 0.48, 1];
const NEAR_RIGHT: ClaimRect = [0.52, 0.55, 0.97, 1];
// Below the horizon, where minified stripes fall several to a pixel.
const FAR: ClaimRect = [0.03, 0.28, 0.97, 0.45];
const FAR_LEFT: ClaimRect = [0.03, 0.28, 0.47, 0.45];
const FAR_RIGHT: ClaimRect = [0.53, 0.28, 0.97, 0.45];
// The page's error overlay: each pixel's error against the ground truth as a heat map (black: none).
const ERROR = { overlay: 'error' };
const edges = (region: ClaimRect, width: { min?: number; max?: number }) => ({ kind: 'edgeWidth', region, colors: COLORS, tolerance: TOLERANCE, ...width }) as const;

export const presets: Preset[] = [
  {
    id: 'stripes',
    title: 'A shader… stripes',
    description: "su = fract(v_uv.x * stripes); color1 where su < sw: the lecture's stripes with their parameters (number of stripes, width, colours) — step() leaves nothing but the two colours.",
    state: { ...stripes, 'm.antialias': 'none', zoom: '0' },
    claim: { kind: 'onlyColors', region: PLANE, colors: COLORS, tolerance: TOLERANCE, atLeast: 0.99 },
  },
  {
    id: 'jaggies',
    title: 'Note the jaggies',
    description: 'step() measures at one point per pixel: magnified, every edge is a staircase. Pixels shown ×4 (View › pixelSize), so each step is a block you can see.',
    state: { ...stripes, 'm.antialias': 'none', zoom: '0.5', pixelSize: '4' },
    // Every edge jumps from one colour to the other between two pixels: no pixel in between.
    claim: edges([0, 0, 1, 1], { max: 0.05 }),
  },
  {
    id: 'step-vs-smoothstep',
    title: 'Step vs. smoothstep',
    description: 'Left step, right smoothstep(sw - blur, sw + blur, su) — here on both edges of each stripe, not only the 0→1 one.',
    state: { ...stripes, 'm.antialias': 'none', compare: 'blur', 'm.blur': '0.03', zoom: '1.5' },
    claim: { kind: 'all', of: [edges(LEFT, { max: 0.05 }), edges(RIGHT, { min: 10 })] },
  },
  {
    id: 'blur-0',
    title: 'Blur width 0 (no blur)',
    description: 'smoothstep with zero width is step: the jaggies are back.',
    state: { ...stripes, 'm.antialias': 'blur', 'm.blur': '0', zoom: '1.5' },
    claim: edges([0, 0, 1, 1], { max: 0.05 }),
  },
  {
    id: 'blur-3',
    title: 'Blur width 3 (blur)',
    description: 'A little blur (0.03 of a period each side) hides the staircase up close: the edges there are several pixels wide.',
    state: { ...stripes, 'm.antialias': 'blur', 'm.blur': '0.03', zoom: '1.5' },
    claim: edges(NEAR, { min: 20 }),
  },
  {
    id: 'blur-10',
    title: 'Blur width 10 (blurry)',
    description: 'Too much of a good thing: 0.1 of a period each side is soft even where the stripes are big on screen.',
    state: { ...stripes, 'm.antialias': 'blur', 'm.blur': '0.1', zoom: '1.5' },
    claim: edges(NEAR, { min: 120 }),
  },
  {
    id: 'fwidth-just-right',
    title: 'fwidth: just right!',
    description:
      'Left no blur, right a transition one pixel wide from fwidth of the continuous coordinate: sharp and smooth at every distance that is magnified. Pixels shown ×3 (View › pixelSize), so the one-pixel edge is visible.',
    state: { ...stripes, 'm.antialias': 'none', compare: 'fwidth', zoom: '0.5', pixelSize: '3' },
    claim: { kind: 'all', of: [edges(NEAR_LEFT, { max: 0.05 }), edges(NEAR_RIGHT, { min: 0.5, max: 2 })] },
  },
  {
    id: 'fwidth-fails',
    title: 'Zoom out… fwidth fails',
    description:
      'Minified, several stripes fall in one pixel: fwidth only widens the edge, so the far plane still shows moiré (turn View › overlay to error for its error against the ground truth).',
    state: { ...stripes, 'm.antialias': 'fwidth', 'm.frequency': '40', zoom: '-4' },
    // The moiré is error: against the ground truth, the far band is far brighter on the heat map than with the exact box average.
    claim: { kind: 'regionDarker', a: { rect: FAR, with: { ...ERROR, 'm.antialias': 'box' } }, b: { rect: FAR, with: ERROR }, by: 20 },
  },
  {
    id: 'box-fixes-it',
    title: "…then 'box' fixes it",
    description: "Left fwidth, right 'box': the exact average of the stripes over each pixel's footprint, which turns to the mean colour instead of moiré.",
    state: { ...stripes, 'm.antialias': 'fwidth', 'm.frequency': '40', zoom: '-4', compare: 'box' },
    claim: { kind: 'regionDarker', a: { rect: FAR_RIGHT, with: ERROR }, b: { rect: FAR_LEFT, with: ERROR }, by: 20 },
  },
  {
    id: 'supersample-vs-box',
    title: 'Over-sampling vs. box',
    description:
      "The lecture's answer for minification, 4×4 samples per pixel (left), against 'box' (right) on a checker: over-sampling still aliases when a pixel spans many checks (View › overlay error measures it).",
    state: { 'm.pattern': 'checker', 'm.frequency': '40', 'm.antialias': 'supersample', 'm.samples': '4', compare: 'box', zoom: '-2.5' },
    claim: { kind: 'regionDarker', a: { rect: FAR_RIGHT, with: ERROR }, b: { rect: FAR_LEFT, with: ERROR }, by: 15 },
  },
];
