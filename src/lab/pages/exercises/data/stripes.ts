import type { Exercise, ExerciseView, Triple } from '../types';
import { edit } from './edit';
import { fragment, UV_VERTEX } from './template';

// Exercises 13–15: the lecture's stripes shader, then anti-aliased with smoothstep and fwidth.

const DECLARE = `varying vec2 v_uv;
uniform vec3 color1;
uniform vec3 color2;
uniform float sw;        // stripe width, a fraction of a period
uniform float stripes;   // stripes across u`;

const stepSolution = {
  vertex: UV_VERTEX,
  fragment: fragment(DECLARE, `float su = fract(v_uv.x * stripes);\nfloat st = step(sw, su);\nvec3 color = mix(color1, color2, st);\ngl_FragColor = vec4(color, 1.0);`),
};

// Both edges of each stripe: at su = sw (color1 → color2), and at the repeat, su = 0 ≡ 1
// (color2 → color1), which is smoothed on both sides of the wrap.
const bothEdges = (blur: string) => `float su = fract(v_uv.x * stripes);
float st = smoothstep(sw - ${blur}, sw + ${blur}, su)   // the edge at sw
         + 1.0 - smoothstep(-${blur}, ${blur}, su)      // the edge at the repeat, just after it
         - smoothstep(1.0 - ${blur}, 1.0 + ${blur}, su); // … and just before it
vec3 color = mix(color1, color2, st);
gl_FragColor = vec4(color, 1.0);`;

const BLUR_DECLARE = `${DECLARE}\nuniform float blur;    // half-width of each edge, a fraction of a period`;
const blurSolution = { vertex: UV_VERTEX, fragment: fragment(BLUR_DECLARE, bothEdges('blur')) };
const blurStarter = { vertex: UV_VERTEX, fragment: fragment(BLUR_DECLARE, `float su = fract(v_uv.x * stripes);\nfloat st = step(sw, su); // TODO: smooth both edges\nvec3 color = mix(color1, color2, st);\ngl_FragColor = vec4(color, 1.0);`) };
const fwidthSolution = {
  vertex: UV_VERTEX,
  fragment: fragment(DECLARE, `// half a pixel, measured on the continuous coordinate (fract jumps at each repeat)\nfloat blur = 0.5 * fwidth(v_uv.x * stripes);\n${bothEdges('blur')}`),
};

const view = (label: string, camera: Triple, u: Record<string, number | Triple>): ExerciseView => ({ label, camera, uniforms: u });
const STEP_VIEWS = [
  view('6 wide stripes, facing', [0, 0, 2.9], { color1: [0.95, 0.7, 0.2], color2: [0.1, 0.2, 0.4], sw: 0.5, stripes: 6 }),
  view('11 thin stripes, at a slant', [1.4, -1.2, 2.2], { color1: [0.9, 0.9, 0.85], color2: [0.5, 0.1, 0.15], sw: 0.3, stripes: 11 }),
];
const BLUR_VIEWS = [
  view('6 stripes, blur 0.05, facing', [0, 0, 2.9], { color1: [0.95, 0.7, 0.2], color2: [0.1, 0.2, 0.4], sw: 0.5, stripes: 6, blur: 0.05 }),
  view('9 stripes, blur 0.1, at a slant', [1.4, -1.2, 2.2], { color1: [0.9, 0.9, 0.85], color2: [0.5, 0.1, 0.15], sw: 0.35, stripes: 9, blur: 0.1 }),
];
const FWIDTH_VIEWS = [
  view('10 stripes, facing', [0, 0, 2.9], { color1: [0.95, 0.7, 0.2], color2: [0.1, 0.2, 0.4], sw: 0.5, stripes: 10 }),
  view('16 stripes, far and at a slant', [1.8, -1.6, 2.4], { color1: [0.9, 0.9, 0.85], color2: [0.5, 0.1, 0.15], sw: 0.4, stripes: 16 }),
];

const patternTarget = (v: ExerciseView, antialias: 'none' | 'blur' | 'fwidth') => ({
  material: 'pattern' as const,
  options: {
    pattern: 'stripes' as const,
    antialias,
    color1: v.uniforms.color1 as Triple,
    color2: v.uniforms.color2 as Triple,
    width: v.uniforms.sw as number,
    frequency: v.uniforms.stripes as number,
    ...(antialias === 'blur' ? { blur: v.uniforms.blur as number } : {}),
  },
});

const ONE_SIDED =
  'One-sided smoothstep: only the edge at sw is smoothed. The other edge of each stripe is at the repeat (su jumps from 1 back to 0) and is still a hard step — smooth it too, on both sides of the wrap.';

