import type { Exercise, ExerciseView, Triple } from '../types';
import { viewLight } from './diffuse';
import { edit, unit } from './edit';
import { fragment, VIEW_VERTEX } from './template';

// Exercises 7–8: where the colour comes from (a vertex attribute) and where lighting is
// computed (the vertex shader: Gouraud shading).

const COLOUR_VERTEX = `varying vec3 fNormal;
varying vec3 fPosition;
varying vec3 fColor;
// 'color', the geometry's colour attribute, is provided by three.js (vertexColors)

void main() {
  fNormal = normalize(normalMatrix * normal);
  fColor = color;
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  fPosition = viewPosition.xyz;
  gl_Position = projectionMatrix * viewPosition;
}
`;

const COLOUR_DECLARE = `varying vec3 fNormal;
varying vec3 fPosition;
varying vec3 fColor;
uniform vec3 lightDir;   // unit, view coordinates
uniform vec3 lightColor;
uniform vec3 ambientColor;`;

const colourSolution = {
  vertex: COLOUR_VERTEX,
  fragment: fragment(COLOUR_DECLARE, `vec3 nhat = normalize(fNormal);\nfloat light = clamp(dot(nhat, lightDir), 0.0, 1.0);\ngl_FragColor = vec4((light * lightColor + ambientColor) * fColor, 1.0);`),
};

const COLOUR_VIEWS: ExerciseView[] = [
  { label: 'front camera, light upper right', camera: [0, 0, 4.2], uniforms: { lightDir: unit([0.6, 0.7, 1]), lightColor: [0.9, 0.9, 0.9], ambientColor: [0.1, 0.1, 0.15] } },
  { label: 'camera from below, light from the left', camera: [-1.5, -2.8, 2.6], uniforms: { lightDir: unit([-1, 0.1, 0.5]), lightColor: [1, 0.9, 0.75], ambientColor: [0.2, 0.2, 0.2] } },
];

export const vertexColour: Exercise = {
  id: 'vertex-colour',
  title: 'Colour from a vertex attribute',
  slide: 'Where do those values come from?',
  statement:
    "The surface colour c_d is no longer a uniform: every vertex of the knot carries one in the attribute 'color'. Pass it to the fragment shader as a varying and light it as before: (max(n̂·l̂, 0) × lightColor + ambientColor) × colour.",
  geometry: 'colouredKnot',
  vertexColors: true,
  starter: {
    vertex: VIEW_VERTEX,
    fragment: fragment(COLOUR_DECLARE.replace('varying vec3 fColor;\n', ''), `vec3 nhat = normalize(fNormal);\nfloat light = clamp(dot(nhat, lightDir), 0.0, 1.0);\n// TODO: the colour comes from the vertices\ngl_FragColor = vec4((light * lightColor + ambientColor) * vec3(1.0), 1.0);`),
  },
  solution: colourSolution,
  hints: [
    "Declare 'varying vec3 fColor;' in both shaders; in the vertex shader, fColor = color;",
    'The rasteriser interpolates the varying between the vertices, as it does the normal.',
  ],
  views: COLOUR_VIEWS,
  target: (view) => ({
    material: 'phong',
    options: { diffuse: [1, 1, 1], specular: [0, 0, 0], vertexColors: true, fixedLights: [viewLight(view.uniforms.lightDir, view.uniforms.lightColor)] },
    ambientLight: view.uniforms.ambientColor as Triple,
  }),
  mistakes: [
    {
      id: 'colour-unlit',
      message: 'The vertex colour is shown as it is, unlit: it is the material colour c_d, so the light must multiply it.',
      code: edit(colourSolution, 'fragment', 'gl_FragColor = vec4((light * lightColor + ambientColor) * fColor, 1.0);', 'gl_FragColor = vec4(fColor, 1.0);'),
    },
    {
      id: 'ambient-uncoloured',
      message: 'The ambient light is added without the vertex colour: it lights the material too — (light * lightColor + ambientColor) * fColor.',
      code: edit(colourSolution, 'fragment', '(light * lightColor + ambientColor) * fColor', 'light * lightColor * fColor + ambientColor'),
    },
  ],
};

const GOURAUD_DECLARE = `uniform vec3 lightDir;   // unit, view coordinates
uniform vec3 lightColor;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;`;

