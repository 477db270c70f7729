// slBlinnSpecular — Blinn-Phong highlight max(n·h, 0)^p with the half vector h = normalize(l + e); zero where n·l <= 0.
// n: unit normal; l: unit vector to the light; e: unit vector to the eye; p: shininess >= 0.
// h is normalised by hand so that l = -e gives 0, not NaN.
// Twin: blinnSpecular in src/reference/lighting/blinnSpecular.ts
#ifndef SL_FNC_BLINNSPECULAR
#define SL_FNC_BLINNSPECULAR
float slBlinnSpecular(vec3 n, vec3 l, vec3 e, float p) {
  vec3 h = l + e;
  h *= inversesqrt(max(dot(h, h), 1e-12));
  float lit = 1.0 - step(dot(n, l), 0.0);
  return lit * pow(max(dot(n, h), 1e-8), p);
}
#endif