export const stripesStep: Exercise = {
  id: 'stripes',
  title: 'Stripes, with parameters',
  slide: 'A Shader... Stripes',
  statement:
    'Draw stripes across u with the lecture’s parameters: `stripes` periods over the square, each color1 for the fraction sw of its period and color2 for the rest. Use built-ins (fract, step, mix), not an if.',
  geometry: 'plane',
  starter: { vertex: UV_VERTEX, fragment: fragment(DECLARE, '// TODO: stripes\ngl_FragColor = vec4(color1, 1.0);') },
  solution: stepSolution,
  hints: ['su = fract(v_uv.x * stripes) is where you are within a period, 0 to 1.', 'step(sw, su) is 0 in the stripe and 1 after it; mix(color1, color2, st) picks the colour.'],
  views: STEP_VIEWS,
  target: (v) => patternTarget(v, 'none'),
  mistakes: [
    {
      id: 'step-swapped',
      message: 'The colours are the wrong way round: step(edge, x) is 1 where x ≥ edge, so step(sw, su) is 0 inside the stripe (color1) and 1 after it.',
      code: edit(stepSolution, 'fragment', 'step(sw, su)', 'step(su, sw)'),
    },
    { id: 'stripes-v', message: 'The stripes run the wrong way: stripes across u follow v_uv.x.', code: edit(stepSolution, 'fragment', 'fract(v_uv.x * stripes)', 'fract(v_uv.y * stripes)') },
  ],
};

export const stripesSmoothstep: Exercise = {
  id: 'stripes-smoothstep',
  title: 'Stripes, smoothstep on both edges',
  slide: 'Step vs. SmoothStep',
  statement:
    'Anti-alias the stripes by hand: replace the hard step by smoothstep over [edge − blur, edge + blur] on BOTH edges of every stripe. The lecture warns that smoothstep(sw − blur, sw + blur, su) alone is one-sided.',
  geometry: 'plane',
  starter: blurStarter,
  solution: blurSolution,
  hints: [
    'Each stripe has two edges: su = sw, and su = 0, where the previous period ends (su = 1).',
    'Near the repeat, smooth on both sides of the jump: just after it (su near 0) and just before it (su near 1).',
    'st = smoothstep(sw − blur, sw + blur, su) + 1 − smoothstep(−blur, blur, su) − smoothstep(1 − blur, 1 + blur, su).',
  ],
  views: BLUR_VIEWS,
  target: (v) => patternTarget(v, 'blur'),
  mistakes: [
    { id: 'one-sided', message: ONE_SIDED, code: edit(blurStarter, 'fragment', 'step(sw, su); // TODO: smooth both edges', 'smoothstep(sw - blur, sw + blur, su);') },
    {
      id: 'blur-half',
      message: 'The edges are half as soft as asked: blur is the half-width of each edge, so smooth over [edge − blur, edge + blur].',
      code: { vertex: UV_VERTEX, fragment: fragment(BLUR_DECLARE, bothEdges('(0.5 * blur)')) },
    },
  ],
};

export const stripesFwidth: Exercise = {
  id: 'stripes-fwidth',
  title: 'Stripes, anti-aliased with fwidth',
  slide: 'fwidth: just right!',
  statement:
    'A fixed blur is too soft close up and too sharp far away. Make each edge one pixel wide wherever the square is: the blur is half the change of the stripe coordinate over one pixel, 0.5 × fwidth(v_uv.x × stripes). Both edges, as before.',
  geometry: 'plane',
  starter: { vertex: UV_VERTEX, fragment: fragment(DECLARE, `float blur = 0.02; // TODO: one pixel, from the derivatives\n${bothEdges('blur')}`) },
  solution: fwidthSolution,
  hints: [
    'fwidth(x) = |dFdx(x)| + |dFdy(x)|: how much x changes from one pixel to the next.',
    'Take it of the continuous v_uv.x * stripes, not of su: fract jumps at each repeat.',
    'A half-width of half a pixel makes an edge one pixel wide.',
  ],
  views: FWIDTH_VIEWS,
  target: (v) => patternTarget(v, 'fwidth'),
  mistakes: [
    {
      id: 'fwidth-of-fract',
      message: 'fwidth of fract(): su jumps from 1 to 0 at each repeat, so its derivative is huge there and those edges smear. Take fwidth of the continuous v_uv.x * stripes.',
      code: edit(fwidthSolution, 'fragment', 'float blur = 0.5 * fwidth(v_uv.x * stripes);\n  float su = fract(v_uv.x * stripes);', 'float su = fract(v_uv.x * stripes);\n  float blur = 0.5 * fwidth(su);'),
    },
    {
      id: 'fwidth-one-sided',
      message: ONE_SIDED,
      code: {
        vertex: UV_VERTEX,
        fragment: fragment(DECLARE, 'float su = fract(v_uv.x * stripes);\nfloat blur = 0.5 * fwidth(v_uv.x * stripes);\nfloat st = smoothstep(sw - blur, sw + blur, su);\ngl_FragColor = vec4(mix(color1, color2, st), 1.0);'),
      },
    },
    {
      id: 'fwidth-full',
      message: 'The edges are two pixels wide: fwidth is the change over one pixel, and blur is a half-width — use half of it.',
      code: edit(fwidthSolution, 'fragment', '0.5 * fwidth(v_uv.x * stripes)', 'fwidth(v_uv.x * stripes)'),
    },
  ],
};
