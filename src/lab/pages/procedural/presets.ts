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
// Just below the horizon, where the box average has turned to the mean colour and moiré shows most.
const HORIZON: ClaimRect = [0.03, 0.29, 0.97, 0.33];
// Left, below the horizon: fwidth's moiré arcs.
const MOIRE: ClaimRect = [0.03, 0.3, 0.3, 0.36];
// The page's error overlay at full opacity: each pixel's error against the ground truth as a heat map
// alone (black: none), so its brightness measures the error.
const ERROR = { overlay: 'error', overlayOpacity: '1' };
// The lecture's square facing the camera: one pixel is the same part of a period everywhere. Its
// left and right halves, and its three strips (compare 'blur 0 | 3 | 10 px'), inside the square.
const SQUARE_LEFT: ClaimRect = [0.1, 0.1, 0.46, 0.9];
const SQUARE_RIGHT: ClaimRect = [0.54, 0.1, 0.9, 0.9];
const STRIP: ClaimRect[] = [
  [0.22, 0.1, 0.32, 0.9],
  [0.36, 0.1, 0.64, 0.9],
  [0.68, 0.1, 0.78, 0.9],
];
type Edge = { min?: number; max?: number; from?: 0 | 1 };
const edges = (region: ClaimRect, width: Edge) => ({ kind: 'edgeWidth', region, colors: COLORS, tolerance: TOLERANCE, ...width }) as const;
// An edge W px wide (smoothstep) has ≈ 0.86·W pixels that are neither colour within 3/255: its flat
// ends are. So a W-pixel edge is claimed between 0.8·W and W in-between pixels.
const pixelsWide = (region: ClaimRect, w: number, from?: 0 | 1) => edges(region, { min: 0.8 * w, max: w, from });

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
    description: 'step() measures at one point per pixel: magnified, every edge is a staircase. Pixels shown ×4 (the view’s “Pixels” magnifier), so each step is a block you can see.',
    state: { ...stripes, 'm.antialias': 'none', zoom: '0.5', pixelSize: '4' },
    // Every edge jumps from one colour to the other between two pixels: no pixel in between.
    claim: edges([0, 0, 1, 1], { max: 0.05 }),
  },
  {
    id: 'step-vs-smoothstep',
    title: 'Step vs. smoothstep',
    description: 'Left step, right smoothstep(sw - blur, sw + blur, su) with blur 0.03 of a period — here on both edges of each stripe, not only the 0→1 one (see “Warning: this is one-sided!”).',
    state: { ...stripes, 'm.antialias': 'none', compare: 'blur', blurUnit: 'period', 'm.blur': '0.03', zoom: '1.5' },
    claim: { kind: 'all', of: [edges(LEFT, { max: 0.05 }), edges(RIGHT, { min: 10 })] },
  },
  {
    id: 'one-sided',
    title: 'Warning: this is one-sided!',
    description:
      "Left, the lecture's shader as written: smoothstep(sw - blur, sw + blur, su) softens the 0→1 edge at su = sw, but the 1→0 edge happens where su wraps and stays a step. Right, PatternMaterial's 'blur', which smooths both. Blur 8 pixels, on the lecture's square.",
    state: { ...stripes, probe: 'square', 'm.frequency': '6', 'm.antialias': 'blur', shader: 'lecture', compare: 'blur', blurUnit: 'pixels', blurPixels: '8' },
    layout: 'side-by-side',
    // Colour 1 → 2 (su = sw) blurred on both sides; 2 → 1 (the wrap) sharp on the left only.
    claim: { kind: 'all', of: [pixelsWide(SQUARE_LEFT, 8, 0), edges(SQUARE_LEFT, { max: 0.05, from: 1 }), pixelsWide(SQUARE_RIGHT, 8, 0), pixelsWide(SQUARE_RIGHT, 8, 1)] },
  },
  {
    id: 'blur-0',
    title: 'Width 0 (no blur)',
    description: 'smoothstep with zero width is step: the jaggies are back.',
    state: { ...stripes, 'm.antialias': 'blur', blurUnit: 'pixels', blurPixels: '0', zoom: '1.5' },
    claim: edges([0, 0, 1, 1], { max: 0.05 }),
  },
  {
    id: 'blur-3',
    title: 'Width 3 (blur)',
    description: 'A little blur, each edge 3 pixels wide at the centre of the view, hides the staircase (nearer, the plane is magnified more and the edges are wider).',
    state: { ...stripes, 'm.antialias': 'blur', blurUnit: 'pixels', blurPixels: '3', zoom: '1.5' },
    claim: edges(NEAR, { min: 2.4, max: 6 }),
  },
  {
    id: 'blur-10',
    title: 'Width 10 (blurry)',
    description: 'Too much of a good thing: edges 10 pixels wide at the centre of the view are soft even where the stripes are big on screen.',
    state: { ...stripes, 'm.antialias': 'blur', blurUnit: 'pixels', blurPixels: '10', zoom: '1.5' },
    claim: edges(NEAR, { min: 8, max: 20 }),
  },
  {
    id: 'blur-0-3-10',
    title: 'Too much of a good thing? Width 0 | 3 | 10',
    description: "The lecture's three widths side by side on its square, in pixels: each edge 0, 3 and 10 pixels wide (blur converted from pixels with the pattern's fwidth, the same everywhere on a square facing the camera).",
    state: { ...stripes, probe: 'square', 'm.frequency': '8', 'm.antialias': 'blur', compare: 'blur 0 | 3 | 10 px' },
    claim: { kind: 'all', of: [edges(STRIP[0], { max: 0.05 }), pixelsWide(STRIP[1], 3), pixelsWide(STRIP[2], 10)] },
  },
  {
    id: 'fwidth-just-right',
    title: 'fwidth: just right!',
    description:
      'Left no blur, right a transition one pixel wide from fwidth of the continuous coordinate: sharp and smooth at every distance that is magnified. Pixels shown ×4 (the view’s “Pixels” magnifier), so the one-pixel edge is visible.',
    state: { ...stripes, 'm.antialias': 'none', compare: 'fwidth', zoom: '0.5', pixelSize: '4' },
    claim: { kind: 'all', of: [edges(NEAR_LEFT, { max: 0.05 }), edges(NEAR_RIGHT, { min: 0.5, max: 2 })] },
  },
  {
    id: 'fwidth-fails',
    title: 'Zoom out… fwidth fails',
    description:
      'Minified, several stripes fall in one pixel: fwidth only widens the edge, so the far plane shows moiré (Error › error overlay measures it against the ground truth).',
    state: { ...stripes, 'm.antialias': 'fwidth', 'm.frequency': '40', zoom: '-4' },
    // The moiré is visible (arcs where the box average is calm; the band under the horizon differs
    // from the box average's) and it is error: on the heat map alone, the far band is far brighter
    // than with the exact box average.
    claim: {
      kind: 'all',
      of: [
        { kind: 'regionCalmer', a: { rect: MOIRE, with: { 'm.antialias': 'box' } }, b: MOIRE, by: 6 },
        { kind: 'regionsDiffer', a: { rect: HORIZON, with: { 'm.antialias': 'box' } }, b: HORIZON, rmse: 10 },
        { kind: 'regionDarker', a: { rect: FAR, with: { ...ERROR, 'm.antialias': 'box' } }, b: { rect: FAR, with: ERROR }, by: 20 },
      ],
    },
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
      "The lecture's answer for minification, 4×4 samples per pixel (left), against 'box' (right) on a checker: over-sampling still aliases when a pixel spans many checks (Error › error overlay measures it).",
    state: { 'm.pattern': 'checker', 'm.frequency': '40', 'm.antialias': 'supersample', 'm.samples': '4', compare: 'box', zoom: '-2.5' },
    claim: { kind: 'regionDarker', a: { rect: FAR_RIGHT, with: ERROR }, b: { rect: FAR_LEFT, with: ERROR }, by: 15 },
  },
];
