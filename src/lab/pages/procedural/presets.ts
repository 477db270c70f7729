import type { Preset } from '../../core/page';

// The lecture's procedural-texture demos (lecture-shaders.md, "A Shader... Stripes" onwards),
// as URL states of the Procedural page. Material keys carry the 'm.' prefix.
const stripes = { 'm.pattern': 'stripes', 'm.frequency': '10', 'm.width': '0.5', 'm.color1': 'f2b233', 'm.color2': '1f3a66' };

export const presets: Preset[] = [
  {
    id: 'stripes',
    title: 'A shader… stripes',
    description: "su = fract(v_uv.x * stripes); color1 where su < sw: the lecture's stripes with their parameters (number of stripes, width, colours).",
    state: { ...stripes, 'm.antialias': 'none', zoom: '0' },
  },
  {
    id: 'jaggies',
    title: 'Note the jaggies',
    description: 'step() measures at one point per pixel: magnified, every edge is a staircase.',
    state: { ...stripes, 'm.antialias': 'none', 'm.frequency': '6', zoom: '1.5' },
  },
  {
    id: 'step-vs-smoothstep',
    title: 'Step vs. smoothstep',
    description: 'Left step, right smoothstep(sw - blur, sw + blur, su) — here on both edges of each stripe, not only the 0→1 one.',
    state: { ...stripes, 'm.antialias': 'none', compare: 'blur', 'm.blur': '0.03', zoom: '1.5' },
  },
  {
    id: 'blur-0',
    title: 'Blur width 0 (no blur)',
    description: 'smoothstep with zero width is step: the jaggies are back.',
    state: { ...stripes, 'm.antialias': 'blur', 'm.blur': '0', zoom: '1.5' },
  },
  {
    id: 'blur-3',
    title: 'Blur width 3 (blur)',
    description: 'A little blur (0.03 of a period each side) hides the staircase up close.',
    state: { ...stripes, 'm.antialias': 'blur', 'm.blur': '0.03', zoom: '1.5' },
  },
  {
    id: 'blur-10',
    title: 'Blur width 10 (blurry)',
    description: 'Too much of a good thing: 0.1 of a period each side is soft even where the stripes are big on screen.',
    state: { ...stripes, 'm.antialias': 'blur', 'm.blur': '0.1', zoom: '1.5' },
  },
  {
    id: 'fwidth-just-right',
    title: 'fwidth: just right!',
    description: 'Left no blur, right a transition one pixel wide from fwidth of the continuous coordinate: sharp and smooth at every distance that is magnified.',
    state: { ...stripes, 'm.antialias': 'none', compare: 'fwidth', zoom: '0.5' },
  },
  {
    id: 'fwidth-fails',
    title: 'Zoom out… fwidth fails',
    description: 'Minified, several stripes fall in one pixel: fwidth only widens the edge, so the far plane still shows moiré. The overlay shows the error against the ground truth.',
    state: { ...stripes, 'm.antialias': 'fwidth', 'm.frequency': '40', zoom: '-3', overlay: 'error' },
  },
  {
    id: 'box-fixes-it',
    title: "…then 'box' fixes it",
    description: "Left fwidth, right 'box': the exact average of the stripes over each pixel's footprint, which turns to the mean colour instead of moiré.",
    state: { ...stripes, 'm.antialias': 'fwidth', 'm.frequency': '40', zoom: '-3', compare: 'box' },
  },
  {
    id: 'supersample-vs-box',
    title: 'Over-sampling vs. box',
    description: "The lecture's answer for minification, 4×4 samples per pixel, against 'box' on a checker: over-sampling still aliases when a pixel spans many checks.",
    state: { 'm.pattern': 'checker', 'm.frequency': '40', 'm.antialias': 'supersample', 'm.samples': '4', compare: 'box', zoom: '-2.5', overlay: 'error' },
  },
];
