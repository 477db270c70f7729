import type { Exercise, ExerciseView, TargetSpec, Triple } from '../types';
import { edit, unit } from './edit';
import { fragment, VIEW_VERTEX } from './template';

// Exercises 1–3: the lecture's "Diffuse Lighting Shader" slide, one idea at a time.

const DECLARE = `varying vec3 fNormal;
varying vec3 fPosition;
uniform vec3 lightDir;   // unit vector towards the light, view coordinates
uniform vec3 lightColor;
uniform vec3 baseColor;`;

const DECLARE_AMBIENT = `${DECLARE}
uniform vec3 ambientColor;`;

const STARTER_BODY = `vec3 nhat = normalize(fNormal);
// TODO: light the surface
gl_FragColor = vec4(baseColor, 1.0);`;

/** A directional light in view coordinates, as the lecture's const vec3 lightDir. */
export const viewLight = (direction: unknown, color: unknown) => ({ type: 'directional' as const, frame: 'view' as const, direction: direction as Triple, color: color as Triple });

const VIEWS: ExerciseView[] = [
  { label: 'front camera, light upper right', camera: [0, 0, 4.2], uniforms: { lightDir: unit([0.6, 0.7, 1]), lightColor: [0.95, 0.95, 0.9], baseColor: [1, 0.8, 0.4] } },
  { label: 'camera up right, light from the left', camera: [2.9, 1.7, 2.4], uniforms: { lightDir: unit([-1, 0.25, 0.35]), lightColor: [0.8, 0.85, 1], baseColor: [0.45, 0.8, 1] } },
];
const AMBIENT_VIEWS: ExerciseView[] = VIEWS.map((v, i) => ({ ...v, uniforms: { ...v.uniforms, ambientColor: i === 0 ? [0.1, 0.1, 0.2] : [0.25, 0.12, 0.05] } }));

const diffuseTarget = (view: ExerciseView, twoSided = false): TargetSpec => ({
  material: 'phong',
  options: { diffuse: view.uniforms.baseColor as Triple, specular: [0, 0, 0], twoSided, fixedLights: [viewLight(view.uniforms.lightDir, view.uniforms.lightColor)] },
  ambientLight: view.uniforms.ambientColor as Triple | undefined,
});

const clampSolution = { vertex: VIEW_VERTEX, fragment: fragment(DECLARE, `vec3 nhat = normalize(fNormal);\nfloat light = clamp(dot(nhat, lightDir), 0.0, 1.0);\ngl_FragColor = vec4(light * lightColor * baseColor, 1.0);`) };
const absSolution = edit(clampSolution, 'fragment', 'clamp(dot(nhat, lightDir), 0.0, 1.0)', 'abs(dot(nhat, lightDir))');
const ambientSolution = {
  vertex: VIEW_VERTEX,
  fragment: fragment(DECLARE_AMBIENT, `vec3 nhat = normalize(fNormal);\nfloat light = clamp(dot(nhat, lightDir), 0.0, 1.0);\ngl_FragColor = vec4((light * lightColor + ambientColor) * baseColor, 1.0);`),
};

const NORMALIZE_MESSAGE =
  'Darker bands between the vertices: the interpolated normal is shorter than 1 there. Renormalise it in the fragment shader: normalize(fNormal).';

