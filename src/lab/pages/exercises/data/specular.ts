import type { Exercise, ExerciseView, Triple } from '../types';
import { viewLight } from './diffuse';
import { edit, unit } from './edit';
import { fragment, VIEW_VERTEX } from './template';

// Exercises 4–6: the specular term (Phong's e·r, Blinn's n·h) and the whole model.

const DECLARE = `varying vec3 fNormal;
varying vec3 fPosition;   // view coordinates: the eye is at the origin
uniform vec3 lightDir;    // unit vector towards the light, view coordinates
uniform vec3 lightColor;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;`;

const STARTER = fragment(DECLARE, `vec3 n = normalize(fNormal);\nfloat diffuse = max(dot(n, lightDir), 0.0);\n// TODO: add the specular highlight\ngl_FragColor = vec4(diffuse * lightColor * baseColor, 1.0);`);

const DIFFUSE = `vec3 n = normalize(fNormal);
vec3 e = normalize(-fPosition);
float nl = dot(n, lightDir);
float diffuse = max(nl, 0.0);`;
const OUT = `gl_FragColor = vec4(diffuse * lightColor * baseColor + s * lightColor * specularColor, 1.0);`;

const phongSolution = {
  vertex: VIEW_VERTEX,
  fragment: fragment(DECLARE, `${DIFFUSE}\nvec3 r = reflect(-lightDir, n);\n// no highlight where the light is behind the surface\nfloat s = step(0.0, nl) * pow(max(dot(e, r), 0.0), shininess);\n${OUT}`),
};
const blinnSolution = {
  vertex: VIEW_VERTEX,
  fragment: fragment(DECLARE, `${DIFFUSE}\nvec3 h = normalize(lightDir + e);\n// no highlight where the light is behind the surface\nfloat s = step(0.0, nl) * pow(max(dot(n, h), 0.0), shininess);\n${OUT}`),
};

const VIEWS: ExerciseView[] = [
  {
    label: 'front camera, light upper left',
    camera: [0, 0, 4.2],
    uniforms: { lightDir: unit([-0.5, 0.6, 1]), lightColor: [1, 1, 1], baseColor: [0.6, 0.25, 0.1], specularColor: [0.9, 0.9, 0.9], shininess: 30 },
  },
  {
    label: 'camera from the right, light low, shinier',
    camera: [3.3, -0.8, 2.4],
    uniforms: { lightDir: unit([0.9, -0.3, 0.5]), lightColor: [0.9, 0.95, 1], baseColor: [0.15, 0.35, 0.6], specularColor: [1, 0.85, 0.6], shininess: 80 },
  },
  {
    // light from behind the knot: only rims are lit, and a highlight where n·l < 0 would show
    label: 'camera above, light from behind',
    camera: [0.6, 2.2, 3.6],
    uniforms: { lightDir: unit([0.25, 0.35, -1]), lightColor: [1, 1, 1], baseColor: [0.6, 0.5, 0.2], specularColor: [0.9, 0.9, 0.9], shininess: 30 },
  },
];

const specularTarget = (view: ExerciseView, specularModel: 'phong' | 'blinn') => ({
  material: 'phong' as const,
  options: {
    diffuse: view.uniforms.baseColor as Triple,
    specular: view.uniforms.specularColor as Triple,
    shininess: view.uniforms.shininess as number,
    specularModel,
    fixedLights: [viewLight(view.uniforms.lightDir, view.uniforms.lightColor)],
  },
});

const UNGATED = 'A highlight shows where the light is behind the surface: the specular term needs n̂·l̂ > 0 too — multiply it by step(0.0, nl).';

