import type { ClaimRect, Preset } from '../../core/page';
import { classicPixel } from './formula';

// Where things are on the canvas (fractions; the camera looks at the unit sphere from 4.2 on
// its axis, fov 40°: the sphere's silhouette spans 0.16 … 0.84 of the height, centred).
const SPHERE: ClaimRect = [0.3, 0.17, 0.7, 0.83];
const LEFT_HALF: ClaimRect = [0.1, 0.1, 0.49, 0.9];
const RIGHT_HALF: ClaimRect = [0.51, 0.1, 0.9, 0.9];
// The sphere's lower left, where neither the directional light (3, 4, 5) nor the point light
// (−2.5, 1.5, 2.5) reaches (n·l < 0 for both): only c_e + c_a·l_a is left.
const UNLIT: [number, number] = [0.42, 0.8];
// The highlight of a light straight above the camera's axis (x = 0) sits on the vertical
// centre line: its left half on the left of the divider, its right half on the right.
const highlightHalves = (top: number, bottom: number) => ({
  left: [0.38, top, 0.5, bottom] as ClaimRect,
  right: { rect: [0.5, top, 0.62, bottom] as ClaimRect, mirror: true },
});
const BLINN_BAND = highlightHalves(0.24, 0.48);
// The left half of the highlight of a light at (0, 2, 5). (Mirror images do not compare here: the
// triangulation of a coarse sphere is not mirror-symmetric, and Gouraud shading follows it.)
const GOURAUD_BAND: ClaimRect = [0.38, 0.28, 0.5, 0.56];
const ROUND = { segments: '64' };
// Blinn-Phong's (n·h)^40 at the sphere's centre, lit by the default directional light (3, 4, 5):
// n = e, so n·h = cos(22.5°) (h halfway between e and l, 45° apart).
const BLINN_CENTRE_40 = Math.pow(Math.cos(Math.PI / 8), 40);
const N_DOT_L_CENTRE = 5 / Math.sqrt(50);

