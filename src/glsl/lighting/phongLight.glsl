// slPhongLight — adds one light to the sums: arriving from unit direction l with colour × intensity cl,
// at unit normal n, unit eye vector e; specularColor c_s (used by brdf 'three'), p the shininess.
//   brdf 'classic' (the lecture): diffuse += max(n·l,0)·cl, specular += s·cl;
//   SL_BRDF_THREE (MeshPhongMaterial's): three's normalised Blinn-Phong with Schlick Fresnel
//   (BRDF_BlinnPhong, c_s inside); with SL_SPECULAR_PHONG the energy-normalised Phong lobe
//   (p + 2)/(2π) (Lafortune & Willems 1994) in place of Blinn-Phong's (p/2 + 1)/(4π).
// SL_TWO_SIDED turns n towards the light (the lecture's |n·l|). With SL_BRDF_THREE it needs
// three's <common> and <bsdfs>; that branch is specified by three itself (tested against
// MeshPhongMaterial), the twin by the 'classic' one.
// Twin: phongLight in src/reference/lighting/phongModel.ts
#ifndef SL_FNC_PHONGLIGHT
#define SL_FNC_PHONGLIGHT
#include <sl_lightSums>
#include <sl_lambert>
#include <sl_phongSpecular>
#include <sl_specularTerm>
void slPhongLight(inout SlLightSums sums, vec3 n, vec3 l, vec3 e, vec3 cl, vec3 specularColor, float p) {
#ifdef SL_TWO_SIDED
  n = faceforward(n, -l, n);
#endif
  float dotNL = slLambert(n, l);
  sums.diffuse += dotNL * cl;
#if defined(SL_BRDF_THREE) && defined(SL_SPECULAR_PHONG)
  vec3 h = normalize(l + e);
  vec3 F = F_Schlick(specularColor, 1.0, saturate(dot(e, h)));
  sums.specular += dotNL * cl * F * (RECIPROCAL_PI * 0.5 * (p + 2.0)) * slPhongSpecular(n, l, e, p);
#elif defined(SL_BRDF_THREE)
  sums.specular += dotNL * cl * BRDF_BlinnPhong(l, e, n, specularColor, p);
#else
  sums.specular += slSpecularTerm(n, l, e, p) * cl;
#endif
}
#endif
