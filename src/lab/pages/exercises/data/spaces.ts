import type { Exercise, ExerciseView, Triple } from '../types';
import { edit, unit } from './edit';
import { fragment, VIEW_VERTEX } from './template';

// Exercises 9–10: the lecture's "What coordinate system?" — a point light given in view
// coordinates, then lighting in world coordinates.

const POINT_DECLARE = `varying vec3 fNormal;
varying vec3 fPosition;   // view coordinates
uniform vec3 lightPos;    // the point light's position, view coordinates
uniform vec3 lightColor;
uniform vec3 baseColor;`;

const pointSolution = {
  vertex: VIEW_VERTEX,
  fragment: fragment(POINT_DECLARE, `vec3 nhat = normalize(fNormal);\nvec3 lhat = normalize(lightPos - fPosition);\nfloat light = clamp(dot(nhat, lhat), 0.0, 1.0);\ngl_FragColor = vec4(light * lightColor * baseColor, 1.0);`),
};

const POINT_VIEWS: ExerciseView[] = [
  { label: 'front camera, light close, upper right', camera: [0, 0, 4.2], uniforms: { lightPos: [1.2, 1.0, -2.6], lightColor: [1, 0.95, 0.85], baseColor: [0.9, 0.75, 0.5] } },
  { label: 'camera to the left, light low left', camera: [-3, 0.6, 2.8], uniforms: { lightPos: [-1.4, -0.9, -3.0], lightColor: [0.75, 0.85, 1], baseColor: [0.6, 0.85, 0.7] } },
];

export const pointLightView: Exercise = {
  id: 'point-light-view',
  title: 'A point light in view coordinates',
  slide: 'Light Geometry 2: Point Light',
  statement:
    'The light is now a point, lightPos, given in view coordinates (it moves with the camera). Its direction changes over the surface: l̂ = normalize(lightPos − fPosition). Diffuse only, no fall-off with distance.',
  geometry: 'knot',
  starter: { vertex: VIEW_VERTEX, fragment: fragment(POINT_DECLARE, `vec3 nhat = normalize(fNormal);\n// TODO: the unit vector towards the light, at this point\ngl_FragColor = vec4(baseColor, 1.0);`) },
  solution: pointSolution,
  hints: ['fPosition and lightPos are in the same space (view), so their difference is meaningful.', 'l̂ points from the surface towards the light.'],
  views: POINT_VIEWS,
  target: (view) => ({
    material: 'phong',
    options: {
      diffuse: view.uniforms.baseColor as Triple,
      specular: [0, 0, 0],
      // decay 0: no fall-off, as the lecture's shader
      fixedLights: [{ type: 'point', frame: 'view', position: view.uniforms.lightPos as Triple, color: view.uniforms.lightColor as Triple, decay: 0 }],
    },
  }),
  mistakes: [
    {
      id: 'light-vector-reversed',
      message: 'The light vector points from the light to the surface (the slide writes fPosition - lightPos): l̂ must point towards the light, normalize(lightPos - fPosition).',
      code: edit(pointSolution, 'fragment', 'normalize(lightPos - fPosition)', 'normalize(fPosition - lightPos)'),
    },
    {
      id: 'as-directional',
      message: 'The light is treated as directional: normalize(lightPos) is the same everywhere. A point light’s direction depends on the point: subtract fPosition.',
      code: edit(pointSolution, 'fragment', 'normalize(lightPos - fPosition)', 'normalize(lightPos)'),
    },
  ],
};

const WORLD_VERTEX = `varying vec3 wNormal;
varying vec3 wPosition;

void main() {
  // normals go by the inverse transpose of the model matrix
  wNormal = normalize(transpose(inverse(mat3(modelMatrix))) * normal);
  vec4 world = modelMatrix * vec4(position, 1.0);
  wPosition = world.xyz;
  gl_Position = projectionMatrix * viewMatrix * world;
}
`;

const WORLD_DECLARE = `varying vec3 wNormal;
varying vec3 wPosition;
uniform vec3 lightDir;    // unit vector towards the light, WORLD coordinates
uniform vec3 lightColor;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;
// cameraPosition (world coordinates) is provided by three.js`;

