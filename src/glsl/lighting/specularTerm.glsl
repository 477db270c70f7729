// slSpecularTerm — the lecture's highlight s: Phong's (e·r)^p with SL_SPECULAR_PHONG, else Blinn's (n·h)^p.
// n: unit normal; l: unit vector to the light; e: unit vector to the eye; p: shininess.
// Twin: specularTerm in src/reference/lighting/phongModel.ts
#ifndef SL_FNC_SPECULARTERM
#define SL_FNC_SPECULARTERM
#include <sl_phongSpecular>
#include <sl_blinnSpecular>
float slSpecularTerm(vec3 n, vec3 l, vec3 e, float p) {
#ifdef SL_SPECULAR_PHONG
  return slPhongSpecular(n, l, e, p);
#else
  return slBlinnSpecular(n, l, e, p);
#endif
}
#endif
