import type { Exercise, ExerciseView, TextureName } from '../types';
import { edit } from './edit';
import { fragment, UV_VERTEX } from './template';

// Exercises 11–12: the lecture's "Getting the color from a texture" and "Adjusting Filtering".

const tex = (name: TextureName) => ({ texture: name });

const lookupSolution = { vertex: UV_VERTEX, fragment: fragment('varying vec2 v_uv;\nuniform sampler2D tex;', 'gl_FragColor = texture2D(tex, v_uv);') };

const LOOKUP_VIEWS: ExerciseView[] = [
  { label: 'uv grid, facing the camera', camera: [0, 0, 2.9], uniforms: { tex: tex('uvGrid') } },
  { label: 'checkerboard, camera low and to the side', camera: [1.2, -1.8, 1.9], uniforms: { tex: tex('checker') } },
];

export const textureLookup: Exercise = {
  id: 'texture-lookup',
  title: 'Texture lookup',
  slide: 'Getting the color from a texture',
  statement:
    'Colour the square from the texture tex at the interpolated texture coordinates v_uv. The texture object already carries its mip-maps and filters; the shader only asks for a colour.',
  geometry: 'plane',
  starter: { vertex: UV_VERTEX, fragment: fragment('varying vec2 v_uv;\nuniform sampler2D tex;', '// TODO: read the texture\ngl_FragColor = vec4(v_uv, 0.0, 1.0);') },
  solution: lookupSolution,
  hints: ['texture2D(sampler, uv) returns a vec4 (texture(…) in GLSL ES 3.00; three accepts both).'],
  views: LOOKUP_VIEWS,
  target: (view) => ({ material: 'texture', options: {}, map: (view.uniforms.tex as { texture: TextureName }).texture }),
  mistakes: [
    {
      id: 'v-flipped',
      message: 'The image is upside down: three.js’s uv already has v = 0 at the bottom of the image, as the texture expects — use v_uv as it is.',
      code: edit(lookupSolution, 'fragment', 'texture2D(tex, v_uv)', 'texture2D(tex, vec2(v_uv.x, 1.0 - v_uv.y))'),
    },
    { id: 'uv-swapped', message: 'u and v are swapped: the image is mirrored about its diagonal. Use v_uv, not v_uv.yx.', code: edit(lookupSolution, 'fragment', 'texture2D(tex, v_uv)', 'texture2D(tex, v_uv.yx)') },
  ],
};

const biasSolution = { vertex: UV_VERTEX, fragment: fragment('varying vec2 v_uv;\nuniform sampler2D tex;\nuniform float bias;', 'gl_FragColor = texture2D(tex, v_uv, bias);') };

const BIAS_VIEWS: ExerciseView[] = [
  { label: 'uv grid seen at a slant, bias +1.5', camera: [0, -2.2, 1.2], uniforms: { tex: tex('uvGrid'), bias: 1.5 } },
  { label: 'checkerboard from the side, bias +0.75', camera: [2.1, -0.6, 1.4], uniforms: { tex: tex('checker'), bias: 0.75 } },
];

export const textureBias: Exercise = {
  id: 'texture-bias',
  title: 'Texture with a LOD bias',
  slide: 'Adjusting Filtering',
  statement:
    'The hardware picks the mip-map level from how far apart neighbouring pixels are in the texture. Shift that choice by the uniform bias: +1 reads a level coarser (blurrier) everywhere, on top of what the hardware picked.',
  geometry: 'plane',
  starter: { vertex: UV_VERTEX, fragment: fragment('varying vec2 v_uv;\nuniform sampler2D tex;\nuniform float bias;', '// TODO: bias the mip-map level\ngl_FragColor = texture2D(tex, v_uv);') },
  solution: biasSolution,
  hints: ['texture2D (and texture) take an optional third argument: the bias.', 'A fixed level is another function (textureLod); a bias is added to the automatic one.'],
  views: BIAS_VIEWS,
  target: (view) => ({ material: 'texture', options: { bias: view.uniforms.bias as number }, map: (view.uniforms.tex as { texture: TextureName }).texture }),
  mistakes: [
    { id: 'bias-ignored', message: 'No bias is applied: the picture is as sharp as the plain lookup. Pass bias as the third argument of texture2D.', code: lookupSolution },
    {
      id: 'lod-for-bias',
      message: 'textureLod reads that one level everywhere, near and far alike. A bias is added to the level the hardware picks: texture2D(tex, v_uv, bias).',
      code: edit(biasSolution, 'fragment', 'texture2D(tex, v_uv, bias)', 'textureLod(tex, v_uv, bias)'),
    },
  ],
};
