import type { Schema } from '../../../params/schema';

/** The library materials whose shaders the page edits, by the name the menu shows. */
export const LIBRARY_MATERIALS = ['PhongModelMaterial', 'PatternMaterial (lit stripes)'] as const;
export const SHAPES = ['sphere', 'plane', 'torusKnot'] as const;
export type Shape = (typeof SHAPES)[number];
export type Stage = 'vertex' | 'fragment';

export const EDITOR_SCHEMA = {
  mode: {
    type: 'enum',
    values: ['library', 'free'],
    default: 'library',
    doc: "'library': edit a library material's shaders (through three's onBeforeCompile). 'free': write your own THREE.ShaderMaterial, starting from the lecture's template.",
  },
  material: { type: 'enum', values: LIBRARY_MATERIALS, default: 'PhongModelMaterial', doc: 'Library mode: whose shaders to edit.' },
  shape: { type: 'enum', values: SHAPES, default: 'sphere', doc: 'The mesh the shaders draw: a sphere, a plane or a torus knot.' },
  lights: {
    type: 'boolean',
    default: false,
    doc: "Free mode: give the ShaderMaterial three's lights (lights: true, UniformsLib.lights merged into its uniforms): the lecture's 'tricky' way.",
  },
  stage: { type: 'enum', values: ['fragment', 'vertex'], default: 'fragment', doc: 'Which shader the editor shows.' },
  fs: { type: 'text', default: '', maxLength: 8000, doc: 'Your edit of the fragment shader (the lines that changed), kept so that a link shares it.' },
  vs: { type: 'text', default: '', maxLength: 8000, doc: 'Your edit of the vertex shader (the lines that changed), kept so that a link shares it.' },
} as const satisfies Schema;
