// slEyeVectorView / slEyeVectorWorld — unit vector from a surface point towards the eye. An
// orthographic camera looks along one direction: +z in view space, the camera's +z axis (read from
// the view matrix) in world space. `orthographic` is known when the shader is built.
// Twins: eyeVectorView, eyeVectorWorld in src/reference/lighting/eyeVector.ts (GLSL siblings: src/glsl/lighting/eyeVector*.glsl)
import { normalize, vec3 } from 'three/tsl';
import type { Mat4, Vec3, Vec4 } from './types';

export const slEyeVectorView = (p: Vec3, orthographic: boolean): Vec3 => (orthographic ? vec3(0, 0, 1) : normalize(p.negate()));

// three's typings give a matrix node no element(); TSL has it (a column, as GLSL's m[i])
type Columns = { element(i: number): Vec4 };

export function slEyeVectorWorld(p: Vec3, cameraPos: Vec3, view: Mat4, orthographic: boolean): Vec3 {
  if (!orthographic) return normalize(cameraPos.sub(p));
  // view[i][2]: row 2 of the view matrix, the camera's +z axis in world space
  const m = view as unknown as Columns;
  return normalize(vec3(m.element(0).z, m.element(1).z, m.element(2).z));
}