const WORLD_BODY = (n: string, e: string) => `vec3 n = normalize(${n});
vec3 e = normalize(${e});
float nl = dot(n, lightDir);
vec3 h = normalize(lightDir + e);
float s = step(0.0, nl) * pow(max(dot(n, h), 0.0), shininess);
gl_FragColor = vec4(max(nl, 0.0) * lightColor * baseColor + s * lightColor * specularColor, 1.0);`;

const worldSolution = { vertex: WORLD_VERTEX, fragment: fragment(WORLD_DECLARE, WORLD_BODY('wNormal', 'cameraPosition - wPosition')) };

const WORLD_VIEWS: ExerciseView[] = [
  {
    label: 'front camera, light from above',
    camera: [0, 0, 4.2],
    uniforms: { lightDir: unit([0.3, 1, 0.4]), lightColor: [1, 1, 1], baseColor: [0.65, 0.3, 0.2], specularColor: [0.8, 0.8, 0.8], shininess: 40 },
  },
  {
    label: 'camera right, knot turned, light from the left',
    camera: [3.4, 0.9, 2.2],
    rotation: [0.4, 0.9, 0],
    uniforms: { lightDir: unit([-1, 0.4, 0.3]), lightColor: [0.9, 0.9, 1], baseColor: [0.25, 0.45, 0.65], specularColor: [1, 0.9, 0.7], shininess: 60 },
  },
];

export const worldSpace: Exercise = {
  id: 'world-space',
  title: 'Lighting in world coordinates',
  slide: 'What coordinate system?',
  statement:
    'The light is fixed in the scene: lightDir is in world coordinates. Light the knot (diffuse + Blinn-Phong) in world coordinates: the normal by the model matrix’s inverse transpose, the position by the model matrix, and the eye vector towards cameraPosition.',
  geometry: 'knot',
  starter: {
    vertex: VIEW_VERTEX,
    fragment: fragment(WORLD_DECLARE.replace('varying vec3 wNormal;\nvarying vec3 wPosition;', 'varying vec3 fNormal;\nvarying vec3 fPosition;'), WORLD_BODY('fNormal', '-fPosition')),
  },
  solution: worldSolution,
  hints: [
    'The starter lights view-space vectors with a world-space light: both must be in one space.',
    'wNormal = normalize(transpose(inverse(mat3(modelMatrix))) * normal); wPosition = (modelMatrix * vec4(position, 1.0)).xyz.',
    'The eye vector in world coordinates: normalize(cameraPosition - wPosition).',
  ],
  views: WORLD_VIEWS,
  target: (view) => ({
    material: 'phong',
    options: {
      space: 'world',
      diffuse: view.uniforms.baseColor as Triple,
      specular: view.uniforms.specularColor as Triple,
      shininess: view.uniforms.shininess as number,
      fixedLights: [{ type: 'directional', frame: 'world', direction: view.uniforms.lightDir as Triple, color: view.uniforms.lightColor as Triple }],
    },
  }),
  mistakes: [
    {
      id: 'view-for-world',
      message: 'View against world space: your normal and eye vector are in view coordinates, the light in world coordinates, so the lighting turns with the camera. Bring the normal and position to world space (modelMatrix).',
      code: { vertex: VIEW_VERTEX, fragment: fragment(WORLD_DECLARE.replace('varying vec3 wNormal;\nvarying vec3 wPosition;', 'varying vec3 fNormal;\nvarying vec3 fPosition;'), WORLD_BODY('fNormal', '-fPosition')) },
    },
    {
      id: 'object-normal',
      message: 'The normal is in the object’s own coordinates: when the knot turns (the second view), the lighting stays glued to it. Transform it by the model matrix’s inverse transpose.',
      code: edit(worldSolution, 'vertex', 'normalize(transpose(inverse(mat3(modelMatrix))) * normal)', 'normal'),
    },
    {
      id: 'eye-view',
      message: 'The eye vector is taken as if the eye were at the origin (true in view coordinates only): in world coordinates it is normalize(cameraPosition - wPosition).',
      code: edit(worldSolution, 'fragment', 'normalize(cameraPosition - wPosition)', 'normalize(-wPosition)'),
    },
  ],
};
