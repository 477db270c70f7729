// The exercise-set file, `shading-lab-exercises/1` (docs/exercises.md; JSON Schema:
// src/course/exercises.schema.json). These types are what validate.ts returns: a value of
// them has been checked field by field, so grading and the page never re-check it.

export const SET_FORMAT = 'shading-lab-exercises/1';

/** The probes an exercise is drawn on (src/course/scene.ts makes them). */
export const GEOMETRIES = ['knot', 'bowl', 'coarseSphere', 'plane', 'colouredKnot', 'sphere', 'box'] as const;
export type GeometryName = (typeof GEOMETRIES)[number];

/** The textures a uniform or a target may name. */
export const TEXTURES = ['uvGrid', 'checker'] as const;
export type TextureName = (typeof TEXTURES)[number];

export const TARGET_MATERIALS = ['phong', 'pattern', 'texture'] as const;
export type TargetMaterial = (typeof TARGET_MATERIALS)[number];

export type Triple = readonly [number, number, number];
/** A uniform's value in a view: a float, a vec3 (three numbers) or a sampler2D (a texture by name). */
export type UniformValue = number | Triple | { readonly texture: TextureName };

export interface ShaderPair {
  vertex: string;
  fragment: string;
}

/** The kinds of three's lights a view may put in the scene (for an exercise with `lights: true`). */
export const LIGHT_TYPES = ['ambient', 'directional', 'point'] as const;
export type LightType = (typeof LIGHT_TYPES)[number];

/**
 * One of three's lights, as three takes it: colour (linear RGB) and intensity (1 unless
 * given). A directional light shines from `position` towards the origin (its target); a
 * point light is at `position`, with three's `distance` (0: no cut-off) and `decay` (2).
 */
export type SceneLight =
  | { type: 'ambient'; color: Triple; intensity?: number }
  | { type: 'directional'; color: Triple; intensity?: number; position: Triple }
  | { type: 'point'; color: Triple; intensity?: number; position: Triple; distance?: number; decay?: number };

/** One picture the verdict is taken on. */
export interface ExerciseView {
  label: string;
  camera: Triple;
  /** The object's rotation, Euler XYZ in radians. */
  rotation?: Triple;
  /** The object's scale per axis (a non-uniform one tells the inverse transpose from the model matrix). */
  scale?: Triple;
  uniforms: Readonly<Record<string, UniformValue>>;
  /** three's lights in the scene of this view; only with the exercise's `lights: true`. */
  sceneLights?: readonly SceneLight[];
}

export interface Mistake {
  id: string;
  message: string;
  code: ShaderPair;
}

/**
 * The library's material that draws the target, its options as the material takes them.
 * Anywhere inside `options` (and in `ambientLight`), `{"uniform": "name"}` stands for that
 * uniform's value in the view being drawn, so one target follows every view.
 */
export interface TargetSpec {
  material: TargetMaterial;
  options: Readonly<Record<string, unknown>>;
  /** three's AmbientLight colour in the target's scene (the model's l_a), phong only. */
  ambientLight?: Triple | { readonly uniform: string };
}

/** Source checks: the code (comments stripped) must not contain these tokens. */
export interface Rules {
  forbid?: readonly { token: string; message: string }[];
}

export interface Exercise {
  id: string;
  title: string;
  statement: string;
  /** Where in the lecture it belongs (shown above the title; orders the built-in course). */
  section?: string;
  geometry: GeometryName;
  /** Both faces drawn (two-sided lighting). */
  doubleSided?: boolean;
  /** The geometry's `color` attribute is declared for the shaders (three's vertexColors). */
  vertexColors?: boolean;
  /** The ShaderMaterial has three's `lights: true`: three fills its light uniforms from each view's `sceneLights`. */
  lights?: boolean;
  starter: ShaderPair;
  solution: ShaderPair;
  views: readonly ExerciseView[];
  hints: readonly string[];
  mistakes: readonly Mistake[];
  /** Without it, the teacher's solution drawn by the lab is the target. */
  target?: TargetSpec;
  rules?: Rules;
}

export interface ExerciseSet {
  format: typeof SET_FORMAT;
  title: string;
  exercises: readonly Exercise[];
}
