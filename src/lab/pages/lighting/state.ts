import type { Schema } from '../../../index';
import { RENDERER_OPTION } from '../../core/rendererSwitch';

const light = (group: string, on: boolean, color: string, intensity: number, [x, y, z]: [number, number, number]) =>
  ({
    [`${group}.on`]: { type: 'boolean', default: on, group: title(group), label: 'on', doc: `Switch the ${title(group).toLowerCase()} on or off (ours never recompiles).` },
    [`${group}.color`]: { type: 'color', default: color, group: title(group), label: 'light colour', doc: 'Light colour.' },
    [`${group}.intensity`]: { type: 'number', default: intensity, min: 0, ui: { min: 0, max: 4, step: 0.01 }, group: title(group), label: 'intensity', symbol: 'c_light', doc: 'c_light = colour × intensity.' },
    [`${group}.x`]: { type: 'number', default: x, ui: { min: -6, max: 6, step: 0.05 }, group: title(group), label: `${where(group)} x`, doc: `${where(group, true)} x (world).` },
    [`${group}.y`]: { type: 'number', default: y, ui: { min: -6, max: 6, step: 0.05 }, group: title(group), label: `${where(group)} y`, doc: `${where(group, true)} y (world).` },
    [`${group}.z`]: { type: 'number', default: z, ui: { min: -6, max: 6, step: 0.05 }, group: title(group), label: `${where(group)} z`, doc: `${where(group, true)} z (world).` },
  }) as const;

// A directional light's x, y, z are a direction towards it (three: position − target); the others' a position.
function where(group: string, long = false): string {
  if (group === 'dir') return long ? 'Direction towards the light (from its target at the origin),' : 'direction to light';
  return long ? 'Position' : 'light position';
}

function title(group: string): string {
  return { dir: 'Directional light', point: 'Point light', spot: 'Spot light' }[group] ?? group;
}

/** The Lighting page's own settings (the material's options come from PHONG_MODEL_SCHEMA). */
export const LIGHTING_PAGE_SCHEMA = {
  probe: { type: 'enum', values: ['sphere', 'plane', 'torus knot'], default: 'sphere', group: 'Probe', label: 'test probe', doc: 'The sphere is the test probe; the plane shows two-sided lighting from behind.' },
  segments: { type: 'number', integer: true, default: 64, min: 3, max: 256, ui: { min: 3, max: 128, step: 1 }, group: 'Probe', label: 'segments (tessellation)', doc: 'Tessellation: few segments make per-vertex (Gouraud) shading visible.' },
  colorSource: { type: 'enum', values: ['uniform', 'vertex', 'texture'], default: 'uniform', group: 'Probe', label: 'colour from', doc: 'Where c_d and c_a come from: the material, the vertices (a colour attribute) or a texture.' },
  fixedLight: {
    type: 'enum',
    values: ['none', 'z-axis camera', 'y-axis camera', 'y-axis world', 'lightPos view', 'lightPos world'],
    default: 'none',
    group: 'Probe',
    label: "the shader's own light",
    doc: "A light owned by the material, as the lecture's const vec3 lightDir: along the camera's Z or Y axis, or the world's Y axis; or its point light const vec3 lightPos = (10, 10, 0), given in view or in world coordinates (no falloff, as the lecture's shader has none).",
  },
  fixedIntensity: {
    type: 'number',
    default: 1,
    min: 0,
    ui: { min: 0, max: 4, step: 0.01 },
    group: 'Probe',
    label: "its light colour (grey)",
    symbol: 'c_light',
    doc: "c_light of the fixed light (the lecture's lightColor, as a grey level).",
  },
  azimuth: { type: 'number', default: 0, min: -360, max: 360, ui: { min: -180, max: 180, step: 1 }, group: 'View', label: 'camera azimuth (°)', doc: 'Camera position: degrees around the vertical axis (0: on the +z axis, looking at the probe).' },
  elevation: { type: 'number', default: 0, min: -89, max: 89, ui: { min: -89, max: 89, step: 1 }, group: 'View', label: 'camera elevation (°)', doc: 'Camera position: degrees above the horizon. Off 0, the camera\'s Y axis is not the world\'s.' },
  layout: {
    type: 'enum',
    values: ['auto', 'split', 'side-by-side', 'two-cameras'],
    default: 'auto',
    group: 'View',
    label: 'layout',
    doc: "How the two sides are shown: one picture cut by a divider, two views of one camera side by side, or the right view from a second camera (a quarter turn round). 'auto': the demo's choice, else side by side on the sphere and split on the plane and knot.",
  },
  colorManagement: {
    type: 'enum',
    values: ['three', 'none'],
    default: 'three',
    group: 'View',
    label: 'colour management',
    doc: "'three': three's colour management — colours are sRGB, decoded to linear, lit in linear space and encoded to sRGB for the screen. 'none': as the lecture's ShaderMaterial — the numbers as written are the numbers lit and the numbers on screen (linear output, no decoding).",
  },
  compare: {
    type: 'enum',
    values: ['MeshPhongMaterial', 'other brdf', 'other shading', 'other specular model', 'other twoSided', 'other frame', 'directional vs point', 'off'],
    default: 'MeshPhongMaterial',
    group: 'Compare',
    label: 'compare with',
    doc: "Right: three's own MeshPhongMaterial under the same lights, or ours with the other brdf (classic/three: brdf 'three' is MeshPhongMaterial's maths), the other shading (vertex/fragment), the other specular model (Blinn/Phong), twoSided the other way (|n·l| / max(n·l, 0)) or the fixed light in the other frame (view/world). 'directional vs point': left the directional light alone, right the point light alone.",
  },
  piCompensate: {
    type: 'boolean',
    default: true,
    group: 'Compare',
    label: "three's lights × π",
    doc: "three's Phong divides the diffuse term by π (physical light units): with ours on brdf 'classic', multiply three's lights by π so both halves get the same light. With brdf 'three' both divide, and nothing is compensated.",
  },
  ambient: { type: 'color', default: '#1a1a26', group: 'Ambient light', label: 'ambient light', symbol: 'l_a', doc: 'AmbientLight colour × intensity: l_a.' },
  hemisphere: { type: 'boolean', default: false, group: 'Ambient light', label: 'sky and ground (hemisphere)', doc: 'Add a HemisphereLight (sky blue above, brown below) into l_a.' },
  ...light('dir', true, '#ffffff', 1, [3, 4, 5]),
  ...light('point', false, '#ffaa55', 2, [-2.5, 1.5, 2.5]),
  ...light('spot', false, '#88bbff', 3, [0, 4, 2]),
  extraLights: {
    type: 'number',
    integer: true,
    default: 0,
    min: 0,
    max: 12,
    ui: { min: 0, max: 12, step: 1 },
    group: 'Compare',
    label: 'extra point lights',
    doc: 'Extra coloured point lights circling the probe: watch three’s program count grow while ours stays.',
  },
  ...RENDERER_OPTION,
} as const satisfies Schema;
