import type { Schema } from '../../../params/schema';

/**
 * The Materials page's settings: the lecture's "What does THREE actually do?", its
 * "Alternative Workflow" (metalness and roughness against c_s and p) and "Transformations of
 * Normals" (by the inverse transpose, or not).
 */
export const MATERIALS_PAGE_SCHEMA = {
  section: {
    type: 'enum',
    values: ['four materials', 'workflow', 'normals'],
    default: 'four materials',
    group: 'Show',
    label: 'what to show',
    doc: 'four materials: one sphere under ShaderMaterial (ours), MeshPhong, MeshStandard and MeshPhysical. workflow: metalness/roughness (MeshStandardMaterial) beside specular colour/shininess (ours). normals: a stretched sphere lit with normals by the normal matrix against the model-view matrix.',
  },
  color: { type: 'color', default: '#c8743a', group: 'Surface', label: 'surface colour', symbol: 'c_d', doc: 'The surface colour: c_d for the Phong materials, the base colour (color) for Standard and Physical.' },
  specular: { type: 'color', default: '#ffffff', group: 'Surface', label: 'specular colour', symbol: 'c_s', doc: "c_s: the specular colour of the Phong materials (the workflow's right half unless it follows metalness)." },
  shininess: { type: 'number', default: 40, min: 1, max: 1000, ui: { min: 1, max: 256, step: 1 }, group: 'Surface', label: 'shininess', symbol: 'p', doc: 'p: how focused the highlight is (the Phong materials).' },
  metalness: { type: 'number', default: 0, min: 0, max: 1, ui: { min: 0, max: 1, step: 0.01 }, group: 'Surface', label: 'metalness', doc: 'MeshStandardMaterial.metalness: a metal keeps its colour in the highlight and has no diffuse; a plastic has a white highlight.' },
  roughness: { type: 'number', default: 0.4, min: 0, max: 1, ui: { min: 0, max: 1, step: 0.01 }, group: 'Surface', label: 'roughness', doc: 'MeshStandardMaterial.roughness: dull (1) or shiny (0): the size and strength of the highlight.' },
  follow: {
    type: 'boolean',
    default: true,
    group: 'Workflow',
    label: 'ours follows metalness and roughness',
    doc: "The workflow's right half (ours) takes c_d, c_s and p from metalness and roughness, through the library's converter toPhongModel; off, it keeps its own c_s and p.",
  },
  stretch: { type: 'number', default: 0.35, min: 0.05, max: 4, ui: { min: 0.1, max: 3, step: 0.05 }, group: 'Normals', label: 'vertical stretch', doc: 'The sphere is scaled by (1, stretch, 1): any stretch but 1 bends the normals wrongly unless they go through the inverse transpose.' },
} as const satisfies Schema;

/** The options each section uses: the others' controls are hidden, not left dead. */
export function usedOptions(values: Record<string, unknown>): string[] {
  if (values.section === 'workflow') return ['section', 'color', 'metalness', 'roughness', 'follow', ...(values.follow ? [] : ['specular', 'shininess'])];
  if (values.section === 'normals') return ['section', 'color', 'stretch'];
  return ['section', 'color', 'specular', 'shininess', 'metalness', 'roughness'];
}