export const phongSpecular: Exercise = {
  id: 'phong-specular',
  title: 'Phong specular (e·r)',
  slide: 'Phong Model',
  statement:
    "Add Phong's highlight to the diffuse term: s = max(ê·r̂, 0)^p with r̂ = reflect(−l̂, n̂) and ê the unit vector to the eye; colour = diffuse × lightColor × baseColor + s × lightColor × specularColor. No highlight where n̂·l̂ ≤ 0.",
  geometry: 'knot',
  starter: { vertex: VIEW_VERTEX, fragment: STARTER },
  solution: phongSolution,
  hints: [
    'In view coordinates the eye sits at the origin: ê = normalize(-fPosition).',
    'reflect(I, N) reflects an incoming direction I: the light travels along −l̂.',
    'pow(max(dot(e, r), 0.0), shininess) — and multiply by step(0.0, nl) so a light behind the surface makes no highlight.',
  ],
  views: VIEWS,
  target: (view) => specularTarget(view, 'phong'),
  mistakes: [
    {
      id: 'reflect-sign',
      message: 'The highlight is in the wrong place: reflect(lightDir, n) mirrors the direction towards the light. The light travels along −l̂: r̂ = reflect(-lightDir, n).',
      code: edit(phongSolution, 'fragment', 'reflect(-lightDir, n)', 'reflect(lightDir, n)'),
    },
    {
      id: 'eye-unnormalized',
      message: 'The eye vector is not a unit vector: -fPosition is as long as the distance to the camera, so ê·r̂ is far above 1 and the highlight floods the surface. ê = normalize(-fPosition).',
      code: edit(phongSolution, 'fragment', 'normalize(-fPosition)', '(-fPosition)'),
    },
    { id: 'ungated', message: UNGATED, code: edit(phongSolution, 'fragment', 'step(0.0, nl) * ', '') },
  ],
};

export const blinnPhong: Exercise = {
  id: 'blinn-phong',
  title: 'Blinn-Phong (n·h)',
  slide: 'An Alternate Way to Compute',
  statement:
    'The same highlight the other way: s = max(n̂·ĥ, 0)^p with the half-way vector ĥ = normalize(l̂ + ê). It is what three.js and the full model use. Again no highlight where n̂·l̂ ≤ 0.',
  geometry: 'knot',
  starter: { vertex: VIEW_VERTEX, fragment: STARTER },
  solution: blinnSolution,
  hints: ['ê = normalize(-fPosition), as for Phong.', 'ĥ lies half-way between l̂ and ê: their sum, normalised.', 'For the same p, n̂·ĥ gives a wider highlight than ê·r̂.'],
  views: VIEWS,
  target: (view) => specularTarget(view, 'blinn'),
  mistakes: [
    {
      id: 'phong-for-blinn',
      message: "That is Phong's ê·r̂ highlight (smaller for the same shininess). Blinn-Phong takes n̂·ĥ with the half-way vector ĥ = normalize(l̂ + ê).",
      code: { vertex: VIEW_VERTEX, fragment: phongSolution.fragment },
    },
    {
      id: 'h-unnormalized',
      message: 'The half-way vector is not normalised: l̂ + ê is longer than 1, so n·h exceeds 1 and the highlight spreads. ĥ = normalize(lightDir + e).',
      code: edit(blinnSolution, 'fragment', 'normalize(lightDir + e)', '(lightDir + e)'),
    },
    { id: 'ungated', message: UNGATED, code: edit(blinnSolution, 'fragment', 'step(0.0, nl) * ', '') },
  ],
};

const FULL_DECLARE = `varying vec3 fNormal;
varying vec3 fPosition;
uniform vec3 emissive;       // c_e
uniform vec3 ambient;        // c_a, the material's ambient colour
uniform vec3 ambientLight;   // l_a
uniform vec3 baseColor;      // c_d
uniform vec3 specularColor;  // c_s
uniform float shininess;     // p
uniform vec3 light1Dir;      // unit, view coordinates
uniform vec3 light1Color;
uniform vec3 light2Dir;
uniform vec3 light2Color;`;

const fullSolution = {
  vertex: VIEW_VERTEX,
  fragment: fragment(
    `${FULL_DECLARE}

// One light's diffuse and Blinn-Phong specular terms.
vec3 shade(vec3 n, vec3 e, vec3 l, vec3 lightColor) {
  float nl = dot(n, l);
  vec3 h = normalize(l + e);
  float s = step(0.0, nl) * pow(max(dot(n, h), 0.0), shininess);
  return max(nl, 0.0) * lightColor * baseColor + s * lightColor * specularColor;
}`,
    `vec3 n = normalize(fNormal);
vec3 e = normalize(-fPosition);
vec3 color = emissive + ambient * ambientLight;
color += shade(n, e, light1Dir, light1Color);
color += shade(n, e, light2Dir, light2Color);
gl_FragColor = vec4(color, 1.0);`,
  ),
};

