import type { ClaimRect, Preset } from '../../core/page';
import { classicPixel } from './formula';
import { distanceTo, eDotR, highlightAngle, highlightRow as peakRow, nDotH, nDotL, pointAt, rowAt as rowOfAngle, unit, type ClaimLight, type V3 } from './sphereView';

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

// Side by side and two cameras: each view is half the canvas, with the sphere in its middle
// (x = 0.25 and 0.75) at the same height as in one full view. A point `dx` of the canvas
// width left of a full view's centre is as far left of each view's centre.
const LEFT_VIEW: ClaimRect = [0.02, 0.1, 0.48, 0.9];
const RIGHT_VIEW: ClaimRect = [0.52, 0.1, 0.98, 0.9];
const LEFT_MIDDLE = 0.25;
// Canvas rows, to 1/10000 (a twentieth of a pixel), for readable claims.
const row = (degrees: number) => Number(rowOfAngle(degrees).toFixed(4));
const highlightRow = (l: ClaimLight) => Number(peakRow(l).toFixed(4));
const RIGHT_MIDDLE = 0.75;
const UNLIT_LEFT: [number, number] = [0.17, UNLIT[1]]; // UNLIT, 0.25 to the left
const P = 40; // the page's shininess (BASE_STATE)
const BASE = { diffuse: 'c8743a', specular: 'ffffff', lightAmbient: '1a1a26' } as const;

/** The page's classic pixel at the sphere's point `p` under one light of grey level `light` (s = 0 where n·l ≤ 0). */
function litPixel(terms: { diffuse: string; specular: string; lightAmbient: string }, l: ClaimLight, p: V3, model: 'blinn' | 'phong' = 'blinn', light = 1, shininess = P) {
  const nl = nDotL(l, p);
  const s = nl > 0 ? Math.pow(Math.max(model === 'blinn' ? nDotH(l, p) : eDotR(l, p), 0), shininess) : 0;
  return classicPixel({ ...terms, light, nl: Math.max(nl, 0), s });
}

// Directional against point light (lecture: "Light Geometry"): the same place, (0, 1.5, 1), as
// a direction towards a light infinitely far and as a point light 1.8 from the centre.
const GEOMETRY_AT: V3 = [0, 1.5, 1];
const DIRECTIONAL: ClaimLight = { direction: GEOMETRY_AT };
const POINT: ClaimLight = { position: GEOMETRY_AT };
const POINT_INTENSITY = 1.5; // the Point light's decay is 1 (LabLights): c_light = 1.5 / d
const pointPixel = (p: V3) => litPixel(BASE, POINT, p, 'blinn', POINT_INTENSITY / distanceTo(GEOMETRY_AT, p));
// 15° below the centre: lit by the directional light (n·l > 0), past the point light's terminator (n·(lightPos − p) < 0).
const BELOW = -15;
const ABOVE = 10; // lit by both, away from the highlights

// The lecture's lightPos (10, 10, 0), seen from the camera on the +x axis (azimuth 90). In the
// claims' frame (the camera on +z: view coordinates shifted by the camera distance 4.2 along z),
// given in view coordinates it is at (10, 10, 4.2); given in world coordinates it is (0, 10, 5.8)
// from the camera: (0, 10, 10).
const LIGHT_POS_VIEW: ClaimLight = { position: [10, 10, 4.2] };
const LIGHT_POS_WORLD: ClaimLight = { position: [0, 10, 10] };
const CENTRE: V3 = [0, 0, 1];

// The Y-axis lights in the claims' frame: along the view's y; the world's y seen from 40° above is (0, cos 40°, sin 40°).
const Y_VIEW: ClaimLight = { direction: [0, 1, 0] };
const Y_WORLD_FROM_40: ClaimLight = { direction: unit([0, Math.cos((40 * Math.PI) / 180), Math.sin((40 * Math.PI) / 180)]) };
const DIM = { ...BASE, specular: '444444' } as const;

