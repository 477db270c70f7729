// phongModel — the local lighting model, kept as light sums so that the material's colours
// (uniform, vertex colour, texture, pattern) multiply them once, after the loop:
//   brdf 'classic' (the lecture):  color = c_e + c_a·l_a + c_d·Σ max(n·l,0)·c_light + c_s·Σ s·c_light
//   brdf 'three' (MeshPhongMaterial): the same sums with Lambert's 1/π and three's normalised
//   Blinn-Phong with Schlick Fresnel (BRDF_BlinnPhong), which already holds c_s; with
//   SL_SPECULAR_PHONG the energy-normalised Phong lobe instead.
// LightSums: ambient = l_a (irradiance from ambient, hemisphere and probe lights), diffuse =
// Σ max(n·l,0)·c_light, specular = Σ s·c_light ('classic') or Σ (n·l)·c_light·BRDF ('three').
// SL_SPECULAR_PHONG picks (e·r)^p, otherwise Blinn's (n·h)^p; SL_TWO_SIDED flips n towards each light.
struct LightSums {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

float specularTerm(vec3 n, vec3 l, vec3 e, float p) {
#ifdef SL_SPECULAR_PHONG
  return phongSpecular(n, l, e, p);
#else
  return blinnSpecular(n, l, e, p);
#endif
}

// Adds one light arriving from unit direction l with colour × intensity cl; p is the shininess.
void slLight(inout LightSums sums, vec3 n, vec3 l, vec3 e, vec3 cl, vec3 specularColor, float p) {
#ifdef SL_TWO_SIDED
  n = faceforward(n, -l, n);
#endif
  float dotNL = lambert(n, l);
  sums.diffuse += dotNL * cl;
#if defined(SL_BRDF_THREE) && defined(SL_SPECULAR_PHONG)
  // Phong's (e·r)^p given three's treatment: Schlick Fresnel, and the energy-normalised
  // Phong lobe (p + 2)/(2π) (Lafortune & Willems 1994) in place of Blinn-Phong's (p/2 + 1)/(4π).
  vec3 h = normalize(l + e);
  vec3 F = F_Schlick(specularColor, 1.0, saturate(dot(e, h)));
  sums.specular += dotNL * cl * F * (RECIPROCAL_PI * 0.5 * (p + 2.0)) * phongSpecular(n, l, e, p);
#elif defined(SL_BRDF_THREE)
  sums.specular += dotNL * cl * BRDF_BlinnPhong(l, e, n, specularColor, p);
#else
  sums.specular += specularTerm(n, l, e, p) * cl;
#endif
}

// The BRDF's diffuse factor: 1/π for three's Lambert, 1 for the lecture's.
vec3 slDiffuseBrdf(vec3 color) {
#ifdef SL_BRDF_THREE
  return BRDF_Lambert(color);
#else
  return color;
#endif
}

// The specular sum times the material's c_s ('three' has it inside the sum already).
vec3 slSpecularBrdf(vec3 sum, vec3 specularColor) {
#ifdef SL_BRDF_THREE
  return sum;
#else
  return sum * specularColor;
#endif
}
