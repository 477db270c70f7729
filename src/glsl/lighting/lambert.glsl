// lambert — Lambertian diffuse reflectance, n·l clamped at zero (light from behind adds nothing).
// lambertTwoSided — the lecture's abs(dot(n, l)): lit from whichever side faces the light.
// n, l: unit normal and unit vector to the light, in the same space.
float lambert(vec3 n, vec3 l) {
  return max(dot(n, l), 0.0);
}

float lambertTwoSided(vec3 n, vec3 l) {
  return abs(dot(n, l));
}