// Phong against Blinn-Phong: the light above the camera, (0, 4, 5); a point 12° below the peak.
const PHONG_LIGHT: ClaimLight = { direction: [0, 4, 5] };
const PHONG_TERMS = { diffuse: '6b2f2f', specular: 'ffffff', lightAmbient: '1a1a26' } as const;
const PHONG_FLANK = highlightAngle(PHONG_LIGHT) - 12;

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
    description:
      "Phong's highlight, the reflection vector r = reflect(−l, n) against the eye vector e, on ours (left); right, ours with Blinn-Phong's (n·h)^p for the same p — wider. The light is above the camera: the highlight peaks on the middle line, where n halves l and e. Raise p for a sharper mirror.",
    state: { 'm.specularModel': 'phong', 'm.specular': 'ffffff', 'm.shininess': '40', 'm.diffuse': '6b2f2f', compare: 'other specular model', 'dir.x': '0', 'dir.y': '4', 'dir.z': '5' },
    layout: 'side-by-side',
    claim: {
      kind: 'all',
      of: [
        // Our Phong highlight, whole, where n halves l and e …
        { kind: 'brightestAt', region: LEFT_VIEW, at: [LEFT_MIDDLE, highlightRow(PHONG_LIGHT)], within: 2, formula: 'n = normalize(l + e)' },
        // … and its flank is (e·r)^p, Blinn-Phong's there is (n·h)^p.
        { kind: 'pixelEquals', at: [LEFT_MIDDLE, row(PHONG_FLANK)], rgb: litPixel(PHONG_TERMS, PHONG_LIGHT, pointAt(PHONG_FLANK), 'phong'), tolerance: 2, formula: 'c_a l_a + (n·l) c_d + (e·r)^40 c_s' },
        { kind: 'pixelEquals', at: [RIGHT_MIDDLE, row(PHONG_FLANK)], rgb: litPixel(PHONG_TERMS, PHONG_LIGHT, pointAt(PHONG_FLANK), 'blinn'), tolerance: 2, formula: 'c_a l_a + (n·l) c_d + (n·h)^40 c_s' },
      ],
    },
  },
  {
    id: 'blinn-specular',
    title: 'Specular: Blinn-Phong (n·h)^p',
    description: 'The half-vector form: for the same p its highlight is wider than Phong’s (about 4× the exponent matches). The light is above the camera, so the divider cuts the highlight in two — left Blinn-Phong, right Phong.',
    state: { 'm.specularModel': 'blinn', 'm.specular': 'ffffff', 'm.shininess': '20', 'm.diffuse': '6b2f2f', compare: 'other specular model', 'dir.x': '0', 'dir.y': '4', 'dir.z': '5' },
    layout: 'split',
    // The wider Blinn-Phong half is brighter than the mirrored Phong half.
    claim: { kind: 'regionDarker', a: BLINN_BAND.right, b: BLINN_BAND.left, by: 30 },
  },
  {
    id: 'full-model',
    title: 'Putting it together: the Phong lighting model',
    description: 'c_e + c_a l_a + Σ (n·l) c_light c_d + (n·h)^p c_light c_s, with its own ambient colour (three.js has none): where no light reaches, c_e + c_a l_a is left — blue on ours (left).',
    state: { 'm.emissive': '140806', 'm.ambient': '3355aa', 'm.diffuse': 'c8642a', 'm.specular': 'ffffff', 'm.shininess': '48', ambient: '404040', 'point.on': 'true' },
    layout: 'side-by-side',
    claim: { kind: 'pixelEquals', at: UNLIT_LEFT, rgb: classicPixel({ emissive: '140806', ambient: '3355aa', diffuse: 'c8642a', lightAmbient: '404040' }), tolerance: 2, formula: 'c_e + c_a l_a' },
  },
  {
    id: 'own-ambient',
    title: 'A separate ambient colour',
    description: 'c_a is the material’s own: a blue ambient reflectance under an orange diffuse (left, where the light does not reach) — MeshPhongMaterial cannot do this (right).',
    state: { 'm.ambient': '3060ff', 'm.diffuse': 'ff9030', ambient: '666666', 'm.specular': '222222' },
    layout: 'side-by-side',
    claim: { kind: 'pixelEquals', at: UNLIT_LEFT, rgb: classicPixel({ ambient: '3060ff', diffuse: 'ff9030', lightAmbient: '666666' }), tolerance: 2, formula: 'c_a l_a' },
  },
  {
    id: 'gouraud',
    title: 'Per-vertex (Gouraud) shading',
    description: 'The model at the vertices, colours interpolated: on a coarse sphere the highlight smears into the facets (left). The right half shades the same mesh per fragment; the light is above the camera, so the divider cuts the highlight in two.',
    state: { 'm.shading': 'vertex', segments: '12', 'm.specular': 'ffffff', 'm.shininess': '30', 'dir.x': '0', 'dir.y': '2', 'dir.z': '5', compare: 'other shading' },
    layout: 'split',
    // The left half of the highlight is not the one per-fragment shading draws on a round sphere.
    claim: { kind: 'regionsDiffer', a: GOURAUD_BAND, b: { rect: GOURAUD_BAND, with: { 'm.shading': 'fragment', ...ROUND } }, rmse: 15 },
  },
  {
    id: 'per-fragment',
    title: 'Per-fragment shading',
    description: 'Normals interpolated, the model per pixel: the same coarse sphere keeps a round highlight (left; right: per vertex, the halves of one highlight).',
    state: { 'm.shading': 'fragment', segments: '12', 'm.specular': 'ffffff', 'm.shininess': '30', 'dir.x': '0', 'dir.y': '2', 'dir.z': '5', compare: 'other shading' },
    layout: 'split',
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
    description:
      'const vec3 lightDir = (0, 0, 1) in view coordinates: the light comes from the eye — the middle of the picture is lit full on — and follows the camera. Left your camera, 40° above; right a second camera a quarter turn round, level: the same picture.',
    state: { fixedLight: 'z-axis camera', 'dir.on': 'false', 'm.specular': '444444', elevation: '40', compare: 'off' },
    layout: 'two-cameras',
    ownCamera: true,
    claim: {
      kind: 'all',
      of: [
        // n = l = e at the centre: c_a l_a + c_light c_d + c_light c_s, from either camera.
        { kind: 'pixelEquals', at: [LEFT_MIDDLE, 0.5], rgb: classicPixel({ ...DIM, nl: 1, s: 1 }), tolerance: 2, formula: 'c_a l_a + c_d + c_s' },
        { kind: 'pixelEquals', at: [RIGHT_MIDDLE, 0.5], rgb: classicPixel({ ...DIM, nl: 1, s: 1 }), tolerance: 2, formula: 'c_a l_a + c_d + c_s' },
        { kind: 'regionsMatch', a: LEFT_VIEW, b: RIGHT_VIEW, rmse: 2 },
      ],
    },
  },
  {
    id: 'y-axis-camera',
    title: 'Does it make a difference? Y-axis camera',
    description:
      'lightDir = (0, 1, 0) in view coordinates: always from the top of the screen, whichever the camera. Left your camera, 40° above the sphere — so this is not the sky; right a second camera, level and a quarter turn round: the same picture.',
    state: { fixedLight: 'y-axis camera', 'dir.on': 'false', 'm.specular': '444444', elevation: '40', compare: 'off' },
    layout: 'two-cameras',
    ownCamera: true,
    claim: {
      kind: 'all',
      of: [
        { kind: 'pixelEquals', at: [LEFT_MIDDLE, row(30)], rgb: litPixel(DIM, Y_VIEW, pointAt(30)), tolerance: 2, formula: 'c_a l_a + (n·l) c_d + (n·h)^40 c_s, l = view y' },
        { kind: 'pixelEquals', at: [RIGHT_MIDDLE, row(30)], rgb: litPixel(DIM, Y_VIEW, pointAt(30)), tolerance: 2, formula: 'the same, l = view y' },
        { kind: 'regionsMatch', a: LEFT_VIEW, b: RIGHT_VIEW, rmse: 2 },
      ],
    },
  },
  {
    id: 'y-axis-world',
    title: 'Does it make a difference? Y-axis world',
    description:
      'lightDir = (0, 1, 0) in world coordinates: from the sky, whichever the camera. Left your camera, 40° above: the lit cap is the top of the sphere, tipped towards you; right a second camera, level and a quarter turn round: lit from the top of the screen. Two pictures — the light stayed in the scene.',
    state: { fixedLight: 'y-axis world', 'dir.on': 'false', 'm.specular': '444444', elevation: '40', compare: 'off' },
    layout: 'two-cameras',
    ownCamera: true,
    claim: {
      kind: 'all',
      of: [
        { kind: 'pixelEquals', at: [LEFT_MIDDLE, 0.5], rgb: litPixel(DIM, Y_WORLD_FROM_40, [0, 0, 1]), tolerance: 2, formula: 'n·l = sin 40° at the centre' },
        { kind: 'pixelEquals', at: [RIGHT_MIDDLE, row(30)], rgb: litPixel(DIM, Y_VIEW, pointAt(30)), tolerance: 2, formula: 'level: l = view y' },
        { kind: 'regionsDiffer', a: LEFT_VIEW, b: RIGHT_VIEW, rmse: 20 },
      ],
    },
  },
  {
    id: 'directional-vs-point',
    title: 'Light geometry: directional against point light',
    description:
      'The same place, (0, 1.5, 1): left a directional light — one lhat for every point, as if infinitely far — right a point light there, lhat = normalize(lightPos − p) at each point p, fading as 1/d. The point light is near: its highlight sits higher, and it lights less than half the sphere (below the middle it is dark).',
    state: {
      compare: 'directional vs point',
      'm.diffuse': 'c8743a',
      'm.specular': 'ffffff',
      'm.shininess': '40',
      'dir.x': '0',
      'dir.y': '1.5',
      'dir.z': '1',
      'point.x': '0',
      'point.y': '1.5',
      'point.z': '1',
      'point.color': 'ffffff',
      'point.intensity': String(POINT_INTENSITY),
    },
    layout: 'side-by-side',
    claim: {
      kind: 'all',
      of: [
        { kind: 'brightestAt', region: LEFT_VIEW, at: [LEFT_MIDDLE, highlightRow(DIRECTIONAL)], within: 2, formula: 'directional: n = normalize(l + e)' },
        { kind: 'brightestAt', region: RIGHT_VIEW, at: [RIGHT_MIDDLE, highlightRow(POINT)], within: 2, formula: 'point: n = normalize(l(p) + e)' },
        { kind: 'pixelEquals', at: [LEFT_MIDDLE, row(BELOW)], rgb: litPixel(BASE, DIRECTIONAL, pointAt(BELOW)), tolerance: 2, formula: '15° below the middle, directional: lit' },
        { kind: 'pixelEquals', at: [RIGHT_MIDDLE, row(BELOW)], rgb: classicPixel(BASE), tolerance: 2, formula: 'point: n·l < 0, c_a l_a only' },
        { kind: 'pixelEquals', at: [RIGHT_MIDDLE, row(ABOVE)], rgb: pointPixel(pointAt(ABOVE)), tolerance: 2, formula: '10° above, point: c_light = 1.5/d, l = normalize(lightPos − p)' },
      ],
    },
  },
  {
    id: 'light-pos-view-world',
    title: 'Light geometry: a point light in view against world coordinates',
    description:
      "The lecture's const vec3 lightPos = vec3(10, 10, 0), seen from a camera on the world's x axis: left given in view coordinates (up and to the right of the camera, wherever it goes), right in world coordinates (a fixed place in the scene; the lecture's wPosition − lightPos form). From here the two are far apart: the lit sides differ. (The lecture's normalize(fPosition − lightPos) points away from the light: towards it is lightPos − fPosition.)",
    state: { fixedLight: 'lightPos view', 'dir.on': 'false', compare: 'other frame', azimuth: '90' },
    layout: 'side-by-side',
    ownCamera: true,
    claim: {
      kind: 'all',
      of: [
        { kind: 'pixelEquals', at: [LEFT_MIDDLE, 0.5], rgb: litPixel(BASE, LIGHT_POS_VIEW, CENTRE), tolerance: 2, formula: 'view: n·l = 3.2/14.5 at the centre' },
        { kind: 'pixelEquals', at: [RIGHT_MIDDLE, 0.5], rgb: litPixel(BASE, LIGHT_POS_WORLD, CENTRE), tolerance: 2, formula: 'world: n·l = 9/13.5 at the centre' },
        { kind: 'brightestAt', region: RIGHT_VIEW, at: [RIGHT_MIDDLE, highlightRow(LIGHT_POS_WORLD)], within: 2, formula: 'world: n = normalize(l + e)' },
        { kind: 'regionsDiffer', a: LEFT_VIEW, b: RIGHT_VIEW, rmse: 20 },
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
    layout: 'split',
    // three's half is what ours draws there.
    claim: { kind: 'regionsMatch', a: RIGHT_HALF, b: { rect: RIGHT_HALF, with: { compare: 'off' } }, rmse: 1.5 },
  },
  {
    id: 'brdf-three',
    title: "What three does differently: brdf 'three'",
    description:
      "Left the lecture's classic model, right ours with brdf 'three': the diffuse term divided by π (darker under the same lights) and three's normalised Blinn-Phong with Fresnel (a brighter highlight) — exactly MeshPhongMaterial's picture.",
    state: { compare: 'other brdf', 'point.on': 'true' },
    layout: 'split',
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
