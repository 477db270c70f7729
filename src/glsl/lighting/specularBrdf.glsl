// slSpecularBrdf — the specular sum of the lights (SlLightSums.specular) times the material's c_s;
// with SL_BRDF_THREE the sum holds c_s already and is returned as it is.
// Twin: specularBrdf in src/reference/lighting/brdf.ts
#ifndef SL_FNC_SPECULARBRDF
#define SL_FNC_SPECULARBRDF
vec3 slSpecularBrdf(vec3 sum, vec3 specularColor) {
#ifdef SL_BRDF_THREE
  return sum;
#else
  return sum * specularColor;
#endif
}
#endif