const GOURAUD_VERTEX = `${GOURAUD_DECLARE}
varying vec3 fColor;

void main() {
  vec3 n = normalize(normalMatrix * normal);
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  vec3 e = normalize(-viewPosition.xyz);
  float nl = dot(n, lightDir);
  vec3 h = normalize(lightDir + e);
  float s = step(0.0, nl) * pow(max(dot(n, h), 0.0), shininess);
  // the colour of this vertex; the rasteriser interpolates it
  fColor = max(nl, 0.0) * lightColor * baseColor + s * lightColor * specularColor;
  gl_Position = projectionMatrix * viewPosition;
}
`;

const gouraudSolution = { vertex: GOURAUD_VERTEX, fragment: `varying vec3 fColor;\n\nvoid main() {\n  gl_FragColor = vec4(fColor, 1.0);\n}\n` };

// The same model per fragment: the mistake of lighting in the wrong stage.
const perFragment = {
  vertex: VIEW_VERTEX,
  fragment: fragment(
    `varying vec3 fNormal;\nvarying vec3 fPosition;\n${GOURAUD_DECLARE}`,
    `vec3 n = normalize(fNormal);\nvec3 e = normalize(-fPosition);\nfloat nl = dot(n, lightDir);\nvec3 h = normalize(lightDir + e);\nfloat s = step(0.0, nl) * pow(max(dot(n, h), 0.0), shininess);\ngl_FragColor = vec4(max(nl, 0.0) * lightColor * baseColor + s * lightColor * specularColor, 1.0);`,
  ),
};

const GOURAUD_VIEWS: ExerciseView[] = [
  {
    label: 'front camera, light upper left',
    camera: [0, 0, 3.6],
    uniforms: { lightDir: unit([-0.4, 0.5, 1]), lightColor: [1, 1, 1], baseColor: [0.55, 0.2, 0.15], specularColor: [0.9, 0.9, 0.9], shininess: 20 },
  },
  {
    label: 'camera from the side, light right',
    camera: [2.6, 1.2, 2.2],
    uniforms: { lightDir: unit([0.8, 0.2, 0.6]), lightColor: [0.9, 0.95, 1], baseColor: [0.2, 0.4, 0.55], specularColor: [1, 0.9, 0.7], shininess: 40 },
  },
];

export const gouraud: Exercise = {
  id: 'gouraud',
  title: 'Per-vertex (Gouraud) lighting',
  slide: 'Where to implement lighting?',
  statement:
    "Light the coarse sphere the old way: compute diffuse + Blinn-Phong at every vertex, in the vertex shader, and let the rasteriser interpolate the colour. The highlight will show the triangles — that is the point. (The vertex shader receives the uniforms too.)",
  geometry: 'coarseSphere',
  starter: {
    vertex: `${GOURAUD_DECLARE}\nvarying vec3 fColor;\n\nvoid main() {\n  vec3 n = normalize(normalMatrix * normal);\n  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);\n  // TODO: light this vertex\n  fColor = baseColor;\n  gl_Position = projectionMatrix * viewPosition;\n}\n`,
    fragment: gouraudSolution.fragment,
  },
  solution: gouraudSolution,
  hints: [
    'Everything you computed per fragment moves to the vertex shader: n, ê = normalize(-viewPosition.xyz), ĥ, the two terms.',
    'The fragment shader only writes the interpolated colour.',
  ],
  views: GOURAUD_VIEWS,
  target: (view) => ({
    material: 'phong',
    options: {
      diffuse: view.uniforms.baseColor as Triple,
      specular: view.uniforms.specularColor as Triple,
      shininess: view.uniforms.shininess as number,
      shading: 'vertex',
      fixedLights: [viewLight(view.uniforms.lightDir, view.uniforms.lightColor)],
    },
  }),
  mistakes: [
    {
      id: 'per-fragment',
      message: 'The highlight is smooth and round: this is per-fragment (Phong) shading. Gouraud shading lights each vertex in the vertex shader and interpolates the colour.',
      code: perFragment,
    },
    {
      id: 'no-specular',
      message: 'The highlight is missing: add the Blinn-Phong term s × lightColor × specularColor at each vertex.',
      code: edit(gouraudSolution, 'vertex', ' + s * lightColor * specularColor;', ';'),
    },
  ],
};
