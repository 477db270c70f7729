// slEyeVectorView — unit vector from surface point p (view space) towards the eye. An orthographic camera
// looks along one direction, so every point sees the same eye vector, +z.
// Twin: eyeVectorView in src/reference/lighting/eyeVector.ts
#ifndef SL_FNC_EYEVECTORVIEW
#define SL_FNC_EYEVECTORVIEW
vec3 slEyeVectorView(vec3 p, bool orthographic) {
  return orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-p);
}
#endif
