import type { PatternOptions, PhongModelOptions, TextureMaterialOptions } from '../../../index';

/** A linear-RGB colour or a vector, as the uniform's three numbers. */
export type Triple = readonly [number, number, number];
/** A uniform's value in a view: a number, three numbers (vec3), or a texture by name. */
export type UniformValue = number | Triple | { texture: TextureName };

export type TextureName = 'uvGrid' | 'checker';
export type GeometryName = 'knot' | 'bowl' | 'coarseSphere' | 'plane' | 'colouredKnot';

/** One picture the verdict is taken on: a camera, the object's turn and the uniforms' values. */
export interface ExerciseView {
  /** What differs in this view, in a few words ("camera above, light from the left"). */
  label: string;
  camera: Triple;
  /** The object's rotation (Euler XYZ, radians); none by default. */
  rotation?: Triple;
  uniforms: Readonly<Record<string, UniformValue>>;
}

/**
 * The target: the LIBRARY's material configured as the exercise asks (never the reference
 * solution), with the scene's ambient light l_a where the exercise has one.
 */
export type TargetSpec =
  | { material: 'phong'; options: PhongModelOptions; ambientLight?: Triple }
  | { material: 'pattern'; options: PatternOptions }
  | { material: 'texture'; options: Omit<TextureMaterialOptions, 'map'>; map: TextureName };

export interface ShaderPair {
  vertex: string;
  fragment: string;
}

/** A typical error, as code (the solution with that error made), and what to tell a student who made it. */
export interface Mistake {
  id: string;
  message: string;
  code: ShaderPair;
}

export interface Exercise {
  id: string;
  title: string;
  /** The lecture's slide it follows. */
  slide: string;
  /** What to write, in a few sentences. */
  statement: string;
  geometry: GeometryName;
  /** Both faces drawn (two-sided lighting). */
  doubleSided?: boolean;
  /** The geometry's `color` attribute is declared for the shader (three's vertexColors). */
  vertexColors?: boolean;
  starter: ShaderPair;
  solution: ShaderPair;
  hints: readonly string[];
  /** At least two, differing in camera and in a light or a parameter, so a hard-coded picture fails. */
  views: readonly ExerciseView[];
  target(view: ExerciseView): TargetSpec;
  mistakes: readonly Mistake[];
}