/** The lecture's lighting demos (lecture-shaders.md), as URL states of the Lighting page. */
export const presets: Preset[] = [
  {
    id: 'diffuse-probe',
    title: 'Diffuse: the sphere as test probe',
    description: 'color = (n·l) c_light c_d — a Lambertian sphere shows every normal direction at once: full c_d where n faces the light, black past the terminator.',
    state: { 'm.specular': '000000', 'm.ambient': '000000', 'm.diffuse': 'd9a066', compare: 'off' },
    claim: {
      kind: 'all',
      of: [
        // The centre faces the camera: n = (0, 0, 1), n·l = 5/√50 for the light at (3, 4, 5).
        { kind: 'pixelEquals', at: [0.5, 0.5], rgb: classicPixel({ diffuse: 'd9a066', ambient: '000000', nl: N_DOT_L_CENTRE }), tolerance: 2, formula: '(n·l) c_light c_d' },
        { kind: 'pixelEquals', at: UNLIT, rgb: [0, 0, 0], tolerance: 1, formula: 'black past the terminator' },
      ],
    },
  },
  {
    id: 'lecture-diffuse-shader',
    title: "The lecture's diffuse shader",
    description:
      "baseColor (1, .8, .4), lightColor .5, ambientColor (.1, .1, .2), lightDir (0, 0, 1) in view space: ((n·l) c_light + c_ambient) c_d — as the lecture's ShaderMaterial, no colour management (the numbers as written are on screen: the centre is (153, 122, 71)).",
    state: {
      'm.diffuse': 'ffcc66',
      'm.ambient': 'ffcc66',
      'm.specular': '000000',
      ambient: 'rgb(10%,10%,20%)',
      'dir.on': 'false',
      fixedLight: 'z-axis camera',
      fixedIntensity: '0.5',
      colorManagement: 'none',
      compare: 'off',
    },
    claim: {
      kind: 'pixelEquals',
      at: [0.5, 0.5],
      rgb: classicPixel({ diffuse: [1, 0.8, 0.4], lightAmbient: [0.1, 0.1, 0.2], light: 0.5, nl: 1 }, 'none'),
      tolerance: 1,
      formula: '(1·lightColor + ambientColor)·baseColor × 255',
    },
  },
  {
    id: 'phong-specular',
    title: 'Specular: Phong (e·r)^p',
    description: "Phong's highlight, the reflection vector against the eye vector, on the whole sphere (ours); raise p to make it a sharper mirror.",
    state: { 'm.specularModel': 'phong', 'm.specular': 'ffffff', 'm.shininess': '20', 'm.diffuse': '6b2f2f', compare: 'off' },
    // The highlight on screen is ours: switching our model to Blinn-Phong changes it.
    claim: { kind: 'regionsDiffer', a: SPHERE, b: { rect: SPHERE, with: { 'm.specularModel': 'blinn' } }, rmse: 15 },
  },
  {
    id: 'blinn-specular',
    title: 'Specular: Blinn-Phong (n·h)^p',
    description: 'The half-vector form: for the same p its highlight is wider than Phong’s (about 4× the exponent matches). The light is above the camera, so the divider cuts the highlight in two — left Blinn-Phong, right Phong.',
    state: { 'm.specularModel': 'blinn', 'm.specular': 'ffffff', 'm.shininess': '20', 'm.diffuse': '6b2f2f', compare: 'other specular model', 'dir.x': '0', 'dir.y': '4', 'dir.z': '5' },
    // The wider Blinn-Phong half is brighter than the mirrored Phong half.
    claim: { kind: 'regionDarker', a: BLINN_BAND.right, b: BLINN_BAND.left, by: 30 },
  },
  {
    id: 'full-model',
    title: 'Putting it together: the Phong lighting model',
    description: 'c_e + c_a l_a + Σ (n·l) c_light c_d + (n·h)^p c_light c_s, with its own ambient colour (three.js has none): where no light reaches, c_e + c_a l_a is left — blue on ours (left).',
    state: { 'm.emissive': '140806', 'm.ambient': '3355aa', 'm.diffuse': 'c8642a', 'm.specular': 'ffffff', 'm.shininess': '48', ambient: '404040', 'point.on': 'true' },
    claim: { kind: 'pixelEquals', at: UNLIT, rgb: classicPixel({ emissive: '140806', ambient: '3355aa', diffuse: 'c8642a', lightAmbient: '404040' }), tolerance: 2, formula: 'c_e + c_a l_a' },
  },
  {
    id: 'own-ambient',
    title: 'A separate ambient colour',
    description: 'c_a is the material’s own: a blue ambient reflectance under an orange diffuse (left, where the light does not reach) — MeshPhongMaterial cannot do this (right).',
    state: { 'm.ambient': '3060ff', 'm.diffuse': 'ff9030', ambient: '666666', 'm.specular': '222222' },
    claim: { kind: 'pixelEquals', at: UNLIT, rgb: classicPixel({ ambient: '3060ff', diffuse: 'ff9030', lightAmbient: '666666' }), tolerance: 2, formula: 'c_a l_a' },
  },
  {
    id: 'gouraud',
    title: 'Per-vertex (Gouraud) shading',
    description: 'The model at the vertices, colours interpolated: on a coarse sphere the highlight smears into the facets (left). The right half shades the same mesh per fragment; the light is above the camera, so the divider cuts the highlight in two.',
    state: { 'm.shading': 'vertex', segments: '12', 'm.specular': 'ffffff', 'm.shininess': '30', 'dir.x': '0', 'dir.y': '2', 'dir.z': '5', compare: 'other shading' },
    // The left half of the highlight is not the one per-fragment shading draws on a round sphere.
    claim: { kind: 'regionsDiffer', a: GOURAUD_BAND, b: { rect: GOURAUD_BAND, with: { 'm.shading': 'fragment', ...ROUND } }, rmse: 15 },
  },
  {
    id: 'per-fragment',
    title: 'Per-fragment shading',
    description: 'Normals interpolated, the model per pixel: the same coarse sphere keeps a round highlight (left; right: per vertex, the halves of one highlight).',
    state: { 'm.shading': 'fragment', segments: '12', 'm.specular': 'ffffff', 'm.shininess': '30', 'dir.x': '0', 'dir.y': '2', 'dir.z': '5', compare: 'other shading' },
    claim: {
      kind: 'all',
      of: [
        // Per fragment, the coarse sphere's highlight is close to a round sphere's …
        { kind: 'regionsMatch', a: GOURAUD_BAND, b: { rect: GOURAUD_BAND, with: ROUND }, rmse: 10 },
        // … per vertex, it is not.
        { kind: 'regionsDiffer', a: { rect: GOURAUD_BAND, with: { 'm.shading': 'vertex' } }, b: { rect: GOURAUD_BAND, with: ROUND }, rmse: 15 },
      ],
    },
  },
  {
    id: 'z-axis-camera',
    title: 'Does it make a difference? Z-axis camera',
    description: 'const vec3 lightDir = (0, 0, 1) in view coordinates: the light comes from the eye — the middle of the picture is lit full on — and follows the camera as you orbit (the camera looks down from 40°).',
    state: { fixedLight: 'z-axis camera', 'dir.on': 'false', 'm.specular': '444444', elevation: '40', compare: 'off' },
    claim: {
      kind: 'all',
      of: [
        // n = l = e at the centre: c_a l_a + c_light c_d + c_light c_s.
        { kind: 'pixelEquals', at: [0.5, 0.5], rgb: classicPixel({ diffuse: 'c8743a', specular: '444444', lightAmbient: '1a1a26', nl: 1, s: 1 }), tolerance: 2, formula: 'c_a l_a + c_d + c_s' },
        // The light follows the camera: from the side, the same picture.
        { kind: 'regionsMatch', a: SPHERE, b: { rect: SPHERE, with: { elevation: '0' } }, rmse: 2 },
      ],
    },
  },
  {
    id: 'y-axis-camera',
    title: 'Does it make a difference? Y-axis camera',
    description: 'lightDir = (0, 1, 0) in view coordinates: always from the top of the screen, whichever way you orbit. The camera looks down from 40°, so this is not the sky.',
    state: { fixedLight: 'y-axis camera', 'dir.on': 'false', 'm.specular': '444444', elevation: '40', compare: 'off' },
    claim: {
      kind: 'all',
      of: [
        { kind: 'regionsDiffer', a: SPHERE, b: { rect: SPHERE, demo: 'y-axis-world' }, rmse: 20 },
        { kind: 'regionsMatch', a: SPHERE, b: { rect: SPHERE, with: { elevation: '0' } }, rmse: 2 },
      ],
    },
  },
  {
    id: 'y-axis-world',
    title: 'Does it make a difference? Y-axis world',
    description: 'lightDir = (0, 1, 0) in world coordinates: from the sky; orbit and the lit side stays put. The camera looks down from 40°: the lit cap is the top of the sphere, not of the screen.',
    state: { fixedLight: 'y-axis world', 'dir.on': 'false', 'm.specular': '444444', elevation: '40', compare: 'off' },
    claim: {
      kind: 'all',
      of: [
        { kind: 'regionsDiffer', a: SPHERE, b: { rect: SPHERE, demo: 'y-axis-camera' }, rmse: 20 },
        { kind: 'regionsDiffer', a: SPHERE, b: { rect: SPHERE, with: { elevation: '0' } }, rmse: 20 },
      ],
    },
  },
  {
    id: 'world-space',
    title: 'Lighting in world space',
    description: 'The same image computed in world coordinates instead of view coordinates (space = world), from a camera off every axis.',
    state: { 'm.space': 'world', 'point.on': 'true', 'm.specular': 'ffffff', azimuth: '35', elevation: '30' },
    claim: { kind: 'regionsMatch', a: [0, 0, 1, 1], b: { rect: [0, 0, 1, 1], with: { 'm.space': 'view' } }, rmse: 1 },
  },
  {
    id: 'two-sided',
    title: 'Two-sided lighting',
    description:
      "A plane seen from behind, the light on its other side. three's DoubleSide turns the back face's normal towards us, so there n·l < 0: left, twoSided — the lecture's abs(n·l) — lights it as if the light shone through; right, twoSided off — clamp(n·l, 0, 1) — leaves it dark.",
    state: { probe: 'plane', 'm.twoSided': 'true', compare: 'other twoSided', azimuth: '172', elevation: '6' },
    claim: { kind: 'regionDarker', a: [0.53, 0.3, 0.68, 0.7], b: [0.32, 0.3, 0.47, 0.7], by: 60 },
  },
  {
    id: 'vertex-colors',
    title: 'Colour from the vertices',
    description: 'c_d and c_a from a colour attribute (0.5 + 0.5 n, interpolated as a varying): the sphere wears its normals.',
    state: { colorSource: 'vertex', 'm.diffuse': 'ffffff', 'm.specular': '333333', compare: 'off' },
    // n = (0, 0, 1) at the centre: the attribute is (0.5, 0.5, 1).
    claim: {
      kind: 'pixelEquals',
      at: [0.5, 0.5],
      rgb: classicPixel({ diffuse: 'ffffff', vertexColor: [0.5, 0.5, 1], specular: '333333', lightAmbient: '1a1a26', nl: N_DOT_L_CENTRE, s: BLINN_CENTRE_40 }),
      tolerance: 2,
      formula: 'c_a l_a + (n·l) c_light c_d + (n·h)^p c_light c_s, c_d = c_a = (0.5, 0.5, 1)',
    },
  },
  {
    id: 'texture-color',
    title: 'Colour from a texture',
    description: 'c_d and c_a read from a texture map (times a white diffuse colour): the UV grid on ours (left) and on MeshPhongMaterial (right).',
    state: { colorSource: 'texture', 'm.diffuse': 'ffffff', 'm.specular': '333333' },
    claim: { kind: 'regionsDiffer', a: LEFT_HALF, b: { rect: LEFT_HALF, with: { colorSource: 'uniform' } }, rmse: 30 },
  },
  {
    id: 'three-lights',
    title: "three.js's lights",
    description:
      "Ambient, hemisphere, directional, point and spot lights, read from three’s scene graph. Ours with brdf 'three' (MeshPhongMaterial's maths, its ambient colour the diffuse one): the two halves are one picture.",
    state: { hemisphere: 'true', 'point.on': 'true', 'spot.on': 'true', 'm.brdf': 'three', 'm.specular': 'ffffff', 'm.shininess': '40' },
    // three's half is what ours draws there.
    claim: { kind: 'regionsMatch', a: RIGHT_HALF, b: { rect: RIGHT_HALF, with: { compare: 'off' } }, rmse: 1.5 },
  },
  {
    id: 'brdf-three',
    title: "What three does differently: brdf 'three'",
    description:
      "Left the lecture's classic model, right ours with brdf 'three': the diffuse term divided by π (darker under the same lights) and three's normalised Blinn-Phong with Fresnel (a brighter highlight) — exactly MeshPhongMaterial's picture.",
    state: { compare: 'other brdf', 'point.on': 'true' },
    claim: {
      kind: 'all',
      of: [
        // The right half is MeshPhongMaterial's, lights not compensated.
        { kind: 'regionsMatch', a: RIGHT_HALF, b: { rect: RIGHT_HALF, with: { compare: 'MeshPhongMaterial', piCompensate: 'false' } }, rmse: 1.5 },
        // … and not the classic model's.
        { kind: 'regionsDiffer', a: RIGHT_HALF, b: { rect: RIGHT_HALF, with: { compare: 'off' } }, rmse: 15 },
      ],
    },
  },
  {
    id: 'no-recompile',
    title: 'Adding lights without recompiling',
    description: 'Eight extra point lights: change their number and watch three’s program count grow while ours stays at one.',
    state: { extraLights: '8', 'dir.intensity': '0.3', 'm.specular': 'ffffff' },
    claim: { kind: 'regionsDiffer', a: SPHERE, b: { rect: SPHERE, with: { extraLights: '0' } }, rmse: 30 },
  },
];
