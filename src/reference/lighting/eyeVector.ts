import { normalize, scale, sub, type Vec3 } from '../vec3';

/** Twins of slEyeVectorView and slEyeVectorWorld (src/glsl/lighting/eyeVector*.glsl). `back` is the camera's +z axis in world space. */
export const eyeVectorView = (p: Vec3, orthographic: boolean): Vec3 => (orthographic ? [0, 0, 1] : normalize(scale(p, -1)));
export const eyeVectorWorld = (p: Vec3, cameraPos: Vec3, back: Vec3, orthographic: boolean): Vec3 =>
  orthographic ? normalize(back) : normalize(sub(cameraPos, p));
