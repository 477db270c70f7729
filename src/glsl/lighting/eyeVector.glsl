// eyeVector — unit vector from surface point p towards the eye, in view or world space.
// Orthographic cameras look along one direction, so every point sees the same eye vector.
vec3 eyeVectorView(vec3 p, bool orthographic) {
  return orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-p);
}

vec3 eyeVectorWorld(vec3 p, vec3 cameraPos, mat4 view, bool orthographic) {
  vec3 back = vec3(view[0][2], view[1][2], view[2][2]);
  return orthographic ? normalize(back) : normalize(cameraPos - p);
}
