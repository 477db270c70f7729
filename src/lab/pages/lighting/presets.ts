import type { Preset } from '../../core/page';

/** The lecture's lighting demos (lecture-shaders.md), as URL states of the Lighting page. */
export const presets: Preset[] = [
  {
    id: 'diffuse-probe',
    title: 'Diffuse: the sphere as test probe',
    description: 'color = (n·l) c_light c_d — a Lambertian sphere shows every normal direction at once.',
    state: { 'm.specular': '000000', 'm.ambient': '000000', 'm.diffuse': 'd9a066' },
  },
  {
    id: 'lecture-diffuse-shader',
    title: "The lecture's diffuse shader",
    description: 'baseColor (1, .8, .4), lightColor .5, ambientColor (.1, .1, .2), lightDir (0, 0, 1) in view space: ((n·l) c_light + c_ambient) c_d.',
    state: { 'm.diffuse': 'ffcc66', 'm.ambient': 'ffcc66', 'm.specular': '000000', ambient: '1a1a33', 'dir.on': 'false', fixedLight: 'z-axis camera', compare: 'off' },
  },
  {
    id: 'phong-specular',
    title: 'Specular: Phong (e·r)^p',
    description: "Phong's highlight, the reflection vector against the eye vector; raise p to make it a sharper mirror.",
    state: { 'm.specularModel': 'phong', 'm.specular': 'ffffff', 'm.shininess': '20', 'm.diffuse': '6b2f2f' },
  },
  {
    id: 'blinn-specular',
    title: 'Specular: Blinn-Phong (n·h)^p',
    description: 'The half-vector form: for the same p its highlight is wider than Phong’s (about 4× the exponent matches). Right: Phong.',
    state: { 'm.specularModel': 'blinn', 'm.specular': 'ffffff', 'm.shininess': '20', 'm.diffuse': '6b2f2f', compare: 'other specular model' },
  },
  {
    id: 'full-model',
    title: 'Putting it together: the Phong lighting model',
    description: 'c_e + c_a l_a + Σ (n·l) c_light c_d + (n·h)^p c_light c_s, with its own ambient colour (three.js has none).',
    state: { 'm.emissive': '140806', 'm.ambient': '3355aa', 'm.diffuse': 'c8642a', 'm.specular': 'ffffff', 'm.shininess': '48', ambient: '404040', 'point.on': 'true' },
  },
  {
    id: 'own-ambient',
    title: 'A separate ambient colour',
    description: 'c_a is the material’s own: a blue ambient reflectance under an orange diffuse — MeshPhongMaterial cannot do this.',
    state: { 'm.ambient': '3060ff', 'm.diffuse': 'ff9030', ambient: '666666', 'm.specular': '222222' },
  },
  {
    id: 'gouraud',
    title: 'Per-vertex (Gouraud) shading',
    description: 'The model at the vertices, colours interpolated: on a coarse sphere the highlight smears into the facets. The right half shades the same mesh per fragment.',
    state: { 'm.shading': 'vertex', segments: '12', 'm.specular': 'ffffff', 'm.shininess': '30', 'dir.x': '1.5', 'dir.y': '2', 'dir.z': '5', compare: 'other shading' },
  },
  {
    id: 'per-fragment',
    title: 'Per-fragment shading',
    description: 'Normals interpolated, the model per pixel: the same coarse sphere keeps a round highlight (right: per vertex).',
    state: { 'm.shading': 'fragment', segments: '12', 'm.specular': 'ffffff', 'm.shininess': '30', 'dir.x': '1.5', 'dir.y': '2', 'dir.z': '5', compare: 'other shading' },
  },
  {
    id: 'z-axis-camera',
    title: 'Does it make a difference? Z-axis camera',
    description: 'const vec3 lightDir = (0, 0, 1) in view coordinates: the light comes from the eye and follows the camera as you orbit.',
    state: { fixedLight: 'z-axis camera', 'dir.on': 'false', 'm.specular': '444444' },
  },
  {
    id: 'y-axis-camera',
    title: 'Does it make a difference? Y-axis camera',
    description: 'lightDir = (0, 1, 0) in view coordinates: always from the top of the screen, whichever way you orbit.',
    state: { fixedLight: 'y-axis camera', 'dir.on': 'false', 'm.specular': '444444' },
  },
  {
    id: 'y-axis-world',
    title: 'Does it make a difference? Y-axis world',
    description: 'lightDir = (0, 1, 0) in world coordinates: from the sky; orbit and the lit side stays put.',
    state: { fixedLight: 'y-axis world', 'dir.on': 'false', 'm.specular': '444444' },
  },
  {
    id: 'world-space',
    title: 'Lighting in world space',
    description: 'The same image computed in world coordinates instead of view coordinates (space = world).',
    state: { 'm.space': 'world', 'point.on': 'true', 'm.specular': 'ffffff' },
  },
  {
    id: 'two-sided',
    title: 'Two-sided lighting',
    description: 'A plane seen from behind, a point light on our side: abs(n·l) lights the back face; turn twoSided off and it goes dark (the clamp).',
    state: { probe: 'plane', 'm.twoSided': 'true', compare: 'off', 'point.on': 'true', 'point.x': '-0.6', 'point.y': '0.5', 'point.z': '-1.6', 'point.intensity': '1.5' },
  },
  {
    id: 'vertex-colors',
    title: 'Colour from the vertices',
    description: 'c_d and c_a from a colour attribute, interpolated (varying).',
    state: { colorSource: 'vertex', 'm.specular': '333333' },
  },
  {
    id: 'texture-color',
    title: 'Colour from a texture',
    description: 'c_d and c_a read from a texture map.',
    state: { colorSource: 'texture', 'm.specular': '333333' },
  },
  {
    id: 'three-lights',
    title: "three.js's lights",
    description: 'Ambient, hemisphere, directional, point and spot lights, read from three’s scene graph. The ambient colour is set to the diffuse one, as three has it, so the two halves compare like for like.',
    state: { hemisphere: 'true', 'point.on': 'true', 'spot.on': 'true', 'm.ambient': 'c8743a', 'm.specular': 'ffffff', 'm.shininess': '40' },
  },
  {
    id: 'no-recompile',
    title: 'Adding lights without recompiling',
    description: 'Eight extra point lights: change their number and watch three’s program count grow while ours stays at one.',
    state: { extraLights: '8', 'dir.intensity': '0.3', 'm.specular': 'ffffff' },
  },
];
