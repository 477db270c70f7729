// slDiffuseBrdf — the BRDF's diffuse factor for a diffuse colour: the colour itself in the lecture's
// model, BRDF_Lambert's colour/π with SL_BRDF_THREE (then needs three's <bsdfs>).
// Twin: diffuseBrdf in src/reference/lighting/brdf.ts
#ifndef SL_FNC_DIFFUSEBRDF
#define SL_FNC_DIFFUSEBRDF
vec3 slDiffuseBrdf(vec3 color) {
#ifdef SL_BRDF_THREE
  return BRDF_Lambert(color);
#else
  return color;
#endif
}
#endif
