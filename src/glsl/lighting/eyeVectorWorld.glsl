// slEyeVectorWorld — unit vector from surface point p (world space) towards the eye at cameraPos; with an
// orthographic camera, the camera's +z axis read from the view matrix (the same for every point).
// Twin: eyeVectorWorld in src/reference/lighting/eyeVector.ts
#ifndef SL_FNC_EYEVECTORWORLD
#define SL_FNC_EYEVECTORWORLD
vec3 slEyeVectorWorld(vec3 p, vec3 cameraPos, mat4 view, bool orthographic) {
  vec3 back = vec3(view[0][2], view[1][2], view[2][2]);
  return orthographic ? normalize(back) : normalize(cameraPos - p);
}
#endif