const FULL_VIEWS: ExerciseView[] = [
  {
    label: 'front camera, key light left, fill right',
    camera: [0, 0, 4.2],
    uniforms: {
      emissive: [0.05, 0.0, 0.08],
      ambient: [0.2, 0.3, 0.6],
      ambientLight: [0.25, 0.25, 0.25],
      baseColor: [0.7, 0.35, 0.15],
      specularColor: [0.8, 0.8, 0.8],
      shininess: 40,
      light1Dir: unit([-0.7, 0.5, 0.8]),
      light1Color: [0.9, 0.85, 0.8],
      light2Dir: unit([1, -0.2, 0.3]),
      light2Color: [0.2, 0.35, 0.5],
    },
  },
  {
    label: 'camera above, lights swapped, glowing',
    camera: [1.2, 3.4, 2.2],
    uniforms: {
      emissive: [0.15, 0.05, 0.0],
      ambient: [0.5, 0.4, 0.1],
      ambientLight: [0.15, 0.2, 0.3],
      baseColor: [0.2, 0.5, 0.3],
      specularColor: [1, 0.9, 0.7],
      shininess: 90,
      light1Dir: unit([0.8, 0.6, 0.3]),
      light1Color: [0.5, 0.45, 0.4],
      light2Dir: unit([-0.6, 0.1, 0.8]),
      light2Color: [0.7, 0.8, 1],
    },
  },
];

export const fullModel: Exercise = {
  id: 'full-model',
  title: 'The full model, with emissive',
  slide: 'The Phong Lighting Model',
  statement:
    'Put it together for two lights: colour = c_e + c_a·l_a + Σ over the lights of ( max(n̂·l̂, 0)·c_light·c_d + max(n̂·ĥ, 0)^p·c_light·c_s ). Here the ambient colour c_a is the material’s own, not c_d.',
  geometry: 'knot',
  starter: { vertex: VIEW_VERTEX, fragment: fragment(FULL_DECLARE, `vec3 n = normalize(fNormal);\n// TODO: emissive + ambient + both lights\ngl_FragColor = vec4(baseColor, 1.0);`) },
  solution: fullSolution,
  hints: [
    'Write one function for one light (diffuse + Blinn-Phong) and call it for each light.',
    'Emissive and ambient are added once, not per light.',
    'The ambient term is c_a × l_a: the uniforms ambient and ambientLight.',
  ],
  views: FULL_VIEWS,
  target: (view) => {
    const u = view.uniforms;
    return {
      material: 'phong',
      options: {
        emissive: u.emissive as Triple,
        ambient: u.ambient as Triple,
        diffuse: u.baseColor as Triple,
        specular: u.specularColor as Triple,
        shininess: u.shininess as number,
        fixedLights: [viewLight(u.light1Dir, u.light1Color), viewLight(u.light2Dir, u.light2Color)],
      },
      ambientLight: u.ambientLight as Triple,
    };
  },
  mistakes: [
    { id: 'no-emissive', message: 'The emissive colour c_e is missing: the material’s own glow is added once, before the lights.', code: edit(fullSolution, 'fragment', 'emissive + ambient * ambientLight', 'ambient * ambientLight') },
    { id: 'one-light', message: 'Only one light: the model sums over every light — call the light term for light 2 as well.', code: edit(fullSolution, 'fragment', 'color += shade(n, e, light2Dir, light2Color);\n', '') },
    {
      id: 'ambient-diffuse',
      message: 'The ambient term uses the diffuse colour: in this exercise the material has its own ambient colour, c_a (the uniform ambient) × l_a.',
      code: edit(fullSolution, 'fragment', 'ambient * ambientLight', 'baseColor * ambientLight'),
    },
  ],
};