export const diffuseClamp: Exercise = {
  id: 'diffuse-clamp',
  title: 'Diffuse, clamped',
  slide: 'Diffuse Lighting Shader',
  statement:
    'Light the knot with one directional light: colour = max(n̂·l̂, 0) × lightColor × baseColor. lightDir is already a unit vector in view coordinates, the same space as fNormal. Surfaces that face away from the light get nothing.',
  geometry: 'knot',
  starter: { vertex: VIEW_VERTEX, fragment: fragment(DECLARE, STARTER_BODY) },
  solution: clampSolution,
  hints: [
    'The amount of light is the cosine of the angle between the normal and the light: dot(nhat, lightDir).',
    'A negative dot product means the light is behind the surface: clamp(x, 0.0, 1.0) keeps it at 0.',
    'Multiply colours component-wise: light * lightColor * baseColor.',
  ],
  views: VIEWS,
  target: (view) => diffuseTarget(view),
  mistakes: [
    { id: 'no-normalize', message: NORMALIZE_MESSAGE, code: edit(clampSolution, 'fragment', 'vec3 nhat = normalize(fNormal);', 'vec3 nhat = fNormal;') },
    {
      id: 'abs-for-clamp',
      message: 'The side facing away from the light is lit: that is abs(n̂·l̂), two-sided lighting. Here light from behind counts as none: clamp the dot product at 0.',
      code: absSolution,
    },
    {
      id: 'light-reversed',
      message: 'The light arrives from the opposite side: lightDir already points from the surface towards the light, so use dot(nhat, lightDir), not its negative.',
      code: edit(clampSolution, 'fragment', 'dot(nhat, lightDir)', 'dot(nhat, -lightDir)'),
    },
  ],
};

export const twoSidedAbs: Exercise = {
  id: 'two-sided-abs',
  title: 'Two-sided, with abs',
  slide: 'Diffuse Lighting Shader',
  statement:
    'The bowl is open, and both of its faces are drawn. Light it two-sided, as the lecture does: colour = |n̂·l̂| × lightColor × baseColor, so a face lit from behind is as bright as one lit from the front.',
  geometry: 'bowl',
  doubleSided: true,
  starter: { vertex: VIEW_VERTEX, fragment: fragment(DECLARE, STARTER_BODY) },
  solution: absSolution,
  hints: ['Start from the clamped diffuse shader.', 'abs(x) turns a negative n̂·l̂ (light from behind) into a positive one.'],
  views: VIEWS,
  target: (view) => diffuseTarget(view, true),
  mistakes: [
    {
      id: 'clamp-for-abs',
      message: 'Clamp where abs was asked: the faces lit from behind (inside the bowl, the far side) stay black. Two-sided lighting uses abs(dot(nhat, lightDir)).',
      code: clampSolution,
    },
    { id: 'no-normalize', message: NORMALIZE_MESSAGE, code: edit(absSolution, 'fragment', 'vec3 nhat = normalize(fNormal);', 'vec3 nhat = fNormal;') },
  ],
};

export const diffuseAmbient: Exercise = {
  id: 'diffuse-ambient',
  title: 'Diffuse plus ambient',
  slide: 'Diffuse and Ambient',
  statement:
    'Add ambient light, the light from nowhere: colour = (max(n̂·l̂, 0) × lightColor + ambientColor) × baseColor. The side away from the light is no longer black; it shows the material lit by the ambient colour.',
  geometry: 'knot',
  starter: { vertex: VIEW_VERTEX, fragment: fragment(DECLARE_AMBIENT, STARTER_BODY) },
  solution: ambientSolution,
  hints: ['Clamp n̂·l̂ first, as in the first exercise.', 'Ambient light is light: add it to the diffuse light before multiplying by the material colour.'],
  views: AMBIENT_VIEWS,
  target: (view) => diffuseTarget(view),
  mistakes: [
    {
      id: 'ambient-unmultiplied',
      message: 'The ambient colour is added on top, like paint: it is light, so the material colour must multiply it too — (light * lightColor + ambientColor) * baseColor.',
      code: edit(ambientSolution, 'fragment', '(light * lightColor + ambientColor) * baseColor', 'light * lightColor * baseColor + ambientColor'),
    },
    {
      id: 'no-clamp',
      message: 'Where the light is behind the surface the ambient light is darkened: a negative n̂·l̂ subtracts light. Clamp it at 0 before adding the ambient.',
      code: edit(ambientSolution, 'fragment', 'clamp(dot(nhat, lightDir), 0.0, 1.0)', 'dot(nhat, lightDir)'),
    },
  ],
};
